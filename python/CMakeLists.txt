# The Python module hybridyn (pybind11 + NumPy): one extension module,
# build/python/hybridyn.<abi>.so, importable with PYTHONPATH=build/python and
# installed into <prefix>/${HYBRIDYN_PYTHON_INSTALL_DIR}.
pybind11_add_module(hybridyn_python MODULE hybridyn_module.cpp)
set_target_properties(hybridyn_python PROPERTIES OUTPUT_NAME hybridyn
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(hybridyn_python PRIVATE hybridyn_prs3 hybridyn_models ${CMAKE_DL_LIBS})
# Nothing of the static libraries is exported: the shipped models' inline
# arrays would be STB_GNU_UNIQUE symbols, bound process-wide by name, and a
# model file of the same name loaded later (Model.from_file) would get them.
target_link_options(hybridyn_python PRIVATE "LINKER:--exclude-libs,ALL")
# Where Model.from_file finds hybridyn-gen, relative to the module: in the
# build tree (build/python -> build/bin) and in the installed prefix.
file(RELATIVE_PATH install_gen ${CMAKE_INSTALL_PREFIX}/${HYBRIDYN_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/hybridyn-gen)
file(RELATIVE_PATH build_gen ${CMAKE_BINARY_DIR}/python ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/hybridyn-gen)
target_compile_definitions(hybridyn_python PRIVATE HYBRIDYN_PY_VERSION="${PROJECT_VERSION}"
                           HYBRIDYN_PY_BUILD_GEN="${build_gen}" HYBRIDYN_PY_INSTALL_GEN="${install_gen}")
install(TARGETS hybridyn_python LIBRARY DESTINATION ${HYBRIDYN_PYTHON_INSTALL_DIR})

if(HYBRIDYN_BUILD_TESTS)
  # pytest, with the module of this build, the command-line program of this
  # build for the C++ results, and a model-file cache of its own.
  set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "HYBRIDYN_CLI=$<TARGET_FILE:hybridyn>"
      "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/pytest-cache" "HYBRIDYN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "HYBRIDYN_HAVE_GENERATOR=$<BOOL:${HYBRIDYN_HAVE_GENERATOR}>" "HYBRIDYN_HAVE_URDF=$<BOOL:${HYBRIDYN_HAVE_URDF}>"
      "MPLBACKEND=Agg")
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${env}" TIMEOUT 900)
  # The examples (matplotlib, Agg) into a fresh folder; their PNGs must be there.
  add_test(NAME python.examples
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSRC=${PROJECT_SOURCE_DIR}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/examples-out -P ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.cmake)
  set_tests_properties(python.examples PROPERTIES ENVIRONMENT "${env}" TIMEOUT 900)
endif()

if(HYBRIDYN_BUILD_TESTS)
  # The overhead benchmark's script runs (a few repetitions; no timing asserted).
  # PASS_REGULAR_EXPRESSION ignores the exit status: the regex is the last line printed.
  set(bench_args "")
  set(bench_regex "inverse_dynamics_batch, per sample")
  if(TARGET hybridyn_bench)
    set(bench_args --bench $<TARGET_FILE:hybridyn_bench>)
    set(bench_regex "batch per sample [0-9.]+x the C\\+\\+ call")
  endif()
  add_test(NAME python.bench_overhead_runs
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python_overhead.py --quick ${bench_args})
  set_tests_properties(python.bench_overhead_runs PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "${bench_regex}")
endif()

if(HYBRIDYN_BUILD_TESTS)
  # `import hybridyn` from an installed prefix, with Model.from_file using the installed hybridyn-gen.
  add_test(NAME python.install_prefix
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DPYTHON=${Python3_EXECUTABLE}
                   -DPYDIR=${HYBRIDYN_PYTHON_INSTALL_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-check
                   -DMODEL=${PROJECT_SOURCE_DIR}/models/fivebar.yaml -DGENERATOR=$<BOOL:${HYBRIDYN_HAVE_GENERATOR}>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
  set_tests_properties(python.install_prefix PROPERTIES TIMEOUT 600)
endif()
