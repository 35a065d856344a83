// The chain of a URDF robot from a base link to a tip link, parsed with urdfdom.
#pragma once

#include <string>

#include "lib/kinematic_chain.hpp"

namespace frontier::import {

/// The joints from `base` (empty: the root link) to `tip` (empty: the only leaf link) of the URDF file
/// `path`. Revolute joints become limited joints, continuous joints free ones, prismatic joints limited
/// shifts; fixed joints stay as transforms; mimic joints follow their source. Each non-zero component of a
/// moving or fixed joint's origin translation becomes a parameter named JOINT_x, JOINT_y or JOINT_z. Throws
/// ImportError for a file urdfdom rejects, unknown links, a tip not below the base, and joint types that
/// have no place in a chain (floating, planar).
KinematicChain chain_from_urdf(const std::string& path, const std::string& base, const std::string& tip);

}  // namespace frontier::import
