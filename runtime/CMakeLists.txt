# The runtime: Eigen on top of the generated functions; never GiNaC.
add_library(hybridyn_runtime STATIC
  src/model.cpp src/generated_terms.cpp src/hybrid_structure.cpp src/forward_kinematics.cpp
  src/assembly_modes.cpp src/inverse_kinematics.cpp src/differential_kinematics.cpp src/singularity.cpp
  src/case_studies.cpp src/inverse_dynamics.cpp src/newton_euler.cpp src/forward_dynamics.cpp)
target_include_directories(hybridyn_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>)
target_link_libraries(hybridyn_runtime PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
add_dependencies(hybridyn_runtime hybridyn_generate)

# The shipped models, for the command line, tests and benchmarks.
add_library(hybridyn_models STATIC src/models.cpp)
target_link_libraries(hybridyn_models PUBLIC hybridyn_runtime
  hybridyn_model_3prs_rrp hybridyn_model_3prs_rrp_extended hybridyn_model_fourbar)

add_executable(hybridyn src/main.cpp)
target_link_libraries(hybridyn PRIVATE hybridyn_models CLI11::CLI11)
