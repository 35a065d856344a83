# The runtime: Taylor series on a tape, ANM patches and branches; the headers that generated code uses.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

add_library(frontier_runtime STATIC
  src/patch.cpp
  src/pade.cpp
  src/branch.cpp
  src/bridge.cpp
  src/bifurcation.cpp
  src/inverse_kinematics.cpp
  src/surface_mesh.cpp
  src/mesh_check.cpp
  src/level_placement.cpp
  src/planar_workspace.cpp
  src/planar/sampling.cpp
  src/planar/track.cpp
  src/planar/crossings.cpp
  src/planar/pieces.cpp
  src/planar/faces.cpp
  src/planar/classification.cpp
  src/planar/loops.cpp
  src/branch_graph.cpp
  src/graph/branch_identity.cpp
  src/graph/branch_switching.cpp
  src/graph/singular_sets.cpp
  src/mechanism_model.cpp
  src/workspace_boundary.cpp
  src/workspace_surface.cpp
  src/loop_polygon.cpp
  src/area_sensitivity.cpp
  src/volume_sensitivity.cpp
  src/slice_volume.cpp)
add_library(frontier::runtime ALIAS frontier_runtime)
target_include_directories(frontier_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(frontier_runtime PUBLIC cxx_std_17)
target_link_libraries(frontier_runtime PUBLIC Eigen3::Eigen PRIVATE fmt::fmt frontier::compile_options)
