// The five-bar's serial and parallel singularities, checked against its geometry: the workspace is the
// intersection of two annuli (the serial singularities are their circles, every outer piece lies on one and
// the area is the closed form), and the parallel singularities are where the two distal links are aligned,
// which a dense sampling of the joint space locates independently of the continuation.
#include <gtest/gtest.h>

#include <cmath>

#include "frontier/workspace_boundary.hpp"

namespace {

using frontier::Singularity;
using frontier::WorkspaceBoundary;

constexpr double kD = 1.0, kA = 2.0, kB = 1.6;  // the declared defaults of mechanisms/fivebar.cpp

const frontier::MechanismModel& fivebar() { return frontier::find_mechanism("fivebar"); }

const WorkspaceBoundary& traced(Singularity kind) {
  static const WorkspaceBoundary serial = frontier::compute_boundary(fivebar(), {});
  static const WorkspaceBoundary parallel = [] {
    frontier::BoundaryRequest request;
    request.kind = Singularity::kParallel;
    return frontier::compute_boundary(fivebar(), request);
  }();
  return kind == Singularity::kSerial ? serial : parallel;
}

Eigen::Vector2d base(int leg) { return {leg == 0 ? -kD / 2 : kD / 2, 0.0}; }

// Area of the intersection of two discs of radii r1, r2 whose centres are d apart.
double lens(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0;
  if (d <= std::fabs(r1 - r2)) return M_PI * std::pow(std::min(r1, r2), 2);
  const double a1 = std::acos((d * d + r1 * r1 - r2 * r2) / (2 * d * r1));
  const double a2 = std::acos((d * d + r2 * r2 - r1 * r1) / (2 * d * r2));
  return r1 * r1 * (a1 - std::sin(2 * a1) / 2) + r2 * r2 * (a2 - std::sin(2 * a2) / 2);
}

TEST(Fivebar, WorkspaceAreaIsThatOfTwoIntersectingAnnuli) {
  const WorkspaceBoundary& b = traced(Singularity::kSerial);
  ASSERT_TRUE(b.failure.empty()) << b.failure;
  ASSERT_TRUE(b.planar);
  const double big = kA + kB, small = kA - kB;
  // (D1 \ d1) ∩ (D2 \ d2) by inclusion and exclusion, the small discs inside the big ones.
  const double exact =
      lens(big, big, kD) - lens(big, small, kD) - lens(small, big, kD) + lens(small, small, kD);
  // The area is a quadrature on the patches, to rounding: the bound is the residual tolerance times the
  // perimeter (a curve off by ε moves the area by at most ε per unit length), with a margin of 10.
  const double perimeter = 2 * M_PI * (2 * big + 2 * small);
  EXPECT_NEAR(b.planar->area, exact, 10 * b.anm.tolerance * b.scale * perimeter);
  EXPECT_EQ(b.planar->loops.size(), 3u);  // the outer loop and the two holes
}

TEST(Fivebar, EveryOuterPieceLiesOnABoundaryCircle) {
  const WorkspaceBoundary& b = traced(Singularity::kSerial);
  ASSERT_TRUE(b.planar);
  int checked = 0;
  for (const frontier::RegionLoop& loop : b.planar->loops) {
    for (const Eigen::Vector2d& p : loop.outline) {
      double best = 1e9;
      for (int leg : {0, 1}) {
        for (double r : {kA + kB, kA - kB}) best = std::min(best, std::fabs((p - base(leg)).norm() - r));
      }
      EXPECT_LE(best, 1e-9) << "(" << p.x() << ", " << p.y() << ")";
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// The distal links' directions at a point U = (x, y, q1, q2, xi) of the parallel system: P - B_i.
std::pair<Eigen::Vector2d, Eigen::Vector2d> distal_links(const Eigen::VectorXd& U) {
  const Eigen::Vector2d P(U[0], U[1]);
  const Eigen::Vector2d B1 = base(0) + kA * Eigen::Vector2d(std::cos(U[2]), std::sin(U[2]));
  const Eigen::Vector2d B2 = base(1) + kA * Eigen::Vector2d(std::cos(U[3]), std::sin(U[3]));
  return {P - B1, P - B2};
}

double alignment(const Eigen::VectorXd& U) {
  const auto [d1, d2] = distal_links(U);
  return (d1.x() * d2.y() - d1.y() * d2.x()) / (d1.norm() * d2.norm());  // sin of the angle between them
}

TEST(Fivebar, ParallelSingularitiesAreWhereTheDistalLinksAlign) {
  const WorkspaceBoundary& b = traced(Singularity::kParallel);
  ASSERT_TRUE(b.failure.empty()) << b.failure;
  ASSERT_FALSE(b.graph.branches.empty());
  int samples = 0;
  for (const frontier::Branch& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.01 * b.scale)) {
      const auto [d1, d2] = distal_links(U);
      // On the loop: both distal links have their length.
      EXPECT_NEAR(d1.norm(), kB, 1e-9);
      EXPECT_NEAR(d2.norm(), kB, 1e-9);
      // The residual bound ε on (R_u)^T ξ = 2 (ξ1 d1 + ξ2 d2) bounds the sine of the angle by ε / b.
      EXPECT_LE(std::fabs(alignment(U)), 10 * b.anm.tolerance * b.scale / kB);
      ++samples;
    }
  }
  EXPECT_GT(samples, 100);
}

// Independent of the continuation: the distal links of length b are aligned exactly where the joints B1 and
// B2 are 2 b apart (P is then their midpoint; the two assembly modes meet there). On a grid of (q1, q2),
// wherever |B1 - B2| - 2 b changes sign between neighbours, the configuration interpolated between them must
// be on a traced curve of the joint space.
TEST(Fivebar, EveryParallelSingularityOfAJointSpaceGridIsTraced) {
  const WorkspaceBoundary& b = traced(Singularity::kParallel);
  std::vector<Eigen::Vector4d> traced_points;  // (x, y, q1, q2)
  for (const frontier::Branch& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.002 * b.scale)) traced_points.emplace_back(U.head<4>());
  }
  constexpr int kGrid = 180;
  const double h = 2 * M_PI / kGrid;
  auto joint = [](int leg, double q) {
    return Eigen::Vector2d(base(leg) + kA * Eigen::Vector2d(std::cos(q), std::sin(q)));
  };
  auto gap = [&](double q1, double q2) { return (joint(0, q1) - joint(1, q2)).norm() - 2 * kB; };
  auto wrapped_distance = [](const Eigen::Vector4d& a, const Eigen::Vector4d& c) {
    double d2 = (a.head<2>() - c.head<2>()).squaredNorm();
    for (int i = 2; i < 4; ++i) d2 += std::pow(std::remainder(a[i] - c[i], 2 * M_PI), 2);
    return std::sqrt(d2);
  };
  int crossings = 0, missed = 0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double q1 = -M_PI + i * h, q2 = -M_PI + j * h;
      const double g0 = gap(q1, q2), g1 = gap(q1 + h, q2);
      if ((g0 > 0) == (g1 > 0)) continue;
      ++crossings;
      const double q1s = q1 + h * g0 / (g0 - g1);  // the linear interpolation of the sign change
      const Eigen::Vector2d P = 0.5 * (joint(0, q1s) + joint(1, q2));
      const Eigen::Vector4d configuration(P.x(), P.y(), q1s, q2);
      double best = 1e9;
      for (const Eigen::Vector4d& t : traced_points)
        best = std::min(best, wrapped_distance(t, configuration));
      // Interpolation is off by O(h^2); the traced samples are 0.002 scale apart.
      if (best > 0.05) ++missed;
    }
  }
  EXPECT_GT(crossings, 50);
  EXPECT_EQ(missed, 0) << "of " << crossings;
}

TEST(Fivebar, SerialArmsHaveNoParallelSingularities) {
  frontier::BoundaryRequest request;
  request.kind = Singularity::kParallel;
  // The 2R arm: RW = u - f(v), so R_u is the identity (its parallel system has curves' dimension, n_v = 2).
  const WorkspaceBoundary b = frontier::compute_boundary(frontier::find_mechanism("rr"), request);
  EXPECT_TRUE(b.graph.branches.empty());
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  ASSERT_FALSE(b.notes.empty());
  EXPECT_NE(b.notes.front().find("no joint-space sample projects"), std::string::npos);
}

}  // namespace
