# The Python module `frontier`, laid out in ${CMAKE_BINARY_DIR}/python/frontier/ so that
# PYTHONPATH=build/python python3 -c "import frontier" works: the C++ extension _frontier (pybind11, over the
# jobs the command line runs) beside the pure-Python package (numpy arrays, matplotlib figures), copied there.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 (Debian: pybind11-dev python3-dev); run "
                      "scripts/install-deps, or configure with -DFRONTIER_BUILD_PYTHON=OFF")
endif()

set(FRONTIER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
pybind11_add_module(_frontier module.cpp)
target_link_libraries(_frontier PRIVATE frontier::jobs frontier::mechanisms frontier::compile_options)
set_target_properties(_frontier PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/frontier)
# GCC 12's -Wnull-dereference fires inside nlohmann::json's inlined accessors, as in cli/.
set_source_files_properties(module.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/frontier/*.py)
set(package_copies)
foreach(source IN LISTS package_sources)
  get_filename_component(file ${source} NAME)
  set(copy ${CMAKE_BINARY_DIR}/python/frontier/${file})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy} DEPENDS ${source}
                     COMMENT "Python package: ${file}")
  list(APPEND package_copies ${copy})
endforeach()
add_custom_target(frontier_python ALL DEPENDS ${package_copies} _frontier)
