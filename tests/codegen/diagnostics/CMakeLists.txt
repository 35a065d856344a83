# frontier-ad's errors: each unsupported construct or bad request is reported at its location, with a
# non-zero exit and no output file.
frontier_add_test(diagnostics_test SOURCES diagnostics_test.cpp)
target_compile_definitions(diagnostics_test PRIVATE
  FRONTIER_AD_EXE="$<TARGET_FILE:frontier-ad>"
  DIAGNOSTICS_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/inputs")
add_dependencies(diagnostics_test frontier-ad)
