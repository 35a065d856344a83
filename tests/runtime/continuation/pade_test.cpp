// Padé approximants of ANM patches (pade.hpp, AnmOptions::pade): the construction on series with a known
// rational sum, the denominator's roots, a rational patch evaluated and differentiated like a polynomial one,
// and the patches per closed circle against the plain series.
#include "frontier/pade.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "frontier/branch.hpp"

namespace {

using frontier::Patch;
using frontier::Residual;

// U(a) = U_0 + a t + Σ_{k=2..K} (a/α)^k u: beyond order 1 a geometric series, the series of a pole at
// a = α, whose sum a t + u (a/α)² / (1 - a/α) is rational. Padé must find Q(a) = 1 - a/α exactly.
TEST(Pade, GeometricSeriesGivesItsPoleAndItsSum) {
  const int K = 20;
  const double alpha = 0.3;
  const Eigen::Vector3d U0(1, 2, 3), t(1, 0, 0), u(0, 0.6, 0.8);
  Eigen::MatrixXd C(3, K + 1);
  C.col(0) = U0;
  C.col(1) = t;
  for (int k = 2; k <= K; ++k) C.col(k) = std::pow(alpha, -k) * u;
  const std::optional<frontier::PadeApproximant> p = frontier::pade_approximant(C);
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->denominator.size(), 2);
  EXPECT_NEAR(p->denominator[1], -1 / alpha, 1e-12 / alpha);
  EXPECT_NEAR(frontier::smallest_positive_real_root(p->denominator), alpha, 1e-13);
  Patch patch;
  patch.coefficients = C;
  patch.numerator = p->numerator;
  patch.denominator = p->denominator;
  // At 0.9 α the truncated series is off by Σ_{k>K} 0.9^k ≈ 1: the rational form is exact to rounding.
  for (double x : {0.1, 0.5, 0.9}) {
    const double a = x * alpha;
    const Eigen::Vector3d exact = U0 + a * t + u * (x * x / (1 - x));
    EXPECT_LE((patch.at(a) - exact).norm(), 1e-13 * exact.norm()) << "a = " << a;
    const Eigen::Vector3d slope = t + u * ((2 * x - x * x) / ((1 - x) * (1 - x)) / alpha);
    EXPECT_LE((patch.derivative(a) - slope).norm(), 1e-12 * slope.norm()) << "a = " << a;
  }
}

TEST(Pade, SmallestPositiveRealRoot) {
  // (1 - a/2)(1 + a/3)(1 + a²) = 1 - a/6 + 5a²/6 - a³/6 - a⁴/6: roots 2, -3, ±i.
  EXPECT_NEAR(frontier::smallest_positive_real_root(
                  Eigen::Vector<double, 5>(1, -1.0 / 6, 5.0 / 6, -1.0 / 6, -1.0 / 6)),
              2.0, 1e-13);
  EXPECT_TRUE(std::isinf(frontier::smallest_positive_real_root(Eigen::Vector3d(1, 0, 1))));  // ±i
  EXPECT_TRUE(std::isinf(frontier::smallest_positive_real_root(Eigen::Vector2d(1, 4))));     // -1/4
  // A double root comes out of the eigenvalues as a pair split by about √rounding: still real.
  EXPECT_NEAR(frontier::smallest_positive_real_root(Eigen::Vector3d(1, -2, 1)), 1.0, 1e-7);
}

// A series with nothing to carry (a straight line: every coefficient beyond the first is zero).
TEST(Pade, NoApproximantWithoutHigherCoefficients) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 11);
  C(0, 1) = 0.6;
  C(1, 1) = 0.8;
  EXPECT_FALSE(frontier::pade_approximant(C).has_value());
}

frontier::BranchOptions circle_options(int order, bool pade) {
  frontier::BranchOptions o;
  o.anm.order = order;
  o.anm.pade = pade;
  return o;
}

// x² + y² = 1 from (1, 0): each patch of either kind is limited by the branch point of the pseudo-arclength
// parametrisation a quarter turn ahead (x = √(1 - a²) from the patch start). The plain series converges
// slowly towards it; the Padé denominator (degree 2 here, n = 2: U_K is orthogonalised against U_{K-2}, the
// odd x coefficients vanishing) takes a pole just past it and gets closer. Measured at |R| ≤ 1e-10: 47 and
// 27 patches at K = 10, 16 and 14 at K = 20, 11 and 10 at K = 30. Fewer with Padé at every order, by far
// the most at low order, where the series is farthest from the branch point.
TEST(Pade, FewerPatchesPerClosedCircle) {
  const Residual r =
      Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
  for (int K : {10, 20, 30}) {
    const frontier::Branch plain =
        trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), circle_options(K, false));
    const frontier::Branch pade =
        trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), circle_options(K, true));
    ASSERT_EQ(plain.end, frontier::BranchEnd::kClosed) << plain.message;
    ASSERT_EQ(pade.end, frontier::BranchEnd::kClosed) << pade.message;
    EXPECT_LT(pade.patches.size(), plain.patches.size()) << "K = " << K;
    if (K == 10) {
      EXPECT_LE(pade.patches.size(), plain.patches.size() * 2 / 3);
    }
    int rational = 0;
    for (const Patch& p : pade.patches) rational += p.rational();
    EXPECT_GE(rational, 1);
    EXPECT_NEAR(pade.length(), 2 * M_PI, 1e-9);
    for (const Eigen::VectorXd& U : pade.samples(0.002)) EXPECT_LE(std::fabs(r(U)[0]), 1e-10);
  }
}

// A rational patch is a curve like any other: its derivatives agree with finite differences, its reach
// bounds its distance from the start, the closest-point search finds its own points, and the branch's
// arclength parametrisation is exact (|dU/ds| = 1 on the circle).
TEST(Pade, RationalPatchIsEvaluatedAndDifferentiated) {
  const Residual r = Residual::from(2, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] + U[1] * U[1] - 1.0 + 0.1 * sin(3.0 * U[0]) * exp(0.2 * U[1]);
  });
  frontier::AnmOptions o;
  o.order = 15;
  o.pade = true;
  const Eigen::Vector2d U0 = *frontier::project(r, Eigen::Vector2d(1, 0), 1e-14);
  const Patch p = frontier::compute_patch(r, U0, Eigen::Vector2d(0, 1), o);
  ASSERT_TRUE(p.rational()) << "the Padé form should extend this patch";
  EXPECT_LE(p.denominator_floor, 1.0);
  EXPECT_GT(p.denominator_floor, 0.0);
  const double h = 1e-5;
  for (int j = 1; j < 8; ++j) {
    const double a = p.a_max * j / 8;
    Eigen::Vector2d U, dU, d2U;
    p.evaluate(a, U.data(), dU.data(), d2U.data());
    const Eigen::VectorXd central = (p.at(a + h) - p.at(a - h)) / (2 * h);
    const Eigen::VectorXd second = (p.at(a + h) - 2 * p.at(a) + p.at(a - h)) / (h * h);
    EXPECT_LE((dU - central).norm(), 1e-8);  // O(h²) truncation
    EXPECT_LE((d2U - second).norm(), 1e-4);  // O(h²) truncation and rounding / h²
    EXPECT_LE((U - p.start()).norm(), p.reach() * (1 + 1e-12));
    const Eigen::VectorXd r_i = p.component_reach();
    for (int i = 0; i < 2; ++i) EXPECT_LE(std::fabs(U[i] - p.start()[i]), r_i[i] * (1 + 1e-12));
    EXPECT_NEAR(p.closest_parameter(U, 0.0, p.a_max), a, 1e-9);
    EXPECT_LE(std::fabs(r(U)[0]), 1e-10);
  }
  frontier::BranchOptions bo;
  bo.anm = o;
  const frontier::Branch b = trace_branch(r, U0, Eigen::Vector2d(0, 1), bo);
  ASSERT_EQ(b.end, frontier::BranchEnd::kClosed) << b.message;
  for (int j = 0; j <= 50; ++j) EXPECT_NEAR(b.tangent(b.length() * j / 50).norm(), 1.0, 1e-12);
  const double s = 0.37 * b.length();
  const Eigen::VectorXd dUds = (b.at(s + 1e-6) - b.at(s - 1e-6)) / 2e-6;
  EXPECT_NEAR(dUds.norm(), 1.0, 1e-6);
}

}  // namespace
