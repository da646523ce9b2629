# Copies generated/<model> (SRC) to OUT with one deliberate mistake in one
# generated function (FAULT), for the tests that hybridyn verify names it:
#   mass_matrix          M[1][1] (out[4]) 1 % too large
#   constraint_jacobian  the sign of J[0][0] (out[0]) flipped
#   inverse_dynamics_terms_lanes  tau_1 (out[1], every lane) 1e-7 too large
#   dynamics_terms_lanes          M[0][1] (out[1], every lane) 1e-7 too large
#   kkt                  the first pivot of the written KKT factorization 1 % too large
#   kkt_zero             L(3, 0) and d_0 L(3, 0) of the written KKT factorization (n = 9, delta) stored as
#                        zeros, as if they were structural (the others computed from their true values)
#   cmake -DSRC=<generated/model> -DOUT=<dir> -DFAULT=<fault, a name above> -P inject_fault.cmake
file(REMOVE_RECURSE ${OUT})
file(COPY ${SRC}/ DESTINATION ${OUT})
file(COPY ${SRC}/../hybridyn_generated_model.hpp DESTINATION ${OUT}/..)  # model.hpp includes it
if(FAULT STREQUAL "mass_matrix")
  set(from "out\\[4\\] = ([^;]*);")
  set(to "out[4] = 1.01 * (\\1);")
elseif(FAULT STREQUAL "constraint_jacobian")
  set(from "out\\[0\\] = ([^;]*);")
  set(to "out[0] = -(\\1);")
elseif(FAULT STREQUAL "inverse_dynamics_terms_lanes" OR FAULT STREQUAL "dynamics_terms_lanes")
  set(from "store\\(out \\+ 1 \\* hybridyn::kLanes, ([^;]*)\\);")
  set(to "store(out + 1 * hybridyn::kLanes, 1.0000001 * (\\1));")
elseif(FAULT STREQUAL "kkt")
  set(from "const T c0_0 = ([^;]*);")
  set(to "const T c0_0 = 1.01 * (\\1);")
elseif(FAULT STREQUAL "kkt_zero")
  set(function kkt)
  set(from "Io::put\\(Q, 3, l3_0\\);")
  set(to "Io::put(Q, 3, T{});")
  set(from2 "Io::put\\(Lt, 27, c3_0\\);")
  set(to2 "Io::put(Lt, 27, T{});")
else()
  message(FATAL_ERROR "inject_fault: unknown fault '${FAULT}'")
endif()
if(NOT function)
  set(function ${FAULT})
endif()
file(READ ${OUT}/${function}.cpp text)
# Each pattern one replacement, or two (from2, to2); each must match exactly once.
foreach(k "" 2)
  if(NOT DEFINED from${k})
    continue()
  endif()
  # Counted through a marker: a match holds semicolons, which a CMake list would split.
  string(REGEX REPLACE "${from${k}}" "@INJECT_FAULT_MATCH@" marked "${text}")
  string(REGEX MATCHALL "@INJECT_FAULT_MATCH@" matches "${marked}")
  list(LENGTH matches count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "inject_fault: '${from${k}}' matches ${count} times in ${OUT}/${function}.cpp, expected once")
  endif()
  string(REGEX REPLACE "${from${k}}" "${to${k}}" text "${text}")
endforeach()
file(WRITE ${OUT}/${function}.cpp "${text}")
