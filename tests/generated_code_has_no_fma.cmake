# Generated code compiled as the project compiles it (-ffp-contract=off and
# the options in GENERATED_OPTIONS) for instruction sets with FMA
# (-march=x86-64-v3: FMA3; x86-64-v4: AVX-512, whose FMAs -mno-fma leaves
# on) holds no FMA instruction, and neither does the model library this build
# made (LIBRARY: its own -march, if any). g++ 12's SLP vectorizer fuses a
# multiply and an add/subtract pair into vfmsubadd despite -ffp-contract=off
# (in stewart_distances' inverse_dynamics_terms; its lane-wise form, not
# fused, then differs by an ulp); CMakeLists.txt says why the options.
#   cmake -DCXX=... -DOBJDUMP=... -DSOURCE=... -DINCLUDES=a;b -DGENERATED_OPTIONS=... -DLIBRARY=... -DWORK=... -P
file(MAKE_DIRECTORY "${WORK}")
set(includes "")
foreach(dir IN LISTS INCLUDES)
  list(APPEND includes "-I${dir}")
endforeach()
function(fma_count out file)
  execute_process(COMMAND "${OBJDUMP}" -d --no-show-raw-insn "${file}" OUTPUT_VARIABLE asm RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} -d ${file} failed (${rc})")
  endif()
  string(REGEX MATCHALL "\tv?f(n?m(add|sub)|maddsub|msubadd)[0-9]*[sp][sd]" hits "${asm}")
  list(LENGTH hits n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()
function(compiled_fma_count out march options)
  execute_process(COMMAND "${CXX}" -std=c++17 -O2 -march=${march} -ffp-contract=off ${options} ${includes}
                          -c "${SOURCE}" -o "${WORK}/object.o"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compiling ${SOURCE} for ${march} with '${options}' failed (${rc}): ${err}")
  endif()
  fma_count(n "${WORK}/object.o")
  set(${out} ${n} PARENT_SCOPE)
endfunction()
string(REPLACE ";" " " shown "${GENERATED_OPTIONS}")
foreach(march x86-64-v3 x86-64-v4)
  compiled_fma_count(without ${march} "")
  compiled_fma_count(with ${march} "${GENERATED_OPTIONS}")
  message(STATUS "${march}: ${without} FMA instructions with -ffp-contract=off alone, ${with} with ${shown}")
  if(NOT with EQUAL 0)
    message(FATAL_ERROR "${SOURCE} for ${march}: ${with} FMA instructions with -ffp-contract=off ${shown}, "
                        "expected none")
  endif()
endforeach()
fma_count(in_library "${LIBRARY}")
message(STATUS "${LIBRARY}: ${in_library} FMA instructions")
if(NOT in_library EQUAL 0)
  message(FATAL_ERROR "${LIBRARY}: ${in_library} FMA instructions, expected none (the generated code's options)")
endif()
