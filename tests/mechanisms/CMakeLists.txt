# The bundled mechanisms through the registry, and the frontier command line end to end.
frontier_add_test(mechanism_model_test SOURCES mechanism_model_test.cpp LIBRARIES frontier::mechanisms)
frontier_add_test(workspace_boundary_test SOURCES workspace_boundary_test.cpp
                  LIBRARIES frontier::mechanisms frontier::output)
add_test(NAME cli_test COMMAND ${CMAKE_COMMAND} -DFRONTIER=$<TARGET_FILE:frontier> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
