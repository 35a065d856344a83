// Branch switching: tangents at nodes from small spheres around them, and the lead-in bridges off nodes.
#include "graph/branch_switching.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <utility>

#include "frontier/bifurcation.hpp"
#include "graph/singular_sets.hpp"

namespace frontier::graph {

int best_match(const GraphNode& node, const Eigen::VectorXd& direction) {
  int best = -1;
  double best_dot = -2.0;
  for (std::size_t j = 0; j < node.tangents.size(); ++j) {
    const double d = node.tangents[j].dot(direction.normalized());
    if (d > best_dot) best_dot = d, best = static_cast<int>(j);
  }
  return best;
}

// Adds the unit direction d to `directions` unless one within 1e-4 of it is there already.
void insert_direction(std::vector<Eigen::VectorXd>& directions, const Eigen::VectorXd& d) {
  for (const Eigen::VectorXd& e : directions) {
    if (e.dot(d) > 1 - 1e-4) return;
  }
  directions.push_back(d);
}

namespace {

// The tangents at Ub of the branches that leave it towards `exits` (unit directions seen at radius r).
// The direction d(r) = (Y - Ub)/|Y - Ub| of a branch's point Y at distance r is t + r c + O(r²):
// `point(d, r)` finds that point near Ub + r d at radii shrinking by 4, up to `steps` times, and Richardson
// extrapolation of the last two, (4 d(r/4) - d(r)) / 3, is t + O(r²).
// A point whose direction turns by more than kSameBranch (cos 8°) from the last may be on another branch:
// on one branch of curvature κ the chord turns by 3 r κ / 8 from r to r/4, and by a quarter of that at the
// next radius. Such a turn, up to kOtherBranch (cos 18°, radii of curvature down to 1.2 r), is taken when
// the next radius confirms it with a turn at most half as large: a circle of radius 2.5 r around a node turns
// the chord by 0.15 rad, then 0.04.
constexpr double kSameBranch = 0.99;
constexpr double kOtherBranch = 0.95;
std::vector<Eigen::VectorXd> extrapolated_tangents(
    const Eigen::VectorXd& Ub, const std::vector<Eigen::VectorXd>& exits, double r, int steps,
    const std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd&, double)>& point) {
  std::vector<Eigen::VectorXd> tangents;
  for (const Eigen::VectorXd& exit : exits) {
    Eigen::VectorXd d = exit, previous = exit;
    double radius = r, last_turn = 0;
    int refined = 0;
    // The state before a large turn that the next radius has not confirmed yet.
    struct Saved {
      Eigen::VectorXd d, previous;
      int refined;
    };
    std::optional<Saved> unconfirmed;
    for (int j = 0; j < steps; ++j) {
      radius *= 0.25;
      const std::optional<Eigen::VectorXd> Y = point(d, radius);
      if (!Y) break;
      const Eigen::VectorXd next = (*Y - Ub).normalized();
      const double dot = next.dot(d);
      if (dot < kOtherBranch) break;  // keep what was found
      const double turn = std::acos(std::min(1.0, dot));
      if (unconfirmed && turn > 0.5 * last_turn) break;
      unconfirmed.reset();
      if (dot < kSameBranch) unconfirmed = Saved{d, previous, refined};
      previous = d;
      d = next;
      ++refined;
      last_turn = turn;
    }
    if (unconfirmed) {
      d = unconfirmed->d;
      previous = unconfirmed->previous;
      refined = unconfirmed->refined;
    }
    tangents.push_back(refined >= 2 ? Eigen::VectorXd(((4 * d - previous) / 3).normalized()) : d);
  }
  return tangents;
}

}  // namespace

// The directions of the branches leaving the singular point Ub, by the random-perturbation fallback
// (GraphOptions::perturbation_radius). Empty when no perturbed curve leads out.
std::vector<Eigen::VectorXd> perturbed_tangents(const Residual& residual, const Eigen::VectorXd& Ub,
                                                const GraphOptions& options, double* epsilon_used) {
  const Eigen::Index n = Ub.size();
  const double scale = options.branch.anm.scale;
  const double eps = options.branch.anm.tolerance * scale;
  double rho = options.perturbation_radius * scale;
  std::mt19937 random(options.perturbation_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto random_unit = [&](Eigen::Index size) {
    Eigen::VectorXd v(size);
    for (Eigen::Index i = 0; i < size; ++i) v[i] = normal(random);
    return Eigen::VectorXd(v.normalized());
  };
  // ε from the size of R on the sphere of radius rho: small against it, so that the perturbed curves stay
  // close to the true ones where they leave the cube, large against the tolerance.
  // Where R vanishes to a high order at Ub (|R| ~ r^4 at the four lines' crossing of the tests) that level
  // may be below the tolerance: the radius doubles until ε stands well above it.
  double epsilon = 0.0;
  for (int grow = 0; grow <= 4; ++grow, rho *= 2) {
    double level = 0.0;
    for (int i = 0; i < 16; ++i)
      level = std::max(level, residual(Ub + rho * random_unit(n)).lpNorm<Eigen::Infinity>());
    epsilon = 1e-3 * level;
    if (epsilon > 100 * eps) break;
  }
  if (epsilon_used) *epsilon_used = epsilon;
  if (!(epsilon > 100 * eps)) return {};

  BranchOptions inside = options.branch;
  inside.box = Box{Ub.array() - rho, Ub.array() + rho};
  inside.max_patches = 200;
  inside.detect_corank = false;
  inside.on_crossing = nullptr;
  std::vector<Eigen::VectorXd> exits;  // unit directions from Ub to the exits projected back
  for (int trial = 0; trial < options.perturbation_trials; ++trial) {
    const Eigen::VectorXd q = random_unit(n - 1);
    const Eigen::VectorXd offset = random_unit(n);
    for (double sign : {1.0, -1.0}) {
      const Residual perturbed = residual.shifted(sign * epsilon * q);
      // From a point half-way to the cube's surface: at Ub itself J may vanish and Gauss-Newton not move.
      const std::optional<Eigen::VectorXd> start = project(perturbed, Ub + 0.5 * rho * offset, eps);
      if (!start || !inside.box->contains(*start)) continue;
      const std::optional<Eigen::VectorXd> t0 = tangent_at(perturbed.jacobian(*start), Eigen::VectorXd());
      if (!t0) continue;
      for (double direction : {1.0, -1.0}) {
        const Branch b = trace_branch(perturbed, *start, direction * *t0, inside);
        if (b.end != BranchEnd::kLeftBox) continue;
        const std::optional<Eigen::VectorXd> Y = project(residual, b.patches.back().end(), 1e-3 * eps);
        if (!Y || (*Y - Ub).norm() < 0.5 * rho) continue;
        insert_direction(exits, (*Y - Ub).normalized());
      }
    }
  }
  // Newton on the branch across the direction, at each radius.
  return extrapolated_tangents(Ub, exits, rho, 7, [&](const Eigen::VectorXd& d, double r) {
    Eigen::VectorXd P = Ub + r * d;
    return correct(residual, P, d, 1e-3 * eps, 30) ? std::optional<Eigen::VectorXd>(P) : std::nullopt;
  });
}

// The unit tangents at Ub of the curves of R on which the auxiliary unknowns (those that do not move
// options.configuration) keep their values at Ub. Gauss-Newton with minimum-norm steps on R(U) = 0, the
// auxiliary unknowns pinned, and |U - Ub| = r, from points spread over the circle or sphere of the null
// directions that hold them, finds where those curves cross the sphere of radius r; each direction
// (Y - Ub)/r is then refined into a tangent (extrapolated_tangents). Empty where there is no such direction.
std::vector<Eigen::VectorXd> held_tangents(const Residual& residual, const Eigen::VectorXd& Ub,
                                           const GraphOptions& options) {
  const Eigen::Index n = Ub.size();
  const double scale = options.branch.anm.scale;
  const double eps = options.branch.anm.tolerance * scale;
  std::vector<Eigen::Index> auxiliary;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (configuration_motion(options, Ub, Eigen::VectorXd::Unit(n, j), scale).norm() < kStill)
      auxiliary.push_back(j);
  }
  const Eigen::Index a = static_cast<Eigen::Index>(auxiliary.size());
  if (a == 0) return {};
  Eigen::MatrixXd pins = Eigen::MatrixXd::Zero(a, n);
  for (Eigen::Index k = 0; k < a; ++k) pins(k, auxiliary[static_cast<std::size_t>(k)]) = 1.0;
  // The null directions of J that hold the auxiliary unknowns.
  const Eigen::MatrixXd N = null_space(residual.jacobian(Ub));
  const Eigen::JacobiSVD<Eigen::MatrixXd> holds(pins * N, Eigen::ComputeFullV);
  Eigen::Index moving = 0;
  for (Eigen::Index k = 0; k < holds.singularValues().size(); ++k) moving += holds.singularValues()[k] > 1e-7;
  const Eigen::MatrixXd H = N * holds.matrixV().rightCols(N.cols() - moving);
  if (H.cols() == 0) return {};

  // The point of R = 0 with the pins held at distance r from Ub, from the estimate Y.
  auto on_sphere = [&](Eigen::VectorXd Y, double r) -> std::optional<Eigen::VectorXd> {
    const Eigen::Index m = n - 1;
    Eigen::VectorXd G(m + a + 1);
    Eigen::MatrixXd DG(m + a + 1, n);
    for (int it = 0; it < 30; ++it) {
      const Eigen::VectorXd R = residual(Y);
      G.head(m) = R;
      G.segment(m, a) = pins * (Y - Ub);
      G[m + a] = ((Y - Ub).squaredNorm() - r * r) / (2 * r);
      if (!G.allFinite()) return std::nullopt;
      if (R.lpNorm<Eigen::Infinity>() <= 1e-3 * eps && std::fabs(G[m + a]) <= 1e-10 * r) return Y;
      DG.topRows(m) = residual.jacobian(Y);
      DG.middleRows(m, a) = pins;
      DG.row(m + a) = (Y - Ub).transpose() / r;
      Y -= DG.completeOrthogonalDecomposition().solve(G);
    }
    return std::nullopt;
  };

  const double r = options.perturbation_radius * scale;
  std::mt19937 random(options.perturbation_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr int kStartsPerDirection = 12;
  std::vector<Eigen::VectorXd> exits;
  for (Eigen::Index s = 0; s < kStartsPerDirection * H.cols(); ++s) {
    Eigen::VectorXd c(H.cols());
    for (Eigen::Index k = 0; k < c.size(); ++k) c[k] = normal(random);
    const std::optional<Eigen::VectorXd> Y = on_sphere(Ub + r * H * c.normalized(), r);
    if (Y) insert_direction(exits, (*Y - Ub).normalized());
  }
  return extrapolated_tangents(Ub, exits, r, 5, [&](const Eigen::VectorXd& d, double radius) {
    return on_sphere(Ub + radius * d, radius);
  });
}

// Steps off a node tried for its bridge: GraphOptions::start_offset, then shorter by kBridgeShrink each
// time. Where the tangent is exact the bridge leaves the curve by O(offset^4); at a degenerate node its
// tangent may be off by 1e-3 or so, and the bridge leaves it by that much times its length.
constexpr int kBridgeAttempts = 9;
constexpr double kBridgeShrink = 0.3;
// The highest order of the series at the first point of a branch that a lead-in bridge follows back to
// its node.
constexpr int kLeadInSeriesOrder = 8;

// The lead-in off N along t: V is N + offset t corrected onto `system` (the system the branch is traced
// on), and the bridge must hold R, the boundary system, to the tolerance. Two kinds of bridge are tried at
// each offset: the Hermite cubic with N's tangent, and the series at V followed back to N to increasing
// orders (for a tangent at N that is off, as at a degenerate node); the offset shrinks until one holds. Where
// none does, the best is returned: the branch carries its residual, and the graph's figure reports it.
std::optional<LeadIn> lead_in_from_node(const Residual& R, const Residual& system, const Eigen::VectorXd& N,
                                        const Eigen::VectorXd& t, double offset, const AnmOptions& anm) {
  const double eps = anm.tolerance * anm.scale;
  std::optional<LeadIn> best;
  auto keep = [&best](Patch bridge, const Eigen::VectorXd& V, const Eigen::VectorXd& tV) {
    if (best && bridge.residual_max >= best->bridge.residual_max) return;
    bridge.kind = Patch::Kind::kBridge;
    best = LeadIn{std::move(bridge), V, tV};
  };
  for (int attempt = 0; attempt < kBridgeAttempts; ++attempt, offset *= kBridgeShrink) {
    Eigen::VectorXd V = N + offset * t;
    // Where J is near singular the correction may converge far away, on another part of the set.
    if (!correct(system, V, t, eps) || (V - N).norm() > 2 * offset) continue;
    const std::optional<Eigen::VectorXd> tV = tangent_at(system.jacobian(V), t);
    if (!tV) continue;
    keep(hermite_bridge(R, N, t, V, *tV), V, *tV);
    if (best->bridge.residual_max <= eps) return best;
    try {
      // Low orders first: the series at V may not converge as far as N, which is a singular point.
      const Patch series = compute_patch(system, V, -*tV, anm);
      if ((N - V).dot(series.tangent()) <= 0) continue;
      for (int order = 2; order <= std::min(series.order(), kLeadInSeriesOrder); ++order) {
        keep(bridge_from_point(R, N, series, order), V, *tV);
        if (best->bridge.residual_max <= eps) return best;
      }
    } catch (const std::runtime_error&) {
      continue;  // J singular at V: no series there
    }
  }
  return best;
}

}  // namespace frontier::graph
