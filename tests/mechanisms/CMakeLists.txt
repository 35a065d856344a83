# The bundled mechanisms through the registry, and the frontier command line end to end.
frontier_add_test(mechanism_model_test SOURCES mechanism_model_test.cpp LIBRARIES frontier::mechanisms)
frontier_add_test(workspace_boundary_test SOURCES workspace_boundary_test.cpp
                  LIBRARIES frontier::mechanisms frontier::output frontier::test_oracles)
add_test(NAME cli_test COMMAND ${CMAKE_COMMAND} -DFRONTIER=$<TARGET_FILE:frontier> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
set_tests_properties(cli_test PROPERTIES COST 600)  # seconds under the sanitizers: started first

# Dropping a file into mechanisms/ of a copy of the tree and rebuilding makes it appear in `frontier list`;
# a file with a header that mechanism files may not include stops the configuration at its line.
add_test(NAME new_mechanism_is_picked_up
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/new_mechanism
                 -DFRONTIER_AD=$<TARGET_FILE:frontier-ad> -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/new_mechanism_test.cmake)
set_tests_properties(new_mechanism_is_picked_up PROPERTIES TIMEOUT 900 COST 300)
frontier_add_test(fivebar_test SOURCES fivebar_test.cpp LIBRARIES frontier::mechanisms)
frontier_add_test(orthoglide_test SOURCES orthoglide_test.cpp LIBRARIES frontier::mechanisms COST 100)
frontier_add_test(area_sensitivity_test SOURCES area_sensitivity_test.cpp LIBRARIES frontier::mechanisms)
frontier_add_test(ball_test SOURCES ball_test.cpp LIBRARIES frontier::mechanisms)
frontier_add_test(revolution_test SOURCES revolution_test.cpp LIBRARIES frontier::mechanisms COST 50)
frontier_add_test(imported_test SOURCES imported_test.cpp LIBRARIES frontier::mechanisms)
