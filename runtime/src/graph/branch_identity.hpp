// Branch identity: whether a branch traced anew is one kept already, compared in the identity space of
// GraphOptions::identity (for a mechanism: the configuration with ξ up to sign), and the distance from a
// point to a branch.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "frontier/branch.hpp"

namespace frontier::graph {

// Identity comparison: kept branches as polylines at this spacing (chord error ~ spacing² κ / 8), candidates
// probed at a coarser one, and the distance under which a probe lies on a kept branch; all times the scale.
constexpr double kIdentitySpacing = 0.005;
constexpr double kIdentityProbeSpacing = 0.05;
constexpr double kIdentityDistance = 1e-4;

// Distance from U to the nearest point of a branch, where it is below `limit` (infinity otherwise).
double distance_to(const Branch& branch, const Eigen::VectorXd& U, double limit);

// A branch in identity space: a polyline dense enough that a point of the same physical curve lies within
// the tolerance of one of its segments, cut in chunks with bounding spheres so that a query skips most of it.
struct IdentityPolyline {
  static constexpr Eigen::Index kChunk = 16;
  Eigen::MatrixXd points;  // one column per point, in order along the branch
  std::vector<Eigen::VectorXd> centers;
  std::vector<double> radii;

  // The identities of the points of `branch` at most `spacing` apart in arclength (the points of
  // Branch::samples, evaluated straight into one matrix).
  IdentityPolyline(const Branch& branch, double spacing,
                   const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& identity);

  // True when x is within `distance` of a segment.
  bool near(const Eigen::VectorXd& x, double distance) const;
};

// True when every probe of a candidate branch lies on `existing` within `distance`. The middle is tried
// first: a branch that is not a duplicate nearly always fails there.
bool same_identity(const std::vector<Eigen::VectorXd>& probes, const IdentityPolyline& existing,
                   double distance);

}  // namespace frontier::graph
