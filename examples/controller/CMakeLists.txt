# A downstream project that uses only the installed hybridyn package: it
# generates code for its own model file at build time and runs a
# computed-torque controller on the simulated robot.
#   cmake -S examples/controller -B build-example -DCMAKE_PREFIX_PATH=<hybridyn prefix>
#   cmake --build build-example && build-example/controller
cmake_minimum_required(VERSION 3.18)
project(hybridyn_controller_example LANGUAGES CXX)
find_package(hybridyn 0.5 REQUIRED)

# Regenerated whenever models/3prs_rrp_long_rod.yaml changes.
hybridyn_generate(TARGET long_rod_model MODEL models/3prs_rrp_long_rod.yaml)

add_executable(controller main.cpp)
target_link_libraries(controller PRIVATE long_rod_model hybridyn::prs3)

# The checks of hybridyn verify on the compiled long_rod_model: `ctest` runs them.
enable_testing()
hybridyn_add_verification_test(TARGET long_rod_model SAMPLES 4)
