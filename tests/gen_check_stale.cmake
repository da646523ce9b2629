# hybridyn-gen --check must notice each kind of stale file of a model with
# force elements: an edited force function, a missing one, and one the model
# no longer has (its forces: section removed). Exit status 1 and a message
# naming the file each time.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(COPY ${SRC}/generated/fourbar_spring DESTINATION ${OUT})
file(COPY ${SRC}/generated/hybridyn_generated_model.hpp DESTINATION ${OUT})
set(model ${SRC}/models/fourbar_spring.yaml)
function(expect_stale what pattern)
  execute_process(COMMAND ${GEN} ${ARGN} --out ${OUT} --check --only model --quiet
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "${what}: expected exit status 1 from --check, got ${rc}: ${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: expected a message matching '${pattern}', got: ${err}")
  endif()
endfunction()
# Fresh first: the copy is current.
execute_process(COMMAND ${GEN} ${model} --out ${OUT} --check --only model --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the copy of generated/fourbar_spring is not fresh: ${err}")
endif()
# One coefficient of the applied forces changed by hand.
file(READ ${OUT}/fourbar_spring/applied_forces.cpp text)
string(REGEX REPLACE "([0-9])\\.([0-9])" "\\1.9\\2" edited "${text}")
if(edited STREQUAL text)
  message(FATAL_ERROR "test setup: no number to change in applied_forces.cpp")
endif()
file(WRITE ${OUT}/fourbar_spring/applied_forces.cpp "${edited}")
expect_stale("edited" "stale: [^\n]*fourbar_spring/applied_forces\\.cpp differs from a fresh generation" ${model})
file(REMOVE ${OUT}/fourbar_spring/spring_energy.cpp)
expect_stale("missing" "stale: [^\n]*fourbar_spring/spring_energy\\.cpp is missing" ${model})
# The same model without its forces: section: the force files are no longer generated.
file(READ ${model} yaml)
string(REGEX REPLACE "\nforces:\n(  -[^\n]*\n)+" "\n" yaml "${yaml}")
if(yaml MATCHES "\nforces:")
  message(FATAL_ERROR "test setup: the forces: section was not removed")
endif()
file(WRITE ${OUT}/fourbar_spring.yaml "${yaml}")
expect_stale("removed" "stale: [^\n]*fourbar_spring/damping_power\\.cpp is no longer generated" ${OUT}/fourbar_spring.yaml)
