// The sensitivities of a planar workspace's area to the mechanism's parameters, from the boundary itself.
//
// The shape derivative of an area is the integral of the normal velocity of its boundary: for the region's
// loops (outer loops and holes, each with the reachable side on its left), dA/dp = ∮ V_n ds with V_n the
// velocity of the boundary along its outward normal as p changes. At a point U of a traced curve,
// R(U; p) = 0 gives J dU/dp = -dR/dp; dU/dp is known only up to a multiple of the curve's tangent, which
// moves the point along the curve and not across it, so V_n is unique. The region's boundary is smooth
// between its corners (where two curves cross, or a curve meets a joint limit); a corner moves too, but a
// point has no length, so the integral taken piece by piece is the derivative. That holds as long as the
// region keeps its topology: at a parameter where a loop appears, vanishes or two loops merge, the area is
// not differentiable and the figure is a one-sided one.
//
// dR/dp is exact: the generated boundary system evaluated on Jets seeded on p, its tangent code in v
// included (MechanismModel::boundary_parameter_jacobian); the integral is Gauss-Legendre on every patch of
// every piece of every loop.
#pragma once

#include <vector>

#include "frontier/workspace_boundary.hpp"

namespace frontier {

/// d area / d p_k for every parameter of `mechanism`, in declaration order, for a boundary computed by
/// compute_boundary (planar, or a slice: the area of the slice in its plane). Throws std::invalid_argument
/// when `boundary` has no region (no classification ran).
std::vector<double> area_sensitivities(const MechanismModel& mechanism, const WorkspaceBoundary& boundary);

}  // namespace frontier
