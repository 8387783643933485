cmake_minimum_required(VERSION 3.25)
project(dtes VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Mission-analysis toolkit for small tethered satellites")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DTES_BUILD_TESTS "Build the unit and validation tests" ON)
option(DTES_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DTES_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DTES_FUZZ "Build libFuzzer targets (needs clang)" OFF)

if(DTES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# All dependencies come from Debian 12 packages (scripts/setup installs them). PLplot is needed by the report
# renderer (dtes::render) only, which only the CLI links.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# Design optimization (modules/optimize): NLopt (libnlopt-cxx-dev, whose nlopt.hpp wraps either of its two configs'
# libraries) for one objective, pagmo2 (libpagmo-dev; its config finds Boost.Serialization, TBB and Eigen3) for two.
find_package(NLopt 2.7 CONFIG REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(DTES_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(DTES_NLOPT_TARGET NLopt::nlopt)
endif()
find_package(pagmo 2.18 CONFIG REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict misreads libstdc++'s inlined std::string concatenation ("x" + s) at -O2 as an overlapping
# memcpy of 2⁶³ bytes (GCC bugs 105329 and 105651, fixed in GCC 13): Debian 12's compiler printed it for a handful of
# correct lines. Off for that compiler only, so that a warning in the build log is one to read.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DtesModule)

add_subdirectory(libdtes)
# Every module is a folder modules/NAME with its CMakeLists.txt (modules/README.md), found here so that a new module
# needs no line in this file; the CLI comes last (it is built once every module library it links exists).
# DTES_MODULES also drives tests/ (tests/NAME, validation/NAME_*.cpp, bench/NAME_*.cpp) and python/.
file(GLOB DTES_MODULE_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/modules/*/CMakeLists.txt)
set(DTES_MODULES "")
foreach(list_file IN LISTS DTES_MODULE_LISTS)
  get_filename_component(module_dir ${list_file} DIRECTORY)
  get_filename_component(module ${module_dir} NAME)
  if(NOT module STREQUAL "cli")
    list(APPEND DTES_MODULES ${module})
  endif()
endforeach()
list(APPEND DTES_MODULES cli)
foreach(module IN LISTS DTES_MODULES)
  add_subdirectory(modules/${module})
endforeach()
# install(EXPORT ...) and dtesConfig.cmake: `cmake --install build --prefix P`, then find_package(dtes) (tests/install).
include(DtesPackage)

if(DTES_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(DTES_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# --- Python bindings (python/): the `dtes` package in build/python/, on when pybind11 is found (pybind11-dev). ---
# Debian's python3 (python3-numpy, python3-pytest, python3-nbconvert), not one that comes first on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the dtes module is built for and tested with")
endif()
find_package(pybind11 2.10 CONFIG QUIET)
option(DTES_BUILD_PYTHON "Build the dtes Python module (python/, into build/python)" ${pybind11_FOUND})
# Not under the sanitizers: an ASan-instrumented extension cannot be loaded into an uninstrumented python3.
if(DTES_BUILD_PYTHON AND pybind11_FOUND AND TARGET dtes_cli AND NOT DTES_SANITIZE)
  add_subdirectory(python)
endif()
