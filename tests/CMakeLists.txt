# GoogleTest suites, mirroring the source tree: tests/codegen for frontier-ad, tests/runtime for the runtime;
# tests/support holds the independent oracles they check against.
find_package(GTest REQUIRED)
include(GoogleTest)

# frontier_add_test(NAME SOURCES a.cpp ... [LIBRARIES lib ...])
function(frontier_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main frontier::compile_options ${ARG_LIBRARIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(codegen)
add_subdirectory(runtime)
add_subdirectory(mechanisms)
add_subdirectory(cli)
