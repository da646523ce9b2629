# cmake -DCMD=<command> -DREGEX=<regex> [-DSUCCESS=1 | -DSTATUS=<n>] [-DABSENT=<path>] -P expect_run.cmake
#
# ABSENT: a path removed before the run that must not exist after it (a
# folder a failed command must not leave behind).
# Runs CMD and fails unless it exits non-zero (with SUCCESS: exits 0; with STATUS: exits n) AND its
# stdout + stderr match REGEX: a refusal must say why, a result must be there. CMD is a list: the program, then its
# arguments. An argument may contain ';' (and REGEX too): write it as %3B and a
# literal '%' as %25 (hybridyn_expect_error and hybridyn_expect_output in CMakeLists.txt encode them).
if(NOT DEFINED CMD OR NOT DEFINED REGEX)
  message(FATAL_ERROR "expect_run.cmake: usage: cmake -DCMD=<program;args...> -DREGEX=<regex> [-DSUCCESS=1] -P expect_run.cmake")
endif()

function(decode out text)
  string(REPLACE "%3B" ";" text "${text}")
  string(REPLACE "%25" "%" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Bracket arguments keep every character of an argument, ';' included.
set(call "")
set(shown "")
foreach(arg IN LISTS CMD)
  decode(arg "${arg}")
  if(arg MATCHES "]==]")
    message(FATAL_ERROR "expect_run.cmake: an argument contains ']==]', which this script cannot pass: ${arg}")
  endif()
  string(APPEND call " [==[${arg}]==]")
  string(APPEND shown " '${arg}'")
endforeach()
decode(regex "${REGEX}")
if(DEFINED ABSENT)
  file(REMOVE_RECURSE "${ABSENT}")
endif()
cmake_language(EVAL CODE "execute_process(COMMAND ${call} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)")
if(DEFINED ABSENT AND EXISTS "${ABSENT}")
  message(FATAL_ERROR "${ABSENT} exists after the run of:${shown}")
endif()

set(output "${out}${err}")
if(SUCCESS AND NOT result EQUAL 0)
  message(FATAL_ERROR "expected exit status 0, got ${result} from:${shown}\noutput:\n${output}")
elseif(NOT SUCCESS AND result EQUAL 0)
  message(FATAL_ERROR "expected a non-zero exit status, got 0 from:${shown}\noutput:\n${output}")
elseif(DEFINED STATUS AND NOT result STREQUAL "${STATUS}")
  message(FATAL_ERROR "expected exit status ${STATUS}, got ${result} from:${shown}\noutput:\n${output}")
endif()
if(NOT output MATCHES "${regex}")
  message(FATAL_ERROR "expected output matching '${regex}', got (exit status ${result}) from:${shown}\n${output}")
endif()
message(STATUS "exit status ${result}, output matches '${regex}'")
