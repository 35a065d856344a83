// The bundled mechanisms as the engine sees them: declarations checked against the generated code, the
// boundary system and its derivatives by two routes, parameters, identity and start points.
#include "frontier/mechanism_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using frontier::MechanismError;
using frontier::MechanismModel;

TEST(Mechanisms, EveryBundledFileIsRegisteredWithConsistentDeclarations) {
  const auto& all = frontier::registered_mechanisms();
  std::vector<std::string> names;
  for (const MechanismModel& m : all) names.push_back(m.name());
  EXPECT_NE(std::find(names.begin(), names.end(), "rrr"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "rr"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(Mechanisms, RrrSizesComeFromTheGeneratedCode) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  EXPECT_EQ(m.sizes().outputs, 2);
  EXPECT_EQ(m.sizes().inputs, 3);
  EXPECT_EQ(m.sizes().equations, 2);
  EXPECT_EQ(m.sizes().parameters, 3);
  EXPECT_EQ(m.unknowns(), 7);
  EXPECT_EQ(m.boundary(m.parameters()).equations(), 6);
}

TEST(Mechanisms, UnknownNameListsTheKnownOnes) {
  try {
    frontier::find_mechanism("scara");
    FAIL() << "no error";
  } catch (const MechanismError& e) {
    EXPECT_NE(std::string(e.what()).find("rrr"), std::string::npos) << e.what();
  }
}

TEST(Mechanisms, UnknownParameterIsAnErrorNamingTheParameters) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  try {
    m.parameters({{"l4", 1.0}});
    FAIL() << "no error";
  } catch (const MechanismError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("l4"), std::string::npos) << what;
    EXPECT_NE(what.find("l1, l2, l3"), std::string::npos) << what;
  }
  EXPECT_THROW(m.parameters({{"l1", std::nan("")}}), MechanismError);
}

TEST(Mechanisms, DeclaredStartSolvesTheBoundarySystem) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  const Eigen::VectorXd U = m.checked_start(m.parameters(), 1e-12);
  EXPECT_LE(m.boundary(m.parameters())(U).lpNorm<Eigen::Infinity>(), 1e-13);
  // With other link lengths the declared start (x = 7) no longer closes the loop: a clear error.
  EXPECT_THROW(m.checked_start(m.parameters({{"l1", 5.0}}), 1e-8), MechanismError);
}

TEST(Mechanisms, ParametersReachTheResidual) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  Eigen::VectorXd U(7);
  U << 8, 0, 0, 0, 0, 1, 0;  // stretched with l1 = 5: x = 5 + 2 + 1
  EXPECT_LE(m.boundary(m.parameters({{"l1", 5.0}}))(U).lpNorm<Eigen::Infinity>(), 1e-13);
  EXPECT_NEAR(m.boundary(m.parameters())(U)[0], 1.0, 1e-13);
}

// Route 1: the Jacobian from the Taylor tape over the generated tangent code; route 2: central differences
// of the same system in double. Agreement to the finite-difference error O(h²) + O(ε/h).
// Every system of every mechanism (serial and parallel; a spatial one cut by a slice).
TEST(Mechanisms, BoundaryJacobianMatchesFiniteDifferences) {
  for (const MechanismModel& m : frontier::registered_mechanisms()) {
    for (frontier::Singularity kind : {frontier::Singularity::kSerial, frontier::Singularity::kParallel}) {
      if (!m.has(kind)) continue;
      std::vector<MechanismModel::Slice> slices;
      if (m.dimension(kind) == 2) slices.push_back({Eigen::VectorXd::Unit(m.sizes().outputs, 0), 0.3});
      const frontier::Residual R = m.boundary(m.parameters(), slices, kind);
      Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(m.unknowns(), -0.7, 0.9);
      const Eigen::MatrixXd J = R.jacobian(U);
      constexpr double h = 1e-6;
      for (int j = 0; j < m.unknowns(); ++j) {
        Eigen::VectorXd Up = U, Um = U;
        Up[j] += h;
        Um[j] -= h;
        const Eigen::VectorXd fd = (R(Up) - R(Um)) / (2 * h);
        EXPECT_LE((fd - J.col(j)).lpNorm<Eigen::Infinity>(), 1e-7)
            << m.name() << " (" << frontier::to_string(kind) << ") column " << j;
      }
    }
  }
}

// The engine's Jacobian is evaluated on Jets (jet.hpp); the Taylor tape gives it by an independent route.
// Both are exact derivatives of the same code, so they agree to rounding, on every bundled system and with
// a slice appended where the system is a surface.
TEST(Mechanisms, BoundaryJacobianOnJetsMatchesTheTape) {
  for (const MechanismModel& m : frontier::registered_mechanisms()) {
    for (frontier::Singularity kind : {frontier::Singularity::kSerial, frontier::Singularity::kParallel}) {
      if (!m.has(kind)) continue;
      std::vector<MechanismModel::Slice> slices;
      if (m.dimension(kind) == 2)
        slices.push_back({Eigen::VectorXd::LinSpaced(m.sizes().outputs, 0.2, 1), 0.3});
      const frontier::Residual R = m.boundary(m.parameters(), slices, kind);
      ASSERT_TRUE(R.has_jet_jacobian()) << m.name() << ": " << m.unknowns() << " unknowns";
      for (double shift : {-0.7, 0.1, 1.3}) {
        const Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(m.unknowns(), shift, shift + 1.6);
        const Eigen::MatrixXd jet = R.jacobian(U), tape = R.tape_jacobian(U);
        ASSERT_EQ(jet.rows(), tape.rows());
        ASSERT_EQ(jet.cols(), tape.cols());
        EXPECT_LE((jet - tape).lpNorm<Eigen::Infinity>(),
                  1e-13 * std::max(1.0, tape.lpNorm<Eigen::Infinity>()))
            << m.name() << " (" << frontier::to_string(kind) << ") at shift " << shift;
      }
    }
  }
}

// dR/dp, route 1: Jets seeded on p through the generated system; route 2: central differences of the
// system in p. Every system of every mechanism, at points off the curves (dR/dp is defined everywhere).
TEST(Mechanisms, BoundaryParameterJacobianMatchesCentralDifferences) {
  for (const MechanismModel& m : frontier::registered_mechanisms()) {
    if (m.sizes().parameters == 0) continue;
    for (frontier::Singularity kind : {frontier::Singularity::kSerial, frontier::Singularity::kParallel}) {
      if (!m.has(kind)) continue;
      std::vector<MechanismModel::Slice> slices;
      if (m.dimension(kind) == 2) slices.push_back({Eigen::VectorXd::Unit(m.sizes().outputs, 2), 0.3});
      const std::vector<double> p = m.parameters();
      const Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(m.unknowns(), -0.6, 0.8);
      const Eigen::MatrixXd Rp = m.boundary_parameter_jacobian(p, slices, kind, U);
      ASSERT_EQ(Rp.cols(), m.sizes().parameters);
      for (int k = 0; k < m.sizes().parameters; ++k) {
        std::vector<double> up = p, down = p;
        const double h = 1e-6 * std::max(1.0, std::fabs(p[static_cast<std::size_t>(k)]));
        up[static_cast<std::size_t>(k)] += h;
        down[static_cast<std::size_t>(k)] -= h;
        const Eigen::VectorXd fd =
            (m.boundary(up, slices, kind)(U) - m.boundary(down, slices, kind)(U)) / (2 * h);
        EXPECT_LE((fd - Rp.col(k)).lpNorm<Eigen::Infinity>(),
                  1e-7 * std::max(1.0, fd.lpNorm<Eigen::Infinity>()))
            << m.name() << " (" << frontier::to_string(kind) << ") parameter " << k;
      }
    }
  }
}

// The 2R arm's loop is linear in its link lengths: dRW/dl1 = -(cos q1, sin q1) exactly, which central
// differences would give only to about 1e-10. The rows after RW are (R_v)^T xi and xi.xi - 1.
TEST(Mechanisms, BoundaryParameterJacobianIsExact) {
  const MechanismModel& rr = frontier::find_mechanism("rr");
  const Eigen::VectorXd U = Eigen::VectorXd::LinSpaced(rr.unknowns(), -0.6, 0.8);
  const Eigen::MatrixXd Rp =
      rr.boundary_parameter_jacobian(rr.parameters(), {}, frontier::Singularity::kSerial, U);
  const double q1 = M_PI / 2 * std::sin(U[2]), q2 = M_PI / 2 + M_PI / 3 * std::sin(U[3]);
  EXPECT_DOUBLE_EQ(Rp(0, 0), -std::cos(q1));
  EXPECT_DOUBLE_EQ(Rp(1, 0), -std::sin(q1));
  EXPECT_DOUBLE_EQ(Rp(0, 1), -std::cos(q1 + q2));
  EXPECT_DOUBLE_EQ(Rp(1, 1), -std::sin(q1 + q2));
  EXPECT_EQ(Rp(Rp.rows() - 1, 0), 0.0);  // xi.xi - 1 does not depend on p
}

// Inverse kinematics takes R_v from the generated tangent (MechanismModel::loop_jacobian), where the serial
// system exists: checked against central differences of the mechanism's own RW, the independent route.
TEST(Mechanisms, LoopJacobianIsTheCentralDifferenceOfTheLoop) {
  for (const MechanismModel& m : frontier::registered_mechanisms()) {
    const auto Rv = m.loop_jacobian(m.parameters());
    ASSERT_EQ(static_cast<bool>(Rv), m.has(frontier::Singularity::kSerial)) << m.name();
    if (!Rv) continue;
    const auto loop = m.loop(m.parameters());
    const int nu = m.sizes().outputs, nv = m.sizes().inputs, ne = m.sizes().equations;
    const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(nu, 0.3, 1.1),
                          v = Eigen::VectorXd::LinSpaced(nv, -0.6, 0.8);
    Eigen::VectorXd RW(ne), expected(ne);
    Eigen::MatrixXd J(ne, nv);
    Rv(u.data(), v.data(), RW.data(), J.data());
    loop(u.data(), v.data(), expected.data());
    EXPECT_LE((RW - expected).lpNorm<Eigen::Infinity>(), 1e-14) << m.name();
    constexpr double h = 1e-6;
    for (int k = 0; k < nv; ++k) {
      Eigen::VectorXd vp = v, vm = v, Rp(ne), Rm(ne);
      vp[k] += h;
      vm[k] -= h;
      loop(u.data(), vp.data(), Rp.data());
      loop(u.data(), vm.data(), Rm.data());
      EXPECT_LE(((Rp - Rm) / (2 * h) - J.col(k)).lpNorm<Eigen::Infinity>(), 1e-7)
          << m.name() << " column " << k;
    }
  }
}

// The parallel system is RW = 0, (R_u)^T xi = 0, xi.xi = 1: for the five-bar, whose rows of R_u are
// 2 (P - B_i), checked against that closed form at an arbitrary point.
TEST(Mechanisms, ParallelSystemIsTheOutputJacobianTransposedTimesXi) {
  const MechanismModel& m = frontier::find_mechanism("fivebar");
  const frontier::Residual R = m.boundary(m.parameters(), {}, frontier::Singularity::kParallel);
  Eigen::VectorXd U(6);
  U << 0.3, 1.7, 0.4, 2.1, 0.6, -0.8;
  const double d = 1.0, a = 2.0;
  const Eigen::Vector2d P(U[0], U[1]);
  const Eigen::Vector2d B1(-d / 2 + a * std::cos(U[2]), a * std::sin(U[2]));
  const Eigen::Vector2d B2(d / 2 + a * std::cos(U[3]), a * std::sin(U[3]));
  const Eigen::Vector2d expected = 2 * (U[4] * (P - B1) + U[5] * (P - B2));
  const Eigen::VectorXd r = R(U);
  EXPECT_NEAR(r[2], expected[0], 1e-14);
  EXPECT_NEAR(r[3], expected[1], 1e-14);
  EXPECT_NEAR(r[4], U[4] * U[4] + U[5] * U[5] - 1, 1e-14);
  EXPECT_EQ(m.equation_names(frontier::Singularity::kParallel)[2], "(R_u^T xi)_x");
}

TEST(Mechanisms, IdentityIgnoresTheSignOfXiAndTheMirrorOfV) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  Eigen::VectorXd U(7), W(7);
  U << 3, 4, 0.3, -0.7, 1.2, 0.6, 0.8;
  W << 3, 4, M_PI - 0.3, -M_PI + 0.7, M_PI - 1.2, -0.6, -0.8;
  EXPECT_LE((m.identity(U) - m.identity(W)).norm(), 1e-14);
  W[2] += 0.1;
  EXPECT_GT((m.identity(U) - m.identity(W)).norm(), 1e-3);
  EXPECT_NEAR(m.joint_coordinates(U.segment(2, 3))[0], M_PI / 3 * std::sin(0.3), 1e-15);
}

TEST(Mechanisms, SpatialCutWithoutSlicesIsAClearError) {
  const MechanismModel& m = frontier::find_mechanism("rrr");
  MechanismModel::Slice slice{Eigen::Vector2d(1, 0), 3.0};
  EXPECT_THROW(m.boundary(m.parameters(), {slice}), MechanismError);  // a planar workspace takes none
  const MechanismModel& spatial = frontier::find_mechanism("orthoglide");
  EXPECT_THROW(spatial.boundary(spatial.parameters()), MechanismError);  // surfaces need one
  EXPECT_EQ(spatial.boundary(spatial.parameters(), {{Eigen::Vector3d(0, 0, 1), 0.4}}).equations(), 8);
}

// With more loop equations than outputs, R_u^T ξ = 0 has solutions ξ at every configuration: such a
// mechanism has no parallel system, and asking for it says why, whatever the slices.
TEST(Mechanisms, MoreLoopEquationsThanOutputsHaveNoParallelSystem) {
  for (const char* name : {"rpr3", "stewart"}) {
    const MechanismModel& m = frontier::find_mechanism(name);
    ASSERT_GT(m.sizes().equations, m.sizes().outputs) << name;
    EXPECT_TRUE(m.has(frontier::Singularity::kSerial)) << name;
    EXPECT_FALSE(m.has(frontier::Singularity::kParallel)) << name;
    try {
      m.boundary(m.parameters(), {}, frontier::Singularity::kParallel);
      ADD_FAILURE() << name << ": no error";
    } catch (const MechanismError& e) {
      EXPECT_NE(std::string(e.what()).find("more loop equations"), std::string::npos) << e.what();
    }
  }
  const MechanismModel& square = frontier::find_mechanism("orthoglide");
  EXPECT_TRUE(square.has(frontier::Singularity::kParallel));
}

}  // namespace
