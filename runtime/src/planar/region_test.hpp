// Whether a point of the plane lies in a region that the planar analysis found: the check that every
// reachable point found without the continuation (a witness) is inside the region traced with it.
#pragma once

#include <Eigen/Core>

#include "frontier/planar_workspace.hpp"

namespace frontier::planar {

/// True when p is inside the region's loops (an outer loop around it that no hole cancels), or within
/// `margin` of one of their outlines: the outlines are polylines within the analysis's flatness of the
/// curves, so a point that close may be on either side.
bool in_region(const PlanarWorkspace& region, const Eigen::Vector2d& p, double margin);

}  // namespace frontier::planar
