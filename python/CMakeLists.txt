# The `dtes` Python package (pybind11): build/python/dtes/ holds __init__.py and the extension _dtes, which links
# the CLI library, so Python runs exactly the code `dtes` runs (the registry, load_mission, run_analyses, sweeps).
find_package(pybind11_json CONFIG QUIET)  # pybind11-json-dev: nlohmann::json <-> Python objects (header-only)
if(NOT pybind11_json_FOUND)
  message(STATUS "dtes Python module not built: pybind11_json (pybind11-json-dev) not found")
  return()
endif()

# A shared object takes only position-independent code: the static libraries it links are built with -fPIC.
list(TRANSFORM DTES_MODULES PREPEND dtes_ OUTPUT_VARIABLE dtes_module_targets)  # every module (the top CMakeLists)
set_target_properties(dtes_core dtes_render ${dtes_module_targets} PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(DTES_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(_dtes MODULE src/module.cpp src/mission.cpp src/sweep.cpp src/optimize.cpp
                     src/interrupt.cpp src/progress_stream.cpp)
target_link_libraries(_dtes PRIVATE dtes::cli pybind11_json)
target_compile_definitions(_dtes PRIVATE DTES_VERSION="${PROJECT_VERSION}")  # dtes.__version__
dtes_compile_checks(_dtes)
set_target_properties(_dtes PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${DTES_PYTHON_DIR}/dtes)
# The pure-Python part of the package, next to the extension (a configure-time copy: an edit re-configures).
set(DTES_PYTHON_SOURCES dtes/__init__.py dtes/_arguments.py dtes/results.py)
foreach(py IN LISTS DTES_PYTHON_SOURCES)
  configure_file(${py} ${DTES_PYTHON_DIR}/${py} COPYONLY)
endforeach()

# cmake --install: the package into <prefix>/DTES_PYTHON_INSTALL_DIR/dtes (default: the interpreter's own layout
# relative to /usr/local, lib/python3.X/dist-packages on Debian, so that with the default prefix `import dtes` works
# at once). The shipped tables go to <prefix>/share/dtes, which the extension finds above itself (io::data_file).
if(NOT DEFINED DTES_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${PYTHON_EXECUTABLE} -c
                  "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); print(os.path.relpath(p, '/usr/local' if p.startswith('/usr/local/') else sys.prefix))"
                  OUTPUT_VARIABLE dtes_python_rel OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR dtes_python_rel MATCHES "^\\.\\.")
    set(dtes_python_rel lib/python3/dist-packages)
  endif()
  set(DTES_PYTHON_INSTALL_DIR ${dtes_python_rel} CACHE STRING "Where cmake --install puts the dtes package, relative to the prefix")
endif()
install(TARGETS _dtes LIBRARY DESTINATION ${DTES_PYTHON_INSTALL_DIR}/dtes COMPONENT python)
install(FILES ${DTES_PYTHON_SOURCES} DESTINATION ${DTES_PYTHON_INSTALL_DIR}/dtes COMPONENT python)

if(DTES_BUILD_TESTS)
  set(py_env "PYTHONPATH=${DTES_PYTHON_DIR}" "DTES_CLI=$<TARGET_FILE:dtes>" "DTES_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
             "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python.pytest
           COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 600)
  # The example notebook, executed headless into the build tree (never into examples/), so it cannot rot.
  add_test(NAME python.notebook
           COMMAND ${PYTHON_EXECUTABLE} -m nbconvert --to notebook --execute --ExecutePreprocessor.timeout=600
                   --output-dir ${DTES_PYTHON_DIR}/notebooks ${PROJECT_SOURCE_DIR}/examples/baseline.ipynb)
  set_tests_properties(python.notebook PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 900)
  # Installed from outside the repository: cmake --install and pip install --no-build-isolation (pyproject.toml).
  add_test(NAME install.python
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/tests/install/python-work -DPYTHON=${PYTHON_EXECUTABLE}
                   -DPYTHON_INSTALL_DIR=${DTES_PYTHON_INSTALL_DIR}
                   -P ${PROJECT_SOURCE_DIR}/tests/install/run_python_install_test.cmake)
  set_tests_properties(install.python PROPERTIES TIMEOUT 900)
endif()
