# The randomized differential test of frontier-ad: a seeded generator writes a corpus of random functions, the
# transformer differentiates all of them in one run, and random_tangent_test checks every tangent against
# finite differences of its original.
set(FRONTIER_RANDOM_SEED 20240601 CACHE STRING "Seed of the random corpus of tests/codegen/random")
set(FRONTIER_RANDOM_COUNT 2000 CACHE STRING "Number of random functions in tests/codegen/random")
# Constructs to leave out while a known transformer bug makes them fail (see FINDINGS.md); empty by default, so
# that the test keeps catching them: e.g. -DFRONTIER_RANDOM_AVOID=value-output-alias.
set(FRONTIER_RANDOM_AVOID "" CACHE STRING "Constructs the random corpus leaves out (tests/codegen/random/FINDINGS.md)")
set(avoid_args)
foreach(construct IN LISTS FRONTIER_RANDOM_AVOID)
  list(APPEND avoid_args --avoid ${construct})
endforeach()
# The registry is split so that the instantiated tangents compile in parallel.
set(parts 4)

# The generator runs on the build machine; it only needs to be deterministic, not fast.
add_executable(random_corpus_generator generator.cpp)
target_link_libraries(random_corpus_generator PRIVATE frontier::compile_options)

set(dir ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(corpus ${dir}/random_corpus.cpp)
set(generated ${dir}/random_corpus_d.hpp)
set(outputs ${corpus} ${dir}/random_corpus_probe.cpp ${dir}/random_parts.cpp)
math(EXPR last_part "${parts} - 1")
foreach(p RANGE ${last_part})
  list(APPEND outputs ${dir}/random_part_${p}.cpp)
endforeach()
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dir}
  COMMAND random_corpus_generator ${FRONTIER_RANDOM_SEED} ${FRONTIER_RANDOM_COUNT} ${parts} ${dir} ${avoid_args}
  DEPENDS random_corpus_generator
  COMMENT "Random corpus for frontier-ad (seed ${FRONTIER_RANDOM_SEED}, ${FRONTIER_RANDOM_COUNT} functions)"
  VERBATIM)

math(EXPR last "${FRONTIER_RANDOM_COUNT} - 1")
set(functions)
foreach(n RANGE ${last})
  list(APPEND functions rf_${n})
endforeach()
frontier_ad_generate(OUTPUT ${generated} SOURCE ${corpus} FUNCTION ${functions} WRT x NAMESPACE rfd)

frontier_add_test(random_tangent_test
  SOURCES random_tangent_test.cpp ${outputs} ${generated}
  LIBRARIES frontier::runtime)
target_include_directories(random_tangent_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
target_compile_definitions(random_tangent_test PRIVATE
  FRONTIER_RANDOM_CORPUS="${corpus}" FRONTIER_RANDOM_GENERATED="${generated}")
# The corpus and its tangents are large and run only a few hundred evaluations each: -O1 (after the build type's
# -O3, so it wins) compiles them several times faster and keeps the warnings that need the optimiser's analyses.
set_source_files_properties(${outputs} PROPERTIES COMPILE_OPTIONS -O1)
