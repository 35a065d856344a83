# GoogleTest suites, mirroring the source tree: tests/codegen for frontier-ad, tests/runtime for the runtime;
# tests/support holds the independent oracles they check against.
find_package(GTest REQUIRED)
include(GoogleTest)

# frontier_add_test(NAME SOURCES a.cpp ... [LIBRARIES lib ...] [COST seconds])
# COST: how long the executable's tests take, roughly, in seconds of the sanitizer build; CTest starts the
# dearest first, so that the few long ones run beside the many short ones instead of after them.
function(frontier_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main frontier::compile_options ${ARG_LIBRARIES})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${ARG_COST})
endfunction()

add_subdirectory(support)
add_subdirectory(codegen)
add_subdirectory(runtime)
add_subdirectory(mechanisms)
add_subdirectory(cli)
add_subdirectory(import)
if(FRONTIER_BUILD_PYTHON)
  add_subdirectory(python)
endif()
