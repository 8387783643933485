# ctest install.python (issue #23 item 6): the Python module installed two ways, each used from outside the
# repository with no DTES_DATA_DIR, so the shipped tables must be found from where the module was installed:
#   1. cmake --install into a fresh prefix: <prefix>/<DTES_PYTHON_INSTALL_DIR>/dtes, tables in <prefix>/share/dtes;
#   2. pip install --no-build-isolation (pyproject.toml's in-tree backend, reusing this build tree) into a target
#      directory: the wheel carries the tables under dtes/share/dtes.
# Inputs (-D): BUILD_DIR, SOURCE_DIR, WORK_DIR, PYTHON, PYTHON_INSTALL_DIR.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Imports dtes from `site` only and runs the baseline's lifetime (the shipped atmosphere table, and the shipped solar
# record behind its solar-cycle Monte Carlo, cut to 8 cases: the 200 the baseline asks for, with the compliance decays
# on them, took ~20 s CPU a run and prove nothing more about where the data are) and debris (the shipped flux table):
# prints where the module came from and the two headline numbers.
function(check_import site)
  set(ENV{PYTHONPATH} ${site})
  set(ENV{DTES_DATA_DIR} "")
  run(${PYTHON} -c "import dtes, json, sys
m = dtes.Mission.load(sys.argv[1], set={'/lifetime/monte_carlo/cases': 8})
r = m.run('lifetime', 'debris')
print(dtes.__file__)
print('lifetime_days', r['lifetime']['lifetime_days'])
print('cuts_per_day', r['debris']['cuts_per_day'])" ${SOURCE_DIR}/mission_configs/dtes_baseline.json)
  string(FIND "${out}" "${site}/dtes/__init__.py" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "dtes not imported from ${site}:\n${out}")
  endif()
  # The paper's Table 2 from the shipped flux table: 20 cuts per strand per day.
  if(NOT out MATCHES "lifetime_days [0-9.]+" OR NOT out MATCHES "cuts_per_day 19\\.99")
    message(FATAL_ERROR "installed module from ${site} did not reproduce the baseline:\n${out}")
  endif()
  message(STATUS "${site}: ${out}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
check_import(${WORK_DIR}/prefix/${PYTHON_INSTALL_DIR})

run(${PYTHON} -m pip install --no-build-isolation --no-deps --no-index --disable-pip-version-check --no-cache-dir
    --config-settings build-dir=${BUILD_DIR} --target ${WORK_DIR}/pip-target ${SOURCE_DIR})
check_import(${WORK_DIR}/pip-target)
file(REMOVE_RECURSE ${WORK_DIR})
