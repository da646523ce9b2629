# cmake -DHYBRIDYN=<program> -P singular_id.cmake
#
# Locates the alpha sweep's singular point with `hybridyn singular`, then asks
# `hybridyn id` for the efforts there: it must refuse (non-zero exit) with the
# singular-configuration message, while 1 s before it gives efforts.
execute_process(COMMAND ${HYBRIDYN} singular --case alpha RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "  t = ([0-9.]+) s")
  message(FATAL_ERROR "hybridyn singular --case alpha failed (${rc}) or found no point:\n${out}${err}")
endif()
set(t ${CMAKE_MATCH_1})
execute_process(COMMAND ${HYBRIDYN} id --case alpha --time ${t} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "hybridyn: error: inverse dynamics: singular configuration, the condition number \\(kappa_1\\)")
  message(FATAL_ERROR "hybridyn id at the singular point t = ${t} s: expected a refusal, got exit ${rc}:\n${out}${err}")
endif()
string(REGEX REPLACE "^([0-9]+)\\..*" "\\1" whole "${t}")
math(EXPR whole_before "${whole} - 1")
execute_process(COMMAND ${HYBRIDYN} id --case alpha --time ${whole_before} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "efforts \\(Lagrange\\)")
  message(FATAL_ERROR "hybridyn id at t = ${whole_before} s, before the singular point: expected efforts, got exit ${rc}:\n${out}${err}")
endif()
message(STATUS "refused at t = ${t} s, efforts at t = ${whole_before} s")
