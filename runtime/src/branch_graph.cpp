// Graph exploration: a work queue of starts over bifurcation points and seeds.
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

// Distance from U to the nearest point of a branch, where it is below `limit` (infinity otherwise).
double distance_to(const Branch& branch, const Eigen::VectorXd& U, double limit) {
  double best = std::numeric_limits<double>::infinity();
  for (const Patch& p : branch.patches) {
    // A patch whose every point is farther than the limit, or than the best distance so far, cannot
    // improve it: the closest-point search, the costly part, is only run on patches that might.
    if ((p.coefficients.col(0) - U).norm() - p.reach() >= std::min(best, limit)) continue;
    best = std::min(best, (p.at(p.closest_parameter(U, 0.0, p.a_max, 16)) - U).norm());
  }
  return best <= limit ? best : std::numeric_limits<double>::infinity();
}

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
                   const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& identity) {
    std::vector<int> pieces(branch.patches.size());
    Eigen::Index count = branch.patches.empty() ? 0 : 1;
    for (std::size_t i = 0; i < branch.patches.size(); ++i) {
      pieces[i] = std::max(1, static_cast<int>(std::ceil(branch.patch_length(i) / spacing)));
      count += pieces[i];
    }
    Eigen::VectorXd U(branch.patches.empty() ? 0 : branch.patches.front().coefficients.rows());
    Eigen::Index column = 0;
    auto add = [&](const Eigen::VectorXd& id) {
      if (column == 0) points.resize(id.size(), count);
      points.col(column++) = id;
    };
    for (std::size_t i = 0; i < branch.patches.size(); ++i) {
      const Patch& p = branch.patches[i];
      for (int j = 0; j < pieces[i]; ++j) {
        p.evaluate(p.a_max * j / pieces[i], U.data());
        add(identity(U));
      }
    }
    if (!branch.patches.empty()) {
      branch.patches.back().evaluate(branch.patches.back().a_max, U.data());
      add(identity(U));
    }
    const Eigen::Index n = points.cols();
    for (Eigen::Index c = 0; c + 1 < n; c += kChunk) {
      const Eigen::Index last = std::min(n - 1, c + kChunk);
      const Eigen::VectorXd center = points.middleCols(c, last - c + 1).rowwise().mean();
      const double radius =
          (points.middleCols(c, last - c + 1).colwise() - center).colwise().norm().maxCoeff();
      centers.push_back(center);
      radii.push_back(radius);
    }
  }

  // True when x is within `distance` of a segment.
  bool near(const Eigen::VectorXd& x, double distance) const {
    if (points.cols() == 0) return false;
    if (points.cols() == 1) return (points.col(0) - x).norm() <= distance;
    for (std::size_t c = 0; c < centers.size(); ++c) {
      if ((x - centers[c]).norm() > radii[c] + distance) continue;
      const Eigen::Index first = static_cast<Eigen::Index>(c) * kChunk,
                         last = std::min(points.cols() - 1, first + kChunk);
      const Eigen::Index dim = points.rows();
      for (Eigen::Index i = first; i < last; ++i) {
        // The closest point of the segment P Q to x, without temporaries: this loop runs for every probe.
        const double* P = points.col(i).data();
        const double* Q = points.col(i + 1).data();
        double len2 = 0.0, along = 0.0;
        for (Eigen::Index r = 0; r < dim; ++r) {
          len2 += (Q[r] - P[r]) * (Q[r] - P[r]);
          along += (x[r] - P[r]) * (Q[r] - P[r]);
        }
        const double t = len2 > 0 ? std::clamp(along / len2, 0.0, 1.0) : 0.0;
        double d2 = 0.0;
        for (Eigen::Index r = 0; r < dim; ++r) {
          const double e = P[r] + t * (Q[r] - P[r]) - x[r];
          d2 += e * e;
        }
        if (d2 <= distance * distance) return true;
      }
    }
    return false;
  }
};

// True when every probe of a candidate branch lies on `existing` within `distance`. The middle is tried
// first: a branch that is not a duplicate nearly always fails there.
bool same_identity(const std::vector<Eigen::VectorXd>& probes, const IdentityPolyline& existing,
                   double distance) {
  if (probes.empty() || !existing.near(probes[probes.size() / 2], distance)) return false;
  for (const Eigen::VectorXd& x : probes) {
    if (!existing.near(x, distance)) return false;
  }
  return true;
}

// Identity comparison: kept branches as polylines at this spacing (chord error ~ spacing² κ / 8), candidates
// probed at a coarser one, and the distance under which a probe lies on a kept branch; all times the scale.
constexpr double kIdentitySpacing = 0.005;
constexpr double kIdentityProbeSpacing = 0.05;
constexpr double kIdentityDistance = 1e-4;

std::string scientific(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", x);
  return text;
}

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

// The tangents at Ub of the branches that leave it towards `exits` (unit directions seen at radius r).
// The direction d(r) = (Y - Ub)/|Y - Ub| of a branch's point Y at distance r is t + r c + O(r²):
// `point(d, r)` finds that point near Ub + r d at radii shrinking by 4, up to `steps` times, and Richardson
// extrapolation of the last two, (4 d(r/4) - d(r)) / 3, is t + O(r²).
// A point whose direction turns by more than kSameBranch (cos 8°) from the last may be on another branch:
// on one branch of curvature κ the chord turns by 3 r κ / 8 from r to r/4, and by a quarter of that at the
// next radius. Such a turn, up to kOtherBranch (cos 18°, radii of curvature down to 1.2 r), is taken when
// the next radius confirms it with a turn at most half as large. A slice near the Orthoglide's poles needs
// that: circles of radius 0.024 around nodes probed at 0.0095, whose chord turns by 0.15 rad, then 0.04.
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

// How fast the configuration moves along the unit direction t at U: a difference quotient over the first
// step away from a node. Below kStill the direction moves only the auxiliary unknowns.
constexpr double kStill = 1e-3;
// How far above the corrector's tolerance R may be on a branch of a pinned system (sheet_system below).
constexpr double kPinnedSlack = kPinnedResidualSlack;
// A degenerate node is refined to this residual (times the scale), and moved only this far (times the
// scale): farther, Gauss-Newton went to another point.
constexpr double kRefinedResidual = 1e-12;
constexpr double kRefinedDistance = 1e-3;
// Steps off a node tried for its bridge: GraphOptions::start_offset, then shorter by kBridgeShrink each
// time. Where the tangent is exact the bridge leaves the curve by O(offset^4); at a degenerate node its
// tangent may be off by 1e-3 or so, and the bridge leaves it by that much times its length.
constexpr int kBridgeAttempts = 9;
constexpr double kBridgeShrink = 0.3;
// The highest order of the series at the first point of a branch that a lead-in bridge follows back to
// its node.
constexpr int kLeadInSeriesOrder = 8;
// The bridge off a node N along t to the first point V of its branch, and the branch's tangent there.
struct LeadIn {
  Patch bridge;
  Eigen::VectorXd V, tV;
};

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

Eigen::VectorXd configuration_motion(const GraphOptions& options, const Eigen::VectorXd& U,
                                     const Eigen::VectorXd& t, double scale) {
  const double h = options.start_offset * scale;
  return (options.configuration(U + h * t) - options.configuration(U)) / h;
}

// The null space of a Jacobian (n - 1 rows, or more with equations added), as orthonormal columns: singular
// values below 1e-7 of the largest (or of 1) count as zero.
// From J's SVD (with the full V), where the caller needs the SVD as well.
Eigen::MatrixXd null_space(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd) {
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double small = 1e-7 * std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma[i] > small ? 1 : 0;
  return svd.matrixV().rightCols(svd.cols() - rank);
}
Eigen::MatrixXd null_space(const Eigen::MatrixXd& J) {
  return null_space(Eigen::JacobiSVD<Eigen::MatrixXd>(J, Eigen::ComputeFullV));
}

// On a surface of solutions the null directions of J other than the one of the curve of configurations
// move only ξ; near a degenerate node the null space computed is tilted towards the configuration by up to
// the distance to it (0.5 % one offset away from a node where a leg is also at its limit and orthogonal).
// Any direction across the curve pins the system as well, so the tilt is allowed up to this.
constexpr double kSheetMotion = 1e-2;

// A column of J below this (relative to the largest singular value, or to 1) is zero: the coordinate sits
// at a multiple root (held_coordinates below).
constexpr double kZeroColumn = 1e-8;
// The gradient of a derivative ∂R_i/∂U_j beyond J's rows below this (relative as above) is zero.
constexpr double kFoldGradient = 1e-3;
// The step of the central difference that gives a fold's equation (Residual::Fold), times the scale.
constexpr double kFoldStep = 1e-4;

// The coordinates of the configuration that every equation ignores at U to first order (their columns of J
// vanish), and what holds each on the curve through U. Two cases:
// - a double root that the curve moves along: some ∂R_i/∂U_j has a non-zero second derivative in U_j and a
//   gradient beyond the rows of J and e_j, so that its equation gives U_j from the other unknowns. On the
//   Orthoglide's plane x = y legs x and y are orthogonal to their axes on one curve (their two cylinders
//   meet the plane in it), and the two roots of each leg's joint meet all along it: ∂R_i/∂U_j = 0 joins
//   the system (a fold, Residual::Fold);
// - a root that stays put: a joint at its limit, where the derivative's gradient lies along e_j alone (a
//   double root at the limit: θ stationary in v), or vanishes (a triple root, where the leg is also
//   orthogonal to its axis at the limit: ρ - z and cos v vanish together, and R is flat in v to third
//   order along a whole curve of configurations). The coordinate is pinned.
// Either way J is rank deficient all along the curve and the system with them is regular. ξ's coordinates
// are left to the manifold's own logic (sheet_system).
struct HeldCoordinates {
  Eigen::MatrixXd pins;               // n x k, unit columns: the coordinates that stay put
  std::vector<Residual::Fold> folds;  // the derivatives that join the system
  Eigen::MatrixXd fold_rows;          // their gradients at U, one row each (0 x n without folds)
};
// `svd` is J's, with the full V.
HeldCoordinates held_coordinates(const Residual& residual, const Eigen::MatrixXd& J,
                                 const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const GraphOptions& options,
                                 const Eigen::VectorXd& U, double scale) {
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double big = std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  // An orthonormal basis of J's rows, to which each fold's gradient adds one.
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma[rank] > kZeroColumn * big) ++rank;
  Eigen::MatrixXd rows = svd.matrixV().leftCols(rank);
  HeldCoordinates held;
  held.fold_rows.resize(0, J.cols());
  std::vector<Eigen::Index> pinned;
  const double h = kFoldStep * scale;
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(J.cols(), j);
    if (J.col(j).norm() > kZeroColumn * big || configuration_motion(options, U, e, scale).norm() < kStill)
      continue;
    // Row i of D is the gradient of ∂R_i/∂U_j.
    const Eigen::MatrixXd D = (residual.jacobian(U + h * e) - residual.jacobian(U - h * e)) / (2 * h);
    // e_j across the basis: a gradient along it and the rows alone only holds U_j where it is.
    Eigen::VectorXd q = e - rows * (rows.transpose() * e);
    q = q.norm() > 1e-12 ? Eigen::VectorXd(q.normalized()) : Eigen::VectorXd(Eigen::VectorXd::Zero(e.size()));
    Eigen::Index best = -1;
    double largest = kFoldGradient * big;
    Eigen::VectorXd best_across;  // the best gradient's part across J's rows (and the folds' so far)
    for (Eigen::Index i = 0; i < D.rows(); ++i) {
      if (std::fabs(D(i, j)) <= kFoldGradient * big) continue;  // no double root in U_j
      const Eigen::VectorXd g = D.row(i).transpose();
      Eigen::VectorXd across = g - rows * (rows.transpose() * g);
      const double beyond = (across - q * q.dot(across)).norm();
      if (beyond > largest) {
        largest = beyond;
        best = i;
        best_across = std::move(across);
      }
    }
    if (best < 0) {
      pinned.push_back(j);
      continue;
    }
    held.folds.push_back(Residual::Fold{static_cast<int>(best), static_cast<int>(j), h});
    held.fold_rows.conservativeResize(held.fold_rows.rows() + 1, Eigen::NoChange);
    held.fold_rows.bottomRows(1) = D.row(best);
    rows.conservativeResize(Eigen::NoChange, rows.cols() + 1);
    rows.rightCols(1) = best_across.normalized();
  }
  held.pins = Eigen::MatrixXd::Zero(J.cols(), static_cast<Eigen::Index>(pinned.size()));
  for (std::size_t k = 0; k < pinned.size(); ++k) held.pins(pinned[k], static_cast<Eigen::Index>(k)) = 1.0;
  return held;
}

// Where the solutions through U are not a regular curve of R, the system that traces its curve through U
// regularly: R with the directions that fix the position on the solution set pinned, and derivatives of R
// added as equations (Residual::pinned). Two cases, which may come together:
// - a curve of singular points: coordinates of the configuration held at a multiple root, pinned where the
//   root stays put and by the derivative of their equation where it moves (held_coordinates); the
//   solutions there are that curve alone, and J is rank deficient all along it;
// - a manifold of solutions (J of rank n - 1 - p, p >= 1 once the held coordinates are set aside) on which
//   exactly one null direction moves the configuration and the other p move only the auxiliary unknowns (ξ
//   free along a whole curve of configurations: on a circle where two legs of a mechanism sit at their
//   limits on one sphere, p = 1; on a sphere where three do, p = 2). Its curves through U are the curve of
//   configurations with ξ held (`turn_xi` false: the p directions of ξ pinned), or on a surface (p = 1) the
//   circle of ξ at the configuration held (`turn_xi` true).
// R alone has no tangent there and its corrections are singular; these systems are regular there. nullopt
// where U is no such point. The pinned coordinates keep their values at `held_at`: U itself, or for a
// branch stepping off a node, the node. R is flat in them (a multiple root), so the point U projected one
// step away has them off the node's by up to the square root of the tolerance; held at U's values, a
// closed curve through the node would miss it by that much and never close.
std::optional<Residual> sheet_system(const Residual& residual, const GraphOptions& options,
                                     const Eigen::VectorXd& U, double scale, bool turn_xi,
                                     const Eigen::VectorXd& held_at) {
  const Eigen::MatrixXd J = residual.jacobian(U);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  if (null_space(svd).cols() < 2) return std::nullopt;
  const HeldCoordinates held = held_coordinates(residual, J, svd, options, U, scale);
  const Eigen::MatrixXd& Z = held.pins;
  const Eigen::Index f = static_cast<Eigen::Index>(held.folds.size());
  // The null directions of J with the folds' gradients, across the held coordinates.
  Eigen::MatrixXd JF(J.rows() + f, J.cols());
  JF.topRows(J.rows()) = J;
  JF.bottomRows(f) = held.fold_rows;
  const Eigen::MatrixXd N0 = null_space(JF);
  Eigen::MatrixXd N = N0 - Z * (Z.transpose() * N0);
  if (Z.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> rest(N, Eigen::ComputeThinU);
    Eigen::Index k = 0;
    while (k < rest.singularValues().size() && rest.singularValues()[k] > 0.5) ++k;
    N = rest.matrixU().leftCols(k);
  }
  const Eigen::Index p = N.cols() - 1;
  if (p < 0 || (turn_xi && p != 1) || (p == 0 && Z.cols() == 0 && f == 0)) return std::nullopt;
  Eigen::MatrixXd W = Z;
  if (p >= 1) {
    Eigen::MatrixXd M(options.configuration(U).size(), N.cols());
    for (Eigen::Index k = 0; k < N.cols(); ++k) M.col(k) = configuration_motion(options, U, N.col(k), scale);
    Eigen::JacobiSVD<Eigen::MatrixXd> moved(M, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = moved.singularValues();
    if (sigma[0] < kStill || (sigma.size() > 1 && sigma[1] >= kSheetMotion)) return std::nullopt;
    const Eigen::MatrixXd sheet = turn_xi ? Eigen::MatrixXd(N * moved.matrixV().col(0))
                                          : Eigen::MatrixXd(N * moved.matrixV().rightCols(p));
    W.conservativeResize(Eigen::NoChange, Z.cols() + sheet.cols());
    W.rightCols(sheet.cols()) = sheet;
  }
  Eigen::MatrixXd A(JF.rows() + W.cols(), J.cols());
  A.topRows(JF.rows()) = JF;
  A.bottomRows(W.cols()) = W.transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> range(A, Eigen::ComputeFullU);
  const Eigen::VectorXd U0 = U + Z * (Z.transpose() * (held_at - U));
  return residual.pinned(W, U0, range.matrixU().leftCols(J.rows()), held.folds);
}

// Below this singular value (relative to the largest, or to 1) a start is taken to be near a singular set.
constexpr double kNearlySingular = 1e-5;

// How many singular values of J are below kNearlySingular (relative to the largest, or to 1).
int nearly_singular(const Eigen::MatrixXd& J) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double big = std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  int count = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) count += sigma[k] <= kNearlySingular * big ? 1 : 0;
  return count;
}

// Whether R vanishes to eps all along the segment from U to P (at seven points between them): P is on the
// same flat stretch of the solution set as U, not on another part of it.
bool flat_between(const Residual& residual, const Eigen::VectorXd& U, const Eigen::VectorXd& P, double eps) {
  constexpr int kProbes = 8;
  for (int k = 1; k < kProbes; ++k) {
    if (residual(U + (P - U) * (static_cast<double>(k) / kProbes)).lpNorm<Eigen::Infinity>() > eps)
      return false;
  }
  return true;
}

// Whether the point P that Gauss-Newton reached from U, read there as of co-rank `corank`, is U itself,
// refined: within kRefinedDistance, or farther, up to kFlatDistance, where P's co-rank exceeds the one read
// at U by two or more and R vanishes to the tolerance all along the segment between them. The co-rank read
// at an estimate is commonly one short; far short, and that far off, it is where R is flat to high order
// around a more degenerate point: where every leg of the Orthoglide is at a limit (the pole of its
// workspace), R is quartic in the joints, and a point solving R to 1e-10 sits up to 4e-3 off it in v.
constexpr double kFlatDistance = 1e-2;
bool same_point(const Residual& residual, const Eigen::VectorXd& U, int corank, const Eigen::VectorXd& P,
                double eps, double scale) {
  const double d = (P - U).norm();
  if (d <= kRefinedDistance * scale) return true;
  return d <= kFlatDistance * scale && nearly_singular(residual.jacobian(P)) >= corank + 2 &&
         flat_between(residual, U, P, eps);
}

// Whether P is inside the graph's box, where there is one: a point that a refinement reached may not be, a
// way from where it began.
bool inside_box(const GraphOptions& options, const Eigen::VectorXd& P) {
  return !options.branch.box || options.branch.box->contains(P);
}

// A start found by sampling near a curve of singular points solves R to the tolerance some way off it (R is
// flat across such a curve to high order: at 1e-10, v within 5e-4 of a limit), where J is merely ill
// conditioned. Gauss-Newton on the extended system of each co-rank up to the one seen there moves it onto
// the set, where the held coordinates are exact; the points reached, nearest configuration first. They may
// lie some way along the set, which for a start is no loss: they are on the solution set all the same,
// as long as they are inside the box (one outside would fail at once, or leave it). Empty where J is not
// nearly singular.
std::vector<Eigen::VectorXd> onto_singular_set(const Residual& residual, const Eigen::VectorXd& U,
                                               double scale, const GraphOptions& options) {
  std::vector<std::pair<double, Eigen::VectorXd>> reached;
  for (int c = nearly_singular(residual.jacobian(U)); c >= 1; --c) {
    std::optional<Eigen::VectorXd> P = refine_singular_point(residual, U, c, kRefinedResidual * scale);
    if (P && inside_box(options, *P)) {
      reached.emplace_back((options.configuration(*P) - options.configuration(U)).norm(), std::move(*P));
    }
  }
  std::stable_sort(reached.begin(), reached.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::VectorXd> points;
  for (auto& r : reached) points.push_back(std::move(r.second));
  return points;
}

// A start on a pinned system: the system, the point and its tangent.
struct PinnedStart {
  Residual system;
  Eigen::VectorXd U, t;
};

// The first of `points` where R has a pinned system (sheet_system, ξ held) with a tangent, the tangent
// oriented along `direction`; nullopt where none has.
std::optional<PinnedStart> pinned_start(const Residual& residual, const GraphOptions& options,
                                        const std::vector<Eigen::VectorXd>& points,
                                        const Eigen::VectorXd& direction, double scale) {
  for (const Eigen::VectorXd& P : points) {
    std::optional<Residual> system = sheet_system(residual, options, P, scale, false, P);
    if (!system) continue;
    if (const std::optional<Eigen::VectorXd> t = tangent_at(system->jacobian(P), direction))
      return PinnedStart{std::move(*system), P, *t};
  }
  return std::nullopt;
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

}  // namespace

BranchGraph explore(const Residual& residual, const std::vector<Seed>& seeds, const GraphOptions& options) {
  BranchGraph graph;
  const double scale = options.branch.anm.scale;
  const double eps = options.branch.anm.tolerance * scale;
  struct Start {
    int node = -1, tangent = -1;
    Eigen::VectorXd U, t;
    bool reverse_of_seed = false;
  };
  std::deque<Start> queue;
  std::vector<IdentityPolyline> identities;  // of every kept branch, when options.identity is set
  for (const Seed& s : seeds) queue.push_back(Start{-1, -1, s.U, s.tangent, false});

  // With options.configuration: the nodes at one configuration, taken together. On a surface of solutions
  // where ξ is free along a whole curve of configurations (two legs of a mechanism at their limits on one
  // sphere), every point of that curve is a node for every ξ, and the same physical curve leaves each of
  // them. A start is therefore one (configuration, direction of the configuration's motion), not one
  // (node, tangent): a direction already followed from or through a configuration is not followed again,
  // and on such a surface the tangents that move only ξ are followed from one node of each configuration,
  // each to its first node. A circle of ξ at an isolated configuration is traced whole (below).
  struct ConfigurationVisit {
    Eigen::VectorXd c;
    std::vector<Eigen::VectorXd> directions;  // unit motions of the configuration, followed or arrived
    int auxiliary_from = -1;                  // the node whose ξ-only tangents were followed
  };
  std::vector<ConfigurationVisit> visits;
  auto visit_at = [&](const Eigen::VectorXd& U) {
    const Eigen::VectorXd c = options.configuration(U);
    for (std::size_t k = 0; k < visits.size(); ++k) {
      if ((visits[k].c - c).norm() <= options.node_distance * scale) return k;
    }
    visits.push_back(ConfigurationVisit{c, {}, -1});
    return visits.size() - 1;
  };
  // Registers the motion m at the configuration of visit k; false when that direction was there already.
  constexpr double kSameDirection = 1e-4;
  auto claim = [&](std::size_t k, const Eigen::VectorXd& m) {
    const Eigen::VectorXd d = m.normalized();
    for (const Eigen::VectorXd& e : visits[k].directions) {
      if ((e - d).norm() <= kSameDirection) return false;
    }
    visits[k].directions.push_back(d);
    return true;
  };

  auto find_node = [&](const Eigen::VectorXd& U) {
    for (std::size_t k = 0; k < graph.nodes.size(); ++k) {
      if ((graph.nodes[k].U - U).norm() <= options.node_distance * scale) return static_cast<int>(k);
    }
    return -1;
  };
  auto add_node = [&](const Eigen::VectorXd& located) {
    // A crossing is located on the branch's patches, to their tolerance; at a degenerate point that can
    // leave |R| a few times the tolerance, and every bridge off the node would inherit it. Minimum-norm
    // Gauss-Newton (which a singular J does not stop) brings it back to rounding level.
    Eigen::VectorXd U = located;
    if (residual(U).lpNorm<Eigen::Infinity>() > 0.1 * eps) {
      if (const std::optional<Eigen::VectorXd> P = project(residual, U, 1e-3 * eps)) {
        if ((*P - U).norm() <= options.node_distance * scale) U = *P;
      }
    }
    BifurcationAnalysis analysis = analyse_bifurcation(residual, U);
    // A degenerate point is located on the curve only to about the square root of the tolerance (J
    // vanishes there to first order). Tangents computed that far from it are those of a nearby regular
    // point, and where a surface of solutions passes through it a configuration off by that much is not
    // on the surface: Gauss-Newton on the extended system of its co-rank, or of more (the co-rank read at
    // an estimate can be short: by one, or by as many as the singular values that are merely small, where
    // R is flat to high order), brings it to the point itself, which may be a node found already from
    // another branch. A point read as co-rank 1 or 0 with several small singular values is refined too.
    const int nearly = nearly_singular(residual.jacobian(U));
    if (analysis.corank >= 2 || nearly >= 2) {
      for (int c = std::max(analysis.corank + 1, nearly); c >= std::max(analysis.corank, 2); --c) {
        const std::optional<Eigen::VectorXd> P =
            refine_singular_point(residual, U, c, kRefinedResidual * scale);
        if (!P || !inside_box(options, *P) || !same_point(residual, U, analysis.corank, *P, eps, scale))
          continue;
        U = *P;
        if (const int k = find_node(U); k >= 0) return k;
        analysis = analyse_bifurcation(residual, U);
        break;
      }
    }
    GraphNode node;
    node.U = U;
    node.corank = analysis.corank;
    node.tangents = analysis.tangents;
    node.type = analysis.corank >= 2 ? NodeType::kDegenerate : NodeType::kBifurcation;
    // Where a manifold of solutions passes through the node (ξ free on it), the bifurcation equations
    // hold along the whole of its tangent space and say nothing of its curves. The ones that matter hold
    // ξ still (the manifold's curves of configurations, and curves that leave it with ξ as it is): they
    // are the curves of R with ξ pinned at the node's, found where they cross a small sphere around it.
    if (analysis.continuum.cols() > 0 && options.configuration) {
      for (const Eigen::VectorXd& t : held_tangents(residual, U, options)) insert_direction(node.tangents, t);
    }
    const int id = static_cast<int>(graph.nodes.size());
    if (analysis.corank >= 1 && (node.tangents.empty() || options.force_perturbation)) {
      double epsilon = 0.0;
      node.tangents = perturbed_tangents(residual, U, options, &epsilon);
      node.perturbation_used = true;
      graph.notes.push_back(
          "node " + std::to_string(id) + " (co-rank " + std::to_string(node.corank) + "): " +
          (options.force_perturbation && !analysis.tangents.empty()
               ? std::string("the bifurcation equation's tangents set aside (option)")
               : std::string("no branch tangents from the bifurcation equation")) +
          "; " + std::to_string(node.tangents.size()) +
          " found by the random-perturbation fallback (epsilon = " + scientific(epsilon) + ")");
    }
    node.traced.assign(node.tangents.size(), false);
    if (node.tangents.empty()) {
      graph.notes.push_back(
          "node " + std::to_string(id) + " (co-rank " + std::to_string(node.corank) +
          "): no branch tangents from the bifurcation equation; only the branches that pass "
          "through it are followed");
    }
    // A node with the physical identity of one already found is its mirror (for a mechanism: the same
    // configuration with -ξ): every branch through it mirrors one through the original, which is followed.
    if (options.identity) {
      const Eigen::VectorXd id_U = options.identity(U);
      for (std::size_t k = 0; k < graph.nodes.size() && node.mirror_of < 0; ++k) {
        if (graph.nodes[k].mirror_of < 0 &&
            (options.identity(graph.nodes[k].U) - id_U).norm() <= options.node_distance * scale) {
          node.mirror_of = static_cast<int>(k);
          node.traced.assign(node.tangents.size(), true);
        }
      }
    }
    // Where ξ is free on a sphere of dimension two or more at one configuration (three legs of a mechanism
    // singular at once), the solutions there are a surface, not curves: every point of it is singular, and
    // branches that only turn ξ would cross one another without end. There the null space of J holds two
    // or more directions that leave the configuration where it is; the tangents along which only the
    // auxiliary unknowns move are then not followed.
    if (options.configuration && node.mirror_of < 0) {
      const Eigen::VectorXd c = options.configuration(U);
      auto moves = [&](const Eigen::VectorXd& t) { return configuration_motion(options, U, t, scale); };
      const Eigen::MatrixXd N = null_space(residual.jacobian(U));
      const Eigen::Index nullity = N.cols();
      Eigen::MatrixXd M(c.size(), nullity);
      for (Eigen::Index k = 0; k < nullity; ++k) M.col(k) = moves(N.col(k));
      Eigen::JacobiSVD<Eigen::MatrixXd> moved(M);
      Eigen::Index rank = 0;
      for (Eigen::Index i = 0; i < moved.singularValues().size(); ++i)
        rank += moved.singularValues()[i] > 1e-3 ? 1 : 0;
      if (nullity - rank >= 2) {
        node.on_surface = true;
        int skipped = 0;
        for (std::size_t j = 0; j < node.tangents.size(); ++j) {
          if (moves(node.tangents[j]).norm() < kStill) {
            node.traced[j] = true;
            ++skipped;
          }
        }
        if (skipped > 0) {
          graph.notes.push_back("node " + std::to_string(id) + ": the auxiliary unknowns are free on a " +
                                "surface at this configuration; " + std::to_string(skipped) +
                                " directions that move only them are not followed");
        }
      }
    }
    graph.nodes.push_back(node);
    for (std::size_t j = 0; node.mirror_of < 0 && j < graph.nodes.back().tangents.size(); ++j) {
      if (graph.nodes.back().traced[j]) continue;
      queue.push_back(Start{id, static_cast<int>(j), U, graph.nodes.back().tangents[j], false});
    }
    return id;
  };

  // Whether a seed lies on a branch traced already.
  auto on_a_branch = [&](const Eigen::VectorXd& P) {
    for (const Branch& b : graph.branches) {
      if (distance_to(b, P, 1e3 * eps) <= 1e3 * eps) return true;
    }
    return false;
  };

  int seeds_outside = 0;  // seeds outside the box, not started
  while (!queue.empty()) {
    if (static_cast<int>(graph.branches.size()) >= options.max_branches ||
        static_cast<int>(graph.nodes.size()) >= options.max_nodes) {
      graph.stopped = "stopped at the " +
                      (static_cast<int>(graph.branches.size()) >= options.max_branches
                           ? "branch limit (" + std::to_string(options.max_branches) + ")"
                           : "node limit (" + std::to_string(options.max_nodes) + ")") +
                      " with " + std::to_string(queue.size()) + " starts left in the queue";
      graph.notes.push_back(graph.stopped);
      break;
    }
    const Start start = queue.front();
    queue.pop_front();
    if (start.node >= 0) {
      GraphNode& node = graph.nodes[static_cast<std::size_t>(start.node)];
      if (node.traced[static_cast<std::size_t>(start.tangent)]) continue;
      node.traced[static_cast<std::size_t>(start.tangent)] = true;
    } else if (!start.reverse_of_seed && on_a_branch(start.U)) {
      continue;
    } else if (!inside_box(options, start.U)) {
      // A branch from it would leave the box at once; at a singular point it would fail first instead.
      ++seeds_outside;
      continue;
    }

    // From a node, step off it along the tangent and bridge the step.
    Eigen::VectorXd U = start.U;
    Eigen::VectorXd t = start.t.normalized();
    Patch lead_in;
    const bool from_node = start.node >= 0;
    std::optional<Residual> sheet;  // the pinned system, where this start lies on a surface of solutions
    // A seed on a curve of singular points, or on a surface of solutions, is moved onto it and followed on
    // the pinned system; its tangent from R alone was any null direction.
    if (!from_node && options.configuration) {
      if (std::optional<PinnedStart> on = pinned_start(
              residual, options, onto_singular_set(residual, start.U, scale, options), t, scale)) {
        sheet = std::move(on->system);
        U = on->U;
        t = on->t;
      }
      if (sheet && !start.reverse_of_seed && on_a_branch(U)) continue;
    }
    bool xi_only = false;         // this start moves only ξ
    bool auxiliary_only = false;  // ... from a seed, or on a sheet (below): it ends at its first node
    std::size_t visit = 0;
    if (options.configuration) {
      const Eigen::VectorXd m = configuration_motion(options, U, t, scale);
      visit = visit_at(U);
      xi_only = m.norm() < kStill;
      if (!xi_only && from_node && !claim(visit, m)) continue;
      auxiliary_only = xi_only && !from_node;
    }
    if (from_node) {
      double offset = options.start_offset * scale;
      if (options.configuration) {
        if (const std::optional<Eigen::VectorXd> P = project(residual, start.U + offset * t, eps)) {
          sheet = sheet_system(residual, options, *P, scale, xi_only, start.U);
        }
      }
      // A circle of ξ at a configuration that is a point of its own (the joints of an arm all at their
      // limits: R_v = 0 there, and every unit ξ solves) is a curve like any other, traced whole through
      // its nodes. Where ξ is free along a whole curve of configurations (a sheet), there is such a circle
      // at every configuration of the curve and every crossing would start more: there the tangents that
      // move only ξ are followed from one node of the configuration, each to its first node.
      if (xi_only && sheet) {
        auxiliary_only = true;
        if (visits[visit].auxiliary_from >= 0 && visits[visit].auxiliary_from != start.node) continue;
        visits[visit].auxiliary_from = start.node;
      }
      const Residual& system = sheet ? *sheet : residual;
      std::optional<LeadIn> off = lead_in_from_node(residual, system, start.U, t, offset, options.branch.anm);
      if (!off) {
        graph.notes.push_back("could not leave node " + std::to_string(start.node) +
                              " along one of its tangents");
        continue;
      }
      U = std::move(off->V);
      lead_in = std::move(off->bridge);
      t = std::move(off->tV);
    }

    std::vector<std::pair<int, double>> met;  // node ids and arclengths of the crossings
    double s_offset = 0.0;                    // arclength of the branch before the part being traced (below)
    // The pinned system has solutions past the end of the surface, where R no longer vanishes: its
    // crossings there are no nodes, and its branch is cut before the first patch that leaves R = 0.
    auto solves_R = [&](const Eigen::VectorXd& P) {
      return residual(P).lpNorm<Eigen::Infinity>() <= kPinnedSlack * eps;
    };
    BranchOptions branch_options = options.branch;
    branch_options.identity = options.identity;
    branch_options.on_crossing = [&](const Crossing& c) {
      if (sheet && !solves_R(c.U)) return false;
      int k = find_node(c.U);
      if (k < 0) k = add_node(c.U);
      met.emplace_back(k, s_offset + c.s);
      GraphNode& node = graph.nodes[static_cast<std::size_t>(k)];
      if (options.configuration) {
        if (auxiliary_only) return false;
        const Eigen::VectorXd m = configuration_motion(options, c.U, c.tangent, scale);
        if (m.norm() >= kStill) {
          const std::size_t v = visit_at(c.U);
          claim(v, m);
          claim(v, -m);
        }
      }
      if (node.tangents.empty()) return true;
      const int out = best_match(node, c.tangent), in = best_match(node, -c.tangent);
      const bool already = node.traced[static_cast<std::size_t>(out)];
      node.traced[static_cast<std::size_t>(out)] = true;
      node.traced[static_cast<std::size_t>(in)] = true;
      return !already;
    };
    // A crossing is a node already found when the piece passes through a simple bifurcation node inside
    // its range (where the determinant changes sign). Not a degenerate node, whose determinant need not
    // change sign, nor one at an end of the piece (the node the branch leaves): the sign change may come
    // from another point of the piece, which is then located.
    branch_options.known_point = [&](const Patch& piece, double lo,
                                     double hi) -> std::optional<Eigen::VectorXd> {
      const double near = options.node_distance * scale;
      const double margin = 1e-3 * (hi - lo);
      for (const GraphNode& node : graph.nodes) {
        if (node.corank != 1 || (node.U - piece.start()).norm() - piece.reach() > near) continue;
        const double a = piece.closest_parameter(node.U, lo, hi);
        if (a > lo + margin && a < hi - margin && (piece.at(a) - node.U).norm() <= near) return node.U;
      }
      return std::nullopt;
    };
    Branch branch =
        trace_branch(sheet ? *sheet : residual, U, t, branch_options, from_node ? &lead_in : nullptr);
    // A branch traced on R that runs onto a surface of solutions, or onto a curve of singular points, fails
    // there once the ANM series no longer hold: its corrections are singular, and R is flat across such a
    // set, so the branch drifts off it by up to the square root of the tolerance. Its last point, as it is
    // or refined onto the set (a short bridge joins them), is then such a point, and the branch goes on
    // from there on the pinned system. A branch on a pinned system fails the same way where the set's
    // kind changes under it (a joint that reaches its limit and stays there: the coordinate held at the
    // start no longer is the one at a multiple root), and goes on on the system pinned where it failed.
    std::string failed_before;  // why the branch failed, where it went on on a pinned system
    // (A pinned branch that failed off R = 0 ran past the end of its set: it is cut below, not retried.)
    if (options.configuration && branch.end == BranchEnd::kFailed && !branch.patches.empty() &&
        (!sheet || solves_R(branch.patches.back().end()))) {
      const Eigen::VectorXd E = branch.patches.back().end();
      const Eigen::VectorXd tE = branch.tangent(branch.length());
      std::vector<Eigen::VectorXd> candidates{E};
      for (Eigen::VectorXd& P : onto_singular_set(residual, E, scale, options)) {
        if ((P - E).norm() <= kRefinedDistance * scale) candidates.push_back(std::move(P));
      }
      if (std::optional<PinnedStart> on = pinned_start(residual, options, candidates, tE, scale)) {
        sheet = std::move(on->system);
        failed_before = branch.message;
        if ((on->U - E).norm() > 0) {
          Patch bridge = hermite_bridge(residual, E, tE, on->U, on->t);
          bridge.kind = Patch::Kind::kBridge;
          branch.append(std::move(bridge));
        }
        s_offset = branch.length();
        Branch rest = trace_branch(*sheet, on->U, on->t, branch_options);
        for (Patch& p : rest.patches) branch.append(std::move(p));
        for (Crossing& c : rest.crossings) {
          c.s += s_offset;
          branch.crossings.push_back(std::move(c));
        }
        branch.end = rest.end;
        branch.message = rest.message;
      }
    }
    if (sheet) {
      ++graph.pinned_branches;
      std::size_t keep = 0;
      for (; keep < branch.patches.size(); ++keep) {
        const Patch& p = branch.patches[keep];
        if (!solves_R(p.at(0.5 * p.a_max)) || !solves_R(p.end())) break;
      }
      if (keep < branch.patches.size()) {
        Branch cut;
        for (std::size_t i = 0; i < keep; ++i) cut.append(branch.patches[i]);
        cut.end = BranchEnd::kReachedTraced;
        cut.message = "the surface of solutions it followed ends here";
        for (const Crossing& c : branch.crossings) {
          if (c.s <= cut.length()) cut.crossings.push_back(c);
        }
        met.erase(
            std::remove_if(met.begin(), met.end(), [&](const auto& m) { return m.second > cut.length(); }),
            met.end());
        branch = std::move(cut);
      }
      // A pinned system taken up where R (or an earlier pinned system) failed that leaves R = 0 at once
      // pinned a direction the curve moves in (a coordinate at a double root, not held along the curve):
      // the failure stands.
      if (!failed_before.empty() && branch.length() <= s_offset) {
        branch.end = BranchEnd::kFailed;
        branch.message = failed_before + " (and on the pinned system it went no further)";
      }
      if (branch.patches.empty()) continue;
    }

    // A branch that ends on a singular point of its system, which it could not step over, ends at a node
    // there when the node has branches of its own: they are followed from it like those of any node. So
    // does one that fails beside a point where R is flat to high order (several singular values of J
    // merely small at its end: its patches shrink ever more as they approach it), when the node there is
    // degenerate: the end refined onto that point by Gauss-Newton on the extended system, inside the box
    // and within kFlatDistance. On the parallel slice z = 0 of the Orthoglide, branches run into
    // (0, 1, 0), where legs x and z are at their limits and orthogonal to their axes at once, and stop
    // 3e-3 short of it in v. A pinned branch cut back to where its system drifted off R = 0
    // (Residual::pinned) ends the same way, at a degenerate node a step from its end, and the curve goes
    // on from there on a system pinned afresh (the parallel slices z = -0.548, -0.54725).
    if (branch.end == BranchEnd::kFailed && !branch.patches.empty()) {
      const Eigen::VectorXd E = branch.patches.back().end();
      const Eigen::VectorXd tE = branch.tangent(branch.length());
      const bool singular_end = !tangent_at((sheet ? *sheet : residual).jacobian(E), tE);
      std::optional<Eigen::VectorXd> at = E;  // the node's estimate
      if (!singular_end) {
        at.reset();
        for (int c = nearly_singular(residual.jacobian(E)); c >= 2 && !at; --c) {
          at = refine_singular_point(residual, E, c, kRefinedResidual * scale);
          // No test of R along the chord from E: where the curve bends into the point, the chord leaves
          // the set (R is 8e-7 on it at the parallel z = 0); the point is within kFlatDistance, and it is
          // taken only if it is degenerate and has tangents of its own.
          if (at && ((*at - E).norm() > kFlatDistance * scale || !inside_box(options, *at))) at.reset();
        }
      }
      if (at && residual(E).lpNorm<Eigen::Infinity>() <= eps) {
        int k = find_node(*at);
        if (k < 0) k = add_node(*at);
        GraphNode& node = graph.nodes[static_cast<std::size_t>(k)];
        if (!node.tangents.empty() && (singular_end || node.corank >= 2)) {
          node.traced[static_cast<std::size_t>(best_match(node, -tE))] = true;
          met.emplace_back(k, branch.length());
          branch.end = BranchEnd::kReachedTraced;
          branch.message =
              "ended on a singular point (" + branch.message + "), followed on from it as a node";
        }
      }
    }

    if (options.identity) {
      std::vector<Eigen::VectorXd> candidate;
      for (const Eigen::VectorXd& sample : branch.samples(kIdentityProbeSpacing * scale)) {
        candidate.push_back(options.identity(sample));
      }
      bool duplicate = false;
      for (std::size_t b = 0; b < identities.size() && !duplicate; ++b) {
        duplicate = same_identity(candidate, identities[b], kIdentityDistance * scale);
      }
      if (duplicate) {
        ++graph.duplicates_dropped;
        continue;
      }
      identities.emplace_back(branch, kIdentitySpacing * scale, options.identity);
    }

    const int id = static_cast<int>(graph.branches.size());
    int from = start.node;
    double s_prev = 0.0;
    for (const auto& [node, s] : met) {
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
    if (branch.end == BranchEnd::kClosed && start.node < 0 && !met.empty()) {
      GraphEdge last = graph.edges.back();
      graph.edges.pop_back();
      GraphEdge& first = graph.edges[graph.edges.size() - met.size()];
      first.from = last.from;
      first.s_begin = last.s_begin;  // s_begin > s_end: the arc wraps through the branch's start
    }
    // A closed branch from a node came back into it along the reverse of its start tangent.
    if (branch.end == BranchEnd::kClosed && from_node) {
      GraphNode& node = graph.nodes[static_cast<std::size_t>(start.node)];
      node.traced[static_cast<std::size_t>(best_match(node, -start.t))] = true;
    }
    const bool open_seed = start.node < 0 && !start.reverse_of_seed && branch.end != BranchEnd::kClosed;
    graph.branches.push_back(std::move(branch));
    if (open_seed) queue.push_back(Start{-1, -1, U, -t, true});
  }
  if (seeds_outside > 0) {
    graph.notes.push_back(std::to_string(seeds_outside) + " seed" + (seeds_outside > 1 ? "s" : "") +
                          " outside the box not started");
  }
  return graph;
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
