# frontier-import: the chain readers against independent transforms, the mechanism files it writes (compiled
# here as plain C++), and the command's diagnostics.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(imported)
foreach(robot spatial_arm wrist)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${robot}_mechanism.cpp)
  set(tip)
  if(robot STREQUAL "spatial_arm")
    set(tip --tip flange)
  endif()
  add_custom_command(OUTPUT ${file} COMMAND frontier-import ${data}/${robot}.urdf ${tip} -o ${file}
                     DEPENDS frontier-import ${data}/${robot}.urdf COMMENT "frontier-import ${robot}.urdf")
  list(APPEND imported ${file})
endforeach()
set_source_files_properties(${imported} PROPERTIES HEADER_FILE_ONLY ON)

frontier_add_test(import_test SOURCES urdf_chain_test.cpp dh_chain_test.cpp mechanism_writer_test.cpp ${imported}
                  LIBRARIES frontier::import)
target_include_directories(import_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/runtime/include)
target_compile_definitions(import_test PRIVATE FRONTIER_IMPORT_TEST_DATA="${data}")

add_test(NAME frontier_import_cli
         COMMAND ${CMAKE_COMMAND} -DIMPORT=$<TARGET_FILE:frontier-import> -DDATA=${data}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${CMAKE_CURRENT_SOURCE_DIR}/frontier_import_cli.cmake)
