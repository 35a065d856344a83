// The main job measured: `frontier boundary` on the bundled mechanisms, without the files. The graph alone
// (continuation, bifurcation points, branch switching) and the whole computation with the classification
// of outer boundary and interior barriers by inverse kinematics.
#include <benchmark/benchmark.h>

#include "frontier/workspace_boundary.hpp"

namespace {

void run(benchmark::State& state, const char* name, bool classify) {
  const frontier::MechanismModel& m = frontier::find_mechanism(name);
  frontier::BoundaryRequest request;
  request.classify = classify;
  std::size_t branches = 0, patches = 0;
  double residual = 0;
  for (auto _ : state) {
    const frontier::WorkspaceBoundary b = frontier::compute_boundary(m, request);
    branches = b.graph.branches.size();
    patches = static_cast<std::size_t>(b.patches);
    residual = b.max_residual;
    benchmark::DoNotOptimize(b.graph.nodes.data());
  }
  state.counters["branches"] = static_cast<double>(branches);
  state.counters["patches"] = static_cast<double>(patches);
  state.counters["max_residual"] = residual;
}

void BM_RrrGraph(benchmark::State& state) { run(state, "rrr", false); }
void BM_RrrBoundary(benchmark::State& state) { run(state, "rrr", true); }
void BM_RrGraph(benchmark::State& state) { run(state, "rr", false); }
void BM_RrBoundary(benchmark::State& state) { run(state, "rr", true); }

BENCHMARK(BM_RrrGraph)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrrBoundary)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrGraph)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrBoundary)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
