# The bundled mechanisms: every mechanisms/*.cpp is one mechanism, picked up without editing this file.
#
# For each, frontier-ad --augment writes the boundary system and its tangent (the paper's eq. 6) to
# ${CMAKE_BINARY_DIR}/generated/NAME.hpp, in namespace frontier::mechanisms::NAME. The committed copies in
# generated/ are refreshed by the `regenerate` target and checked by the `generated_up_to_date` test.
file(GLOB mechanism_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(FRONTIER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${FRONTIER_GENERATED_DIR})
set(generated_headers)
set(FRONTIER_MECHANISMS)
foreach(source IN LISTS mechanism_sources)
  get_filename_component(name ${source} NAME_WE)
  set(header ${FRONTIER_GENERATED_DIR}/${name}.hpp)
  frontier_ad_generate(OUTPUT ${header} SOURCE ${source} FUNCTION ResidualW AUGMENT
                       NAMESPACE frontier::mechanisms::${name})
  list(APPEND generated_headers ${header})
  list(APPEND FRONTIER_MECHANISMS ${name})
endforeach()
set(FRONTIER_MECHANISMS ${FRONTIER_MECHANISMS} PARENT_SCOPE)

add_custom_target(generated_mechanisms ALL DEPENDS ${generated_headers})
add_library(frontier_mechanisms INTERFACE)
add_library(frontier::mechanisms ALIAS frontier_mechanisms)
add_dependencies(frontier_mechanisms generated_mechanisms)
target_include_directories(frontier_mechanisms INTERFACE ${FRONTIER_GENERATED_DIR})
target_link_libraries(frontier_mechanisms INTERFACE frontier::runtime)

# cmake --build build --target regenerate: copy the fresh generation into the source tree's generated/.
add_custom_target(regenerate
  COMMAND ${CMAKE_COMMAND} -DFROM=${FRONTIER_GENERATED_DIR} -DTO=${PROJECT_SOURCE_DIR}/generated
          -DMODE=copy -P ${PROJECT_SOURCE_DIR}/cmake/SyncGenerated.cmake
  DEPENDS ${generated_headers}
  COMMENT "Refreshing generated/ from a fresh frontier-ad run")
