// Reading Denavit-Hartenberg tables: standard and modified rows give the tip point of the conventions'
// transforms, written out independently; bad tables say what is wrong and where.
#include "lib/dh_chain.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "chain_oracle.hpp"

namespace frontier::import {
namespace {

const std::string kData = FRONTIER_IMPORT_TEST_DATA;

// The configuration q of the chain's steps, from one value per input joint.
std::vector<double> configuration(const KinematicChain& chain, const std::vector<double>& inputs) {
  std::vector<double> q(chain.joints.size(), 0.0);
  std::size_t k = 0;
  for (std::size_t j = 0; j < chain.joints.size(); ++j)
    if (chain.joints[j].is_input()) q[j] = inputs.at(k++);
  EXPECT_EQ(k, inputs.size());
  return q;
}

TEST(DhChain, StandardRowsAreTheUr5sTransforms) {
  const KinematicChain chain = chain_from_dh(kData + "/ur5.dh.json");
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, a[6] = {0, -0.425, -0.39225, 0, 0, 0},
               alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int i = 0; i < 50; ++i) {
    std::vector<double> q(6);
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    for (int k = 0; k < 6; ++k) {
      q[k] = angle(rng);
      T = T * oracle::dh_standard(q[k], d[k], a[k], alpha[k]);
    }
    const Eigen::Vector3d got = tip_point(chain, configuration(chain, q), parameter_values(chain));
    EXPECT_LE((got - oracle::point(T)).norm(), 1e-14) << i;
  }
}

TEST(DhChain, ModifiedRowsWithAPrismaticJointAndAToolAreCraigsTransforms) {
  const KinematicChain chain = chain_from_dh(kData + "/modified.dh.json");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 50; ++i) {
    const double q1 = -2 + 4 * unit(rng), q2 = -1 + 2 * unit(rng), q3 = 0.3 * unit(rng);
    const Eigen::Matrix4d T =
        oracle::dh_modified(0, 0, 0.2 + q1, 0.3) * oracle::dh_modified(1.2, 0.1, q2, 0.05) *
        oracle::dh_modified(-0.7, 0.4, 0, 0.2 + q3) * oracle::translation(0.15, 0.02, 0.1);
    const Eigen::Vector3d got = tip_point(chain, configuration(chain, {q1, q2, q3}), parameter_values(chain));
    EXPECT_LE((got - oracle::point(T)).norm(), 1e-14) << i;
  }
}

TEST(DhChain, TheUr5sWristRollIsHeld) {
  KinematicChain chain = chain_from_dh(kData + "/ur5.dh.json");
  const std::vector<std::string> notes = hold_joints_that_cannot_move(chain, {0, 1, 2});
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("wrist_3"), std::string::npos) << notes[0];
}

void expect_error(const std::string& text, const std::string& says) {
  const std::string path = ::testing::TempDir() + "/bad.dh.json";
  std::ofstream(path) << text;
  try {
    chain_from_dh(path);
    ADD_FAILURE() << "no error for " << text;
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(DhChain, BadTablesSayWhatIsWrongAndWhere) {
  expect_error("{", "not valid JSON");
  expect_error("{\"joints\": []}", "no \"joints\" array");
  expect_error("{\"convention\": \"craig\", \"joints\": [{\"lower\": 0, \"upper\": 1}]}",
               "convention 'craig'");
  expect_error("{\"joints\": [{\"name\": \"j\", \"upper\": 1}]}", "row 1 ('j') has no \"lower\"");
  expect_error("{\"joints\": [{\"lower\": 1, \"upper\": 0}]}", "\"lower\" must be below");
  expect_error("{\"joints\": [{\"type\": \"spherical\"}]}", "type 'spherical'");
  expect_error("{\"joints\": [{\"type\": \"continuous\", \"d\": \"x\"}]}", "\"d\" must be a finite number");
}

}  // namespace
}  // namespace frontier::import
