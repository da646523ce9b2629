# cmake -DHYBRIDYN=<program> -DOUT=<folder> -P draw_images.cmake
#
# hybridyn draw of the 3PRS-RRP at a case-study pose and of the five-bar at its
# reference pose, each twice: PNGs of the expected size, two runs byte-identical.
include("${CMAKE_CURRENT_LIST_DIR}/image_checks.cmake")
file(REMOVE_RECURSE "${OUT}")
set(args_prs3 --case alpha --time 30 --view 40,20)
set(args_fivebar --model fivebar)
foreach(name prs3 fivebar)
  set(args ${args_${name}})
  foreach(run a b)
    execute_process(COMMAND "${HYBRIDYN}" draw ${args} --out "${OUT}/${run}/${name}.png"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "hybridyn draw ${args} exited with ${rc}:\n${out}${err}")
    endif()
  endforeach()
  set(f "${OUT}/a/${name}.png")
  check_png("${f}" 900 900 10000)
  file(SHA256 "${f}" ha)
  file(SHA256 "${OUT}/b/${name}.png" hb)
  if(NOT ha STREQUAL hb)
    message(FATAL_ERROR "${name}.png differs between two runs")
  endif()
  if(EXISTS "${OUT}/a/${name}.png.gp" OR EXISTS "${OUT}/a/${name}.png.tmp")
    message(FATAL_ERROR "hybridyn draw left its script or temporary file behind")
  endif()
endforeach()
message(STATUS "drawings made, PNGs 900 x 900, two runs identical")
