// Graph exploration: a work queue of starts over bifurcation points and seeds. Each start is traced to a
// branch (follow() below, step by step), whose crossings add nodes and their tangents to the queue; branch
// identity, branch switching and the singular sets are in graph/.
#include "frontier/branch_graph.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <random>
#include <stdexcept>

#include "frontier/bifurcation.hpp"
#include "graph/branch_identity.hpp"
#include "graph/branch_switching.hpp"
#include "graph/singular_sets.hpp"

namespace frontier {

const char* to_string(NodeType type) {
  switch (type) {
    case NodeType::kBifurcation:
      return "bifurcation";
    case NodeType::kDegenerate:
      return "degenerate";
    case NodeType::kSeed:
      return "seed";
  }
  return "?";
}

namespace {

using graph::best_match;
using graph::configuration_motion;
using graph::distance_to;
using graph::held_tangents;
using graph::IdentityPolyline;
using graph::insert_direction;
using graph::inside_box;
using graph::kFlatDistance;
using graph::kIdentityDistance;
using graph::kIdentityProbeSpacing;
using graph::kIdentitySpacing;
using graph::kPinnedSlack;
using graph::kRefinedDistance;
using graph::kRefinedResidual;
using graph::kStill;
using graph::lead_in_from_node;
using graph::LeadIn;
using graph::nearly_singular;
using graph::null_space;
using graph::onto_singular_set;
using graph::perturbed_tangents;
using graph::pinned_start;
using graph::PinnedStart;
using graph::same_identity;
using graph::same_point;
using graph::sheet_system;

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", x);
  return text;
}

// A start of the work queue: a seed (or its reverse, once its branch is traced) or a tangent of a node.
struct Start {
  int node = -1, tangent = -1;
  Eigen::VectorXd U, t;
  bool reverse_of_seed = false;
};

// With options.configuration: the nodes at one configuration, taken together. On a surface of solutions
// where ξ is free along a whole curve of configurations (two legs of a mechanism at their limits on one
// sphere), every point of that curve is a node for every ξ, and the same physical curve leaves each of
// them. A start is therefore one (configuration, direction of the configuration's motion), not one
// (node, tangent): a direction already followed from or through a configuration is not followed again,
// and on such a surface the tangents that move only ξ are followed from one node of each configuration,
// each to its first node. A circle of ξ at an isolated configuration is traced whole (leave_node).
struct ConfigurationVisit {
  Eigen::VectorXd c;
  std::vector<Eigen::VectorXd> directions;  // unit motions of the configuration, followed or arrived
  int auxiliary_from = -1;                  // the node whose ξ-only tangents were followed
};

// The state of one exploration: the graph so far, the starts still to follow, and what tells branches and
// configurations met before.
struct Exploration {
  Exploration(const Residual& system, const GraphOptions& given)
      : residual(system),
        options(given),
        scale(given.branch.anm.scale),
        eps(given.branch.anm.tolerance * given.branch.anm.scale) {}

  const Residual& residual;
  const GraphOptions& options;
  double scale, eps;
  BranchGraph graph;
  std::deque<Start> queue;
  std::vector<IdentityPolyline> identities;  // of every kept branch, when options.identity is set
  std::vector<ConfigurationVisit> visits;
  int seeds_outside = 0;  // seeds outside the box, not started
};

// The visit of U's configuration, made when it is the first.
std::size_t visit_at(Exploration& ex, const Eigen::VectorXd& U) {
  const Eigen::VectorXd c = ex.options.configuration(U);
  for (std::size_t k = 0; k < ex.visits.size(); ++k) {
    if ((ex.visits[k].c - c).norm() <= ex.options.node_distance * ex.scale) return k;
  }
  ex.visits.push_back(ConfigurationVisit{c, {}, -1});
  return ex.visits.size() - 1;
}

// Registers the motion m at the configuration of visit k; false when that direction was there already.
bool claim(Exploration& ex, std::size_t k, const Eigen::VectorXd& m) {
  constexpr double kSameDirection = 1e-4;
  const Eigen::VectorXd d = m.normalized();
  for (const Eigen::VectorXd& e : ex.visits[k].directions) {
    if ((e - d).norm() <= kSameDirection) return false;
  }
  ex.visits[k].directions.push_back(d);
  return true;
}

// The node within the node distance of U, or -1.
int find_node(const Exploration& ex, const Eigen::VectorXd& U) {
  for (std::size_t k = 0; k < ex.graph.nodes.size(); ++k) {
    if ((ex.graph.nodes[k].U - U).norm() <= ex.options.node_distance * ex.scale) return static_cast<int>(k);
  }
  return -1;
}

// A crossing is located on the branch's patches, to their tolerance; at a degenerate point that can leave |R|
// a few times the tolerance, and every bridge off the node would inherit it. Minimum-norm Gauss-Newton (which
// a singular J does not stop) brings it back to rounding level.
Eigen::VectorXd polished(const Exploration& ex, const Eigen::VectorXd& located) {
  if (ex.residual(located).lpNorm<Eigen::Infinity>() > 0.1 * ex.eps) {
    if (const std::optional<Eigen::VectorXd> P = project(ex.residual, located, 1e-3 * ex.eps)) {
      if ((*P - located).norm() <= ex.options.node_distance * ex.scale) return *P;
    }
  }
  return located;
}

// A degenerate point is located on the curve only to about the square root of the tolerance (J vanishes there
// to first order). Tangents computed that far from it are those of a nearby regular point, and where a
// surface of solutions passes through it a configuration off by that much is not on the surface: Gauss-Newton
// on the extended system of its co-rank, or of more (the co-rank read at an estimate can be short: by one, or
// by as many as the singular values that are merely small, where R is flat to high order), brings it to the
// point itself (U and its analysis updated), which may be a node found already from another branch: its
// index, or -1. A point read as co-rank 1 or 0 with several small singular values is refined too.
int refine_degenerate_point(const Exploration& ex, Eigen::VectorXd& U, BifurcationAnalysis& analysis) {
  const int nearly = nearly_singular(ex.residual.jacobian(U));
  if (analysis.corank < 2 && nearly < 2) return -1;
  for (int c = std::max(analysis.corank + 1, nearly); c >= std::max(analysis.corank, 2); --c) {
    const std::optional<Eigen::VectorXd> P =
        refine_singular_point(ex.residual, U, c, kRefinedResidual * ex.scale);
    if (!P || !inside_box(ex.options, *P) ||
        !same_point(ex.residual, U, analysis.corank, *P, ex.eps, ex.scale))
      continue;
    U = *P;
    if (const int k = find_node(ex, U); k >= 0) return k;
    analysis = analyse_bifurcation(ex.residual, U);
    break;
  }
  return -1;
}

// The node's tangents, from the bifurcation equation, from the curves that hold ξ where a manifold of
// solutions passes through it, or by the random-perturbation fallback; noted where they are missing.
void find_tangents(Exploration& ex, GraphNode& node, const BifurcationAnalysis& analysis, int id) {
  const GraphOptions& options = ex.options;
  node.tangents = analysis.tangents;
  // Where a manifold of solutions passes through the node (ξ free on it), the bifurcation equations hold
  // along the whole of its tangent space and say nothing of its curves. The ones that matter hold ξ still
  // (the manifold's curves of configurations, and curves that leave it with ξ as it is): they are the curves
  // of R with ξ pinned at the node's, found where they cross a small sphere around it.
  if (analysis.continuum.cols() > 0 && options.configuration) {
    for (const Eigen::VectorXd& t : held_tangents(ex.residual, node.U, options))
      insert_direction(node.tangents, t);
  }
  if (analysis.corank >= 1 && (node.tangents.empty() || options.force_perturbation)) {
    double epsilon = 0.0;
    node.tangents = perturbed_tangents(ex.residual, node.U, options, &epsilon);
    node.perturbation_used = true;
    ex.graph.notes.push_back(
        "node " + std::to_string(id) + " (co-rank " + std::to_string(node.corank) + "): " +
        (options.force_perturbation && !analysis.tangents.empty()
             ? std::string("the bifurcation equation's tangents set aside (option)")
             : std::string("no branch tangents from the bifurcation equation")) +
        "; " + std::to_string(node.tangents.size()) +
        " found by the random-perturbation fallback (epsilon = " + scientific(epsilon) + ")");
  }
  node.traced.assign(node.tangents.size(), false);
  if (node.tangents.empty()) {
    ex.graph.notes.push_back(
        "node " + std::to_string(id) + " (co-rank " + std::to_string(node.corank) +
        "): no branch tangents from the bifurcation equation; only the branches that pass "
        "through it are followed");
  }
}

// A node with the physical identity of one already found is its mirror (for a mechanism: the same
// configuration with -ξ): every branch through it mirrors one through the original, which is followed.
void find_mirror(const Exploration& ex, GraphNode& node) {
  const Eigen::VectorXd id_U = ex.options.identity(node.U);
  for (std::size_t k = 0; k < ex.graph.nodes.size() && node.mirror_of < 0; ++k) {
    if (ex.graph.nodes[k].mirror_of < 0 &&
        (ex.options.identity(ex.graph.nodes[k].U) - id_U).norm() <= ex.options.node_distance * ex.scale) {
      node.mirror_of = static_cast<int>(k);
      node.traced.assign(node.tangents.size(), true);
    }
  }
}

// Where ξ is free on a sphere of dimension two or more at one configuration (three legs of a mechanism
// singular at once), the solutions there are a surface, not curves: every point of it is singular, and
// branches that only turn ξ would cross one another without end. There the null space of J holds two or more
// directions that leave the configuration where it is; the tangents along which only the auxiliary unknowns
// move are then not followed.
void set_aside_surface_tangents(Exploration& ex, GraphNode& node, int id) {
  const GraphOptions& options = ex.options;
  const Eigen::VectorXd& U = node.U;
  const Eigen::VectorXd c = options.configuration(U);
  auto moves = [&](const Eigen::VectorXd& t) { return configuration_motion(options, U, t, ex.scale); };
  const Eigen::MatrixXd N = null_space(ex.residual.jacobian(U));
  const Eigen::Index nullity = N.cols();
  Eigen::MatrixXd M(c.size(), nullity);
  for (Eigen::Index k = 0; k < nullity; ++k) M.col(k) = moves(N.col(k));
  Eigen::JacobiSVD<Eigen::MatrixXd> moved(M);
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < moved.singularValues().size(); ++i)
    rank += moved.singularValues()[i] > 1e-3 ? 1 : 0;
  if (nullity - rank < 2) return;
  node.on_surface = true;
  int skipped = 0;
  for (std::size_t j = 0; j < node.tangents.size(); ++j) {
    if (moves(node.tangents[j]).norm() < kStill) {
      node.traced[j] = true;
      ++skipped;
    }
  }
  if (skipped > 0) {
    ex.graph.notes.push_back("node " + std::to_string(id) + ": the auxiliary unknowns are free on a " +
                             "surface at this configuration; " + std::to_string(skipped) +
                             " directions that move only them are not followed");
  }
}

// Adds the node at (or refined from) `located`, and queues its tangents; its index, or that of the node found
// already at the refined point.
int add_node(Exploration& ex, const Eigen::VectorXd& located) {
  Eigen::VectorXd U = polished(ex, located);
  BifurcationAnalysis analysis = analyse_bifurcation(ex.residual, U);
  if (const int k = refine_degenerate_point(ex, U, analysis); k >= 0) return k;
  GraphNode node;
  node.U = U;
  node.corank = analysis.corank;
  node.type = analysis.corank >= 2 ? NodeType::kDegenerate : NodeType::kBifurcation;
  const int id = static_cast<int>(ex.graph.nodes.size());
  find_tangents(ex, node, analysis, id);
  if (ex.options.identity) find_mirror(ex, node);
  if (ex.options.configuration && node.mirror_of < 0) set_aside_surface_tangents(ex, node, id);
  ex.graph.nodes.push_back(node);
  for (std::size_t j = 0; node.mirror_of < 0 && j < node.tangents.size(); ++j) {
    if (node.traced[j]) continue;
    ex.queue.push_back(Start{id, static_cast<int>(j), U, node.tangents[j], false});
  }
  return id;
}

// Whether P lies on a branch traced already.
bool on_a_branch(const Exploration& ex, const Eigen::VectorXd& P) {
  for (const Branch& b : ex.graph.branches) {
    if (distance_to(b, P, 1e3 * ex.eps) <= 1e3 * ex.eps) return true;
  }
  return false;
}

// True, with the graph's reason, once the graph holds as many branches or nodes as the options allow.
bool stopped_at_limits(Exploration& ex) {
  const GraphOptions& options = ex.options;
  BranchGraph& graph = ex.graph;
  const bool branches = static_cast<int>(graph.branches.size()) >= options.max_branches;
  if (!branches && static_cast<int>(graph.nodes.size()) < options.max_nodes) return false;
  graph.stopped = "stopped at the " +
                  (branches ? "branch limit (" + std::to_string(options.max_branches) + ")"
                            : "node limit (" + std::to_string(options.max_nodes) + ")") +
                  " with " + std::to_string(ex.queue.size()) + " starts left in the queue";
  graph.notes.push_back(graph.stopped);
  return true;
}

// Whether a start is still to be followed: a node's tangent not traced yet (then marked), a seed on no branch
// traced and inside the box (counted when outside).
bool worth_starting(Exploration& ex, const Start& start) {
  if (start.node >= 0) {
    GraphNode& node = ex.graph.nodes[static_cast<std::size_t>(start.node)];
    if (node.traced[static_cast<std::size_t>(start.tangent)]) return false;
    node.traced[static_cast<std::size_t>(start.tangent)] = true;
  } else if (!start.reverse_of_seed && on_a_branch(ex, start.U)) {
    return false;
  } else if (!inside_box(ex.options, start.U)) {
    // A branch from it would leave the box at once; at a singular point it would fail first instead.
    ++ex.seeds_outside;
    return false;
  }
  return true;
}

// One branch being traced from a start: where it begins, the system it is traced on, and the nodes it meets.
struct Trace {
  explicit Trace(Start from)
      : start(std::move(from)), from_node(start.node >= 0), U(start.U), t(start.t.normalized()) {}

  const Residual& system(const Exploration& ex) const { return sheet ? *sheet : ex.residual; }

  const Start start;
  const bool from_node;
  Eigen::VectorXd U, t;           // the branch's first point and tangent (off the node, for a node's start)
  Patch lead_in;                  // from the node to U
  std::optional<Residual> sheet;  // the pinned system, where this start lies on a surface of solutions
  bool xi_only = false;           // this start moves only ξ
  bool auxiliary_only = false;    // ... from a seed, or on a sheet (leave_node): it ends at its first node
  std::size_t visit = 0;
  std::vector<std::pair<int, double>> met;  // node ids and arclengths of the crossings
  int nodes_before = 0;                     // the graph's nodes when it began
  double s_offset = 0.0;      // arclength of the branch before the part being traced (go_on_pinned)
  std::string failed_before;  // why the branch failed, where it went on on a pinned system
  Branch branch;
};

// A seed on a curve of singular points, or on a surface of solutions, is moved onto it and followed on the
// pinned system; its tangent from R alone was any null direction. False when it lands on a traced branch.
bool move_seed_onto_singular_set(const Exploration& ex, Trace& tr) {
  if (std::optional<PinnedStart> on =
          pinned_start(ex.residual, ex.options,
                       onto_singular_set(ex.residual, tr.start.U, ex.scale, ex.options), tr.t, ex.scale)) {
    tr.sheet = std::move(on->system);
    tr.U = on->U;
    tr.t = on->t;
  }
  return !(tr.sheet && !tr.start.reverse_of_seed && on_a_branch(ex, tr.U));
}

// The start's motion of the configuration, claimed at its visit; false when a node's start goes a way
// followed already from or through that configuration.
bool claim_direction(Exploration& ex, Trace& tr) {
  const Eigen::VectorXd m = configuration_motion(ex.options, tr.U, tr.t, ex.scale);
  tr.visit = visit_at(ex, tr.U);
  tr.xi_only = m.norm() < kStill;
  if (!tr.xi_only && tr.from_node && !claim(ex, tr.visit, m)) return false;
  tr.auxiliary_only = tr.xi_only && !tr.from_node;
  return true;
}

// From a node, step off it along the tangent and bridge the step, on the pinned system where the step lands
// on a surface of solutions. False when the start is not followed.
bool leave_node(Exploration& ex, Trace& tr) {
  const GraphOptions& options = ex.options;
  const double offset = options.start_offset * ex.scale;
  if (options.configuration) {
    if (const std::optional<Eigen::VectorXd> P = project(ex.residual, tr.start.U + offset * tr.t, ex.eps)) {
      tr.sheet = sheet_system(ex.residual, options, *P, ex.scale, tr.xi_only, tr.start.U);
    }
  }
  // A circle of ξ at a configuration that is a point of its own (the joints of an arm all at their limits:
  // R_v = 0 there, and every unit ξ solves) is a curve like any other, traced whole through its nodes. Where
  // ξ is free along a whole curve of configurations (a sheet), there is such a circle at every configuration
  // of the curve and every crossing would start more: there the tangents that move only ξ are followed from
  // one node of the configuration, each to its first node.
  if (tr.xi_only && tr.sheet) {
    tr.auxiliary_only = true;
    ConfigurationVisit& visit = ex.visits[tr.visit];
    if (visit.auxiliary_from >= 0 && visit.auxiliary_from != tr.start.node) return false;
    visit.auxiliary_from = tr.start.node;
  }
  std::optional<LeadIn> off =
      lead_in_from_node(ex.residual, tr.system(ex), tr.start.U, tr.t, offset, options.branch.anm);
  if (!off) {
    ex.graph.notes.push_back("could not leave node " + std::to_string(tr.start.node) +
                             " along one of its tangents");
    return false;
  }
  tr.U = std::move(off->V);
  tr.lead_in = std::move(off->bridge);
  tr.t = std::move(off->tV);
  return true;
}

// The branch's first point, tangent and system; false when the start is not followed after all.
bool prepare(Exploration& ex, Trace& tr) {
  if (!tr.from_node && ex.options.configuration && !move_seed_onto_singular_set(ex, tr)) return false;
  if (ex.options.configuration && !claim_direction(ex, tr)) return false;
  return !tr.from_node || leave_node(ex, tr);
}

// The pinned system has solutions past the end of the surface, where R no longer vanishes: its crossings
// there are no nodes, and its branch is cut before the first patch that leaves R = 0.
bool solves_R(const Exploration& ex, const Eigen::VectorXd& P) {
  return ex.residual(P).lpNorm<Eigen::Infinity>() <= kPinnedSlack * ex.eps;
}

// A crossing of the branch being traced: the node there (added if new) is met, and the branch goes on
// through it unless the way on was followed already (or the start moves only ξ).
bool on_crossing(Exploration& ex, Trace& tr, const Crossing& c) {
  if (tr.sheet && !solves_R(ex, c.U)) return false;
  int k = find_node(ex, c.U);
  if (k < 0) k = add_node(ex, c.U);
  tr.met.emplace_back(k, tr.s_offset + c.s);
  GraphNode& node = ex.graph.nodes[static_cast<std::size_t>(k)];
  if (ex.options.configuration) {
    if (tr.auxiliary_only) return false;
    const Eigen::VectorXd m = configuration_motion(ex.options, c.U, c.tangent, ex.scale);
    if (m.norm() >= kStill) {
      const std::size_t v = visit_at(ex, c.U);
      claim(ex, v, m);
      claim(ex, v, -m);
    }
  }
  if (node.tangents.empty()) return true;
  const int out = best_match(node, c.tangent), in = best_match(node, -c.tangent);
  const bool already = node.traced[static_cast<std::size_t>(out)];
  node.traced[static_cast<std::size_t>(out)] = true;
  node.traced[static_cast<std::size_t>(in)] = true;
  return !already;
}

// A crossing is a node already found when the piece passes through a simple bifurcation node inside its range
// (where the determinant changes sign). Not a degenerate node, whose determinant need not change sign, nor
// one at an end of the piece (the node the branch leaves): the sign change may come from another point of the
// piece, which is then located.
std::optional<Eigen::VectorXd> known_point(const Exploration& ex, const Patch& piece, double lo, double hi) {
  const double near = ex.options.node_distance * ex.scale;
  const double margin = 1e-3 * (hi - lo);
  for (const GraphNode& node : ex.graph.nodes) {
    if (node.corank != 1 || (node.U - piece.start()).norm() - piece.reach() > near) continue;
    const double a = piece.closest_parameter(node.U, lo, hi);
    if (a > lo + margin && a < hi - margin && (piece.at(a) - node.U).norm() <= near) return node.U;
  }
  return std::nullopt;
}

BranchOptions branch_options(Exploration& ex, Trace& tr) {
  BranchOptions options = ex.options.branch;
  options.identity = ex.options.identity;
  options.on_crossing = [&ex, &tr](const Crossing& c) { return on_crossing(ex, tr, c); };
  options.known_point = [&ex](const Patch& piece, double lo, double hi) {
    return known_point(ex, piece, lo, hi);
  };
  return options;
}

// A branch traced on R that runs onto a surface of solutions, or onto a curve of singular points, fails there
// once the ANM series no longer hold: its corrections are singular, and R is flat across such a set, so the
// branch drifts off it by up to the square root of the tolerance. Its last point, as it is or refined onto
// the set (a short bridge joins them), is then such a point, and the branch goes on from there on the pinned
// system. A branch on a pinned system fails the same way where the set's kind changes under it (a joint that
// reaches its limit and stays there: the coordinate held at the start no longer is the one at a multiple
// root), and goes on on the system pinned where it failed. (A pinned branch that failed off R = 0 ran past
// the end of its set: cut_to_where_R_holds cuts it, it is not retried.)
void go_on_pinned(const Exploration& ex, Trace& tr, const BranchOptions& options) {
  Branch& branch = tr.branch;
  if (!ex.options.configuration || branch.end != BranchEnd::kFailed || branch.patches.empty() ||
      (tr.sheet && !solves_R(ex, branch.patches.back().end())))
    return;
  const Eigen::VectorXd E = branch.patches.back().end();
  const Eigen::VectorXd tE = branch.tangent(branch.length());
  std::vector<Eigen::VectorXd> candidates{E};
  for (Eigen::VectorXd& P : onto_singular_set(ex.residual, E, ex.scale, ex.options)) {
    if ((P - E).norm() <= kRefinedDistance * ex.scale) candidates.push_back(std::move(P));
  }
  std::optional<PinnedStart> on = pinned_start(ex.residual, ex.options, candidates, tE, ex.scale);
  if (!on) return;
  tr.sheet = std::move(on->system);
  tr.failed_before = branch.message;
  if ((on->U - E).norm() > 0) {
    Patch bridge = hermite_bridge(ex.residual, E, tE, on->U, on->t);
    bridge.kind = Patch::Kind::kBridge;
    branch.append(std::move(bridge));
  }
  tr.s_offset = branch.length();
  Branch rest = trace_branch(*tr.sheet, on->U, on->t, options);
  for (Patch& p : rest.patches) branch.append(std::move(p));
  for (Crossing& c : rest.crossings) {
    c.s += tr.s_offset;
    branch.crossings.push_back(std::move(c));
  }
  branch.end = rest.end;
  branch.message = rest.message;
}

// A branch on a pinned system, cut before its first patch that leaves R = 0; false when nothing is left.
bool cut_to_where_R_holds(Exploration& ex, Trace& tr) {
  ++ex.graph.pinned_branches;
  Branch& branch = tr.branch;
  std::size_t keep = 0;
  for (; keep < branch.patches.size(); ++keep) {
    const Patch& p = branch.patches[keep];
    if (!solves_R(ex, p.at(0.5 * p.a_max)) || !solves_R(ex, p.end())) break;
  }
  if (keep < branch.patches.size()) {
    Branch cut;
    for (std::size_t i = 0; i < keep; ++i) cut.append(branch.patches[i]);
    cut.end = BranchEnd::kReachedTraced;
    cut.message = "the surface of solutions it followed ends here";
    for (const Crossing& c : branch.crossings) {
      if (c.s <= cut.length()) cut.crossings.push_back(c);
    }
    tr.met.erase(
        std::remove_if(tr.met.begin(), tr.met.end(), [&](const auto& m) { return m.second > cut.length(); }),
        tr.met.end());
    branch = std::move(cut);
  }
  // A pinned system taken up where R (or an earlier pinned system) failed that leaves R = 0 at once pinned a
  // direction the curve moves in (a coordinate at a double root, not held along the curve): the failure
  // stands.
  if (!tr.failed_before.empty() && branch.length() <= tr.s_offset) {
    branch.end = BranchEnd::kFailed;
    branch.message = tr.failed_before + " (and on the pinned system it went no further)";
  }
  return !branch.patches.empty();
}

// A branch that ends on a singular point of its system, which it could not step over, ends at a node there
// when the node has branches of its own: they are followed from it like those of any node. So does one that
// fails beside a point where R is flat to high order (several singular values of J merely small at its end:
// its patches shrink ever more as they approach it), when the node there is degenerate: the end refined onto
// that point by Gauss-Newton on the extended system, inside the box and within kFlatDistance. A pinned branch
// cut back to where its system drifted off R = 0 (Residual::pinned) ends the same way, at a degenerate node a
// step from its end, and the curve goes on from there on a system pinned afresh.
void end_at_singular_point(Exploration& ex, Trace& tr) {
  Branch& branch = tr.branch;
  if (branch.end != BranchEnd::kFailed || branch.patches.empty()) return;
  const Eigen::VectorXd E = branch.patches.back().end();
  const Eigen::VectorXd tE = branch.tangent(branch.length());
  const bool singular_end = !tangent_at(tr.system(ex).jacobian(E), tE);
  std::optional<Eigen::VectorXd> at = E;  // the node's estimate
  if (!singular_end) {
    at.reset();
    for (int c = nearly_singular(ex.residual.jacobian(E)); c >= 2 && !at; --c) {
      at = refine_singular_point(ex.residual, E, c, kRefinedResidual * ex.scale);
      // No test of R along the chord from E: where the curve bends into the point, the chord leaves the set;
      // the point is within kFlatDistance, and it is taken only if it is degenerate and has tangents of its
      // own.
      if (at && ((*at - E).norm() > kFlatDistance * ex.scale || !inside_box(ex.options, *at))) at.reset();
    }
  }
  if (!at || !(ex.residual(E).lpNorm<Eigen::Infinity>() <= ex.eps)) return;
  int k = find_node(ex, *at);
  if (k < 0) k = add_node(ex, *at);
  GraphNode& node = ex.graph.nodes[static_cast<std::size_t>(k)];
  if (!node.tangents.empty() && (singular_end || node.corank >= 2)) {
    node.traced[static_cast<std::size_t>(best_match(node, -tE))] = true;
    tr.met.emplace_back(k, branch.length());
    branch.end = BranchEnd::kReachedTraced;
    branch.message = "ended on a singular point (" + branch.message + "), followed on from it as a node";
  }
}

// Whether a kept branch has an edge at node k, or at the node k mirrors.
bool met_by_a_kept_branch(const Exploration& ex, int k) {
  const int m = ex.graph.nodes[static_cast<std::size_t>(k)].mirror_of;
  return std::any_of(ex.graph.edges.begin(), ex.graph.edges.end(), [k, m](const GraphEdge& e) {
    return e.from == k || e.to == k || (m >= 0 && (e.from == m || e.to == m));
  });
}

// A branch whose probes all lie on kept branches may still join its start to a node along a stretch that
// none of them covers: they end short of the node by less than the identity distance, or the stretch is
// shorter than the probes' spacing (a seed a little short of a corner, whose way towards it ends there;
// where a curve comes back on itself in identity space, past a joint's limit, what follows the node
// retraces what came before it). Then the stretch from its start to the first node it met is kept, as a
// branch that ends at that node (the ways there along it were marked traced when it crossed it); false
// when a kept branch covers that stretch.
bool cut_to_first_node(Exploration& ex, Trace& tr) {
  if (tr.met.empty() || tr.start.node >= 0) return false;
  const auto [k, cut] = tr.met.front();
  Branch& branch = tr.branch;
  Branch kept;
  for (std::size_t i = 0; i < branch.patches.size() && kept.length() < cut; ++i)
    kept.append(branch.patches[i]);
  // A node that no kept branch meets (nor the node it mirrors), found by this branch, is not on the kept
  // branches' stretches. Any other node may be, and then the stretch is dropped only when its identity lies
  // on them all along: the node being known says nothing of the arc that leads to it (a seed a little short
  // of a corner, whose way there is shorter than the probes' spacing). The stretch is probed at evenly
  // spaced arclengths up to the node, and within a tenth of its own extent at most: a stretch not much
  // longer than the identity distance lies within it of whatever meets the node (a curve on which only ξ
  // moves there, the branch that leaves the seed the other way), covered or not.
  if (k < tr.nodes_before || met_by_a_kept_branch(ex, k)) {
    constexpr int kStretchProbes = 32;
    const double end = std::min(cut, branch.length());
    std::vector<double> at;
    for (int i = 0; i <= kStretchProbes; ++i) at.push_back(end * i / kStretchProbes);
    std::vector<Eigen::VectorXd> probes;
    for (const Eigen::VectorXd& U : branch.at_each(at)) probes.push_back(ex.options.identity(U));
    const double distance =
        std::min(kIdentityDistance * ex.scale, 0.1 * (probes.back() - probes.front()).norm());
    const bool covered = std::all_of(probes.begin(), probes.end(), [&](const Eigen::VectorXd& x) {
      return std::any_of(ex.identities.begin(), ex.identities.end(),
                         [&](const IdentityPolyline& p) { return p.near(x, distance); });
    });
    if (covered) return false;
  }
  kept.end = BranchEnd::kReachedTraced;
  kept.message = "reached a node past which it retraces branches kept already";
  for (const Crossing& c : branch.crossings) {
    if (c.s <= cut) kept.crossings.push_back(c);
  }
  tr.met.resize(1);
  branch = std::move(kept);
  return true;
}

// With options.identity: false (counted) when the branch has the physical identity of one kept already
// (but for a stretch of it that none covers, which is kept instead), else its identity is kept.
bool keep_unless_duplicate(Exploration& ex, Trace& tr) {
  if (!ex.options.identity) return true;
  std::vector<Eigen::VectorXd> candidate;
  for (const Eigen::VectorXd& sample : tr.branch.samples(kIdentityProbeSpacing * ex.scale)) {
    candidate.push_back(ex.options.identity(sample));
  }
  for (const IdentityPolyline& kept : ex.identities) {
    if (same_identity(candidate, kept, kIdentityDistance * ex.scale)) {
      if (cut_to_first_node(ex, tr)) break;
      ++ex.graph.duplicates_dropped;
      return false;
    }
  }
  ex.identities.emplace_back(tr.branch, kIdentitySpacing * ex.scale, ex.options.identity);
  return true;
}

// The branch joins the graph with its edges between the nodes it met; an open branch from a seed queues its
// seed's other way.
void add_branch(Exploration& ex, Trace& tr) {
  BranchGraph& graph = ex.graph;
  Branch& branch = tr.branch;
  const Start& start = tr.start;
  const int id = static_cast<int>(graph.branches.size());
  int from = start.node;
  double s_prev = 0.0;
  for (const auto& [node, s] : tr.met) {
    graph.edges.push_back(GraphEdge{id, s_prev, s, from, node});
    from = node;
    s_prev = s;
  }
  if (branch.end != BranchEnd::kReachedTraced) {
    graph.edges.push_back(
        GraphEdge{id, s_prev, branch.length(), from, branch.end == BranchEnd::kClosed ? start.node : -1});
  }
  if (branch.end == BranchEnd::kPatchLimit || branch.end == BranchEnd::kFailed) {
    graph.notes.push_back("branch " + std::to_string(id) + " ended early: " + branch.message);
  }
  // A closed branch from a seed: its first and last pieces are one arc through the seed, which is no node.
  if (branch.end == BranchEnd::kClosed && start.node < 0 && !tr.met.empty()) {
    GraphEdge last = graph.edges.back();
    graph.edges.pop_back();
    GraphEdge& first = graph.edges[graph.edges.size() - tr.met.size()];
    first.from = last.from;
    first.s_begin = last.s_begin;  // s_begin > s_end: the arc wraps through the branch's start
  }
  // A closed branch from a node came back into it along the reverse of its start tangent.
  if (branch.end == BranchEnd::kClosed && tr.from_node) {
    GraphNode& node = graph.nodes[static_cast<std::size_t>(start.node)];
    node.traced[static_cast<std::size_t>(best_match(node, -start.t))] = true;
  }
  const bool open_seed = start.node < 0 && !start.reverse_of_seed && branch.end != BranchEnd::kClosed;
  graph.branches.push_back(std::move(branch));
  if (open_seed) ex.queue.push_back(Start{-1, -1, tr.U, -tr.t, true});
}

// One start of the queue: the branch from it traced, recovered where it fails on a singular set, and kept
// unless it repeats one.
void follow(Exploration& ex, Trace& tr) {
  tr.nodes_before = static_cast<int>(ex.graph.nodes.size());
  if (!worth_starting(ex, tr.start) || !prepare(ex, tr)) return;
  const BranchOptions options = branch_options(ex, tr);
  tr.branch = trace_branch(tr.system(ex), tr.U, tr.t, options, tr.from_node ? &tr.lead_in : nullptr);
  go_on_pinned(ex, tr, options);
  if (tr.sheet && !cut_to_where_R_holds(ex, tr)) return;
  end_at_singular_point(ex, tr);
  if (keep_unless_duplicate(ex, tr)) add_branch(ex, tr);
}

}  // namespace

BranchGraph explore(const Residual& residual, const std::vector<Seed>& seeds, const GraphOptions& options) {
  Exploration ex(residual, options);
  for (const Seed& s : seeds) ex.queue.push_back(Start{-1, -1, s.U, s.tangent, false});
  while (!ex.queue.empty() && !stopped_at_limits(ex)) {
    Trace tr(ex.queue.front());
    ex.queue.pop_front();
    follow(ex, tr);
  }
  if (ex.seeds_outside > 0) {
    ex.graph.notes.push_back(std::to_string(ex.seeds_outside) + " seed" + (ex.seeds_outside > 1 ? "s" : "") +
                             " outside the box not started");
  }
  return std::move(ex.graph);
}

std::vector<Seed> seeds_from_samples(const Residual& residual, const Box& box, int count,
                                     unsigned random_seed, double tolerance, double merge_distance) {
  const int n = residual.unknowns();
  if (box.lower.size() != n || box.upper.size() != n) {
    throw std::invalid_argument("seeds_from_samples: expected a box of " + std::to_string(n) +
                                " unknowns, got " + std::to_string(box.lower.size()));
  }
  std::mt19937 random(random_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Seed> seeds;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd sample(n);
    for (int j = 0; j < n; ++j) {
      // An unbounded coordinate is sampled in [-1, 1] around the finite bound, or around 0.
      const double lo =
          std::isfinite(box.lower[j]) ? box.lower[j] : (std::isfinite(box.upper[j]) ? box.upper[j] - 2 : -1);
      const double hi = std::isfinite(box.upper[j]) ? box.upper[j] : lo + 2;
      sample[j] = lo + (hi - lo) * unit(random);
    }
    const std::optional<Eigen::VectorXd> U = project(residual, sample, tolerance);
    if (!U || !box.contains(*U)) continue;
    bool known = false;
    for (const Seed& s : seeds) known = known || (s.U - *U).norm() <= merge_distance;
    if (known) continue;
    const std::optional<Eigen::VectorXd> t = tangent_at(residual.jacobian(*U), Eigen::VectorXd());
    if (!t) continue;  // a singular point: the branches through it are found from the nodes
    seeds.push_back(Seed{*U, *t});
  }
  return seeds;
}

std::string early_ends(const BranchGraph& graph) {
  std::vector<std::pair<std::string, int>> reasons;  // in the order first met
  int count = 0;
  for (const Branch& b : graph.branches) {
    if (b.end != BranchEnd::kFailed && b.end != BranchEnd::kPatchLimit) continue;
    ++count;
    auto it =
        std::find_if(reasons.begin(), reasons.end(), [&](const auto& r) { return r.first == b.message; });
    if (it == reasons.end()) {
      reasons.emplace_back(b.message, 1);
    } else {
      ++it->second;
    }
  }
  if (count == 0) return {};
  std::string line = count == 1 ? std::string("a branch") : std::to_string(count) + " branches";
  line += " ended early (";
  for (std::size_t k = 0; k < reasons.size(); ++k) {
    line += (k > 0 ? "; " : "") + reasons[k].first;
    if (reasons[k].second > 1) line += ", " + std::to_string(reasons[k].second) + " times";
  }
  return line + ")";
}

}  // namespace frontier
