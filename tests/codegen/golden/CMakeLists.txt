# Golden text: frontier-ad's output for a few small functions, compared byte for byte with what a person
# reviewed (*.expected.hpp). After an intended change of the output, refresh them with
#   cmake --build <build> --target update_golden
# and review the diff.
set(golden_cases "square|--function square --wrt x" "polar|--function polar --wrt p"
                 "scaled_norm|--function scaled_norm --wrt x" "header_and_switch|--function header_and_switch --wrt x")
set(update_commands)
foreach(case IN LISTS golden_cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME golden_${name}
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:frontier-ad> -DINPUT=tests/codegen/golden/${name}.cpp
                   "-DARGS=${args}" -DEXPECTED=${CMAKE_CURRENT_SOURCE_DIR}/${name}.expected.hpp
                   -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/${name}.actual.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  list(APPEND update_commands COMMAND $<TARGET_FILE:frontier-ad> tests/codegen/golden/${name}.cpp ${args}
                              -o ${CMAKE_CURRENT_SOURCE_DIR}/${name}.expected.hpp)
endforeach()
add_custom_target(update_golden ${update_commands} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DEPENDS frontier-ad
                  COMMENT "Rewriting tests/codegen/golden/*.expected.hpp from frontier-ad")
