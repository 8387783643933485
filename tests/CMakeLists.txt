# Unit tests per module live in tests/<module>/ (each folder's CMakeLists adds its executable);
# validation tests against the paper and the literature in tests/validation/<module>_*.cpp;
# benchmarks in tests/bench/<module>_*.cpp (Google Benchmark; run by scripts/bench, never as timed unit tests);
# tests/install: cmake --install, then a find_package(dtes) consumer project.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)  # shared test helpers (dtes_test.hpp)
# Tests find mission_configs/ and their data through dtes::test::source_path().
add_compile_definitions(DTES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(core)
foreach(m IN LISTS DTES_MODULES)  # the top CMakeLists.txt finds the modules
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(validation)
if(DTES_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(install)
if(DTES_FUZZ AND TARGET dtes_cli)
  add_subdirectory(fuzz)
endif()
# Issue #23 item 2: adding an atmosphere or a closed-loop law touches only its module's registration, CMakeLists
# and README (the script names any other file that names a kind).
add_test(NAME extension_points.files COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-extension-points ${PROJECT_SOURCE_DIR})
