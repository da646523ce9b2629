cmake_minimum_required(VERSION 3.18)
project(hybridyn VERSION 0.5.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HYBRIDYN_REGENERATE "Regenerate generated/ when a model file or the generator changes (needs GiNaC)" ON)
option(HYBRIDYN_BUILD_TESTS "Build the tests" ON)
option(HYBRIDYN_GENERATOR "Build the generator where GiNaC is found (OFF: the runtime from the checked-in generated/ only)" ON)
option(HYBRIDYN_FUZZ "Build libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
option(HYBRIDYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
# The instruction set of the machines the code will run on, as -march=VALUE
# (native, x86-64-v3, ...); empty: the compiler's portable default. Every
# target of the project is compiled with it, the generator too (Eigen's
# templates compiled with two instruction sets in one program are one
# definition twice: the generator's tests, which link the generator's library
# and the runtime, freed memory twice that way), and it is a PUBLIC option of
# the runtime and in hybridyn.pc's Cflags, so that consumers compile with it
# as well. Models compiled on first use (--model FILE) get it too. "native"
# is resolved here to the build machine's CPU (g++), so that the installed
# package and the model cache name what the code needs.
set(HYBRIDYN_ARCH "" CACHE STRING "Compile for this instruction set (-march=VALUE: native, x86-64-v3, ...); empty: portable")
if(HYBRIDYN_ARCH)
  include(CheckCXXCompilerFlag)
  string(MAKE_C_IDENTIFIER "HYBRIDYN_ARCH_ACCEPTED_${HYBRIDYN_ARCH}" arch_ok)
  check_cxx_compiler_flag("-march=${HYBRIDYN_ARCH}" ${arch_ok})
  if(NOT ${arch_ok})
    message(FATAL_ERROR "HYBRIDYN_ARCH=${HYBRIDYN_ARCH}: the compiler (${CMAKE_CXX_COMPILER}) does not accept "
                        "-march=${HYBRIDYN_ARCH}; expected an instruction set it knows, such as native or x86-64-v3, "
                        "or empty for the portable default")
  endif()
  set(HYBRIDYN_MARCH "${HYBRIDYN_ARCH}")
  if(HYBRIDYN_ARCH STREQUAL "native" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                    OUTPUT_VARIABLE target_help ERROR_QUIET)
    if(target_help MATCHES "\n[ \t]*-march=[ \t]+([^ \t\n]+)")
      set(HYBRIDYN_MARCH "${CMAKE_MATCH_1}")
    endif()
  endif()
  message(STATUS "hybridyn: compiling for -march=${HYBRIDYN_MARCH}")
  add_compile_options(-march=${HYBRIDYN_MARCH})
  set(HYBRIDYN_PC_CFLAGS "-march=${HYBRIDYN_MARCH}")
endif()
# -ffp-contract=off, always: g++ contracts a * b + c into FMAs in C++ by
# default wherever the instruction set has them (HYBRIDYN_ARCH on x86-64, and
# every aarch64), differently in the fused and the separate generated
# functions, whose values are then no longer the same to the bit (tests
# GeneratedTerms.*); the generated code stays plain IEEE arithmetic. Eigen's
# own explicit FMAs remain. Models compiled on first use get it too.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-ffp-contract=off)
endif()
# -mno-fma -mno-avx512f for the generated code (x86; where the compiler
# takes them): with -ffp-contract=off g++ 12's SLP vectorizer still fuses a
# multiply and an add/subtract pair into vfmsubadd where the instruction set
# has FMA (HYBRIDYN_ARCH=x86-64-v3), in one generated function and not in
# another (stewart_distances' inverse_dynamics_terms against its lane-wise
# form, one ulp apart), so the generated code is compiled without FMA
# instructions; AVX-512 (x86-64-v4) brings its own FMAs, which -mno-fma
# leaves on. AVX and AVX2 stay (the lanes' width). Test generated_code_has_no_fma.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mno-fma HYBRIDYN_HAVE_MNO_FMA)
check_cxx_compiler_flag(-mno-avx512f HYBRIDYN_HAVE_MNO_AVX512F)
set(HYBRIDYN_GENERATED_CODE_OPTIONS "")
if(HYBRIDYN_HAVE_MNO_FMA AND HYBRIDYN_HAVE_MNO_AVX512F)
  list(APPEND HYBRIDYN_GENERATED_CODE_OPTIONS -mno-fma -mno-avx512f)
endif()
# The same options for the models compiled on first use (the runtime's
# model_files.cpp), hybridyn_generate (hybridynConfig.cmake) and hybridyn.pc.
list(JOIN HYBRIDYN_GENERATED_CODE_OPTIONS " " HYBRIDYN_GENERATED_CODE_OPTIONS_TEXT)
if(HYBRIDYN_SANITIZE OR HYBRIDYN_FUZZ)
  # -g1: line tables are all a sanitizer's stack trace needs, and full debug
  # information of the Eigen-heavy sources costs CI minutes.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HYBRIDYN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The runtime's WorkerPool (batches, sweeps on all cores).
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC IMPORTED_TARGET ginac)
find_package(OpenSSL COMPONENTS Crypto)

add_compile_options(-Wall -Wextra)
include(GNUInstallDirs)

# Models shipped with the project; each has models/<name>.yaml and generated/<name>/.
set(HYBRIDYN_MODELS 3prs_rrp 3prs_rrp_extended fourbar puma560 pendulum fivebar delta stewart_ups stewart_distances fourbar_spring spring_mass)
set(HYBRIDYN_GENERATED_FUNCTIONS
    constraints constraint_jacobian constraint_bias mass_matrix velocity_product gravity
    inverse_dynamics inverse_dynamics_terms inverse_dynamics_terms_lanes dynamics_terms dynamics_terms_lanes kinetic_energy potential_energy points frames derived derived_rates
    frame_jacobians frame_biases transform_amounts point_offsets friction_forces parameter_checks parameter_terms kkt)
# A model with force elements (a top-level `forces:` section) has these too.
set(HYBRIDYN_FORCE_FUNCTIONS applied_forces spring_forces spring_energy damping_power)

set(HYBRIDYN_HAVE_GENERATOR OFF)
if(HYBRIDYN_GENERATOR AND GINAC_FOUND AND OpenSSL_FOUND)
  set(HYBRIDYN_HAVE_GENERATOR ON)
  add_subdirectory(generator)
else()
  message(STATUS "hybridyn: GiNaC or OpenSSL not found: building from the checked-in generated/ only")
endif()

# One static library per model from generated/<name>/, regenerated in place when
# the model file or the generator changes (the output is byte-identical when
# nothing changed, so git shows no difference). Each generated file has exactly
# one rule: each model's command writes only generated/<name>/ (--only model),
# one command writes the common generated/hybridyn_generated_model.hpp (--only
# header); Ninja refuses two rules for one output, and Make would run them at once.
function(hybridyn_model_library name)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/generated/${name})
  set(srcs ${dir}/model.cpp)
  set(functions ${HYBRIDYN_GENERATED_FUNCTIONS})
  set(yaml ${CMAKE_CURRENT_SOURCE_DIR}/models/${name}.yaml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${yaml})
  file(STRINGS ${yaml} forces_line REGEX "^forces:")
  if(forces_line)
    list(APPEND functions ${HYBRIDYN_FORCE_FUNCTIONS})
  endif()
  foreach(f IN LISTS functions)
    list(APPEND srcs ${dir}/${f}.cpp)
  endforeach()
  if(HYBRIDYN_HAVE_GENERATOR AND HYBRIDYN_REGENERATE)
    set(stamp ${CMAKE_CURRENT_BINARY_DIR}/generated-${name}.stamp)
    add_custom_command(
      OUTPUT ${stamp}
      BYPRODUCTS ${srcs} ${dir}/model.hpp
      COMMAND hybridyn-gen ${CMAKE_CURRENT_SOURCE_DIR}/models/${name}.yaml --out ${CMAKE_CURRENT_SOURCE_DIR}/generated
              --only model --quiet
      COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
      DEPENDS hybridyn-gen ${CMAKE_CURRENT_SOURCE_DIR}/models/${name}.yaml
      COMMENT "hybridyn-gen: deriving models/${name}.yaml into generated/${name}"
      VERBATIM)
    add_custom_target(hybridyn_generate_${name} DEPENDS ${stamp})
    add_dependencies(hybridyn_generate hybridyn_generate_${name})
  endif()
  add_library(hybridyn_model_${name} STATIC ${srcs})
  add_dependencies(hybridyn_model_${name} hybridyn_generate)
  target_include_directories(hybridyn_model_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/generated>)
  # Generated code is flat arithmetic; no fast-math, results must not change.
  target_compile_options(hybridyn_model_${name} PRIVATE -O2 -Wno-unused-variable ${HYBRIDYN_GENERATED_CODE_OPTIONS})
endfunction()

# Everything that includes generated headers waits for this target.
add_custom_target(hybridyn_generate)
if(HYBRIDYN_HAVE_GENERATOR AND HYBRIDYN_REGENERATE)
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/generated-header.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${CMAKE_CURRENT_SOURCE_DIR}/generated/hybridyn_generated_model.hpp
    COMMAND hybridyn-gen --only header --out ${CMAKE_CURRENT_SOURCE_DIR}/generated --quiet
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS hybridyn-gen
    COMMENT "hybridyn-gen: the descriptor header generated/hybridyn_generated_model.hpp"
    VERBATIM)
  add_custom_target(hybridyn_generate_header DEPENDS ${stamp})
  add_dependencies(hybridyn_generate hybridyn_generate_header)
endif()
foreach(m IN LISTS HYBRIDYN_MODELS)
  hybridyn_model_library(${m})
endforeach()

add_subdirectory(runtime)

# The Python module (python/): ON, OFF, or AUTO (the default: where pybind11,
# Python's headers and NumPy are found, and not with the sanitizers, whose
# runtime would have to be preloaded into python3). AUTO is decided anew at
# each configure, so installing the packages later is enough. Debian's
# interpreter first: NumPy and pytest from Debian's packages are only on its path.
set(HYBRIDYN_PYTHON AUTO CACHE STRING "Build the Python module hybridyn: AUTO (where pybind11 and NumPy are found), ON or OFF")
set_property(CACHE HYBRIDYN_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(HYBRIDYN_BUILD_PYTHON OFF)
if(NOT HYBRIDYN_PYTHON STREQUAL "AUTO" AND NOT HYBRIDYN_PYTHON)
  message(STATUS "hybridyn: no Python module (HYBRIDYN_PYTHON=${HYBRIDYN_PYTHON})")
else()
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)  # uses the Python3 found here
  endif()
  set(found OFF)
  if(Python3_FOUND AND pybind11_FOUND)
    set(found ON)
  endif()
  if(HYBRIDYN_PYTHON STREQUAL "AUTO")
    if(found AND NOT HYBRIDYN_SANITIZE AND NOT HYBRIDYN_FUZZ)
      set(HYBRIDYN_BUILD_PYTHON ON)
    else()
      message(STATUS "hybridyn: no Python module (AUTO: pybind11, Python's headers or NumPy not found, or a sanitizer build; "
                     "apt-get install python3-dev python3-numpy pybind11-dev)")
    endif()
  elseif(NOT found)
    message(FATAL_ERROR "HYBRIDYN_PYTHON is ON but Python 3 with its headers and NumPy, or pybind11, was not found "
                        "(apt-get install python3-dev python3-numpy pybind11-dev)")
  else()
    set(HYBRIDYN_BUILD_PYTHON ON)
  endif()
endif()
if(HYBRIDYN_BUILD_PYTHON)
  set(HYBRIDYN_PYTHON_INSTALL_DIR "lib/python3.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
      "Where cmake --install puts the Python module, relative to the prefix")
  message(STATUS "hybridyn: the Python module for ${Python3_EXECUTABLE} ${Python3_VERSION}, installed into "
                 "<prefix>/${HYBRIDYN_PYTHON_INSTALL_DIR}")
endif()
option(HYBRIDYN_BUILD_BENCH "Build the benchmarks" ON)
if(HYBRIDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(HYBRIDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYBRIDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(fuzz)

# Installation: libraries, headers, the generated code, both programs, the
# model files, an exported CMake package with hybridyn_generate(), pkg-config.
include(CMakePackageConfigHelpers)
set(HYBRIDYN_INSTALL_TARGETS hybridyn_runtime hybridyn_parameter_files hybridyn_prs3 hybridyn_models hybridyn_cases hybridyn)
set(HYBRIDYN_PC_MODEL_LIBS "")
foreach(m IN LISTS HYBRIDYN_MODELS)
  list(APPEND HYBRIDYN_INSTALL_TARGETS hybridyn_model_${m})
  string(APPEND HYBRIDYN_PC_MODEL_LIBS " -lhybridyn_model_${m}")
endforeach()
if(HYBRIDYN_HAVE_GENERATOR)
  list(APPEND HYBRIDYN_INSTALL_TARGETS hybridyn-gen)
endif()
install(TARGETS ${HYBRIDYN_INSTALL_TARGETS} EXPORT hybridynTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY runtime/include/hybridyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY runtime/prs3/include/hybridyn/prs3 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hybridyn)
install(FILES generated/hybridyn_generated_model.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY generated/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hybridyn/generated FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hybridyn/models FILES_MATCHING PATTERN "*.yaml" PATTERN "*.md")
install(EXPORT hybridynTargets NAMESPACE hybridyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hybridyn)
configure_package_config_file(cmake/hybridynConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hybridynConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hybridyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hybridynConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hybridynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hybridynConfigVersion.cmake
              cmake/HybridynGenerate.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hybridyn)
string(STRIP "-ffp-contract=off ${HYBRIDYN_GENERATED_CODE_OPTIONS_TEXT}" HYBRIDYN_PC_GENERATED_CFLAGS)
configure_file(cmake/hybridyn.pc.in ${CMAKE_CURRENT_BINARY_DIR}/hybridyn.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hybridyn.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
