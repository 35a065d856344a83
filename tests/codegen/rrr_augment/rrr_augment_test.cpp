// The boundary system that frontier-ad --augment builds for mechanisms/rrr.cpp (the paper's eq. 6), checked
// against the analytic Jacobian of the RRR loop-closure equations, written here by hand.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "frontier/mechanism.hpp"
#include "frontier/taylor.hpp"
#include "rrr.hpp"  // generated at build time from mechanisms/rrr.cpp
#include "rrr_wrt_u.hpp"  // the same with --wrt u

namespace original {
#include "rrr.cpp"  // the user's residual, as written (its own includes are already included above)
}  // namespace original

namespace {

namespace gen = frontier::mechanisms::rrr;

// Both sides are a few dozen floating-point operations on values of order 10: agreement to a few ulps.
constexpr double kRoundoff = 1e-13;
constexpr double kL[3] = {4.0, 2.0, 1.0};
constexpr double kA = M_PI / 3;  // theta_i = kA * sin(v_i)

struct Jacobian {
  double d[2][3];
};

// dR/dv for R = (x - sum l_i cos(phi_i), y - sum l_i sin(phi_i)), phi_i = theta_1 + ... + theta_i.
Jacobian analytic_jacobian(const double v[3]) {
  double phi[3];
  double acc = 0;
  for (int i = 0; i < 3; ++i) {
    acc += kA * std::sin(v[i]);
    phi[i] = acc;
  }
  Jacobian jac{};
  for (int j = 0; j < 3; ++j) {
    double dx = 0, dy = 0;  // d/dtheta_j of the end-effector position
    for (int i = j; i < 3; ++i) {
      dx += -kL[i] * std::sin(phi[i]);
      dy += kL[i] * std::cos(phi[i]);
    }
    const double dtheta = kA * std::cos(v[j]);
    jac.d[0][j] = -dx * dtheta;
    jac.d[1][j] = -dy * dtheta;
  }
  return jac;
}

class RrrAugment : public ::testing::Test {
 protected:
  std::mt19937_64 rng{20261214};
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
};

TEST_F(RrrAugment, RWdIsTheAnalyticJacobianWithIdentitySeeds) {
  for (int trial = 0; trial < 50; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // vd[i * 3 + k]: direction k of v[i]
    double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
    gen::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, 3);
    const Jacobian jac = analytic_jacobian(v);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(rwd[i * 3 + j], jac.d[i][j], kRoundoff * 10) << i << "," << j;
    }
  }
}

TEST_F(RrrAugment, RWtXidIsTheTransposedJacobianTimesXi) {
  for (int trial = 0; trial < 50; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
    gen::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, 3);
    const Jacobian jac = analytic_jacobian(v);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(rwtxid[j], jac.d[0][j] * xi[0] + jac.d[1][j] * xi[1], kRoundoff * 10) << j;
    }
    EXPECT_NEAR(rwtxi, rw[0] * xi[0] + rw[1] * xi[1], kRoundoff * 10);
    EXPECT_NEAR(nxi, xi[0] * xi[0] + xi[1] * xi[1] - 1, kRoundoff);
  }
}

TEST_F(RrrAugment, RandomSeedsGiveJacobianTimesSeedMatrix) {
  for (int trial = 0; trial < 20; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    constexpr int kDirs = 2;
    double vd[3 * kDirs];
    for (double& s : vd) s = uniform(-1, 1);
    double rw[2], rwd[2 * kDirs], rwtxi, rwtxid[kDirs], nxi;
    gen::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, kDirs);
    const Jacobian jac = analytic_jacobian(v);
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < kDirs; ++k) {
        double expected = 0;
        for (int j = 0; j < 3; ++j) expected += jac.d[i][j] * vd[j * kDirs + k];
        EXPECT_NEAR(rwd[i * kDirs + k], expected, kRoundoff * 20);
      }
    }
  }
}

TEST_F(RrrAugment, PrimalCopiesComputeTheUsersResidual) {
  for (int trial = 0; trial < 20; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    double expected[2], rw[2], rw_aug[2], rwtxi, nxi;
    original::ResidualW(u, v, expected, kL);
    gen::ResidualW(u, v, rw, kL);
    gen::ResidualW(u, v, xi, rw_aug, rwtxi, nxi, kL);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(rw[i], expected[i]);
      EXPECT_EQ(rw_aug[i], expected[i]);
    }
  }
}

TEST_F(RrrAugment, StartPointOfThePaperSolvesTheBoundarySystem) {
  // The extended configuration (u, v) = (7, 0, 0, 0, 0) with xi = (1, 0): all links along x, the end-effector
  // cannot move further in x, so (R_v)^T xi = 0.
  const double u[2] = {7, 0}, v[3] = {0, 0, 0}, xi[2] = {1, 0};
  const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
  gen::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, 3);
  EXPECT_NEAR(rw[0], 0, kRoundoff);
  EXPECT_NEAR(rw[1], 0, kRoundoff);
  for (double r : rwtxid) EXPECT_NEAR(r, 0, kRoundoff);
  EXPECT_NEAR(nxi, 0, kRoundoff);
}

// The third route: the Taylor runtime records the generated primal residual, and its first-order sweep is
// the Jacobian; it must equal the generated tangent RWd.
TEST_F(RrrAugment, TaylorRuntimeJacobianEqualsGeneratedTangent) {
  using frontier::Tape;
  using frontier::Taylor;
  for (int trial = 0; trial < 20; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    Tape tape;
    {
      Tape::Recording recording(tape);
      Taylor tu[2], tv[3], trw[2];
      for (int i = 0; i < 2; ++i) tu[i] = u[i];  // constants: only v is an input
      for (int i = 0; i < 3; ++i) tv[i] = tape.input(v[i]);
      const Taylor tl[3] = {kL[0], kL[1], kL[2]};
      gen::ResidualW(tu, tv, trw, tl);
      for (const Taylor& r : trw) tape.output(r);
    }
    const double vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    double rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
    gen::ResidualW_d(u, v, vd, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, 3);
    for (int j = 0; j < 3; ++j) {
      double dv[3] = {0, 0, 0}, dr[2];
      dv[j] = 1;
      tape.linear(dv, dr);
      for (int i = 0; i < 2; ++i) EXPECT_NEAR(dr[i], rwd[i * 3 + j], kRoundoff * 10) << i << "," << j;
    }
  }
}

// The continuation differentiates the boundary residual (RW, RWtXid, nXi) once more, with respect to all of
// U = (u, v, xi), by running the generated tangent on Taylor values. Checked against central differences of
// the generated tangent evaluated in double.
template <class Scalar>
void boundary_residual(const Scalar* U, Scalar* R) {  // U = (u, v, xi): 7 unknowns; R: 6 equations
  const Scalar vd[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const Scalar l[3] = {kL[0], kL[1], kL[2]};
  Scalar rw[2], rwd[6], rwtxi, rwtxid[3], nxi;
  gen::ResidualW_d(U, U + 2, vd, U + 5, rw, rwd, rwtxi, rwtxid, nxi, l, 3);
  R[0] = rw[0], R[1] = rw[1], R[2] = rwtxid[0], R[3] = rwtxid[1], R[4] = rwtxid[2], R[5] = nxi;
}

TEST_F(RrrAugment, BoundarySystemJacobianOnTaylorMatchesFiniteDifferences) {
  using frontier::Tape;
  using frontier::Taylor;
  constexpr double kStep = 1e-6, kFiniteDifferenceTolerance = 1e-7;  // O(h² |R'''|) + O(eps |R| / h)
  for (int trial = 0; trial < 10; ++trial) {
    double U[7];
    for (double& x : U) x = uniform(-2, 2);
    Tape tape;
    {
      Tape::Recording recording(tape);
      Taylor tU[7], tR[6];
      for (int i = 0; i < 7; ++i) tU[i] = tape.input(U[i]);
      boundary_residual(tU, tR);
      for (const Taylor& r : tR) tape.output(r);
    }
    for (int j = 0; j < 7; ++j) {
      double dU[7] = {0, 0, 0, 0, 0, 0, 0}, dR[6];
      dU[j] = 1;
      tape.linear(dU, dR);
      double Up[7], Um[7], Rp[6], Rm[6];
      for (int i = 0; i < 7; ++i) Up[i] = Um[i] = U[i];
      Up[j] += kStep;
      Um[j] -= kStep;
      boundary_residual(Up, Rp);
      boundary_residual(Um, Rm);
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(dR[i], (Rp[i] - Rm[i]) / (2 * kStep), kFiniteDifferenceTolerance) << i << "," << j;
      }
    }
  }
}

// With --wrt u the tangent is R_u, which for a serial arm (u minus the forward kinematics) is the identity:
// RWd = I and RWtXid = Xi.
TEST_F(RrrAugment, WrtUGivesTheOutputJacobian) {
  for (int trial = 0; trial < 10; ++trial) {
    const double u[2] = {uniform(-7, 7), uniform(-7, 7)};
    const double v[3] = {uniform(-4, 4), uniform(-4, 4), uniform(-4, 4)};
    const double xi[2] = {uniform(-1, 1), uniform(-1, 1)};
    const double ud[4] = {1, 0, 0, 1};
    double rw[2], rwd[4], rwtxi, rwtxid[2], nxi;
    rrr_wrt_u::ResidualW_d(u, ud, v, xi, rw, rwd, rwtxi, rwtxid, nxi, kL, 2);
    EXPECT_NEAR(rwd[0], 1.0, kRoundoff);
    EXPECT_NEAR(rwd[1], 0.0, kRoundoff);
    EXPECT_NEAR(rwd[2], 0.0, kRoundoff);
    EXPECT_NEAR(rwd[3], 1.0, kRoundoff);
    EXPECT_NEAR(rwtxid[0], xi[0], kRoundoff);
    EXPECT_NEAR(rwtxid[1], xi[1], kRoundoff);
  }
}

}  // namespace
