cmake_minimum_required(VERSION 3.25)
project(gaitbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GAITBENCH_TESTS "Build the GoogleTest suite" ON)
option(GAITBENCH_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(GAITBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITBENCH_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GaitbenchWarnings)
include(GaitbenchSanitizers)
include(GaitbenchDependencies)

# Every module library is built from the project root so includes read "sim/core/pose.h".
add_subdirectory(sim)
add_subdirectory(algorithms)
add_subdirectory(datasets)
add_subdirectory(bench)
add_subdirectory(examples/plugin)

if(GAITBENCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
