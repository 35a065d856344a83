// The chain of a Denavit-Hartenberg table, from a small JSON file:
//
//   {
//     "robot": "ur5",
//     "convention": "standard",            // or "modified" (Craig's)
//     "unit": "m",
//     "joints": [
//       {"name": "shoulder_pan", "type": "revolute", "theta": 0, "d": 0.089159, "a": 0, "alpha": 1.5707963,
//        "lower": -3.14159, "upper": 3.14159},
//       ...
//     ],
//     "tool": [0, 0, 0.1]                   // optional: the tip point in the last frame
//   }
//
// Each row is one joint. "type" is revolute (q adds to theta), prismatic (q adds to d) or continuous (a
// revolute joint without limits, which then has no "lower" and "upper"). Standard rows are
// Rz(theta) Tz(d) Tx(a) Rx(alpha); modified rows Rx(alpha) Tx(a) Rz(theta) Tz(d). Angles are in radians. The
// non-zero d and a of each row are parameters named NAME_d and NAME_a; so are the tool's components.
#pragma once

#include <string>

#include "lib/kinematic_chain.hpp"

namespace frontier::import {

/// Reads the table `path`. Throws ImportError with what is wrong (a missing field, an unknown type or
/// convention, limits out of order) and where.
KinematicChain chain_from_dh(const std::string& path);

}  // namespace frontier::import
