// ANM patches and branches on curves whose geometry is known in closed form.
#include "frontier/branch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace {

using frontier::Branch;
using frontier::BranchEnd;
using frontier::BranchOptions;
using frontier::Residual;

// The engine's promise: every point of every patch has |R|∞ below the tolerance.
constexpr double kTolerance = 1e-10;
// Geometric quantities computed from the series (lengths by quadrature, closure points by minimisation) are
// exact to a small multiple of the tolerance.
constexpr double kGeometry = 1e-8;

Residual unit_circle() {
  return Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
}

TEST(Branch, UnitCircleIsOneClosedBranchOfLengthTwoPi) {
  BranchOptions options;
  const Branch b = trace_branch(unit_circle(), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
  ASSERT_EQ(b.end, BranchEnd::kClosed) << b.message;
  EXPECT_NEAR(b.length(), 2 * M_PI, kGeometry);
  EXPECT_TRUE(b.determinant_sign_changes().empty());
  for (const Eigen::VectorXd& U : b.samples(0.01)) {
    EXPECT_LE(std::fabs(U.squaredNorm() - 1.0), kTolerance);
  }
}

TEST(Branch, EveryPatchMeetsTheToleranceAtDenseSamples) {
  BranchOptions options;
  const Residual r = unit_circle();
  const Branch b = trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
  for (const auto& p : b.patches) {
    for (int j = 0; j <= 100; ++j)
      EXPECT_LE(r(p.at(p.a_max * j / 100)).lpNorm<Eigen::Infinity>(), kTolerance);
  }
}

TEST(Branch, HigherOrderTakesFewerPatches) {
  for (auto criterion : {frontier::RangeCriterion::kResidual, frontier::RangeCriterion::kCoefficient,
                         frontier::RangeCriterion::kBoth}) {
    int previous = 1 << 30;
    for (int order : {5, 10, 20, 30}) {
      BranchOptions options;
      options.anm.order = order;
      options.anm.criterion = criterion;
      options.max_patches = 5000;
      const Branch b = trace_branch(unit_circle(), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
      ASSERT_EQ(b.end, BranchEnd::kClosed) << "order " << order << ": " << b.message;
      EXPECT_NEAR(b.length(), 2 * M_PI, kGeometry);
      EXPECT_LT(static_cast<int>(b.patches.size()), previous) << "order " << order;
      previous = static_cast<int>(b.patches.size());
    }
  }
}

TEST(Branch, ArclengthParametrisationIsExact) {
  BranchOptions options;
  const Branch b = trace_branch(unit_circle(), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
  for (double s : {0.1, 1.0, 2.5, 4.0, 6.0}) {
    const Eigen::VectorXd U = b.at(s);
    EXPECT_NEAR(U[0], std::cos(s), kGeometry) << s;
    EXPECT_NEAR(U[1], std::sin(s), kGeometry) << s;
    const Eigen::VectorXd t = b.tangent(s);
    EXPECT_NEAR(t[0], -std::sin(s), kGeometry) << s;
  }
}

TEST(Branch, AtEachWalksToTheSamePointsAsAt) {
  // On an ellipse (its speed varies along every patch), the walk's incremental arclength and at()'s
  // quadrature from each patch's start are the same integral by the same rule: equal to rounding.
  const Residual ellipse =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] / 4.0 + U[1] * U[1] - 1.0; });
  const Branch b = trace_branch(ellipse, Eigen::Vector2d(2, 0), Eigen::Vector2d(0, 1), BranchOptions());
  ASSERT_EQ(b.end, BranchEnd::kClosed) << b.message;
  std::vector<double> s;
  for (int k = 0; k <= 997; ++k) s.push_back(b.length() * k / 997);
  s.push_back(b.length());  // a repeated arclength
  const std::vector<Eigen::VectorXd> walked = b.at_each(s);
  ASSERT_EQ(walked.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k)
    EXPECT_LE((walked[k] - b.at(s[k])).norm(), 1e-13) << "s = " << s[k];
  EXPECT_TRUE(b.at_each({}).empty());
  EXPECT_THROW(b.at_each({1.0, 0.5}), std::invalid_argument);
}

TEST(Branch, FoldsAreEventsNotBifurcations) {
  // The ellipse x²/4 + y² = 1 has folds in y at (0, ±1): dy/da changes sign there.
  const Residual ellipse =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] / 4.0 + U[1] * U[1] - 1.0; });
  BranchOptions options;
  const Branch b = trace_branch(ellipse, Eigen::Vector2d(2, 0), Eigen::Vector2d(0, 1), options);
  ASSERT_EQ(b.end, BranchEnd::kClosed) << b.message;
  const auto folds = b.events([](const Eigen::VectorXd&, const Eigen::VectorXd& dU) { return dU[1]; });
  ASSERT_EQ(folds.size(), 2u);
  for (const auto& fold : folds) {
    EXPECT_NEAR(std::fabs(fold.U[1]), 1.0, kGeometry);
    EXPECT_NEAR(fold.U[0], 0.0, kGeometry);
  }
  EXPECT_TRUE(b.determinant_sign_changes().empty());
}

TEST(Branch, LeavesTheBoundingBox) {
  // The line y = x / 2 leaves the box [-1, 1]² at x = 1.
  const Residual line = Residual::from(2, [](const auto* U, auto* R) { R[0] = U[1] - 0.5 * U[0]; });
  BranchOptions options;
  options.box = frontier::Box{Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)};
  const Branch b = trace_branch(line, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0.5), options);
  ASSERT_EQ(b.end, BranchEnd::kLeftBox) << b.message;
  EXPECT_NEAR(b.patches.back().end()[0], 1.0, 1e-12);
}

TEST(Branch, ComponentReachBoundsEachCoordinateAndIsTighterThanTheBall) {
  // On the ellipse x² + 100 y² = 1, from (1, 0) upwards, y moves ten times less than x: the bound of each
  // coordinate holds at dense samples, and the one of y is far below the ball's radius.
  const Residual ellipse =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + 100.0 * U[1] * U[1] - 1.0; });
  frontier::AnmOptions o;
  const frontier::Patch p = frontier::compute_patch(ellipse, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), o);
  const Eigen::VectorXd r = p.component_reach();
  for (int j = 0; j <= 200; ++j) {
    const Eigen::VectorXd d = p.at(p.a_max * j / 200) - p.start();
    for (int i = 0; i < 2; ++i) EXPECT_LE(std::fabs(d[i]), r[i] * (1 + 1e-12)) << "sample " << j;
  }
  EXPECT_LE(r.norm(), p.reach() * (1 + 1e-12));  // |Σ a^k |c_k|| <= Σ a^k |c_k|
  EXPECT_LT(r[1], 0.5 * p.reach());
}

TEST(Branch, KnownPointOnThePatchIsTheCrossingWithoutLocatingIt) {
  // The two circles of DeterminantChangesSignAcrossASimpleBifurcation cross at (0, ±1). A caller that
  // knows (0, 1) hands it over when asked: the crossing there is that very point, to the last bit, and is
  // asked for on the patch that holds it; where the caller knows nothing, the crossing is located.
  const Residual two_circles = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  const Eigen::Vector2d known(0.0, 1.0);
  int asked = 0;
  BranchOptions options;
  options.max_patches = 200;
  options.known_point = [&](const frontier::Patch& piece, double lo,
                            double hi) -> std::optional<Eigen::VectorXd> {
    ++asked;
    const double a = piece.closest_parameter(known, lo, hi);
    if ((piece.at(a) - known).norm() <= 1e-7) return Eigen::VectorXd(known);
    return std::nullopt;
  };
  const Branch b =
      trace_branch(two_circles, Eigen::Vector2d(1 + std::sqrt(2.0), 0), Eigen::Vector2d(0, 1), options);
  ASSERT_EQ(b.crossings.size(), 2u) << b.message;
  EXPECT_GE(asked, 2);
  int exact = 0;
  for (const frontier::Crossing& c : b.crossings) {
    if (c.U == known) {
      ++exact;
    } else {
      EXPECT_NEAR(c.U[0], 0.0, 1e-12);  // (0, -1), located
      EXPECT_NEAR(c.U[1], -1.0, 1e-12);
    }
    EXPECT_NEAR(c.tangent.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b.at(c.s)[0], c.U[0], kGeometry);  // the arclength of the crossing points at it
    EXPECT_NEAR(b.at(c.s)[1], c.U[1], kGeometry);
  }
  EXPECT_EQ(exact, 1);
}

TEST(Branch, StartPointOffTheCurveIsReported) {
  BranchOptions options;
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] + 1.0; });
  const Branch b = trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
  EXPECT_EQ(b.end, BranchEnd::kFailed);
  EXPECT_NE(b.message.find("start point does not solve the equations"), std::string::npos);
}

TEST(Branch, DeterminantChangesSignAcrossASimpleBifurcation) {
  // Two circles of radius √2 centred at (±1, 0) cross at (0, ±1). Along the right circle from (1 + √2, 0)
  // the determinant changes sign at each crossing.
  const Residual two_circles = Residual::from(2, [](const auto* U, auto* R) {
    const auto a = (U[0] - 1.0) * (U[0] - 1.0) + U[1] * U[1] - 2.0;
    const auto b = (U[0] + 1.0) * (U[0] + 1.0) + U[1] * U[1] - 2.0;
    R[0] = a * b;
  });
  BranchOptions options;
  options.max_patches = 200;
  const Branch b =
      trace_branch(two_circles, Eigen::Vector2d(1 + std::sqrt(2.0), 0), Eigen::Vector2d(0, 1), options);
  EXPECT_GE(b.determinant_sign_changes().size(), 1u) << b.message;
}

TEST(Branch, FirstOrderMethodFollowsTheSameCircle) {
  // The classical Euler-Newton method: only the step end points are on the curve, the pieces between them
  // are cubic Hermite interpolants (error O(h^4)), so the length is accurate to about the step size^4.
  BranchOptions options;
  options.anm.order = 1;
  options.max_patches = 5000;
  const Residual r = unit_circle();
  const Branch b = trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), options);
  ASSERT_EQ(b.end, BranchEnd::kClosed) << b.message;
  EXPECT_NEAR(b.length(), 2 * M_PI, 1e-5);
  for (const auto& p : b.patches) EXPECT_LE(std::fabs(r(p.start())[0]), kTolerance);
  // It needs many more steps than the ANM needs patches.
  BranchOptions anm;
  EXPECT_GT(b.patches.size(),
            3 * trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), anm).patches.size());
}

// y (x² + y² - 1) = 0 from the origin along the x axis: the axis is a straight line, its series is exact and
// its range unbounded, cut at a = 1, exactly at the pitchfork point (1, 0), where no patch can start (J = 0
// in the tangent direction). It used to end the branch as failed; now the patch is cut short of the point and
// bridged over it, the crossing is located, and the axis is followed on to the box.
TEST(Branch, StraightBranchEndingOnASingularPointStepsOverIt) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[1] * (U[0] * U[0] + U[1] * U[1] - 1.0); });
  for (int order : {10, 20, 30}) {
    BranchOptions options;
    options.anm.order = order;
    options.box = frontier::Box{Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2)};
    const Branch b = trace_branch(r, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), options);
    ASSERT_EQ(b.end, BranchEnd::kLeftBox) << "K = " << order << ": " << b.message;
    ASSERT_EQ(b.crossings.size(), 1u);
    EXPECT_NEAR(b.crossings[0].U[0], 1.0, 1e-10);
    EXPECT_NEAR(b.crossings[0].U[1], 0.0, 1e-10);
    EXPECT_NEAR(b.crossings[0].s, 1.0, 1e-10);
    int bridges = 0;
    for (const auto& p : b.patches) bridges += p.kind == frontier::Patch::Kind::kBridge;
    EXPECT_EQ(bridges, 1);
    EXPECT_NEAR(b.length(), 2.0, 1e-10);
    for (const Eigen::VectorXd& U : b.samples(0.001)) EXPECT_LE(std::fabs(r(U)[0]), kTolerance);
  }
}

}  // namespace
