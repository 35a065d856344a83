// A serial chain of joints from a base link to a tip link, as a robot description gives it: what
// frontier-import reads from a URDF file (urdf_chain.hpp) or a Denavit-Hartenberg table (dh_chain.hpp), and
// writes as a mechanism file (mechanism_writer.hpp).
//
// Each step of the chain is a fixed transform, its origin (a translation, then a rotation, as URDF's
// <origin xyz rpy> reads), followed by the joint's motion: a turn about `axis` by q (revolute), a shift
// along it by q (prismatic), or nothing (fixed). The translation's components are either numbers or design
// parameters (the link lengths), so that --param, sweeps and sensitivities work on imported robots.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace frontier::import {

/// A robot description that cannot be imported, with what is wrong; the tool prints it after the file name.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A design parameter of an imported chain: a length in a joint's origin.
struct LengthParameter {
  std::string name;
  double value = 0;
  std::string description;
};

/// One component of an origin's translation: a number, or a parameter (by index) times a number (the sign,
/// or the cosine of a DH twist).
struct Offset {
  double constant = 0;
  int parameter = -1;  // index into KinematicChain::parameters, or -1
  double factor = 1;
};

struct ChainJoint {
  enum class Type { kRevolute, kContinuous, kPrismatic, kFixed };
  std::string name;
  Type type = Type::kFixed;
  std::string parent_link, child_link;
  Offset origin[3];                                        // the translation, in the parent link's frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // then this rotation
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         // unit, in the frame after the origin
  double lower = 0, upper = 0;                             // the range of q (revolute, prismatic)
  /// q = multiplier * q(of joint `mimic_of`) + offset, instead of an input of its own.
  std::optional<std::size_t> mimic_of;
  double multiplier = 1, offset = 0;
  /// Left out of the inputs: the joint cannot move the chosen outputs (it stays at the middle of its range).
  bool held = false;
  std::string held_because;

  bool moves() const { return type != Type::kFixed; }
  /// An input of the mechanism: a moving joint that follows no other and is not held.
  bool is_input() const { return moves() && !mimic_of && !held; }
  /// The value a held or reference configuration gives it: the middle of its range (0 when free).
  double middle() const { return type == Type::kContinuous ? 0.0 : 0.5 * (lower + upper); }
};

struct KinematicChain {
  std::string robot;  // the description's own name
  std::string base, tip;
  std::vector<ChainJoint> joints;  // from the base to the tip
  std::vector<LengthParameter> parameters;
  std::string source;  // the file it came from, for the comments
};

/// The tip point (the origin of the tip link) in the base frame, with every moving joint at q[j] (indexed
/// like `chain.joints`; a mimic joint follows its source, whatever q says of it).
Eigen::Vector3d tip_point(const KinematicChain& chain, const std::vector<double>& q,
                          const std::vector<double>& parameters);

/// The parameters' declared values.
std::vector<double> parameter_values(const KinematicChain& chain);

/// Which coordinates of the tip point (0 x, 1 y, 2 z) change as the joints move, by sampling the joint
/// space: an output that never changes (z of a planar arm) has no boundary.
std::vector<int> moving_coordinates(const KinematicChain& chain);

/// Marks `held` every joint that cannot move the `outputs` coordinates of the tip point anywhere in the joint
/// space (a wrist roll about an axis through the tip): its column of the Jacobian vanishes at every sample,
/// and left in, it would make R_v singular everywhere. Returns one note per joint held.
std::vector<std::string> hold_joints_that_cannot_move(KinematicChain& chain, const std::vector<int>& outputs);

}  // namespace frontier::import
