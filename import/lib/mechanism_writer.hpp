// A chain as a mechanism file: its ResidualW is the forward kinematics of the tip point, u - x(v; p) for
// the chosen coordinates, written as plain scalar code that frontier-ad differentiates like any other
// mechanism, and its describe() declares the joints, outputs and parameters.
#pragma once

#include <string>
#include <vector>

#include "lib/kinematic_chain.hpp"

namespace frontier::import {

struct WriterOptions {
  std::string name;                // the mechanism's name (a comment; the file name is what names it)
  std::vector<int> outputs;        // coordinates of the tip point, 0 x, 1 y, 2 z, in order
  std::vector<std::string> notes;  // what the import decided (joints held, outputs left out), as comments
};

/// The mechanism file of `chain`. Throws ImportError when the chain has no input joint.
std::string mechanism_source(const KinematicChain& chain, const WriterOptions& options);

}  // namespace frontier::import
