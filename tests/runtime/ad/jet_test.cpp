// Jet<N>, the forward-mode scalar of the engine's Jacobians: every elementary function against central
// differences and against the Taylor tape (two independent routes), the tape's kink and folding rules, and
// Residual's choice of route.
#include "frontier/jet.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "frontier/residual.hpp"

namespace {

using frontier::Jet;
using frontier::Residual;

// One output per elementary function, of the three unknowns, each at a point where it is smooth.
template <class T>
void elementary(const T* U, T* R) {
  using std::abs;
  using std::acos;
  using std::asin;
  using std::atan;
  using std::atan2;
  using std::cbrt;
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::hypot;
  using std::log;
  using std::log10;
  using std::pow;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  using std::tan;
  using std::tanh;
  const T x = U[0], y = U[1], z = U[2];
  int i = 0;
  R[i++] = x * y - z / (x + 2.0);
  R[i++] = sqrt(x * x + 1.0) + exp(y) * log(z + 3.0);
  R[i++] = log10(z + 2.0) - sin(x) * cos(y);
  R[i++] = tan(x / 3.0) + sinh(y) - cosh(z) + tanh(x * z);
  R[i++] = atan(x) + asin(y / 3.0) + acos(z / 4.0);
  R[i++] = atan2(y, x) + atan2(-x, z - 4.0);  // one ratio on each side of |x| = |y|
  R[i++] = pow(x + 2.0, 3) + pow(z + 2.0, 0.7) + pow(y + 3.0, x);
  R[i++] = cbrt(x - 5.0) + hypot(x, y) + abs(z - 1.0);
  R[i++] = 2.0 - x + 3.0 * (y - 1.0) / 0.5 - (-z);
}
constexpr int kUnknowns = 3, kEquations = 9;

Eigen::MatrixXd jacobian_on_jets(const Eigen::VectorXd& U) {
  Eigen::VectorXd R(kEquations);
  Eigen::MatrixXd J(kEquations, kUnknowns);
  frontier::jet_jacobian<8>([](const auto* u, auto* r) { elementary(u, r); }, kUnknowns, kEquations, U.data(),
                            R.data(), J.data(), kEquations);
  return J;
}

Eigen::MatrixXd jacobian_on_tape(const Eigen::VectorXd& U) {
  frontier::ScratchTape tape;
  {
    frontier::Tape::Recording recording(*tape);
    frontier::Taylor u[kUnknowns], r[kEquations];
    for (int j = 0; j < kUnknowns; ++j) u[j] = tape->input(U[j]);
    elementary(u, r);
    for (const frontier::Taylor& ri : r) tape->output(ri);
  }
  return frontier::jacobian_of(*tape);
}

Eigen::VectorXd values(const Eigen::VectorXd& U) {
  Eigen::VectorXd R(kEquations);
  elementary(U.data(), R.data());
  return R;
}

TEST(Jet, EveryElementaryFunctionMatchesCentralDifferences) {
  for (const Eigen::Vector3d& U : {Eigen::Vector3d(0.3, -0.4, 0.8), Eigen::Vector3d(-1.1, 0.9, 1.7)}) {
    const Eigen::MatrixXd J = jacobian_on_jets(U);
    constexpr double h = 1e-6;  // central differences: error h² f''' ~ 1e-12, rounding 1e-16 / h ~ 1e-10
    for (int j = 0; j < kUnknowns; ++j) {
      Eigen::VectorXd Up = U, Um = U;
      Up[j] += h;
      Um[j] -= h;
      const Eigen::VectorXd fd = (values(Up) - values(Um)) / (2 * h);
      for (int i = 0; i < kEquations; ++i)
        EXPECT_NEAR(J(i, j), fd[i], 1e-8) << "output " << i << ", input " << j;
    }
  }
}

TEST(Jet, EveryElementaryFunctionMatchesTheTapeToRounding) {
  for (const Eigen::Vector3d& U : {Eigen::Vector3d(0.3, -0.4, 0.8), Eigen::Vector3d(-1.1, 0.9, 1.7)}) {
    const Eigen::MatrixXd jet = jacobian_on_jets(U), tape = jacobian_on_tape(U);
    for (int i = 0; i < kEquations; ++i) {
      for (int j = 0; j < kUnknowns; ++j) {
        EXPECT_NEAR(jet(i, j), tape(i, j), 1e-14 * std::max(1.0, std::fabs(tape(i, j))))
            << "output " << i << ", input " << j;
      }
    }
  }
}

TEST(Jet, ValueIsTheDoubleEvaluation) {
  const Eigen::Vector3d U(0.3, -0.4, 0.8);
  Eigen::VectorXd R(kEquations);
  Eigen::MatrixXd J(kEquations, kUnknowns);
  frontier::jet_jacobian<8>([](const auto* u, auto* r) { elementary(u, r); }, kUnknowns, kEquations, U.data(),
                            R.data(), J.data(), kEquations);
  const Eigen::VectorXd expected = values(U);
  for (int i = 0; i < kEquations; ++i)
    EXPECT_NEAR(R[i], expected[i], 1e-15 * std::max(1.0, std::fabs(expected[i])));
}

// The kink rule of the tape: abs and fabs follow the sign of the value (u itself at 0), min and max take
// the argument with the smaller or larger value (the first one at a tie).
TEST(Jet, KinksFollowTheValueAsOnTheTape) {
  const Jet<2> x = Jet<2>::input(0.0, 0), y = Jet<2>::input(0.0, 1);
  EXPECT_EQ(fabs(x).derivative(0), 1.0);
  EXPECT_EQ(fabs(x - 1.0).derivative(0), -1.0);
  EXPECT_EQ(fmin(x, y).derivative(0), 1.0);
  EXPECT_EQ(fmin(x, y).derivative(1), 0.0);
  EXPECT_EQ(fmax(x, y + 1.0).derivative(1), 1.0);
  EXPECT_TRUE(x < y + 1.0);
  EXPECT_FALSE(x != y);
}

// Generated tangent code multiplies by its seeds, 0 and 1: x·0 is the constant 0 wherever x is finite,
// even where x has no derivative, and x·1 and x + 0 are x, as the tape folds them.
TEST(Jet, ProductsWithExactZeroAndOneFoldAsOnTheTape) {
  const Jet<1> u = Jet<1>::input(0.0, 0);
  const Jet<1> root = sqrt(u);  // derivative +inf at 0
  EXPECT_TRUE(std::isinf(root.derivative(0)));
  const Jet<1> folded = root * 0.0;
  EXPECT_TRUE(folded.is_constant());
  EXPECT_EQ(folded.value(), 0.0);
  EXPECT_EQ(folded.derivative(0), 0.0);
  EXPECT_TRUE(std::isinf((root * 1.0).derivative(0)));
  EXPECT_EQ((u + 0.0).derivative(0), 1.0);
  // Not folded where the value itself is not finite: inf · 0 is NaN, as IEEE says.
  const Jet<1> pole = 1.0 / u;
  EXPECT_TRUE(std::isnan((pole * 0.0).value()));
}

TEST(Jet, ConstantsCarryNoDerivative) {
  const Jet<3> c = 2.5;
  EXPECT_TRUE(c.is_constant());
  EXPECT_TRUE((sin(c) * c + 1.0).is_constant());
  EXPECT_EQ((sin(c) * c).derivative(2), 0.0);
  const Jet<3> x = Jet<3>::input(1.0, 2);
  EXPECT_FALSE((x * c).is_constant());
  EXPECT_EQ((x * c).derivative(2), 2.5);
  EXPECT_EQ((x * c).derivative(0), 0.0);
}

TEST(Jet, ResidualTakesItsJacobianOnJetsUpToTheLimitAndFromTheTapeBeyond) {
  auto sum_of_squares = [](const auto* U, auto* R, int n) {
    for (int i = 0; i + 1 < n; ++i) R[i] = U[i] * U[i] + 0.5 * U[i + 1];
  };
  constexpr int kSmall = 5, kLarge = Residual::kMaxJetUnknowns + 2;
  const Residual small =
      Residual::from(kSmall, [&](const auto* U, auto* R) { sum_of_squares(U, R, kSmall); });
  const Residual large =
      Residual::from(kLarge, [&](const auto* U, auto* R) { sum_of_squares(U, R, kLarge); });
  EXPECT_TRUE(small.has_jet_jacobian());
  EXPECT_FALSE(large.has_jet_jacobian());
  for (const Residual* r : {&small, &large}) {
    const Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(r->unknowns(), -1.0, 2.0);
    const Eigen::MatrixXd J = r->jacobian(U);
    for (int i = 0; i < r->equations(); ++i) {
      for (int j = 0; j < r->unknowns(); ++j) {
        const double expected = j == i ? 2 * U[i] : (j == i + 1 ? 0.5 : 0.0);
        EXPECT_DOUBLE_EQ(J(i, j), expected) << r->unknowns() << " unknowns, (" << i << ", " << j << ")";
      }
    }
  }
}

// shifted() and pinned() keep the Jet route, and it agrees with their tapes.
TEST(Jet, ShiftedAndPinnedResidualsKeepTheRoute) {
  const Residual sphere = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] + U[1] * U[1] + U[2] * U[2] - 1.0;
    R[1] = U[2] - 0.2 * U[0];
  });
  Eigen::VectorXd shift(2);
  shift << 0.1, -0.3;
  const Eigen::Vector3d w(0.0, 1.0, 0.0), U0(0.6, 0.0, 0.12);
  Eigen::MatrixXd B(3, 2);
  B << 1, 0, 0.5, 1, 0, -2;
  // Two pins: W is 3 x 2, B (2 + 2) x 2.
  Eigen::MatrixXd W(3, 2);
  W << 0.0, 1.0, 1.0, 0.0, 0.0, 0.5;
  Eigen::MatrixXd B2(4, 2);
  B2 << 1, 0, 0.5, 1, 0, -2, 0.3, 0.7;
  for (const Residual& r : {sphere.shifted(shift), sphere.pinned(w, U0, B), sphere.pinned(W, U0, B2)}) {
    ASSERT_TRUE(r.has_jet_jacobian());
    const Eigen::Vector3d U(0.3, -0.5, 0.7);
    EXPECT_LE((r.jacobian(U) - r.tape_jacobian(U)).lpNorm<Eigen::Infinity>(), 1e-15);
  }
  // The two-pin system's value is B^T [R(U); W^T (U - U0)], written out here.
  const Eigen::Vector3d U(0.3, -0.5, 0.7);
  Eigen::Vector4d full;
  full << U.squaredNorm() - 1.0, U[2] - 0.2 * U[0], W.col(0).dot(U - U0), W.col(1).dot(U - U0);
  EXPECT_LE((sphere.pinned(W, U0, B2)(U) - B2.transpose() * full).lpNorm<Eigen::Infinity>(), 1e-15);
}

// A fold adds ∂R_row/∂U_column as an equation, by a central difference: for R_0 cubic in U_1 it is
// 3 U_1² + h², O(h²) off the derivative. With a pin as well the stack is [R; fold; pin], combined by B.
// The three routes (values, Jets, tape) agree, and the series along a line is that of the stack.
TEST(Jet, AFoldAddsTheDerivativeOfItsRowAsAnEquation) {
  const Residual cubic = Residual::from(3, [](const auto* U, auto* R) {
    R[0] = U[0] * U[0] + U[1] * U[1] * U[1] + U[2] * U[2] - 1.0;
    R[1] = U[2] - 0.2 * U[0];
  });
  const double h = 1e-3;
  const Eigen::Vector3d U0(0.6, 0.0, 0.12);
  const Eigen::Vector3d w(1.0, 0.0, 0.5);  // one pin: w^T (U - U0)
  Eigen::MatrixXd B(4, 2);
  B << 1, 0, 0.5, 1, 0, -2, 0.3, 0.7;
  const Residual folded = cubic.pinned(w, U0, B, {Residual::Fold{0, 1, h}});
  ASSERT_TRUE(folded.has_jet_jacobian());
  const Eigen::Vector3d U(0.3, -0.5, 0.7);
  Eigen::Vector4d full;
  full << U[0] * U[0] + U[1] * U[1] * U[1] + U[2] * U[2] - 1.0, U[2] - 0.2 * U[0], 3 * U[1] * U[1] + h * h,
      w.dot(U - U0);
  EXPECT_LE((folded(U) - B.transpose() * full).lpNorm<Eigen::Infinity>(), 1e-12);
  Eigen::MatrixXd Jfull(4, 3);
  Jfull << 2 * U[0], 3 * U[1] * U[1], 2 * U[2], -0.2, 0, 1, 0, 6 * U[1], 0, w[0], w[1], w[2];
  EXPECT_LE((folded.jacobian(U) - B.transpose() * Jfull).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LE((folded.jacobian(U) - folded.tape_jacobian(U)).lpNorm<Eigen::Infinity>(), 1e-9);
  // Along U + a d: R_0's coefficients from the cubic, the fold's 3 (U_1 + a d_1)² + h², the pin's w^T d.
  const Eigen::Vector3d d(0.2, 0.4, -0.1);
  frontier::Tape tape;
  folded.record(U, tape);
  tape.prepare(3);
  for (int i = 0; i < 3; ++i) tape.input_coefficient(i, 1) = d[i];
  for (int k = 1; k <= 3; ++k) tape.sweep(k);
  const Eigen::Vector4d lines[] = {
      full,
      Eigen::Vector4d(2 * U[0] * d[0] + 3 * U[1] * U[1] * d[1] + 2 * U[2] * d[2], d[2] - 0.2 * d[0],
                      6 * U[1] * d[1], w.dot(d)),
      Eigen::Vector4d(d[0] * d[0] + 3 * U[1] * d[1] * d[1] + d[2] * d[2], 0, 3 * d[1] * d[1], 0),
      Eigen::Vector4d(d[1] * d[1] * d[1], 0, 0, 0)};
  for (int k = 0; k <= 3; ++k) {
    const Eigen::Vector2d expected = B.transpose() * lines[k];
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(tape.output_coefficient(i, k), expected[i], 1e-9) << "order " << k << ", row " << i;
  }
}

}  // namespace
