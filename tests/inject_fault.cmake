# Copies generated/<model> (SRC) to OUT with one deliberate mistake in one
# generated function (FAULT), for the tests that hybridyn verify names it:
#   mass_matrix          M[1][1] (out[4]) 1 % too large
#   constraint_jacobian  the sign of J[0][0] (out[0]) flipped
#   inverse_dynamics_terms_lanes  tau_1 (out[1], every lane) 1e-7 too large
#   dynamics_terms_lanes          M[0][1] (out[1], every lane) 1e-7 too large
#   kkt                  the first pivot of the written KKT factorization 1 % too large
#   cmake -DSRC=<generated/model> -DOUT=<dir> -DFAULT=<function> -P inject_fault.cmake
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
else()
  message(FATAL_ERROR "inject_fault: unknown fault '${FAULT}'")
endif()
file(READ ${OUT}/${FAULT}.cpp text)
string(REGEX REPLACE "${from}" "${to}" changed "${text}")
if(changed STREQUAL text)
  message(FATAL_ERROR "inject_fault: '${from}' not found in ${OUT}/${FAULT}.cpp")
endif()
file(WRITE ${OUT}/${FAULT}.cpp "${changed}")
