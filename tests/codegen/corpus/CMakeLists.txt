# The corpus: every construct frontier-ad supports, differentiated at build time and checked against two
# routes that do not use the generated code (central finite differences and forward dual numbers).
#
# functions.txt lists "SOURCE FUNCTION WRT" per line. Each function gets its own header
# generated/FUNCTION.hpp in namespace corpus_ad::FUNCTION, so that the headers of one source can all be
# included in its test; generated/SOURCE_all.hpp includes them together. SOURCE_test.cpp tests SOURCE.
set(corpus_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(corpus_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${corpus_out})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${corpus_dir}/functions.txt)
file(STRINGS ${corpus_dir}/functions.txt corpus_lines REGEX "^[^#]")

set(corpus_sources)
foreach(line IN LISTS corpus_lines)
  string(REGEX REPLACE "[ \t]+" ";" fields "${line}")
  list(LENGTH fields field_count)
  if(NOT field_count EQUAL 3)
    message(FATAL_ERROR "tests/codegen/corpus/functions.txt: expected 'SOURCE FUNCTION WRT', got '${line}'")
  endif()
  list(GET fields 0 source)
  list(GET fields 1 function)
  list(GET fields 2 wrt)
  get_filename_component(stem ${source} NAME_WE)
  set(header ${corpus_out}/${function}.hpp)
  frontier_ad_generate(OUTPUT ${header} SOURCE ${corpus_dir}/${source} FUNCTION ${function} WRT ${wrt}
                       NAMESPACE corpus_ad::${function})
  if(NOT stem IN_LIST corpus_sources)
    list(APPEND corpus_sources ${stem})
    set(headers_of_${stem})
  endif()
  list(APPEND headers_of_${stem} ${header})
endforeach()

foreach(stem IN LISTS corpus_sources)
  set(includes "// Every header generated from tests/codegen/corpus/${stem}.cpp (written by CMake).\n#pragma once\n")
  foreach(header IN LISTS headers_of_${stem})
    get_filename_component(name ${header} NAME)
    string(APPEND includes "#include \"${name}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT ${corpus_out}/${stem}_all.hpp CONTENT "${includes}")
  frontier_add_test(corpus_${stem}_test SOURCES ${stem}_test.cpp ${headers_of_${stem}})
  # Generated code needs only the header-only part of frontier::runtime (frontier/local_tangent.hpp):
  # take its include directories without linking its compiled sources, which the corpus does not use.
  target_include_directories(corpus_${stem}_test PRIVATE ${corpus_dir} ${corpus_out}
                             $<TARGET_PROPERTY:frontier::runtime,INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()

# Constructs frontier-ad cannot differentiate correctly must be reported as errors (unsupported.cpp):
# "TEST_NAME FUNCTION" and the start of the expected message.
set(corpus_unsupported
  "ReadOfAnOutputPointerOfUnknownSize|reads_unsized_output|error: the body reads the output 'y'"
  "RecursiveCall|recursive|error: recursive call of 'recursive'"
  "ActiveAssignmentInAConditionalBranch|active_assignment_in_conditional_branch|error: an assignment to the variable 's' inside a branch of"
  "CallOfAFunctionWithoutBody|calls_function_without_body|error: call to 'unknown_function'")
file(RELATIVE_PATH unsupported_source ${PROJECT_SOURCE_DIR} ${corpus_dir}/unsupported.cpp)
foreach(entry IN LISTS corpus_unsupported)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 test_name)
  list(GET fields 1 function)
  list(GET fields 2 message)
  add_test(NAME CorpusUnsupported.${test_name}
           COMMAND frontier-ad ${unsupported_source} --function ${function} --wrt x
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # The message is required; the exit status is checked by the second test of the pair.
  set_tests_properties(CorpusUnsupported.${test_name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
  add_test(NAME CorpusUnsupported.${test_name}.ExitStatus
           COMMAND frontier-ad ${unsupported_source} --function ${function} --wrt x
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(CorpusUnsupported.${test_name}.ExitStatus PROPERTIES WILL_FAIL TRUE)
endforeach()
