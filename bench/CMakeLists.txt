# Google Benchmark programs; the figures and the commands that produce them are in docs/BENCHMARKS.md.
find_package(benchmark REQUIRED)

add_executable(codegen_bench codegen_bench.cpp)
target_link_libraries(codegen_bench PRIVATE benchmark::benchmark frontier::mechanisms frontier_ad_lib
                                            frontier::compile_options)
target_compile_definitions(codegen_bench PRIVATE
  FRONTIER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FRONTIER_CLANG_RESOURCE_DIR="${FRONTIER_CLANG_RESOURCE_DIR}")

add_executable(runtime_bench runtime_bench.cpp)
target_link_libraries(runtime_bench PRIVATE benchmark::benchmark frontier::runtime frontier::compile_options)

add_executable(boundary_bench boundary_bench.cpp)
target_link_libraries(boundary_bench PRIVATE benchmark::benchmark frontier::mechanisms frontier::compile_options)

# Frontier's side of bench/run-peers.
add_executable(peer_frontier peer_frontier.cpp)
target_link_libraries(peer_frontier PRIVATE frontier::mechanisms frontier::compile_options)

add_executable(surface_bench surface_bench.cpp)
target_link_libraries(surface_bench PRIVATE benchmark::benchmark frontier::mechanisms frontier::compile_options)
