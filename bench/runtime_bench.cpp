// The cost of the ANM engine: one patch against the order K (the tape makes it O(K²) in the number of
// operations) and against the size of the system; patches and time per closed loop against K, with the plain
// series and with Padé approximants.
#include <benchmark/benchmark.h>

#include <cmath>

#include "frontier/branch.hpp"

namespace {

using frontier::Residual;

// A closed curve in R^n: U_i² + U_{i+1}² = 1 for i < n - 1 (n - 1 equations, through U = (1/√2, ...)).
Residual chain(int n) {
  return Residual::from(n, [n](const auto* U, auto* R) {
    for (int i = 0; i + 1 < n; ++i) R[i] = U[i] * U[i] + U[i + 1] * U[i + 1] - 1.0;
  });
}

Eigen::VectorXd chain_point(int n) { return Eigen::VectorXd::Constant(n, 1 / std::sqrt(2.0)); }

void BM_PatchAgainstOrder(benchmark::State& state) {
  const int order = static_cast<int>(state.range(0));
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] + U[1] * U[1] - 1.0 + 0.1 * sin(3.0 * U[0]) * exp(0.2 * U[1]);
  });
  frontier::AnmOptions options;
  options.order = order;
  const Eigen::Vector2d U0 = *frontier::project(r, Eigen::Vector2d(1, 0), 1e-14);
  for (auto _ : state) {
    frontier::Patch p = frontier::compute_patch(r, U0, Eigen::Vector2d(0, 1), options);
    benchmark::DoNotOptimize(p.a_max);
  }
  state.SetComplexityN(order);
}
BENCHMARK(BM_PatchAgainstOrder)
    ->DenseRange(5, 40, 5)
    ->Complexity(benchmark::oNSquared)
    ->Unit(benchmark::kMicrosecond);

void BM_PatchAgainstSystemSize(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Residual r = chain(n);
  frontier::AnmOptions options;
  const Eigen::VectorXd U0 = chain_point(n);
  const Eigen::VectorXd t = Eigen::VectorXd::Unit(n, 0);
  for (auto _ : state) {
    frontier::Patch p = frontier::compute_patch(r, U0, t, options);
    benchmark::DoNotOptimize(p.a_max);
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_PatchAgainstSystemSize)->RangeMultiplier(2)->Range(2, 32)->Unit(benchmark::kMicrosecond);

void BM_CircleLoopAgainstOrder(benchmark::State& state) {
  const int order = static_cast<int>(state.range(0));
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(1)));
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
  frontier::BranchOptions options;
  options.anm.order = order;
  options.anm.tolerance = tolerance;
  options.max_patches = 10000;
  std::size_t patches = 0;
  for (auto _ : state) {
    const frontier::Branch b = trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
    if (b.end != frontier::BranchEnd::kClosed) state.SkipWithError("the circle did not close");
    patches = b.patches.size();
  }
  state.counters["patches"] = static_cast<double>(patches);
}
BENCHMARK(BM_CircleLoopAgainstOrder)
    ->ArgsProduct({{5, 10, 15, 20, 30}, {6, 10, 13}})
    ->Unit(benchmark::kMicrosecond);

// Patches and time per closed loop, Padé approximants off (0) and on (1), against K, at |R| <= 1e-10: the
// unit circle, and a loop without its symmetry (x² + y² - 1 + 0.1 sin(3x) e^(0.2y) = 0).
void BM_LoopPade(benchmark::State& state) {
  const int order = static_cast<int>(state.range(0));
  const bool pade = state.range(1) != 0;
  const bool symmetric = state.range(2) == 0;
  const Residual r =
      symmetric ? Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; })
                : Residual::from(2, [](const auto* U, auto* R) {
                    R[0] = U[0] * U[0] + U[1] * U[1] - 1.0 + 0.1 * sin(3.0 * U[0]) * exp(0.2 * U[1]);
                  });
  const Eigen::Vector2d start = *frontier::project(r, Eigen::Vector2d(1, 0), 1e-14);
  frontier::BranchOptions options;
  options.anm.order = order;
  options.anm.pade = pade;
  options.max_patches = 10000;
  std::size_t patches = 0, rational = 0;
  for (auto _ : state) {
    const frontier::Branch b = trace_branch(r, start, Eigen::Vector2d(0, 1), options);
    if (b.end != frontier::BranchEnd::kClosed) state.SkipWithError("the loop did not close");
    patches = b.patches.size();
    rational = 0;
    for (const frontier::Patch& p : b.patches) rational += p.rational();
  }
  state.counters["patches"] = static_cast<double>(patches);
  state.counters["rational"] = static_cast<double>(rational);
}
BENCHMARK(BM_LoopPade)->ArgsProduct({{5, 10, 15, 20, 30, 40}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

// The classical first-order method (order 1: Euler predictor, Newton corrector) on the same loop.
void BM_CircleLoopFirstOrder(benchmark::State& state) {
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
  frontier::BranchOptions options;
  options.anm.order = 1;
  options.anm.tolerance = tolerance;
  options.max_patches = 100000;
  std::size_t steps = 0;
  for (auto _ : state) {
    const frontier::Branch b = trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
    if (b.end != frontier::BranchEnd::kClosed) state.SkipWithError("the circle did not close");
    steps = b.patches.size();
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_CircleLoopFirstOrder)->Arg(6)->Arg(10)->Arg(13)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
