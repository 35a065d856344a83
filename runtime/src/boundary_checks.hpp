// What a finished boundary is checked against: the boundary system along everything it writes, and the
// reachable points of its plane that it must hold. Private to compute_boundary (workspace_boundary.cpp).
#pragma once

#include <Eigen/Core>

#include "frontier/branch_graph.hpp"
#include "frontier/residual.hpp"
#include "frontier/workspace_boundary.hpp"

namespace frontier {

/// |R|∞ over every patch of the graph at 33 evenly spaced parameters of its range, and every node: what a
/// reader rebuilding the patches from the file would evaluate.
double largest_residual(const Residual& residual, const BranchGraph& graph);

/// The residual bound of the boundary (the tolerance times the scale, more where branches were traced on
/// pinned systems), and a note, or a failure far above it, where max_residual exceeds it.
void check_residual(WorkspaceBoundary& out);

/// Whether the boundary holds p: inside its region (or within `margin` of a loop's outline), or within
/// `margin` of a traced curve, so that a reachable point on a curve of zero thickness (a slice through the
/// rim of a workspace) is accounted for, though no loop holds it.
bool holds(const WorkspaceBoundary& boundary, const Eigen::Vector2d& p, double margin);

}  // namespace frontier
