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

# The case studies with their data files, figures and report (the main job).
find_package(nlohmann_json 3 REQUIRED)
add_library(hybridyn_cases STATIC src/case_report.cpp)
target_link_libraries(hybridyn_cases PUBLIC hybridyn_models PRIVATE nlohmann_json::nlohmann_json)

add_executable(hybridyn src/main.cpp)
target_link_libraries(hybridyn PRIVATE hybridyn_cases hybridyn_models CLI11::CLI11)
