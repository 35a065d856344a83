// Inverse kinematics on mechanisms whose workspace is known in closed form: points inside are reached with a
// v that solves the loop equations, points just outside are not, and the answer does not depend on the run.
#include "frontier/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using frontier::InverseKinematics;
using frontier::InverseKinematicsOptions;
using frontier::LoopResidual;

// The planar 2R arm of the issue: l = (1, 0.6), q1 in [-pi/2, pi/2], q2 in [pi/6, 5pi/6], q = c + r sin v.
constexpr double kL1 = 1.0, kL2 = 0.6;
constexpr double kC1 = 0.0, kR1 = M_PI / 2;
constexpr double kC2 = M_PI / 2, kR2 = M_PI / 3;

// Every side of the RR workspace is tested this far inside and outside: 1e-4 of its size (about 3), the
// offset the workspace classification uses.
constexpr double kSideOffset = 3e-4;
constexpr double kTolerance = 1e-10;  // the solver's default |R|_inf

Eigen::Vector2d rr_point(double q1, double q2) {
  return {kL1 * std::cos(q1) + kL2 * std::cos(q1 + q2), kL1 * std::sin(q1) + kL2 * std::sin(q1 + q2)};
}

const LoopResidual kRR = [](const double* u, const double* v, double* R) {
  const double q1 = kC1 + kR1 * std::sin(v[0]);
  const double q2 = kC2 + kR2 * std::sin(v[1]);
  const Eigen::Vector2d p = rr_point(q1, q2);
  R[0] = u[0] - p.x();
  R[1] = u[1] - p.y();
};

double residual_norm(const LoopResidual& r, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                     int equations) {
  Eigen::VectorXd R(equations);
  r(u.data(), v.data(), R.data());
  return R.lpNorm<Eigen::Infinity>();
}

// d p / d q_i at (q1, q2): the direction in which the end-effector moves when joint i moves.
Eigen::Vector2d rr_partial(double q1, double q2, int i) {
  const Eigen::Vector2d outer(-kL2 * std::sin(q1 + q2), kL2 * std::cos(q1 + q2));
  if (i == 1) return outer;
  return Eigen::Vector2d(-kL1 * std::sin(q1), kL1 * std::cos(q1)) + outer;
}

TEST(InverseKinematics, ReachesEveryPointOfAGridInsideTheRRWorkspace) {
  const InverseKinematics ik(kRR, 2, 2, 2);
  for (int i = 0; i <= 8; ++i) {
    for (int j = 0; j <= 8; ++j) {
      // Joint values strictly inside the ranges, up to 1e-3 from their limits.
      const double q1 = kC1 + kR1 * (1 - 1e-3) * (-1 + i / 4.0);
      const double q2 = kC2 + kR2 * (1 - 1e-3) * (-1 + j / 4.0);
      const Eigen::VectorXd u = rr_point(q1, q2);
      const auto v = ik.solve(u);
      ASSERT_TRUE(v.has_value()) << "q = (" << q1 << ", " << q2 << ")";
      EXPECT_LE(residual_norm(kRR, u, *v, 2), kTolerance);
    }
  }
}

// R and its exact R_v, for the solver's Jacobian route (MechanismModel::loop_jacobian gives it from the
// generated tangent); without it the solver differentiates R by central differences.
const frontier::LoopJacobian kRRJacobian = [](const double* u, const double* v, double* R, double* J) {
  kRR(u, v, R);
  const double q1 = kC1 + kR1 * std::sin(v[0]);
  const double q2 = kC2 + kR2 * std::sin(v[1]);
  const double dq[2] = {kR1 * std::cos(v[0]), kR2 * std::cos(v[1])};
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d d = -dq[k] * rr_partial(q1, q2, k);
    J[0 + 2 * k] = d.x();
    J[1 + 2 * k] = d.y();
  }
};

TEST(InverseKinematics, TellsTheInsideFromTheOutsideOfEveryRRSideAtTheClassificationOffset) {
  for (const bool exact : {false, true}) {
    SCOPED_TRACE(exact ? "exact Jacobian" : "central differences");
    const InverseKinematics ik(kRR, 2, 2, 2, {}, exact ? kRRJacobian : frontier::LoopJacobian());
    // The middle of each of the four sides: (joint at a limit, direction out of the range).
    struct Side {
      double q1, q2;
      int joint;
      double outward;
    };
    const Side sides[] = {{-M_PI / 2, M_PI / 2, 0, -1.0},
                          {M_PI / 2, M_PI / 2, 0, 1.0},
                          {0.0, M_PI / 6, 1, -1.0},
                          {0.0, 5 * M_PI / 6, 1, 1.0}};
    for (const Side& side : sides) {
      // Moving along +-dp/dq_joint crosses the side transversally; the map q -> p is one-to-one on the joint
      // box (sin q2 > 0), so the point just outside has no other preimage.
      const Eigen::Vector2d out = side.outward * rr_partial(side.q1, side.q2, side.joint).normalized();
      const Eigen::Vector2d p = rr_point(side.q1, side.q2);
      EXPECT_TRUE(ik.reachable(p - kSideOffset * out)) << "just inside, joint " << side.joint;
      EXPECT_FALSE(ik.reachable(p + kSideOffset * out)) << "just outside, joint " << side.joint;
    }
    EXPECT_FALSE(ik.reachable(Eigen::Vector2d(3.0, 0.0)));  // beyond l1 + l2
    EXPECT_FALSE(ik.reachable(Eigen::Vector2d(0.0, 0.0)));  // the base: needs q2 = pi
  }
}

TEST(InverseKinematics, IsDeterministic) {
  const InverseKinematics a(kRR, 2, 2, 2), b(kRR, 2, 2, 2);
  const Eigen::VectorXd u = rr_point(-1.2, 2.4);
  const auto va = a.solve(u), va_again = a.solve(u), vb = b.solve(u);
  ASSERT_TRUE(va && va_again && vb);
  EXPECT_EQ(*va, *va_again);  // bit for bit
  EXPECT_EQ(*va, *vb);
}

// The RR solver counting its residual evaluations, and the sample of the outer arc (q2 at its lower limit,
// v2 = -pi/2) at q1 = 0.3, with that sample's v as the hint.
struct CountedRR {
  CountedRR() = default;
  CountedRR(const CountedRR&) = delete;  // the solver's residual counts into this object
  CountedRR& operator=(const CountedRR&) = delete;

  int calls = 0;
  const InverseKinematics ik{[this](const double* u, const double* v, double* R) {
                               ++calls;
                               kRR(u, v, R);
                             },
                             2, 2, 2};
  const double q1 = 0.3;
  const Eigen::Vector2d p = rr_point(q1, M_PI / 6);
  const Eigen::VectorXd hint = Eigen::Vector2d(std::asin((q1 - kC1) / kR1), -M_PI / 2);
};

TEST(InverseKinematics, AHintFromTheNearbyBoundaryPointSavesWork) {
  // A point just inside the outer arc: from the sample's v the solve takes a few residual evaluations; from
  // the fixed starts it takes more.
  CountedRR rr;
  const Eigen::VectorXd u = rr.p - kSideOffset * rr.p.normalized();
  const auto with_hint = rr.ik.solve(u, &rr.hint);
  const int calls_with_hint = rr.calls;
  rr.calls = 0;
  const auto without = rr.ik.solve(u);
  ASSERT_TRUE(with_hint && without);
  EXPECT_LE(residual_norm(kRR, u, *with_hint, 2), kTolerance);
  EXPECT_LT(calls_with_hint, rr.calls);
  // The answer from the hint is the configuration next to the hint (sin v2 slightly above -1).
  EXPECT_NEAR(kC1 + kR1 * std::sin((*with_hint)[0]), rr.q1, 1e-2);
}

TEST(InverseKinematics, ASearchNearTheHintFindsANearbyPointForAFractionOfAFullSearch) {
  // reachable_near() tries the hint and its perturbed copies only: it reaches the point just inside the outer
  // arc beside the hint's sample. A point just outside is unreachable either way, and the search near the
  // hint takes a fraction of the residual evaluations of the full search, which tries every fixed start.
  CountedRR rr;
  EXPECT_TRUE(rr.ik.reachable_near(rr.p - kSideOffset * rr.p.normalized(), rr.hint));
  const Eigen::VectorXd outside = rr.p + kSideOffset * rr.p.normalized();
  rr.calls = 0;
  EXPECT_FALSE(rr.ik.reachable_near(outside, rr.hint));
  const int near_calls = rr.calls;
  rr.calls = 0;
  EXPECT_FALSE(rr.ik.reachable(outside, &rr.hint));
  EXPECT_LT(5 * near_calls, rr.calls);
  EXPECT_THROW(rr.ik.reachable_near(Eigen::Vector3d::Zero(), rr.hint), std::invalid_argument);
}

TEST(InverseKinematics, SolvesARedundantArmWithMoreInputsThanEquations) {
  // The paper's RRR arm, l = (4, 2, 1), every joint in [-pi/3, pi/3]: two equations, three inputs.
  const LoopResidual rrr = [](const double* u, const double* v, double* R) {
    const double t1 = M_PI / 3 * std::sin(v[0]);
    const double t2 = t1 + M_PI / 3 * std::sin(v[1]);
    const double t3 = t2 + M_PI / 3 * std::sin(v[2]);
    R[0] = u[0] - (4 * std::cos(t1) + 2 * std::cos(t2) + std::cos(t3));
    R[1] = u[1] - (4 * std::sin(t1) + 2 * std::sin(t2) + std::sin(t3));
  };
  const InverseKinematics ik(rrr, 2, 3, 2);
  const Eigen::VectorXd inside = Eigen::Vector2d(5.0, 2.0);
  const auto v = ik.solve(inside);
  ASSERT_TRUE(v.has_value());
  EXPECT_LE(residual_norm(rrr, inside, *v, 2), kTolerance);
  // Fully extended the arm reaches 7: just beyond it nothing does.
  EXPECT_TRUE(ik.reachable(Eigen::Vector2d(7.0 - 1e-3, 0.0)));
  EXPECT_FALSE(ik.reachable(Eigen::Vector2d(7.0 + 1e-3, 0.0)));
}

TEST(InverseKinematics, SolvesALoopWithMoreEquationsThanInputs) {
  // The RR arm with a third, consistent equation (the squared distance from the base): three equations, two
  // inputs, solved by the normal equations. Reachability is that of the RR arm.
  const LoopResidual closed = [](const double* u, const double* v, double* R) {
    kRR(u, v, R);
    const double q2 = kC2 + kR2 * std::sin(v[1]);
    R[2] = u[0] * u[0] + u[1] * u[1] - (kL1 * kL1 + kL2 * kL2 + 2 * kL1 * kL2 * std::cos(q2));
  };
  const InverseKinematics ik(closed, 2, 2, 3);
  const Eigen::VectorXd inside = rr_point(0.3, 1.2);
  const auto v = ik.solve(inside);
  ASSERT_TRUE(v.has_value());
  EXPECT_LE(residual_norm(closed, inside, *v, 3), kTolerance);
  // The arm reaches farthest with its elbow least bent (q2 = pi/6): beyond that distance nothing is reached.
  const double reach = rr_point(0.0, M_PI / 6).norm();
  EXPECT_TRUE(ik.reachable(Eigen::Vector2d(reach - 1e-3, 0.0)));
  EXPECT_FALSE(ik.reachable(Eigen::Vector2d(reach + 1e-3, 0.0)));
}

TEST(InverseKinematics, SolvesAnArmWithMoreInputsThanTheSmallSizesItSpecialises) {
  // A planar 4R arm, every link 1, joints free: four inputs, past the sizes solved with fixed-size matrices.
  const LoopResidual arm = [](const double* u, const double* v, double* R) {
    double angle = 0.0, x = 0.0, y = 0.0;
    for (int i = 0; i < 4; ++i) {
      angle += v[i];
      x += std::cos(angle);
      y += std::sin(angle);
    }
    R[0] = u[0] - x;
    R[1] = u[1] - y;
  };
  const InverseKinematics ik(arm, 2, 4, 2);
  for (const Eigen::Vector2d& point :
       {Eigen::Vector2d(3.9, 0.0), Eigen::Vector2d(-1.0, 2.5), Eigen::Vector2d(0.1, -0.2)}) {
    const auto v = ik.solve(point);
    ASSERT_TRUE(v.has_value()) << point.transpose();
    EXPECT_LE(residual_norm(arm, point, *v, 2), kTolerance);
  }
  EXPECT_FALSE(ik.reachable(Eigen::Vector2d(4.0 + 1e-3, 0.0)));
}

TEST(InverseKinematics, RejectsBadInputWithAMessage) {
  EXPECT_THROW(InverseKinematics(LoopResidual(), 2, 2, 2), std::invalid_argument);
  EXPECT_THROW(InverseKinematics(kRR, 2, 0, 2), std::invalid_argument);
  InverseKinematicsOptions no_starts;
  no_starts.starts = 0;
  EXPECT_THROW(InverseKinematics(kRR, 2, 2, 2, no_starts), std::invalid_argument);
  const InverseKinematics ik(kRR, 2, 2, 2);
  EXPECT_THROW(ik.solve(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(ik.solve(Eigen::Vector2d(std::nan(""), 0.0)), std::invalid_argument);
  const Eigen::VectorXd short_hint = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(ik.solve(Eigen::Vector2d(1.0, 0.5), &short_hint), std::invalid_argument);
  try {
    ik.solve(Eigen::VectorXd::Zero(3));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected 2 outputs, got 3"), std::string::npos) << e.what();
  }
}

}  // namespace
