# Frontier: workspace boundaries of mechanisms by source-transformation AD and higher-order continuation.
#
# One build of everything: the source transformer (codegen/), the runtime the generated code runs on
# (runtime/), the bundled mechanisms, tests and benchmarks. Debian 12 packages only; see scripts/install-deps.
cmake_minimum_required(VERSION 3.20)
# C is enabled as well as C++: Debian's LLVM CMake package files probe the C compiler.
project(Frontier VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRONTIER_WERROR "Treat compiler warnings as errors" OFF)
option(FRONTIER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FRONTIER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FRONTIER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

include(cmake/FrontierCompileOptions.cmake)

add_subdirectory(runtime)
add_subdirectory(codegen)
include(cmake/FrontierAD.cmake)
add_subdirectory(mechanisms)
add_subdirectory(cli)
add_subdirectory(examples)

if(FRONTIER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRONTIER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
