# Generated code compiled as the project compiles it (-ffp-contract=off and
# the options in GENERATED_OPTIONS) for an instruction set with FMA
# (-march=x86-64-v3) holds no FMA instruction. g++ 12's SLP vectorizer fuses
# a multiply and an add/subtract pair into vfmsubadd despite -ffp-contract=off
# (in stewart_distances' inverse_dynamics_terms; its lane-wise form, not
# fused, then differs by an ulp); CMakeLists.txt adds -mno-fma for that.
#   cmake -DCXX=... -DOBJDUMP=... -DSOURCE=... -DINCLUDES=a;b -DGENERATED_OPTIONS=... -DWORK=... -P
file(MAKE_DIRECTORY "${WORK}")
set(includes "")
foreach(dir IN LISTS INCLUDES)
  list(APPEND includes "-I${dir}")
endforeach()
function(fma_count out options)
  execute_process(COMMAND "${CXX}" -std=c++17 -O2 -march=x86-64-v3 -ffp-contract=off ${options} ${includes}
                          -c "${SOURCE}" -o "${WORK}/object.o"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compiling ${SOURCE} with ${options} failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${WORK}/object.o" OUTPUT_VARIABLE asm RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d failed (${rc})")
  endif()
  string(REGEX MATCHALL "\tv?f(n?m(add|sub)|maddsub|msubadd)[0-9]*[sp][sd]" hits "${asm}")
  list(LENGTH hits n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()
fma_count(without "")
message(STATUS "FMA instructions with -ffp-contract=off alone: ${without}")
fma_count(with "${GENERATED_OPTIONS}")
if(NOT with EQUAL 0)
  message(FATAL_ERROR "${SOURCE}: ${with} FMA instructions with -ffp-contract=off ${GENERATED_OPTIONS}, expected none")
endif()
message(STATUS "with ${GENERATED_OPTIONS}: none")
