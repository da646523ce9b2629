# cmake -DHYBRIDYN=<program> -DMODEL=<model file> -DCACHE=<folder> -P model_file_cache.cmake
#
# A model file given on the command line (outside the repository): the first
# call generates and compiles it, the next loads the cached library; a damaged
# entry is rebuilt, never loaded; three processes asking for the same new
# model at once end with one valid entry; a killed build's folder goes a day
# later; another generator program makes another entry.
file(REMOVE_RECURSE ${CACHE})
set(ENV{XDG_CACHE_HOME} ${CACHE})
function(call expect_regex)
  execute_process(COMMAND ${HYBRIDYN} info --model ${MODEL} --verbose ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT "${out}${err}" MATCHES "${expect_regex}")
    message(FATAL_ERROR "hybridyn info --model ${MODEL}: expected exit 0 and '${expect_regex}', got ${rc}:\n${out}${err}")
  endif()
  string(REGEX MATCH "in [0-9.]+ s" took "${err}")
  message(STATUS "${expect_regex}: ok ${took}")
endfunction()
# The build folder of a process killed while compiling, two days old, is
# removed by the next build; one of today (a build in progress) is not.
file(MAKE_DIRECTORY ${CACHE}/hybridyn/build.abandoned ${CACHE}/hybridyn/build.recent)
file(WRITE ${CACHE}/hybridyn/build.abandoned/build.log "killed")
execute_process(COMMAND touch -d "2 days ago" ${CACHE}/hybridyn/build.abandoned RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "touch -d failed")
endif()
call("generated and compiled in [0-9.]+ s into")
if(EXISTS ${CACHE}/hybridyn/build.abandoned OR NOT EXISTS ${CACHE}/hybridyn/build.recent)
  message(FATAL_ERROR "expected build.abandoned removed and build.recent kept")
endif()
file(REMOVE_RECURSE ${CACHE}/hybridyn/build.recent)
call("cached library")
# A truncated library is detected and rebuilt.
file(GLOB libs ${CACHE}/hybridyn/*.so)
list(LENGTH libs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one cached library, found ${n}: ${libs}")
endif()
file(WRITE ${libs} "not a library")
call("cached library unusable \\(not an ELF library\\), rebuilding")
call("cached library")
# Cut short (a full disk, a copy that stopped): before, dlopen mapped the
# missing segments and the process died of SIGBUS.
file(COPY_FILE ${libs} ${CACHE}/whole.so)
foreach(bytes 40 1000 8000)
  execute_process(COMMAND head -c ${bytes} ${CACHE}/whole.so OUTPUT_FILE ${libs})
  file(SIZE ${libs} cut)
  if(NOT cut EQUAL bytes)
    message(FATAL_ERROR "could not cut the library to ${bytes} bytes (${cut})")
  endif()
  call("cached library unusable \\(truncated \\(${bytes} bytes; [a-zA-Z0-9 ]+\\)\\), rebuilding")
  call("cached library")
endforeach()
# Concurrent first use: three processes at once.
file(REMOVE_RECURSE ${CACHE})
set(one "'${HYBRIDYN}' info --model '${MODEL}' > /dev/null")
execute_process(COMMAND sh -c "${one} & a=$!; ${one} & b=$!; ${one} & c=$!; wait $a && wait $b && wait $c"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a concurrent first use failed (${rc}):\n${err}")
endif()
file(GLOB libs ${CACHE}/hybridyn/*.so)
file(GLOB leftovers ${CACHE}/hybridyn/build.*)
list(LENGTH libs n)
if(NOT n EQUAL 1 OR leftovers)
  message(FATAL_ERROR "after concurrent use: ${n} libraries (expected 1), leftovers: ${leftovers}")
endif()
call("cached library")
# Another generator program (a rebuilt hybridyn-gen: here the same one with a
# byte appended, which runs the same) makes a new entry; the old one stays.
get_filename_component(bin ${HYBRIDYN} DIRECTORY)
file(REMOVE_RECURSE ${CACHE}/other-generator)
file(MAKE_DIRECTORY ${CACHE}/other-generator)
file(COPY ${HYBRIDYN} ${bin}/hybridyn-gen DESTINATION ${CACHE}/other-generator)
file(APPEND ${CACHE}/other-generator/hybridyn-gen "x")
set(plain_hybridyn ${HYBRIDYN})
set(HYBRIDYN ${CACHE}/other-generator/hybridyn)
call("generated and compiled in [0-9.]+ s into")
call("cached library")
set(HYBRIDYN ${plain_hybridyn})
call("cached library")
