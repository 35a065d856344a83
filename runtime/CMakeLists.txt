# The runtime: header-only support that generated code and the continuation engine build on.
add_library(frontier_runtime INTERFACE)
add_library(frontier::runtime ALIAS frontier_runtime)
target_include_directories(frontier_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(frontier_runtime INTERFACE cxx_std_17)
