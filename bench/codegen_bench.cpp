// The cost of generated code and of generating it:
//  * the RRR boundary system with its Jacobian, as frontier-ad --augment writes it (T = double), against the
//    same quantities (RW, R_v, (R_v)^T xi, xi.xi - 1) written by hand from the analytic Jacobian;
//  * frontier-ad itself on mechanisms/rrr.cpp (parse, analysis, generation, formatting), in process.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rrr.hpp"
#include "transformer.h"

namespace {

constexpr double kLinks[3] = {4.0, 2.0, 1.0};  // the parameters of mechanisms/rrr.cpp

struct Point {
  double u[2], v[3], xi[2];
};

std::vector<Point> points() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-3, 3);
  std::vector<Point> p(64);
  for (Point& q : p) q = Point{{d(rng), d(rng)}, {d(rng), d(rng), d(rng)}, {d(rng) / 3, d(rng) / 3}};
  return p;
}

// The hand-written reference: what a careful person writes from the analytic derivatives.
void rrr_boundary_by_hand(const double u[2], const double v[3], const double xi[2], double rw[2],
                          double jac[6], double rwtxid[3], double& nxi) {
  constexpr double l1 = 4.0, l2 = 2.0, l3 = 1.0, a = M_PI / 3;
  const double s1 = std::sin(v[0]), s2 = std::sin(v[1]), s3 = std::sin(v[2]);
  const double t1 = a * s1, t2 = t1 + a * s2, t3 = t2 + a * s3;
  const double c1 = std::cos(t1), c2 = std::cos(t2), c3 = std::cos(t3);
  const double n1 = std::sin(t1), n2 = std::sin(t2), n3 = std::sin(t3);
  rw[0] = u[0] - (l1 * c1 + l2 * c2 + l3 * c3);
  rw[1] = u[1] - (l1 * n1 + l2 * n2 + l3 * n3);
  const double dx3 = l3 * n3, dx2 = l2 * n2 + dx3, dx1 = l1 * n1 + dx2;
  const double dy3 = l3 * c3, dy2 = l2 * c2 + dy3, dy1 = l1 * c1 + dy2;
  const double g1 = a * std::cos(v[0]), g2 = a * std::cos(v[1]), g3 = a * std::cos(v[2]);
  jac[0] = dx1 * g1, jac[1] = dx2 * g2, jac[2] = dx3 * g3;
  jac[3] = -dy1 * g1, jac[4] = -dy2 * g2, jac[5] = -dy3 * g3;
  for (int j = 0; j < 3; ++j) rwtxid[j] = jac[j] * xi[0] + jac[3 + j] * xi[1];
  nxi = xi[0] * xi[0] + xi[1] * xi[1] - 1;
}

void BM_RrrBoundaryGenerated(benchmark::State& state) {
  const std::vector<Point> p = points();
  const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::size_t i = 0;
  for (auto _ : state) {
    const Point& q = p[i++ & 63];
    double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
    frontier::mechanisms::rrr::ResidualW_d(q.u, q.v, vd, q.xi, rw, rwd, rwtxi, rwtxid, nxi, kLinks, 3);
    benchmark::DoNotOptimize(rw);
    benchmark::DoNotOptimize(rwd);
    benchmark::DoNotOptimize(rwtxid);
    benchmark::DoNotOptimize(nxi);
  }
}
BENCHMARK(BM_RrrBoundaryGenerated);

void BM_RrrBoundaryHandWritten(benchmark::State& state) {
  const std::vector<Point> p = points();
  std::size_t i = 0;
  for (auto _ : state) {
    const Point& q = p[i++ & 63];
    double rw[2], jac[6], rwtxid[3], nxi;
    rrr_boundary_by_hand(q.u, q.v, q.xi, rw, jac, rwtxid, nxi);
    benchmark::DoNotOptimize(rw);
    benchmark::DoNotOptimize(jac);
    benchmark::DoNotOptimize(rwtxid);
    benchmark::DoNotOptimize(nxi);
  }
}
BENCHMARK(BM_RrrBoundaryHandWritten);

void BM_FrontierAdOnRrr(benchmark::State& state) {
  frontier::ad::TransformRequest request;
  request.input_path = std::string(FRONTIER_SOURCE_DIR) + "/mechanisms/rrr.cpp";
  request.functions = {"ResidualW"};
  request.augment = true;
  request.resource_dir = FRONTIER_CLANG_RESOURCE_DIR;
  for (auto _ : state) {
    frontier::ad::TransformResult result = frontier::ad::transform(request);
    if (!result.ok) state.SkipWithError("frontier-ad failed on mechanisms/rrr.cpp");
    benchmark::DoNotOptimize(result.code.data());
  }
}
BENCHMARK(BM_FrontierAdOnRrr)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
