cmake_minimum_required(VERSION 3.16)
project(ColortableStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CTAB_BUILD_TESTS "Build the tests (needs GoogleTest)" ON)
option(CTAB_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(CTAB_WERROR "Treat warnings as errors" OFF)
# The readers' libFuzzer targets alone (clang; the core without the editor and tools).
option(CTAB_FUZZ "Build only the core and its libFuzzer targets (tests/fuzz)" OFF)
if(CTAB_FUZZ)
  set(CTAB_BUILD_TESTS OFF)
  set(CTAB_BUILD_BENCH OFF)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Real robot data beside the project (never copied into it); tests skip without it.
set(CTAB_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Specs and robot data")

add_library(ctab_warnings INTERFACE)
target_compile_options(ctab_warnings INTERFACE -Wall -Wextra $<$<BOOL:${CTAB_WERROR}>:-Werror>)

include(cmake/dependencies.cmake)

add_subdirectory(core)
if(CTAB_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(ui)
add_subdirectory(app)

if(CTAB_BUILD_TESTS)
  include(CTest)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CTAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
