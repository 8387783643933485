# Unit tests per module live in tests/<module>/ (each folder's CMakeLists adds its executable);
# validation tests against the paper and the literature in tests/validation/<module>_*.cpp;
# benchmarks in tests/bench/<module>_*.cpp (Google Benchmark; run by scripts/bench, never as timed unit tests);
# tests/install: cmake --install, then a find_package(dtes) consumer project.
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)  # shared test helpers (dtes_test.hpp)
# Tests find mission_configs/ and their data through dtes::test::source_path().
add_compile_definitions(DTES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(DTES_BUILD_BENCHMARKS)
  add_subdirectory(bench)  # before the -O1 below: a benchmark's own loop is compiled as the libraries are
endif()
# The tests' own code is set-up and assertions: GCC compiles it at -O1 in Release, which takes a third less time than
# -O3 (the optimizer was 60 % of a test file's compile time; BENCHMARKS.md "CI time"). The libraries and programs
# under test keep -O3, and the results are the same bits at either level: without -ffast-math or an -march that
# brings FMA, GCC changes no floating-point result between optimization levels.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<CONFIG:Release>:-O1>)
endif()
add_subdirectory(core)
foreach(m IN LISTS DTES_MODULES)  # the top CMakeLists.txt finds the modules
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(validation)
add_subdirectory(install)
if(DTES_FUZZ AND TARGET dtes_cli)
  add_subdirectory(fuzz)
endif()
# Issue #23 item 2: adding an atmosphere or a closed-loop law touches only its module's registration, CMakeLists
# and README (the script names any other file that names a kind).
add_test(NAME extension_points.files COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-extension-points ${PROJECT_SOURCE_DIR})
