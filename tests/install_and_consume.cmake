# Installs hybridyn into a temporary prefix, builds and runs the example
# controller against it (only the installed package), checks that a change to
# the example's model file regenerates its code on the next build, and
# compiles and runs the README's code sample.
#   cmake -DBUILD=<build dir> -DSRC=<source dir> -DWORK=<scratch dir> -P install_and_consume.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f bin/hybridyn bin/hybridyn-gen lib/cmake/hybridyn/hybridynConfig.cmake lib/pkgconfig/hybridyn.pc
          include/hybridyn/inverse_dynamics.hpp include/hybridyn_generated_model.hpp)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# hybridyn.pc names the options generated code is compiled with.
file(READ ${prefix}/lib/pkgconfig/hybridyn.pc pc)
if(NOT pc MATCHES "\ngenerated_cflags=-ffp-contract=off[^\n]*\n")
  message(FATAL_ERROR "hybridyn.pc has no generated_cflags=-ffp-contract=off ...:\n${pc}")
endif()

# The exported link interface: the runtime needs no YAML parser (only
# hybridyn::parameter_files does), and no entry is an empty generator expression.
file(READ ${prefix}/lib/cmake/hybridyn/hybridynTargets.cmake targets)
string(REGEX MATCH "set_target_properties\\(hybridyn::runtime PROPERTIES[^)]*\\)" runtime_props "${targets}")
if(NOT runtime_props OR runtime_props MATCHES "yaml-cpp")
  message(FATAL_ERROR "hybridyn::runtime's exported interface names yaml-cpp (or is missing):\n${runtime_props}")
endif()
if(targets MATCHES "LINK_ONLY:>")
  message(FATAL_ERROR "the exported targets carry an empty $<LINK_ONLY:> entry")
endif()
if(NOT targets MATCHES "hybridyn::parameter_files")
  message(FATAL_ERROR "hybridyn::parameter_files is not exported")
endif()

# The example, copied so that its model file can be changed.
file(COPY ${SRC}/examples/controller DESTINATION ${WORK})
set(ex ${WORK}/controller)
run(${CMAKE_COMMAND} -S ${ex} -B ${ex}/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${ex}/build)
run(${ex}/build/controller)
message(STATUS "${out}")
if(NOT out MATCHES "tracking error: initial 1.000e-03, largest after the first second")
  message(FATAL_ERROR "the example printed no tracking error:\n${out}")
endif()

# A longer rod still: the next build regenerates the code, nothing else needed.
set(header ${ex}/build/hybridyn_generated_long_rod_model/3prs_rrp_long_rod/model.hpp)
file(READ ${header} before)
file(READ ${ex}/models/3prs_rrp_long_rod.yaml yaml)
string(REPLACE "a6:  {value: 0.6," "a6:  {value: 0.61," yaml "${yaml}")
file(WRITE ${ex}/models/3prs_rrp_long_rod.yaml "${yaml}")
run(${CMAKE_COMMAND} --build ${ex}/build)
file(READ ${header} after)
if(before STREQUAL after)
  message(FATAL_ERROR "changing the model file did not regenerate the example's code")
endif()
if(NOT after MATCHES "0.60999999999999999")
  message(FATAL_ERROR "the regenerated code does not carry the new rod length")
endif()
run(${ex}/build/controller)
# Its hybridyn_add_verification_test: ctest runs the checks on the compiled library.
run(${CMAKE_CTEST_COMMAND} --test-dir ${ex}/build --output-on-failure)
if(NOT out MATCHES "hybridyn_verify\\.long_rod_model[^\n]*Passed" OR NOT out MATCHES "100% tests passed")
  message(FATAL_ERROR "the example's verification test did not run and pass:\n${out}")
endif()

# The README's code sample, as a user would build it.
file(READ ${SRC}/README.md readme)
string(REGEX MATCH "<!-- sample: compiled by the install test -->[^`]*```c\\+\\+\n([^`]*)```" m "${readme}")
if(NOT CMAKE_MATCH_1)
  message(FATAL_ERROR "no code sample in README.md")
endif()
file(WRITE ${WORK}/sample/main.cpp "${CMAKE_MATCH_1}")
file(WRITE ${WORK}/sample/CMakeLists.txt "cmake_minimum_required(VERSION 3.18)\nproject(sample LANGUAGES CXX)\nfind_package(hybridyn REQUIRED)\nadd_executable(sample main.cpp)\ntarget_link_libraries(sample PRIVATE hybridyn::models)\n")
run(${CMAKE_COMMAND} -S ${WORK}/sample -B ${WORK}/sample/build -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/sample/build)
run(${WORK}/sample/build/sample)
message(STATUS "README sample: ${out}")

# A downstream model with force elements through hybridyn_generate(): the
# three force functions are generated and compiled into its library, and
# the runtime sees them (the spring's Q at rest is non-zero, its power zero).
file(MAKE_DIRECTORY ${WORK}/forces)
file(COPY ${SRC}/models/fourbar_spring.yaml DESTINATION ${WORK}/forces)
file(WRITE ${WORK}/forces/main.cpp [=[
#include <cstdio>
#include "fourbar_spring/model.hpp"
#include "hybridyn/generated_terms.hpp"
int main() {
  hybridyn::Model m(hybridyn_fourbar_spring::model);
  const Eigen::VectorXd q = m.reference_pose(), qd = Eigen::VectorXd::Zero(m.nq());
  const Eigen::VectorXd Q = hybridyn::applied_forces(m, q, qd, 0.0);
  std::printf("force elements %d, |Q| %.6g, damping power %.3g\n", m.generated().nforces, Q.norm(),
              hybridyn::damping_power(m, q, qd));
  return m.has_forces() && Q.norm() > 0 && hybridyn::damping_power(m, q, qd) == 0 ? 0 : 1;
}
]=])
file(WRITE ${WORK}/forces/CMakeLists.txt "cmake_minimum_required(VERSION 3.18)\nproject(forces LANGUAGES CXX)\nfind_package(hybridyn REQUIRED)\nhybridyn_generate(TARGET spring_model MODEL fourbar_spring.yaml)\nadd_executable(forces main.cpp)\ntarget_link_libraries(forces PRIVATE spring_model)\n")
run(${CMAKE_COMMAND} -S ${WORK}/forces -B ${WORK}/forces/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/forces/build)
run(${WORK}/forces/build/forces)
message(STATUS "model with force elements: ${out}")

# hybridyn_generate() reads the model's name and files through the generator
# (hybridyn-gen --print-files), as YAML: a quoted name with a comment after it
# (a regular expression on the `name:` line refused it), with its force
# elements' functions.
file(MAKE_DIRECTORY ${WORK}/quoted)
file(READ ${SRC}/models/spring_mass.yaml text)
string(REPLACE "name: spring_mass" "name: \"spring_quoted\"  # quoted, as YAML allows" text "${text}")
file(WRITE ${WORK}/quoted/model.yaml "${text}")
file(WRITE ${WORK}/quoted/main.cpp [=[
#include <cstdio>
#include <cstring>
#include "hybridyn/model.hpp"
#include "spring_quoted/model.hpp"
int main() {
  hybridyn::Model m(hybridyn_spring_quoted::model);
  std::printf("model %s, force elements %d\n", m.generated().name, m.generated().nforces);
  return std::strcmp(m.generated().name, "spring_quoted") == 0 && m.has_forces() ? 0 : 1;
}
]=])
file(WRITE ${WORK}/quoted/CMakeLists.txt "cmake_minimum_required(VERSION 3.18)\nproject(quoted LANGUAGES CXX)\nfind_package(hybridyn REQUIRED)\nhybridyn_generate(TARGET quoted_model MODEL model.yaml)\nadd_executable(quoted main.cpp)\ntarget_link_libraries(quoted PRIVATE quoted_model)\n")
run(${CMAKE_COMMAND} -S ${WORK}/quoted -B ${WORK}/quoted/build -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK}/quoted/build)
run(${WORK}/quoted/build/quoted)
message(STATUS "quoted model name: ${out}")
# A model file the generator refuses stops the configure with its message.
file(MAKE_DIRECTORY ${WORK}/refused)
file(WRITE ${WORK}/refused/model.yaml "format: hybridyn-model 1\nname: bad name\n")
file(WRITE ${WORK}/refused/CMakeLists.txt "cmake_minimum_required(VERSION 3.18)\nproject(refused LANGUAGES CXX)\nfind_package(hybridyn REQUIRED)\nhybridyn_generate(TARGET refused_model MODEL model.yaml)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/refused -B ${WORK}/refused/build -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE status OUTPUT_VARIABLE refused_out ERROR_VARIABLE refused_err)
# (CMake wraps a message's lines.)
if(status EQUAL 0 OR NOT refused_err MATCHES "hybridyn_generate: hybridyn-gen: error:[ \n]+[^ ]*refused/model.yaml:1:1:[ \n]+missing[ \n]+required[ \n]+key[ \n]+'bodies'")
  message(FATAL_ERROR "a refused model file configured (status ${status}):\n${refused_out}\n${refused_err}")
endif()
message(STATUS "refused model file: ${refused_err}")
