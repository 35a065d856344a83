// Spatial workspaces measured: the Orthoglide's slices at the paper's six levels (its Fig. 3a), one
// benchmark each, three planes through the z axis, and its boundary surface from 50 levels (Fig. 3b),
// slices and mesh included; then its parallel singularities, three slices and the sheets from 16 levels.
// Counters say whether each slice completed, its area, and the size of what was built.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "frontier/workspace_surface.hpp"

namespace {

const frontier::MechanismModel& orthoglide() { return frontier::find_mechanism("orthoglide"); }

// A slice's counters: whether it completed, its branches, its area and the largest |R| at its samples.
void report(benchmark::State& state, const frontier::WorkspaceBoundary& b, const std::string& label) {
  state.SetLabel(label);
  state.counters["complete"] = b.failure.empty() ? 1 : 0;
  state.counters["branches"] = static_cast<double>(b.graph.branches.size());
  state.counters["area"] = b.planar ? b.planar->area : 0.0;
  state.counters["max_residual"] = b.max_residual;
}

void BM_OrthoglideSlice(benchmark::State& state, frontier::Singularity kind) {
  const double z = static_cast<double>(state.range(0)) / 100;
  frontier::BoundaryRequest request;
  request.slice = frontier::z_slice(z);
  request.kind = kind;
  frontier::WorkspaceBoundary b;
  for (auto _ : state) {
    b = frontier::compute_boundary(orthoglide(), request);
    benchmark::DoNotOptimize(b.graph.nodes.data());
  }
  report(state, b, "z = " + std::to_string(z));
}

// The plane through the z axis at φ degrees (cylindrical coordinates).
void BM_OrthoglidePhiSlice(benchmark::State& state) {
  const double phi = static_cast<double>(state.range(0));
  frontier::BoundaryRequest request;
  request.slice = frontier::phi_slice(phi * M_PI / 180);
  frontier::WorkspaceBoundary b;
  for (auto _ : state) {
    b = frontier::compute_boundary(orthoglide(), request);
    benchmark::DoNotOptimize(b.graph.nodes.data());
  }
  report(state, b, "phi = " + std::to_string(static_cast<int>(phi)) + " deg");
}

void BM_OrthoglideSurface(benchmark::State& state, frontier::Singularity kind) {
  const int levels = static_cast<int>(state.range(0));
  frontier::BoundaryRequest request;
  request.kind = kind;
  frontier::WorkspaceSurface s;
  for (auto _ : state) {
    s = frontier::compute_surface(orthoglide(), request, levels);
    benchmark::DoNotOptimize(s.interior.vertices.data());
  }
  state.counters["triangles"] = static_cast<double>(s.check.triangles);
  state.counters["levels"] = static_cast<double>(s.placement.levels.size());
  state.counters["slices"] = static_cast<double>(s.slices.size());
  state.counters["incomplete"] = static_cast<double>(s.failures.size());
  state.counters["volume"] = s.volume;
  state.counters["volume_error"] = s.volume_error;
  state.counters["mesh_volume"] = s.mesh_volume;
  state.counters["closed"] = s.check.closed_manifold() ? 1 : 0;
}

// The levels in hundredths: 0, 0.4, 0.6, 0.8, 0.9, 0.99.
BENCHMARK_CAPTURE(BM_OrthoglideSlice, serial, frontier::Singularity::kSerial)
    ->Arg(0)
    ->Arg(40)
    ->Arg(60)
    ->Arg(80)
    ->Arg(90)
    ->Arg(99)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_OrthoglidePhiSlice)->Arg(0)->Arg(30)->Arg(45)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_OrthoglideSurface, serial, frontier::Singularity::kSerial)
    ->Arg(50)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_OrthoglideSlice, parallel, frontier::Singularity::kParallel)
    ->Arg(20)
    ->Arg(50)
    ->Arg(80)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_OrthoglideSurface, parallel, frontier::Singularity::kParallel)
    ->Arg(16)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
