// Reading URDF chains: the joints from the base to the tip with their types, limits, mimics and parameters,
// and the tip point they give against the URDF specification's transforms written out independently.
#include "lib/urdf_chain.hpp"

#include <gtest/gtest.h>

#include <random>

#include "chain_oracle.hpp"

namespace frontier::import {
namespace {

const std::string kData = FRONTIER_IMPORT_TEST_DATA;

TEST(UrdfChain, FollowsTheChainFromTheRootToTheTipLeavingOtherBranchesOut) {
  const KinematicChain chain = chain_from_urdf(kData + "/spatial_arm.urdf", "", "flange");
  EXPECT_EQ(chain.base, "world");
  std::vector<std::string> names;
  for (const ChainJoint& j : chain.joints) names.push_back(j.name);
  EXPECT_EQ(names, (std::vector<std::string>{"mount", "j1", "j2", "slide", "j4", "flange_joint"}));
  EXPECT_EQ(chain.joints[3].type, ChainJoint::Type::kPrismatic);
  EXPECT_EQ(chain.joints[3].lower, 0.1);
  EXPECT_EQ(chain.joints[3].upper, 0.5);
  ASSERT_TRUE(chain.joints[4].mimic_of.has_value());
  EXPECT_EQ(*chain.joints[4].mimic_of, 2u);
  EXPECT_FALSE(chain.joints[4].is_input());
  // Every non-zero component of an origin is a parameter, named after its joint.
  ASSERT_FALSE(chain.parameters.empty());
  EXPECT_EQ(chain.parameters.front().name, "mount_x");
  EXPECT_EQ(chain.parameters.front().value, 0.1);
}

TEST(UrdfChain, TipPointIsTheSpecificationsProductOfTransforms) {
  const KinematicChain chain = chain_from_urdf(kData + "/spatial_arm.urdf", "", "flange");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 50; ++i) {
    const double q1 = -2 + 4 * unit(rng), q2 = -1 + 2.5 * unit(rng), slide = 0.1 + 0.4 * unit(rng);
    std::vector<double> q(chain.joints.size(), 0.0);
    q[1] = q1, q[2] = q2, q[3] = slide, q[4] = 123;  // a mimic follows its source whatever q says
    const Eigen::Vector3d got = tip_point(chain, q, parameter_values(chain));
    EXPECT_LE((got - oracle::spatial_arm(q1, q2, slide)).norm(), 1e-14) << i;
  }
}

TEST(UrdfChain, ParametersMoveTheOrigins) {
  const KinematicChain chain = chain_from_urdf(kData + "/wrist.urdf", "", "");
  EXPECT_EQ(chain.tip, "tip");  // the only leaf
  std::vector<double> p = parameter_values(chain);
  ASSERT_EQ(chain.parameters[1].name, "wrist_pitch_x");
  const std::vector<double> q(chain.joints.size(), 0.0);
  const double x0 = tip_point(chain, q, p).x();
  p[1] += 0.25;
  EXPECT_NEAR(tip_point(chain, q, p).x() - x0, 0.25, 1e-15);
}

TEST(UrdfChain, AWristRollAboutTheFlangeAxisIsHeldAndTheWristPitchIsNot) {
  KinematicChain chain = chain_from_urdf(kData + "/wrist.urdf", "", "tip");
  EXPECT_EQ(moving_coordinates(chain), (std::vector<int>{0, 1, 2}));
  const std::vector<std::string> notes = hold_joints_that_cannot_move(chain, {0, 1, 2});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("wrist_roll"), std::string::npos) << notes[0];
  for (const ChainJoint& j : chain.joints) EXPECT_EQ(j.held, j.name == "wrist_roll") << j.name;
}

TEST(UrdfChain, APlanarArmsHeightDoesNotMove) {
  const KinematicChain chain = chain_from_urdf(kData + "/../../../mechanisms/planar3r.urdf", "", "");
  EXPECT_EQ(moving_coordinates(chain), (std::vector<int>{0, 1}));
}

void expect_error(const std::string& file, const std::string& base, const std::string& tip,
                  const std::string& says) {
  try {
    chain_from_urdf(file, base, tip);
    ADD_FAILURE() << "no error for " << file << " " << tip;
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(UrdfChain, BadFilesAndLinksSayWhatIsWrong) {
  expect_error(kData + "/spatial_arm.urdf", "", "gripper", "has no link 'gripper'");
  expect_error(kData + "/spatial_arm.urdf", "", "", "2 leaf links ('camera', 'flange')");
  expect_error(kData + "/spatial_arm.urdf", "l2", "l1", "is not below link 'l2'");
  expect_error(kData + "/spatial_arm.urdf", "l1", "l1", "the same link");
  expect_error(kData + "/missing.urdf", "", "", "cannot be read");
  expect_error(kData + "/ur5.dh.json", "", "", "not a valid URDF");
}

}  // namespace
}  // namespace frontier::import
