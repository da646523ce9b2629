# hybridyn_generate(TARGET <name> MODEL <file.yaml> [BAKE_PARAMETERS])
#
# Runs hybridyn-gen on a model file at build time and makes <name> a static
# library of the generated code, linked with hybridyn::runtime. The code is
# regenerated whenever the model file (or the generator) changes; nothing else
# needs doing. Include "<model name>/model.hpp" and use hybridyn_<model name>::model:
#
#   hybridyn::Model robot(hybridyn_my_robot::model);
#
# The model's name and the files to compile come from the generator itself
# (hybridyn-gen --print-files: the same reading of the file as the build's),
# run when CMake configures; CMake configures again when the file changes.
#
# hybridyn_add_verification_test(TARGET <name> [SAMPLES <n>] [SEED <s>])
#
# Adds a CTest test, hybridyn_verify.<name>, that runs hybridyn's checks
# (hybridyn/verification.hpp: J against differences of Gamma, M against the
# Hessian of K, tau against Euler-Lagrange by differences, ...) on the code of
# <name>, a target made by hybridyn_generate: the compiled library you link,
# not a fresh generation. It fails, naming the check, when one does not hold.
function(hybridyn_generate)
  cmake_parse_arguments(HG "BAKE_PARAMETERS" "TARGET;MODEL" "" ${ARGN})
  if(NOT HG_TARGET OR NOT HG_MODEL)
    message(FATAL_ERROR "hybridyn_generate: usage: hybridyn_generate(TARGET name MODEL file.yaml [BAKE_PARAMETERS])")
  endif()
  get_filename_component(model "${HG_MODEL}" ABSOLUTE)
  if(NOT EXISTS "${model}")
    message(FATAL_ERROR "hybridyn_generate: model file ${model} does not exist")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${model}")
  if(TARGET hybridyn::gen)
    set(gen hybridyn::gen)
  else()
    set(gen hybridyn-gen)
  endif()
  # The generator's program, to run now: the installed package's, else one on PATH.
  set(gen_program "")
  if(TARGET hybridyn::gen)
    get_target_property(imported hybridyn::gen IMPORTED)
    if(imported)
      foreach(p IMPORTED_LOCATION IMPORTED_LOCATION_RELEASE IMPORTED_LOCATION_NOCONFIG IMPORTED_LOCATION_RELWITHDEBINFO
                IMPORTED_LOCATION_MINSIZEREL IMPORTED_LOCATION_DEBUG)
        get_target_property(location hybridyn::gen ${p})
        if(location AND EXISTS "${location}")
          set(gen_program "${location}")
          break()
        endif()
      endforeach()
    endif()
  elseif(NOT TARGET hybridyn-gen)
    # No generator target: the build runs the hybridyn-gen on PATH, so does this.
    find_program(HYBRIDYN_GEN_PROGRAM hybridyn-gen)
    if(HYBRIDYN_GEN_PROGRAM)
      set(gen_program "${HYBRIDYN_GEN_PROGRAM}")
    endif()
  endif()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/hybridyn_generated_${HG_TARGET}")
  set(srcs)
  if(gen_program)
    execute_process(COMMAND "${gen_program}" "${model}" --print-files
                    RESULT_VARIABLE status OUTPUT_VARIABLE listing ERROR_VARIABLE message)
    if(NOT status EQUAL 0 AND message MATCHES "not expected[^\n]*--print-files")
      # A generator from before --print-files (0.4): the file is read below.
      set(gen_program "")
    elseif(NOT status EQUAL 0)
      string(STRIP "${message}" message)
      message(FATAL_ERROR "hybridyn_generate: ${message}")
    endif()
  endif()
  if(gen_program)
    string(STRIP "${listing}" listing)
    string(REPLACE "\n" ";" listing "${listing}")
    list(GET listing 0 name)
    list(REMOVE_AT listing 0)
    foreach(f IN LISTS listing)
      if(f MATCHES "\\.cpp$")
        list(APPEND srcs "${out}/${f}")
      endif()
    endforeach()
  else()
    # No generator to run before the build (one built in this same project,
    # or one from before --print-files):
    # the name from the file's top-level `name:` line (plain or quoted), and
    # the force functions where a `forces:` section has entries.
    file(STRINGS "${model}" name_line REGEX "^name:[ ]*[\"']?[A-Za-z0-9_]+")
    if(NOT name_line)
      message(FATAL_ERROR "hybridyn_generate: ${model} has no 'name:' line")
    endif()
    list(GET name_line 0 name_line)
    string(REGEX REPLACE "^name:[ ]*[\"']?([A-Za-z0-9_]+).*" "\\1" name "${name_line}")
    set(functions constraints constraint_jacobian constraint_bias mass_matrix velocity_product gravity
        inverse_dynamics inverse_dynamics_terms inverse_dynamics_terms_lanes dynamics_terms dynamics_terms_lanes kinetic_energy potential_energy points frames derived derived_rates
        frame_jacobians frame_biases transform_amounts point_offsets friction_forces parameter_checks parameter_terms kkt)
    file(STRINGS "${model}" forces_line REGEX "^forces:")
    if(forces_line AND NOT forces_line MATCHES "^forces:[ ]*(\\[[ ]*\\]|\\{[ ]*\\})")
      list(APPEND functions applied_forces spring_forces spring_energy damping_power)
    endif()
    set(srcs "${out}/${name}/model.cpp")
    foreach(f IN LISTS functions)
      list(APPEND srcs "${out}/${name}/${f}.cpp")
    endforeach()
  endif()
  set(flags)
  if(HG_BAKE_PARAMETERS)
    set(flags --bake-parameters)
  endif()
  add_custom_command(
    OUTPUT ${srcs} "${out}/${name}/model.hpp" "${out}/hybridyn_generated_model.hpp"
    COMMAND ${gen} "${model}" --out "${out}" --quiet ${flags}
    # Touch every output: the generator leaves unchanged files alone.
    COMMAND ${CMAKE_COMMAND} -E touch ${srcs} "${out}/${name}/model.hpp"
    DEPENDS "${model}" ${gen}
    COMMENT "hybridyn-gen: ${HG_MODEL} -> ${out}/${name}"
    VERBATIM)
  add_library(${HG_TARGET} STATIC ${srcs})
  set_target_properties(${HG_TARGET} PROPERTIES HYBRIDYN_MODEL_NAME "${name}")
  target_include_directories(${HG_TARGET} PUBLIC "${out}")
  target_compile_features(${HG_TARGET} PUBLIC cxx_std_17)
  target_compile_options(${HG_TARGET} PRIVATE -O2)
  # As hybridyn's own generated code: no FMA contraction and, on x86, no FMA
  # instructions (g++ 12's vectorizer fuses some despite -ffp-contract=off;
  # AVX-512 has FMAs of its own), so that the fused and the separate
  # generated functions and their lane-wise forms agree to the bit
  # (hybridyn's CMakeLists.txt; the options come from hybridynConfig.cmake).
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    get_property(generated_code_options GLOBAL PROPERTY HYBRIDYN_GENERATED_CODE_OPTIONS)
    target_compile_options(${HG_TARGET} PRIVATE -ffp-contract=off ${generated_code_options})
  endif()
  if(TARGET hybridyn::runtime)
    target_link_libraries(${HG_TARGET} PUBLIC hybridyn::runtime)
  elseif(TARGET hybridyn_runtime)
    target_link_libraries(${HG_TARGET} PUBLIC hybridyn_runtime)
  endif()
endfunction()

# A program that runs hybridyn::verification_main on the model of LIBRARY
# (whose generated header is "<model name>/model.hpp"). For hybridyn's own
# tests as well as for hybridyn_add_verification_test.
function(hybridyn_verification_program EXE LIBRARY MODEL_NAME)
  set(src "${CMAKE_CURRENT_BINARY_DIR}/${EXE}.cpp")
  file(CONFIGURE OUTPUT "${src}" CONTENT
"// Written by hybridyn_verification_program: the checks of hybridyn/verification.hpp on model '@MODEL_NAME@'.
#include \"@MODEL_NAME@/model.hpp\"
#include \"hybridyn/verification.hpp\"
int main(int argc, char** argv) { return hybridyn::verification_main(hybridyn_@MODEL_NAME@::model, argc, argv); }
" @ONLY)
  add_executable(${EXE} "${src}")
  target_link_libraries(${EXE} PRIVATE ${LIBRARY})
endfunction()

function(hybridyn_add_verification_test)
  cmake_parse_arguments(HV "" "TARGET;SAMPLES;SEED" "" ${ARGN})
  if(NOT HV_TARGET OR NOT TARGET ${HV_TARGET})
    message(FATAL_ERROR "hybridyn_add_verification_test: usage: hybridyn_add_verification_test(TARGET name [SAMPLES n] [SEED s]) "
                        "with a target made by hybridyn_generate (got '${HV_TARGET}')")
  endif()
  get_target_property(name ${HV_TARGET} HYBRIDYN_MODEL_NAME)
  if(NOT name)
    message(FATAL_ERROR "hybridyn_add_verification_test: '${HV_TARGET}' was not made by hybridyn_generate")
  endif()
  if(NOT HV_SAMPLES)
    set(HV_SAMPLES 4)
  endif()
  if(NOT HV_SEED)
    set(HV_SEED 1)
  endif()
  hybridyn_verification_program(hybridyn_verify_${HV_TARGET} ${HV_TARGET} ${name})
  add_test(NAME hybridyn_verify.${HV_TARGET}
           COMMAND hybridyn_verify_${HV_TARGET} --samples ${HV_SAMPLES} --seed ${HV_SEED})
endfunction()
