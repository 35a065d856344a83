// A box of the unknowns U: the region a branch graph is traced in. A branch that leaves it ends there.
#pragma once

#include <Eigen/Core>

namespace frontier {

struct Box {
  Eigen::VectorXd lower, upper;  // per unknown; ±inf for an unbounded coordinate
  bool contains(const Eigen::VectorXd& U) const {
    return (U.array() >= lower.array()).all() && (U.array() <= upper.array()).all();
  }
};

}  // namespace frontier
