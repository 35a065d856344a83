// The URDF side of frontier-import: urdfdom parses the file; this walks from the tip link up to the base
// and turns each joint on the way into a step of the chain.
#include "lib/urdf_chain.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace frontier::import {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ImportError("cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A C++-friendly parameter name: letters, digits and _ only.
std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out.front()))) out = "j_" + out;
  return out;
}

ChainJoint::Type joint_type(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
      return ChainJoint::Type::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return ChainJoint::Type::kContinuous;
    case urdf::Joint::PRISMATIC:
      return ChainJoint::Type::kPrismatic;
    case urdf::Joint::FIXED:
      return ChainJoint::Type::kFixed;
    case urdf::Joint::FLOATING:
      throw ImportError("joint '" + j.name +
                        "' is floating: a chain from a fixed base has no floating joints");
    case urdf::Joint::PLANAR:
      throw ImportError("joint '" + j.name +
                        "' is planar (two translations): not supported; model it as two "
                        "prismatic joints");
    default:
      throw ImportError("joint '" + j.name + "' has an unknown type");
  }
}

// The links from `base` down to `tip`, as the joints between them, base first.
std::vector<urdf::JointConstSharedPtr> joints_between(const urdf::ModelInterface& model,
                                                      const std::string& base, const std::string& tip) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = model.getLink(tip); link && link->name != base;
       link = link->getParent()) {
    if (!link->parent_joint)
      throw ImportError("link '" + tip + "' is not below link '" + base + "' (its chain reaches the root, '" +
                        link->name + "', first)");
    joints.push_back(link->parent_joint);
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

std::string only_leaf(const urdf::ModelInterface& model) {
  std::vector<std::string> leaves;
  for (const auto& [name, link] : model.links_)
    if (link->child_links.empty()) leaves.push_back(name);
  std::sort(leaves.begin(), leaves.end());
  if (leaves.size() == 1) return leaves.front();
  std::string list;
  for (const std::string& l : leaves) list += (list.empty() ? "" : ", ") + ("'" + l + "'");
  throw ImportError("the robot has " + std::to_string(leaves.size()) + " leaf links (" + list +
                    "): name the tip with --tip");
}

ChainJoint chain_joint(const urdf::Joint& j, KinematicChain& chain) {
  ChainJoint out;
  out.name = j.name;
  out.type = joint_type(j);
  out.parent_link = j.parent_link_name;
  out.child_link = j.child_link_name;
  const urdf::Pose& pose = j.parent_to_joint_origin_transform;
  const double xyz[3] = {pose.position.x, pose.position.y, pose.position.z};
  static const char* kAxes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (xyz[k] == 0) continue;
    out.origin[k].parameter = static_cast<int>(chain.parameters.size());
    chain.parameters.push_back({identifier(j.name) + "_" + kAxes[k], xyz[k],
                                std::string(kAxes[k]) + " of the origin of joint '" + j.name + "'"});
  }
  const urdf::Rotation& r = pose.rotation;
  out.rotation = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  if (out.moves()) {
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!(axis.norm() > 0)) throw ImportError("joint '" + j.name + "' has a zero axis");
    out.axis = axis.normalized();
  }
  if (out.type == ChainJoint::Type::kRevolute || out.type == ChainJoint::Type::kPrismatic) {
    if (!j.limits) throw ImportError("joint '" + j.name + "' has no <limit>: URDF requires one for its type");
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
    if (!(out.lower < out.upper))
      throw ImportError("joint '" + j.name + "' has the limits [" + std::to_string(out.lower) + ", " +
                        std::to_string(out.upper) + "]: the lower must be below the upper");
  }
  return out;
}

void link_mimics(const std::vector<urdf::JointConstSharedPtr>& joints, KinematicChain& chain) {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const urdf::JointMimicSharedPtr& mimic = joints[i]->mimic;
    if (!mimic || !chain.joints[i].moves()) continue;
    const auto source = std::find_if(chain.joints.begin(), chain.joints.begin() + static_cast<long>(i),
                                     [&](const ChainJoint& j) { return j.name == mimic->joint_name; });
    if (source == chain.joints.begin() + static_cast<long>(i))
      throw ImportError("joint '" + joints[i]->name + "' mimics '" + mimic->joint_name +
                        "', which is not an earlier joint of the chain");
    chain.joints[i].mimic_of = static_cast<std::size_t>(source - chain.joints.begin());
    chain.joints[i].multiplier = mimic->multiplier;
    chain.joints[i].offset = mimic->offset;
  }
}

}  // namespace

KinematicChain chain_from_urdf(const std::string& path, const std::string& base, const std::string& tip) {
  const std::string text = read_file(path);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) throw ImportError("is not a valid URDF robot (urdfdom could not parse it)");
  KinematicChain chain;
  chain.robot = model->getName();
  chain.source = path;
  chain.base = base.empty() ? model->getRoot()->name : base;
  chain.tip = tip.empty() ? only_leaf(*model) : tip;
  for (const std::string& link : {chain.base, chain.tip})
    if (!model->getLink(link)) throw ImportError("has no link '" + link + "'");
  if (chain.base == chain.tip)
    throw ImportError("the base and the tip are the same link, '" + chain.tip + "'");
  const std::vector<urdf::JointConstSharedPtr> joints = joints_between(*model, chain.base, chain.tip);
  for (const urdf::JointConstSharedPtr& j : joints) chain.joints.push_back(chain_joint(*j, chain));
  link_mimics(joints, chain);
  return chain;
}

}  // namespace frontier::import
