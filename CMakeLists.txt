cmake_minimum_required(VERSION 3.25)

project(gur
  VERSION 0.1.0
  DESCRIPTION "Certified on-line geometric uncertainty reduction for planar robotic assembly"
  LANGUAGES CXX)

# Tests, benchmarks and fuzzers are on by default only when gur is the top-level
# project; a parent project that add_subdirectory()s gur gets the libraries alone.
if(PROJECT_IS_TOP_LEVEL)
  set(_gur_top ON)
else()
  set(_gur_top OFF)
endif()

option(GUR_BUILD_EXACT "Build the CGAL exact reference (exact/, compare/); OFF builds float/ alone" ON)
option(GUR_BUILD_TESTS "Build the Catch2/RapidCheck test suite" ${_gur_top})
option(GUR_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_gur_top})
option(GUR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(GUR_BUILD_CLI "Build the gur command-line program" ON)
option(GUR_BUILD_SIM "Build the MuJoCo world (sim/; skipped with a message when MuJoCo or gur::exact is missing)" ON)
option(GUR_BUILD_PYTHON "Build the Python module gur (python/; skipped with a message when pybind11 or Python's headers are missing)" ON)
option(GUR_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(GUR_INSTALL "Generate install rules" ${_gur_top})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(GUR_CCACHE ccache)
if(GUR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GUR_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GurCompileOptions)
include(GNUInstallDirs)

add_subdirectory(float)
add_subdirectory(motion)

find_package(nlohmann_json 3.10 QUIET)
if(nlohmann_json_FOUND)
  add_subdirectory(io)
else()
  message(STATUS "gur: nlohmann_json not found; the task-file reader (gur::io) and the gur program are skipped")
endif()

if(GUR_BUILD_EXACT)
  add_subdirectory(exact)
  if(TARGET gur_exact)
    add_subdirectory(compare)
  endif()
endif()

if(GUR_BUILD_SIM)
  add_subdirectory(sim)
endif()

if(GUR_BUILD_CLI AND TARGET gur_io)
  add_subdirectory(cli)
endif()

if(GUR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After tests/: its CTest tests need enable_testing() first.
if(GUR_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# tests/fuzz builds the libFuzzer targets (GUR_BUILD_FUZZERS, clang) and, in
# ordinary test builds, the same targets with a replay driver that runs their
# seed corpus under CTest.
if((GUR_BUILD_FUZZERS OR GUR_BUILD_TESTS) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()

if(GUR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(GUR_INSTALL)
  include(GurInstall)
endif()
