// The complete graph of the solution curves of R(U) = 0 reachable from a set of seeds.
//
// Nodes are the bifurcation points met on the way (located to rounding, with the tangents of every branch
// through them from the bifurcation equation, bifurcation.hpp); edges are the pieces of branches between
// them. A work queue holds (point, tangent) starts: the seeds, then every tangent of every new node. Each
// start is followed once: a branch ends when it closes on itself, leaves the bounding box, hits the patch
// limit, or arrives at a node along a direction that is already traced. Branches that an identity map says
// are the same (for a mechanism: equal joint angles, and ξ up to its sign) are kept once.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "frontier/branch.hpp"

namespace frontier {

enum class NodeType { kBifurcation, kDegenerate, kSeed };
const char* to_string(NodeType type);

struct GraphNode {
  NodeType type = NodeType::kBifurcation;
  Eigen::VectorXd U;
  int corank = 1;
  std::vector<Eigen::VectorXd> tangents;  // every direction leaving the node
  std::vector<bool> traced;               // per tangent
  bool perturbation_used = false;         // the tangents come from the random-perturbation fallback
  int mirror_of = -1;  // the node with the same physical identity found first; its branches are followed
  /// On a surface of solutions where only the auxiliary unknowns move (GraphOptions::configuration): a
  /// branch that reaches it moving only those unknowns ends there.
  bool on_surface = false;
};

struct GraphEdge {
  int branch = -1;
  double s_begin = 0.0, s_end = 0.0;  // arclength range on the branch; s_begin > s_end: it wraps through
                                      // the start of a closed branch
  int from = -1, to = -1;             // node ids
};

struct Seed {
  Eigen::VectorXd U;
  Eigen::VectorXd tangent;  // a direction; both are followed
};

struct GraphOptions {
  BranchOptions branch;
  double node_distance = 1e-7;  // times the scale: two points closer than this are the same node
  double start_offset = 1e-3;   // times the scale: first step away from a node along a tangent
  int max_branches = 200;
  int max_nodes = 1000;  // a graph that grows past either limit is stopped, and says so in `stopped`
  /// The physical identity of a point; two branches whose samples all have the same identity are one.
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> identity;
  /// The configuration of a point: the unknowns without the auxiliary ones (for a mechanism, u and v
  /// without ξ). With this set, the nodes at one configuration are taken together: a start is one
  /// (configuration, direction of its motion), followed once whichever node it leaves from; tangents that
  /// move only ξ are followed from one node per configuration, each to its first node, and none where ξ
  /// is free on a sphere of dimension >= 2 (noted). Where the solutions form a surface (ξ free along a
  /// curve of configurations: J of rank n - 2), its curves are traced on R pinned along the other
  /// direction (Residual::pinned), and cut where they leave R = 0.
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> configuration;
  // Branch switching where the bifurcation equation gives no tangents (its quadratic form vanishes, as at a
  // point of higher-order contact): the random-perturbation fallback. The system R(U) + ε q, q a random
  // unit vector (a Mersenne twister seeded with `perturbation_seed`: reproducible), has regular curves
  // near the point; they are followed out of the cube of half-width `perturbation_radius` (times the
  // scale) around it, each exit is projected back onto R = 0 by Gauss-Newton, and the direction from the
  // node to it is refined on the branch at radii shrinking by 4 (with Richardson extrapolation) into a
  // tangent. ε is 1e-3 of |R| on the sphere of that radius, so the perturbed curves leave the cube close
  // to the true branches whatever the order of contact. `perturbation_trials` vectors q, each with ±ε.
  double perturbation_radius = 1e-2;
  unsigned perturbation_seed = 1994;
  int perturbation_trials = 8;
  bool force_perturbation = false;  // ignore the bifurcation equation's tangents (to test the fallback)
};

struct BranchGraph {
  std::vector<GraphNode> nodes;
  std::vector<Branch> branches;
  std::vector<GraphEdge> edges;
  std::vector<std::string> notes;  // what a person should know: fallbacks, limits, failures
  int duplicates_dropped = 0;      // traced branches whose identity is that of a kept one
  std::string stopped;             // empty when the work queue ran out; else the limit that stopped it
  /// Branches traced on a pinned system (a surface of solutions, or a curve of singular points), which
  /// holds only a combination of R's equations to the tolerance, and R itself to kPinnedResidualSlack
  /// times it.
  int pinned_branches = 0;
};

/// How far above the tolerance R may be on a branch of a pinned system.
constexpr double kPinnedResidualSlack = 10.0;

BranchGraph explore(const Residual& residual, const std::vector<Seed>& seeds, const GraphOptions& options);

/// The branches of `graph` that ended early (failed, or stopped at the patch limit) in one line: how many,
/// and each reason once, in the order first met, with its count where it is more than one ("a branch ended
/// early (R)", "3 branches ended early (R1, 2 times; R2)"). Empty where none did.
std::string early_ends(const BranchGraph& graph);

/// Seeds on components that no start may reach: `count` points drawn uniformly in `box` (a Mersenne
/// twister seeded with `random_seed`, so the result is reproducible), each projected onto the solution set
/// by minimum-norm Gauss-Newton (`project`); the ones that converge to `tolerance`, inside the box and with
/// a regular Jacobian, become seeds with their curve tangent. Points that land within `merge_distance` of an
/// earlier seed are dropped. explore() skips seeds on curves already traced, so extra seeds cost little.
std::vector<Seed> seeds_from_samples(const Residual& residual, const Box& box, int count,
                                     unsigned random_seed, double tolerance = 1e-13,
                                     double merge_distance = 1e-6);

}  // namespace frontier
