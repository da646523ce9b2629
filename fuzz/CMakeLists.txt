# Fuzz targets. In the normal build they are replayed over the seed corpus and
# the regression inputs (tests fuzz_replay.*); with HYBRIDYN_FUZZ=ON and clang
# they are libFuzzer executables (scripts/fuzz.sh).
set(HYBRIDYN_FUZZ_TARGETS numeric_inputs)
if(HYBRIDYN_HAVE_GENERATOR)  # the model loader is the generator's
  list(APPEND HYBRIDYN_FUZZ_TARGETS model_loader)
endif()
set(fuzz_libs_model_loader hybridyn_genlib)
set(fuzz_libs_numeric_inputs hybridyn_prs3 hybridyn_models)
set(fuzz_corpus_model_loader model)
set(fuzz_corpus_numeric_inputs numbers)
foreach(t IN LISTS HYBRIDYN_FUZZ_TARGETS)
  if(HYBRIDYN_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_libs_${t}})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    if(HYBRIDYN_BUILD_TESTS)  # libFuzzer's own replay: -runs=0 runs the corpus once, fuzzes nothing
      add_test(NAME fuzz_replay.${t}
               COMMAND fuzz_${t} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${fuzz_corpus_${t}}
                       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${fuzz_corpus_${t}})
    endif()
  elseif(HYBRIDYN_BUILD_TESTS)
    add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${t} PRIVATE ${fuzz_libs_${t}})
    add_test(NAME fuzz_replay.${t}
             COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${fuzz_corpus_${t}}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${fuzz_corpus_${t}})
  endif()
endforeach()
