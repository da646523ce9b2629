# The runtime: Eigen on top of the generated functions; never GiNaC.
add_library(hybridyn_runtime STATIC
  src/model.cpp src/generated_terms.cpp src/inverse_dynamics.cpp src/forward_dynamics.cpp
  src/assembly.cpp src/tool_kinematics.cpp src/singularity_analysis.cpp src/model_files.cpp src/trajectory.cpp
  src/process.cpp src/verification.cpp src/worker_pool.cpp src/written_kkt_comparison.cpp src/batch_dynamics.cpp src/grid_continuation.cpp
  src/output_files.cpp)
target_compile_definitions(hybridyn_runtime PRIVATE HYBRIDYN_VERSION="${PROJECT_VERSION}")
target_link_libraries(hybridyn_runtime PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(hybridyn_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hybridyn_runtime PUBLIC cxx_std_17)
target_link_libraries(hybridyn_runtime PUBLIC Eigen3::Eigen Threads::Threads)
if(HYBRIDYN_ARCH)  # the top-level CMakeLists.txt says why PUBLIC
  target_compile_options(hybridyn_runtime PUBLIC -march=${HYBRIDYN_MARCH})
  target_compile_definitions(hybridyn_runtime PRIVATE HYBRIDYN_ARCH="${HYBRIDYN_MARCH}")
endif()
# The generated code's options (the top-level CMakeLists.txt says why), for the models compiled on first use.
target_compile_definitions(hybridyn_runtime PRIVATE
                           HYBRIDYN_GENERATED_CODE_OPTIONS="${HYBRIDYN_GENERATED_CODE_OPTIONS_TEXT}")
set_target_properties(hybridyn_runtime PROPERTIES EXPORT_NAME runtime)
add_dependencies(hybridyn_runtime hybridyn_generate)

# Parameter values read from YAML files: apart, so that the runtime alone
# needs no YAML parser (its consumers then need no yaml-cpp either).
add_library(hybridyn_parameter_files STATIC src/parameter_files.cpp)
target_link_libraries(hybridyn_parameter_files PUBLIC hybridyn_runtime yaml-cpp)
set_target_properties(hybridyn_parameter_files PROPERTIES EXPORT_NAME parameter_files)

# The shipped models, for the command line, tests and benchmarks.
add_library(hybridyn_models STATIC src/models.cpp)
set_target_properties(hybridyn_models PROPERTIES EXPORT_NAME models)
target_link_libraries(hybridyn_models PUBLIC hybridyn_runtime
  hybridyn_model_3prs_rrp hybridyn_model_3prs_rrp_extended hybridyn_model_fourbar
  hybridyn_model_puma560 hybridyn_model_pendulum hybridyn_model_fivebar hybridyn_model_delta
  hybridyn_model_stewart_ups hybridyn_model_fourbar_spring
  hybridyn_model_spring_mass hybridyn_model_stewart_distances)

# What only the paper's 3PRS-RRP family needs, built on the general runtime:
# its leg structure, the degree-16 resultant of all assembly modes, the leg
# quadratic, its forward/inverse/differential kinematics and singularity types,
# the case studies and the free-body Newton-Euler check.
add_library(hybridyn_prs3 STATIC
  prs3/src/hybrid_structure.cpp prs3/src/forward_kinematics.cpp prs3/src/assembly_modes.cpp
  prs3/src/inverse_kinematics.cpp prs3/src/differential_kinematics.cpp prs3/src/singularity.cpp
  prs3/src/case_studies.cpp prs3/src/newton_euler.cpp prs3/src/singular_locus.cpp)
target_include_directories(hybridyn_prs3 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/prs3/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hybridyn_prs3 PUBLIC hybridyn_runtime)
set_target_properties(hybridyn_prs3 PROPERTIES EXPORT_NAME prs3)

# nlohmann_json is header-only and used inside the libraries only (the
# verification report, the case report): its headers, not a link dependency,
# so the exported targets carry nothing for it.
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(hybridyn_runtime PRIVATE
  $<BUILD_INTERFACE:$<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>>)

# The case studies with their data files, figures and report (the main job).
add_library(hybridyn_cases STATIC prs3/src/case_report.cpp)
target_link_libraries(hybridyn_cases PUBLIC hybridyn_prs3)
target_include_directories(hybridyn_cases PRIVATE
  $<BUILD_INTERFACE:$<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>>)
set_target_properties(hybridyn_cases PROPERTIES EXPORT_NAME cases)

add_executable(hybridyn src/main.cpp src/cli_general.cpp src/cli_workspace.cpp src/cli_draw.cpp)
target_link_libraries(hybridyn PRIVATE hybridyn_cases hybridyn_models hybridyn_parameter_files CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(hybridyn PROPERTIES EXPORT_NAME cli)
