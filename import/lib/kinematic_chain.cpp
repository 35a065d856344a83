// Forward kinematics of an imported chain, and what it is used for at import time: which coordinates of the
// tip move, and which joints cannot move them.
#include "lib/kinematic_chain.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace frontier::import {

namespace {

// Samples of the joint space used to decide what moves: enough that a column of the Jacobian that vanishes
// at all of them vanishes identically (the kinematics are analytic in q).
constexpr int kSamples = 64;

double offset_value(const Offset& o, const std::vector<double>& parameters) {
  return o.constant + (o.parameter >= 0 ? o.factor * parameters[o.parameter] : 0.0);
}

// A random configuration: limited joints within their range, free ones over a turn.
std::vector<double> random_configuration(const KinematicChain& chain, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> q(chain.joints.size(), 0.0);
  for (std::size_t j = 0; j < chain.joints.size(); ++j) {
    const ChainJoint& joint = chain.joints[j];
    if (joint.type == ChainJoint::Type::kContinuous) {
      q[j] = -M_PI + 2 * M_PI * unit(rng);
    } else if (joint.moves()) {
      q[j] = joint.held ? joint.middle() : joint.lower + (joint.upper - joint.lower) * unit(rng);
    }
  }
  return q;
}

// A length that sets the scale of "does not move": the largest reach of the chain's offsets.
double chain_scale(const KinematicChain& chain, const std::vector<double>& parameters) {
  double scale = 0;
  for (const ChainJoint& j : chain.joints)
    for (const Offset& o : j.origin) scale += std::fabs(offset_value(o, parameters));
  for (const ChainJoint& j : chain.joints)
    if (j.type == ChainJoint::Type::kPrismatic) scale += std::max(std::fabs(j.lower), std::fabs(j.upper));
  return scale > 0 ? scale : 1.0;
}

}  // namespace

std::vector<double> parameter_values(const KinematicChain& chain) {
  std::vector<double> values;
  for (const LengthParameter& p : chain.parameters) values.push_back(p.value);
  return values;
}

Eigen::Vector3d tip_point(const KinematicChain& chain, const std::vector<double>& q,
                          const std::vector<double>& parameters) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  std::vector<double> value(chain.joints.size(), 0.0);
  for (std::size_t j = 0; j < chain.joints.size(); ++j) {
    const ChainJoint& joint = chain.joints[j];
    const Eigen::Vector3d d(offset_value(joint.origin[0], parameters),
                            offset_value(joint.origin[1], parameters),
                            offset_value(joint.origin[2], parameters));
    t += R * d;
    R = R * joint.rotation;
    value[j] = joint.mimic_of ? joint.multiplier * value[*joint.mimic_of] + joint.offset
               : joint.held   ? joint.middle()
                              : q[j];
    if (joint.type == ChainJoint::Type::kRevolute || joint.type == ChainJoint::Type::kContinuous) {
      R = R * Eigen::AngleAxisd(value[j], joint.axis).toRotationMatrix();
    } else if (joint.type == ChainJoint::Type::kPrismatic) {
      t += R * (joint.axis * value[j]);
    }
  }
  return t;
}

std::vector<int> moving_coordinates(const KinematicChain& chain) {
  const std::vector<double> p = parameter_values(chain);
  std::mt19937_64 rng(1);
  const double tolerance = 1e-12 * chain_scale(chain, p);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = 0; i < kSamples; ++i) {
    const Eigen::Vector3d x = tip_point(chain, random_configuration(chain, rng), p);
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  std::vector<int> out;
  for (int k = 0; k < 3; ++k)
    if (hi[k] - lo[k] > tolerance) out.push_back(k);
  return out;
}

std::vector<std::string> hold_joints_that_cannot_move(KinematicChain& chain,
                                                      const std::vector<int>& outputs) {
  const std::vector<double> p = parameter_values(chain);
  const double scale = chain_scale(chain, p), h = 1e-6;
  std::vector<std::string> notes;
  for (std::size_t j = 0; j < chain.joints.size(); ++j) {
    ChainJoint& joint = chain.joints[j];
    if (!joint.is_input()) continue;
    std::mt19937_64 rng(1 + j);
    double largest = 0;
    for (int i = 0; i < kSamples; ++i) {
      std::vector<double> q = random_configuration(chain, rng), q_minus = q;
      q[j] += h;
      q_minus[j] -= h;
      const Eigen::Vector3d dx = (tip_point(chain, q, p) - tip_point(chain, q_minus, p)) / (2 * h);
      for (int k : outputs) largest = std::max(largest, std::fabs(dx[k]));
    }
    // Central differences are exact to about h^2 times the third derivative plus rounding, 1e-10 x scale.
    if (largest > 1e-8 * scale) continue;
    joint.held = true;
    joint.held_because = fmt::format(
        "it cannot move the outputs anywhere in the joint space (largest derivative {:.1e})", largest);
    notes.push_back("joint '" + joint.name + "' is left out of the inputs: " + joint.held_because +
                    "; it is held at the middle of its range");
  }
  return notes;
}

}  // namespace frontier::import
