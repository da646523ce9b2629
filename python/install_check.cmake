# cmake -DBUILD=<build> -DPYTHON=python3 -DPYDIR=<dir under the prefix> -DWORK=<scratch> -DMODEL=<a model file>
#       -DGENERATOR=0|1 -P install_check.cmake
# Installs into a temporary prefix; there, with PYTHONPATH=<prefix>/PYDIR only,
# `import hybridyn` must load the installed module, and Model.from_file must
# find the installed hybridyn-gen (not the build's).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(code "import hybridyn, pathlib\nprint(pathlib.Path(hybridyn.__file__).parent)\n")
string(APPEND code "m = hybridyn.Model('3prs_rrp')\nprint('nq', m.nq)\n")
if(GENERATOR)
  file(COPY ${MODEL} DESTINATION ${WORK})
  get_filename_component(name ${MODEL} NAME)
  string(APPEND code "f = hybridyn.Model.from_file('${WORK}/${name}', cache_dir='${WORK}/cache', verbose=True)\n"
                     "print('from_file', f.name, f.nq)\n")
endif()
file(WRITE ${WORK}/check.py "${code}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=HYBRIDYN_GEN PYTHONPATH=${WORK}/prefix/${PYDIR}
                        PATH=/usr/bin:/bin ${PYTHON} ${WORK}/check.py
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "python3 -c 'import hybridyn' from the prefix failed (${rc}):\n${out}${err}")
endif()
if(NOT out MATCHES "^${WORK}/prefix/${PYDIR}\nnq 12\n")
  message(FATAL_ERROR "the module did not come from the prefix:\n${out}")
endif()
if(GENERATOR AND NOT out MATCHES "from_file fivebar")
  message(FATAL_ERROR "Model.from_file from the prefix printed no model:\n${out}${err}")
endif()
message(STATUS "${out}${err}")
