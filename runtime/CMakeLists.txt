# The runtime: Taylor series on a tape, ANM patches and branches; the headers that generated code uses.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

add_library(frontier_runtime STATIC
  # continuation/: ANM patches and their Padé forms, branches, bridges, bifurcation points
  src/continuation/patch.cpp
  src/continuation/pade.cpp
  src/continuation/branch.cpp
  src/continuation/bridge.cpp
  src/continuation/bifurcation.cpp
  # graph/: the work queue that traces every branch once, and its parts
  src/graph/branch_graph.cpp
  src/graph/branch_identity.cpp
  src/graph/branch_switching.cpp
  src/graph/singular_sets.cpp
  # mechanism/: a mechanism's systems, and reachability by its loop equations
  src/mechanism/mechanism_model.cpp
  src/mechanism/inverse_kinematics.cpp
  # planar/: the planar analysis, one stage per file
  src/planar/planar_workspace.cpp
  src/planar/sampling.cpp
  src/planar/track.cpp
  src/planar/crossings.cpp
  src/planar/pieces.cpp
  src/planar/faces.cpp
  src/planar/classification.cpp
  src/planar/loops.cpp
  src/planar/region_test.cpp
  # the boundary job: seeds, the graph, the classification
  src/workspace_boundary.cpp
  src/boundary_plane.cpp
  src/boundary_checks.cpp
  # surface/: levels, slices lofted into a mesh, the volume
  src/surface/level_placement.cpp
  src/surface/workspace_surface.cpp
  src/surface/loop_polygon.cpp
  src/surface/surface_mesh.cpp
  src/surface/mesh_check.cpp
  src/surface/slice_volume.cpp
  # design/: sensitivities of the area and the volume to the parameters
  src/design/area_sensitivity.cpp
  src/design/volume_sensitivity.cpp)
add_library(frontier::runtime ALIAS frontier_runtime)
target_include_directories(frontier_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(frontier_runtime PUBLIC cxx_std_17)
target_link_libraries(frontier_runtime PUBLIC Eigen3::Eigen PRIVATE fmt::fmt frontier::compile_options)
