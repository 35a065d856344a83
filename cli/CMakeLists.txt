# The command line: `frontier`, over three libraries that the Python module (python/) shares: the output
# writers (boundary.json, branches.csv, boundary.svg, the surface's PLY, OBJ and SVG), so that tests can read
# what they write; the design studies (sweeps and the optimiser); and the jobs, what each command computes.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

add_library(frontier_output STATIC output/atomic_file.cpp output/boundary_json.cpp output/boundary_svg.cpp
                            output/mesh_files.cpp output/surface_json.cpp output/svg_figure.cpp)
add_library(frontier::output ALIAS frontier_output)
target_include_directories(frontier_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(frontier_output PUBLIC frontier::runtime nlohmann_json::nlohmann_json fmt::fmt
                                      PRIVATE frontier::compile_options)
target_compile_definitions(frontier_output PUBLIC FRONTIER_VERSION="${PROJECT_VERSION}")

find_package(NLopt REQUIRED)
add_library(frontier_design STATIC design/design_measure.cpp design/design_sweep.cpp design/design_optimizer.cpp)
add_library(frontier::design ALIAS frontier_design)
target_link_libraries(frontier_design PUBLIC frontier::output PRIVATE frontier::compile_options)
# Debian's NLopt packages install the C library's target and the C++ build's; nlopt.hpp works with either.
if(TARGET NLopt::nlopt_cxx)
  target_link_libraries(frontier_design PRIVATE NLopt::nlopt_cxx)
else()
  target_link_libraries(frontier_design PRIVATE NLopt::nlopt)
endif()

add_library(frontier_jobs STATIC jobs/jobs.cpp)
add_library(frontier::jobs ALIAS frontier_jobs)
target_link_libraries(frontier_jobs PUBLIC frontier::output frontier::design PRIVATE frontier::compile_options)

add_executable(frontier main.cpp)
target_link_libraries(frontier PRIVATE frontier::jobs frontier::mechanisms CLI11::CLI11 frontier::compile_options)
# GCC 12's -Wnull-dereference fires inside nlohmann::json's inlined accessors (a middle-end warning that
# system-header suppression does not reach); our own code keeps it everywhere else. Source properties come
# after the target's options on the command line, so this one wins.
set_source_files_properties(output/boundary_json.cpp output/boundary_svg.cpp output/surface_json.cpp
                            design/design_optimizer.cpp jobs/jobs.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-null-dereference)
