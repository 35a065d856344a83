// Simple bifurcation points on curves that cross at known points.
#include "frontier/bifurcation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using frontier::Residual;

// Location is exact to rounding on the curve: well below the 1e-10 the method promises.
constexpr double kLocation = 1e-10;
constexpr double kTangent = 1e-8;

// Circles of radius √2 centred at (±1, 0): they cross at (0, ±1) at right angles.
Residual two_circles() {
  return Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
}

Eigen::VectorXd on_right_circle(double angle) {
  return Eigen::Vector2d(1 + std::sqrt(2.0) * std::cos(angle), std::sqrt(2.0) * std::sin(angle));
}

TEST(Bifurcation, DeterminantChangesSignAcrossTheCrossing) {
  const Residual r = two_circles();
  const Eigen::VectorXd before = on_right_circle(0.70 * M_PI), after = on_right_circle(0.80 * M_PI);
  const Eigen::VectorXd dir = (after - before).normalized();
  EXPECT_LT(frontier::bordered_determinant(r, before, dir) * frontier::bordered_determinant(r, after, dir),
            0);
}

TEST(Bifurcation, LocatedExactlyOnTheCurve) {
  const Residual r = two_circles();
  const auto curve = [](double angle) { return on_right_circle(angle); };
  const auto derivative = [](double angle) {
    return Eigen::VectorXd(Eigen::Vector2d(-std::sin(angle), std::cos(angle)));
  };
  const Eigen::VectorXd Ub =
      frontier::locate_bifurcation(r, curve, derivative, 0.70 * M_PI, 0.80 * M_PI, 1e-14);
  EXPECT_NEAR(Ub[0], 0.0, kLocation);
  EXPECT_NEAR(Ub[1], 1.0, kLocation);
  EXPECT_LE(std::fabs(r(Ub)[0]), 1e-12);
}

TEST(Bifurcation, ExtendedSystemConvergesFromARoughEstimate) {
  const Eigen::VectorXd Ub = frontier::refine_bifurcation(two_circles(), Eigen::Vector2d(0.02, 1.03));
  EXPECT_NEAR(Ub[0], 0.0, 1e-14);
  EXPECT_NEAR(Ub[1], 1.0, 1e-14);
}

TEST(Bifurcation, FourTangentsFromTheBifurcationEquation) {
  const Residual r = two_circles();
  const frontier::BifurcationAnalysis analysis = frontier::analyse_bifurcation(r, Eigen::Vector2d(0, 1));
  EXPECT_EQ(analysis.corank, 1);
  EXPECT_FALSE(analysis.perturbation_used);
  ASSERT_EQ(analysis.tangents.size(), 4u);
  // The right circle's tangent at (0, 1) is ±(1, 1)/√2, the left one's ±(1, -1)/√2.
  for (const Eigen::VectorXd& t : analysis.tangents) {
    EXPECT_NEAR(std::fabs(t[0]), 1 / std::sqrt(2.0), kTangent);
    EXPECT_NEAR(std::fabs(t[1]), 1 / std::sqrt(2.0), kTangent);
  }
  EXPECT_NEAR(std::fabs(analysis.tangents[0].dot(analysis.tangents[2])), 0.0, kTangent);  // the two branches
}

TEST(Bifurcation, PitchforkTangents) {
  // y (y² - x) = 0: the line y = 0 and the parabola x = y² meet at the origin.
  const Residual pitchfork =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[1] * (U[1] * U[1] - U[0]); });
  const frontier::BifurcationAnalysis analysis =
      frontier::analyse_bifurcation(pitchfork, Eigen::Vector2d(0, 0));
  ASSERT_EQ(analysis.tangents.size(), 4u);
  int along_x = 0, along_y = 0;
  for (const Eigen::VectorXd& t : analysis.tangents) {
    along_x += std::fabs(std::fabs(t[0]) - 1) < kTangent;
    along_y += std::fabs(std::fabs(t[1]) - 1) < kTangent;
  }
  EXPECT_EQ(along_x, 2);  // the line y = 0
  EXPECT_EQ(along_y, 2);  // the parabola's vertex tangent
}

TEST(Bifurcation, GeometricSeriesAppearsApproachingTheCrossing) {
  const Residual r = two_circles();
  frontier::AnmOptions options;
  const Eigen::VectorXd U0 = on_right_circle(0.74 * M_PI);
  const Eigen::VectorXd t = (on_right_circle(0.75 * M_PI) - U0).normalized();
  const frontier::Patch p = frontier::compute_patch(r, U0, t, options);
  const std::optional<double> alpha = frontier::geometric_series_ratio(p);
  ASSERT_TRUE(alpha.has_value());
  const double distance = std::sqrt(2.0) * 0.01 * M_PI;  // arc to the crossing at 0.75 pi
  EXPECT_NEAR(*alpha, distance, 0.05 * distance);
}

TEST(Bifurcation, CorankTwoPointHasEveryBranchTangent) {
  // x² = y² and y² = z²: four lines through the origin, where the Jacobian vanishes (co-rank 2).
  const Residual cones = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] - U[1] * U[1];
    R[1] = U[1] * U[1] - U[2] * U[2];
  });
  const frontier::BifurcationAnalysis analysis =
      frontier::analyse_bifurcation(cones, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(analysis.corank, 2);
  ASSERT_EQ(analysis.tangents.size(), 8u);  // four lines, both orientations
  for (const Eigen::VectorXd& t : analysis.tangents) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::fabs(t[i]), 1 / std::sqrt(3.0), kTangent);
  }
}

// x z = 0 and y z = 0: the plane z = 0 (a surface of solutions) and the z axis, through the origin where J
// vanishes. Every direction of the plane solves the bifurcation equations: that continuum is reported as
// the plane itself, and only the axis, an isolated root, gives tangents.
TEST(Bifurcation, AContinuumOfRootsIsThePlaneOfASurfaceNotTangents) {
  const Residual plane_and_axis = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[2];
    R[1] = U[1] * U[2];
  });
  const frontier::BifurcationAnalysis analysis =
      frontier::analyse_bifurcation(plane_and_axis, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(analysis.corank, 2);
  ASSERT_EQ(analysis.tangents.size(), 2u);
  for (const Eigen::VectorXd& t : analysis.tangents) EXPECT_NEAR(std::fabs(t[2]), 1.0, kTangent);
  ASSERT_EQ(analysis.continuum.cols(), 2);
  // An orthonormal basis of z = 0: no z component, and e_x, e_y in its span.
  EXPECT_LE(analysis.continuum.row(2).norm(), kTangent);
  EXPECT_NEAR((analysis.continuum.transpose() * Eigen::Vector3d::UnitX()).norm(), 1.0, kTangent);
  EXPECT_NEAR((analysis.continuum.transpose() * Eigen::Vector3d::UnitY()).norm(), 1.0, kTangent);
  EXPECT_FALSE(analysis.perturbation_used);
}

// The curved version of the lines above: cubic terms bend the four branches, the origin stays a point where
// J = 0. From an estimate 1e-3 away (where |R| is about 1e-6: R is quadratic there) Gauss-Newton on the
// extended system of co-rank 2 lands on the origin to rounding.
Residual curved_cones() {
  return Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] - U[1] * U[1] + 0.5 * U[2] * U[2] * U[2];
    R[1] = U[1] * U[1] - U[2] * U[2] + 0.5 * U[0] * U[0] * U[0];
  });
}

TEST(Bifurcation, CorankTwoPointRefinedByGaussNewton) {
  const Residual r = curved_cones();
  const Eigen::Vector3d estimate(1e-3, -0.7e-3, 0.4e-3);
  ASSERT_GT(r(estimate).lpNorm<Eigen::Infinity>(), 1e-8);
  const std::optional<Eigen::VectorXd> U = frontier::refine_singular_point(r, estimate, 2);
  ASSERT_TRUE(U.has_value());
  EXPECT_LE(U->norm(), kLocation);
  EXPECT_LE(r(*U).lpNorm<Eigen::Infinity>(), 1e-12);
  // Co-rank 1 on the same estimate has its own solutions (a curve of them: wherever one singular value of
  // J vanishes) but none is asked for here; co-rank 3 does not exist for 2 equations.
  EXPECT_FALSE(frontier::refine_singular_point(r, estimate, 3).has_value());
}

// From a regular point 0.5 from the origin the refinement either fails or finds the one co-rank-2 point
// there is: it never returns the regular start (or any other point) as one.
TEST(Bifurcation, RegularPointIsNoCorankTwoPoint) {
  const Residual r = curved_cones();
  const std::optional<Eigen::VectorXd> start = frontier::project(r, Eigen::Vector3d(0.3, 0.3, 0.3), 1e-14);
  ASSERT_TRUE(start.has_value());
  const std::optional<Eigen::VectorXd> U = frontier::refine_singular_point(r, *start, 2);
  if (U) {
    EXPECT_LE(U->norm(), kLocation) << "a co-rank-2 point where there is none";
  }
}

}  // namespace
