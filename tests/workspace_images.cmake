# cmake -DHYBRIDYN=<program> -DOUT=<folder> -P workspace_images.cmake
#
# hybridyn workspace twice (coarse steps) into two folders: every file must be
# there, the images PNGs of a sensible size, and the two runs byte-identical.
include("${CMAKE_CURRENT_LIST_DIR}/image_checks.cmake")
foreach(run a b)
  file(REMOVE_RECURSE "${OUT}/${run}")
  execute_process(COMMAND "${HYBRIDYN}" workspace --step-deg 5 --quiet --out "${OUT}/${run}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "hybridyn workspace exited with ${rc}:\n${out}${err}")
  endif()
endforeach()
foreach(f workspace.csv singular_locus.csv workspace.png force_map.png)
  if(NOT EXISTS "${OUT}/a/${f}")
    message(FATAL_ERROR "hybridyn workspace did not write ${f}")
  endif()
  file(SHA256 "${OUT}/a/${f}" ha)
  file(SHA256 "${OUT}/b/${f}" hb)
  if(NOT ha STREQUAL hb)
    message(FATAL_ERROR "${f} differs between two runs")
  endif()
endforeach()
foreach(f workspace.png force_map.png)
  check_png("${OUT}/a/${f}" 1000 900 20000)
endforeach()
file(STRINGS "${OUT}/a/singular_locus.csv" rows)
list(LENGTH rows n)
if(n LESS 40)
  message(FATAL_ERROR "singular_locus.csv: expected a forward point on most of the 72 rays, got ${n} rows")
endif()
message(STATUS "workspace files made, PNGs 1000 x 900, two runs identical")

# A map over other axes: its titles name the held coordinates' values.
file(REMOVE_RECURSE "${OUT}/fixed")
execute_process(COMMAND "${HYBRIDYN}" workspace --axes qz,alpha --fix beta=0.1 --range 0.05 --step 0.025
                        --range-deg 30 --step-deg 15 --quiet --out "${OUT}/fixed"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "hybridyn workspace --axes qz,alpha --fix beta=0.1 exited with ${rc}:\n${out}${err}")
endif()
file(READ "${OUT}/fixed/maps.gp" gp)
foreach(t "forward conditioning at beta = 5.73 deg" "holding the mechanism (static, gravity) at beta = 5.73 deg")
  string(FIND "${gp}" "${t}\"" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "maps.gp: no title ending in '${t}':\n${gp}")
  endif()
endforeach()
