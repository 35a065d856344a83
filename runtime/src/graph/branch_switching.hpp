// Branch switching: the directions in which branches leave a node. From the bifurcation equation (in
// bifurcation.hpp) where it has them; otherwise from the curves that cross a small sphere around the node,
// with ξ held (held_tangents) or by the random-perturbation fallback (perturbed_tangents). And the lead-in
// bridge that takes a branch off its node.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "frontier/branch_graph.hpp"
#include "frontier/patch.hpp"
#include "frontier/residual.hpp"

namespace frontier::graph {

// The node's tangent closest to `direction` (by angle); -1 for a node without tangents.
int best_match(const GraphNode& node, const Eigen::VectorXd& direction);

// Adds the unit direction d to `directions` unless one within 1e-4 of it is there already.
void insert_direction(std::vector<Eigen::VectorXd>& directions, const Eigen::VectorXd& d);

// The directions of the branches leaving the singular point Ub, by the random-perturbation fallback
// (GraphOptions::perturbation_radius), and the perturbation used. Empty when no perturbed curve leads out.
std::vector<Eigen::VectorXd> perturbed_tangents(const Residual& residual, const Eigen::VectorXd& Ub,
                                                const GraphOptions& options, double* epsilon_used);

// The unit tangents at Ub of the curves of R on which the auxiliary unknowns (those that do not move
// options.configuration) keep their values at Ub. Empty where there is no such direction.
std::vector<Eigen::VectorXd> held_tangents(const Residual& residual, const Eigen::VectorXd& Ub,
                                           const GraphOptions& options);

// The bridge off a node N along t to the first point V of its branch, and the branch's tangent there.
struct LeadIn {
  Patch bridge;
  Eigen::VectorXd V, tV;
};

// The lead-in off N along t, onto `system` (the system the branch is traced on), the bridge holding R;
// nullopt where no step off N corrects onto the system.
std::optional<LeadIn> lead_in_from_node(const Residual& R, const Residual& system, const Eigen::VectorXd& N,
                                        const Eigen::VectorXd& t, double offset, const AnmOptions& anm);

}  // namespace frontier::graph
