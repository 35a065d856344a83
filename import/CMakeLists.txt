# frontier-import: robot descriptions (URDF through urdfdom, DH tables in JSON) as mechanism files.
# lib/ is the chain, its readers and the writer, a library so that tests can call them; tool/ the command.
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(frontier_import STATIC lib/kinematic_chain.cpp lib/urdf_chain.cpp lib/dh_chain.cpp
                                   lib/mechanism_writer.cpp)
add_library(frontier::import ALIAS frontier_import)
target_include_directories(frontier_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(frontier_import PUBLIC Eigen3::Eigen fmt::fmt PRIVATE ${urdfdom_LIBRARIES}
                                      nlohmann_json::nlohmann_json frontier::compile_options)
set_source_files_properties(lib/dh_chain.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

add_executable(frontier-import tool/frontier_import.cpp)
target_include_directories(frontier-import PRIVATE ${console_bridge_INCLUDE_DIRS})
target_link_libraries(frontier-import PRIVATE frontier::import CLI11::CLI11 ${console_bridge_LIBRARIES}
                                      frontier::compile_options)
