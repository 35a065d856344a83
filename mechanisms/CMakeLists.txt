# The bundled mechanisms: every mechanisms/*.cpp, *.urdf and *.dh.json is one mechanism, named after its
# file, picked up without editing this file (add a file, rebuild, and `frontier list` shows it).
#
# For each, add_workspace_mechanism() runs frontier-ad --augment, which writes the boundary system and its
# tangent (the paper's eq. 6) to ${CMAKE_BINARY_DIR}/generated/NAME.hpp, in namespace
# frontier::mechanisms::NAME. The committed copies in generated/ are refreshed by the `regenerate` target and
# checked by the `generated_up_to_date` test.
include(${PROJECT_SOURCE_DIR}/cmake/FrontierMechanisms.cmake)

file(GLOB mechanism_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(SORT mechanism_sources)
foreach(source IN LISTS mechanism_sources)
  get_filename_component(name ${source} NAME_WE)
  add_workspace_mechanism(NAME ${name} SOURCE ${source})
endforeach()
# Robot descriptions are mechanisms too: a URDF file (the chain from its root to its only leaf link) or a DH
# table (NAME.dh.json), imported at build time by frontier-import.
file(GLOB robot_descriptions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.urdf ${CMAKE_CURRENT_SOURCE_DIR}/*.dh.json)
list(SORT robot_descriptions)
foreach(description IN LISTS robot_descriptions)
  get_filename_component(name ${description} NAME_WE)
  if(description MATCHES "[.]urdf$")
    add_workspace_mechanism(NAME ${name} URDF ${description})
  else()
    add_workspace_mechanism(NAME ${name} DH ${description})
  endif()
endforeach()
frontier_mechanism_library(TARGET frontier_mechanisms)
add_library(frontier::mechanisms ALIAS frontier_mechanisms)
set(FRONTIER_MECHANISMS ${FRONTIER_MECHANISMS} PARENT_SCOPE)

# cmake --build build --target regenerate: copy the fresh generation into the source tree's generated/.
set(FRONTIER_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
get_property(generated_headers GLOBAL PROPERTY FRONTIER_MECHANISM_HEADERS_BUILT)
frontier_generated_header_names(generated_names)
add_custom_target(regenerate
  COMMAND ${CMAKE_COMMAND} -DFROM=${FRONTIER_GENERATED_DIR} -DTO=${PROJECT_SOURCE_DIR}/generated
          -DNAMES=${generated_names} -DMODE=copy -P ${PROJECT_SOURCE_DIR}/cmake/SyncGenerated.cmake
  DEPENDS ${generated_headers}
  COMMENT "Refreshing generated/ from a fresh frontier-ad run"
  VERBATIM)
