// The mechanism files frontier-import writes, compiled here as the plain C++ they are: their ResidualW
// vanishes at the tip point of the independent transforms (chain_oracle.hpp) through the joint map, and
// their describe() declares the inputs, outputs and parameters the chain has.
#include <cmath>

#include "frontier/mechanism.hpp"

// Each file inside a namespace of its own, after the headers it includes, as the mechanism build does.
namespace spatial_arm {
#include "spatial_arm_mechanism.cpp"
}
namespace wrist {
#include "wrist_mechanism.cpp"
}

#include <gtest/gtest.h>

#include <random>

#include "chain_oracle.hpp"
#include "lib/urdf_chain.hpp"

namespace frontier::import {
namespace {

std::vector<double> values(const MechanismSpec& spec) {
  std::vector<double> p;
  for (const Parameter& x : spec.parameters) p.push_back(x.value);
  return p;
}

TEST(MechanismWriter, ResidualVanishesAtTheSpecificationsTipPoint) {
  const MechanismSpec spec = spatial_arm::describe();
  EXPECT_EQ(spec.outputs, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(spec.joints.size(), 3u);  // j1, j2, slide; j4 mimics j2
  EXPECT_EQ(spec.joints[2].name, "slide");
  EXPECT_EQ(spec.joints[2].unit, "m");
  const std::vector<double> p = values(spec);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-4, 4);
  for (int i = 0; i < 50; ++i) {
    const double v[3] = {unit(rng), unit(rng), unit(rng)};
    double q[3];
    for (int k = 0; k < 3; ++k) {
      const frontier::Joint& j = spec.joints[k];
      q[k] = 0.5 * (j.lower + j.upper) + 0.5 * (j.upper - j.lower) * std::sin(v[k]);
    }
    const Eigen::Vector3d u = oracle::spatial_arm(q[0], q[1], q[2]);
    double RW[3];
    spatial_arm::ResidualW(u.data(), v, RW, p.data());
    for (double r : RW) EXPECT_LE(std::fabs(r), 1e-14) << i;
  }
}

TEST(MechanismWriter, AHeldJointIsNoInputAndTheRestFollowTheChain) {
  const MechanismSpec spec = wrist::describe();
  ASSERT_EQ(spec.joints.size(), 3u);
  for (const frontier::Joint& j : spec.joints) EXPECT_NE(j.name, "wrist_roll");
  KinematicChain chain = chain_from_urdf(std::string(FRONTIER_IMPORT_TEST_DATA) + "/wrist.urdf", "", "");
  hold_joints_that_cannot_move(chain, {0, 1, 2});
  const std::vector<double> p = values(spec);
  const double v[3] = {0.3, -0.7, 1.1};
  std::vector<double> q(chain.joints.size(), 0.0);
  for (std::size_t j = 0, k = 0; j < chain.joints.size(); ++j) {
    if (!chain.joints[j].is_input()) continue;
    const frontier::Joint& joint = spec.joints[k];
    q[j] = 0.5 * (joint.lower + joint.upper) + 0.5 * (joint.upper - joint.lower) * std::sin(v[k]);
    ++k;
  }
  const Eigen::Vector3d u = tip_point(chain, q, parameter_values(chain));
  double RW[3];
  wrist::ResidualW(u.data(), v, RW, p.data());
  for (double r : RW) EXPECT_LE(std::fabs(r), 1e-14);
}

}  // namespace
}  // namespace frontier::import
