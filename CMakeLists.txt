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
option(FRONTIER_BUILD_PYTHON "Build the Python module frontier (python/)" ON)
if(FRONTIER_BUILD_PYTHON)
  # The libraries are linked into the Python extension as well as into the programs.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's interpreter, where Debian's numpy, pytest and matplotlib are, unless one is named: a python3
  # earlier on PATH may have none of them.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()

include(cmake/FrontierCompileOptions.cmake)

add_subdirectory(runtime)
# A transformer built elsewhere can stand in for codegen/ (the test that adds a mechanism to a copy of the
# tree uses it, so as not to build Clang tooling twice).
set(FRONTIER_AD_EXECUTABLE "" CACHE FILEPATH "A prebuilt frontier-ad to use instead of building codegen/")
if(FRONTIER_AD_EXECUTABLE)
  add_executable(frontier-ad IMPORTED GLOBAL)
  set_target_properties(frontier-ad PROPERTIES IMPORTED_LOCATION ${FRONTIER_AD_EXECUTABLE})
else()
  add_subdirectory(codegen)
endif()
include(cmake/FrontierAD.cmake)
add_subdirectory(mechanisms)
add_subdirectory(cli)
add_subdirectory(import)
if(FRONTIER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(examples)

if(FRONTIER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRONTIER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
