// compute_boundary: scale, starts and seeds, the branch graph, and the planar classification.
#include "frontier/workspace_boundary.hpp"

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "frontier/inverse_kinematics.hpp"

namespace frontier {

namespace {

// A small deterministic generator (splitmix64): the same samples on every platform.
class Samples {
 public:
  explicit Samples(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

// A random configuration v over one period of every joint.
Eigen::VectorXd sample_inputs(const MechanismModel& m, Samples& rng) {
  Eigen::VectorXd v(m.sizes().inputs);
  for (int i = 0; i < v.size(); ++i) {
    v[i] = m.spec().joints[static_cast<std::size_t>(i)].limited ? rng.uniform(-M_PI / 2, M_PI / 2)
                                                                : rng.uniform(-M_PI, M_PI);
  }
  return v;
}

// Outputs u with RW(u, v) = 0 by Newton's method in u from `guess` (central differences: the loop equations
// are cheap, and this only has to find a point, not be exact to rounding; the projection that follows is).
std::optional<Eigen::VectorXd> solve_outputs(
    const std::function<void(const double*, const double*, double*)>& loop, const Eigen::VectorXd& v,
    Eigen::VectorXd u, int equations) {
  if (equations != u.size()) return std::nullopt;
  Eigen::VectorXd R(equations), Rp(equations), Rm(equations);
  for (int it = 0; it < 30; ++it) {
    loop(u.data(), v.data(), R.data());
    if (!R.allFinite()) return std::nullopt;
    if (R.lpNorm<Eigen::Infinity>() <= 1e-12 * (1 + u.lpNorm<Eigen::Infinity>())) return u;
    Eigen::MatrixXd J(equations, u.size());
    for (int j = 0; j < u.size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::fabs(u[j]));
      Eigen::VectorXd up = u, um = u;
      up[j] += h;
      um[j] -= h;
      loop(up.data(), v.data(), Rp.data());
      loop(um.data(), v.data(), Rm.data());
      J.col(j) = (Rp - Rm) / (2 * h);
    }
    u -= J.colPivHouseholderQr().solve(R);
  }
  return std::nullopt;
}

// R_v at (u, v) by central differences, for the normal of a sample.
Eigen::MatrixXd input_jacobian(const std::function<void(const double*, const double*, double*)>& loop,
                               const Eigen::VectorXd& u, const Eigen::VectorXd& v, int equations) {
  Eigen::MatrixXd J(equations, v.size());
  Eigen::VectorXd Rp(equations), Rm(equations);
  for (int j = 0; j < v.size(); ++j) {
    Eigen::VectorXd vp = v, vm = v;
    vp[j] += 1e-6;
    vm[j] -= 1e-6;
    loop(u.data(), vp.data(), Rp.data());
    loop(u.data(), vm.data(), Rm.data());
    J.col(j) = (Rp - Rm) / 2e-6;
  }
  return J;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

WorkspaceBoundary compute_boundary(const MechanismModel& mechanism, const BoundaryRequest& request) {
  WorkspaceBoundary out;
  auto say = [&](const std::string& line) {
    if (request.progress) request.progress(line);
  };
  out.parameters = mechanism.parameters(request.parameters);
  const Residual residual = mechanism.boundary(out.parameters);
  const auto loop = mechanism.loop(out.parameters);
  const MechanismModel::Sizes& sizes = mechanism.sizes();
  const int nu = sizes.outputs, nv = sizes.inputs, ne = sizes.equations;

  // Samples of the joint space: the scale of the workspace, and seeds on the boundary system.
  Samples rng(request.seed);
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> configurations;  // (u, v)
  double extent = 0;
  for (int k = 0; k < std::max(request.sample_seeds, 16); ++k) {
    const Eigen::VectorXd v = sample_inputs(mechanism, rng);
    const Eigen::VectorXd guess =
        configurations.empty() ? Eigen::VectorXd(Eigen::VectorXd::Zero(nu)) : configurations.back().first;
    if (const auto u = solve_outputs(loop, v, guess, ne)) {
      configurations.emplace_back(*u, v);
      extent = std::max(extent, u->lpNorm<Eigen::Infinity>());
    }
  }
  out.scale = extent > 0 ? extent : 1.0;
  out.anm.order = request.order > 0 ? request.order : mechanism.spec().order;
  out.anm.tolerance = request.tolerance > 0 ? request.tolerance : mechanism.spec().tolerance;
  out.anm.scale = out.scale;
  const double eps = out.anm.tolerance * out.scale;

  std::vector<Seed> seeds;
  auto seed_at = [&](const Eigen::VectorXd& U) {
    const std::optional<Eigen::VectorXd> t =
        tangent_at(residual.jacobian(U), Eigen::VectorXd::Zero(U.size()));
    // A start on a singular point of the curve (a bifurcation) still has directions: the null space.
    Eigen::VectorXd direction = t ? *t : Eigen::VectorXd::Unit(U.size(), 0);
    if (!t) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual.jacobian(U), Eigen::ComputeFullV);
      direction = svd.matrixV().col(U.size() - 1);
    }
    seeds.push_back(Seed{U, direction});
  };
  if (!mechanism.spec().start.empty()) {
    Eigen::VectorXd U = mechanism.checked_start(out.parameters, 1e-8 * out.scale);
    correct(residual, U, Eigen::VectorXd::Unit(U.size(), 0), eps);
    out.start = U;
    seed_at(U);
  }
  int projected = 0;
  for (std::size_t k = 0; k < configurations.size() && static_cast<int>(k) < request.sample_seeds; ++k) {
    const auto& [u, v] = configurations[k];
    Eigen::VectorXd U(mechanism.unknowns());
    U.head(nu) = u;
    U.segment(nu, nv) = v;
    // ξ: the direction in which the outputs move least, the left singular vector of R_v's smallest value.
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(input_jacobian(loop, u, v, ne), Eigen::ComputeFullU);
    U.tail(ne) = svd.matrixU().col(ne - 1);
    if (const auto on = project(residual, U, eps)) {
      if (out.start.size() == 0) out.start = *on;
      seed_at(*on);
      ++projected;
    }
  }
  if (seeds.empty()) {
    throw MechanismError("no start point for '" + mechanism.name() +
                         "': none is declared and no joint-space sample projects onto the boundary system; "
                         "declare one in describe()");
  }
  say("scale " + std::to_string(out.scale) + ", " + std::to_string(seeds.size()) + " starts (" +
      std::to_string(projected) + " projected from joint-space samples)");

  // The graph.
  GraphOptions options;
  options.branch.anm = out.anm;
  options.branch.box = mechanism.box();
  options.max_branches = request.max_branches;
  options.identity = [&mechanism](const Eigen::VectorXd& U) { return mechanism.identity(U); };
  const auto t0 = std::chrono::steady_clock::now();
  out.graph = explore(residual, seeds, options);
  out.seconds_graph = seconds_since(t0);
  for (const Branch& b : out.graph.branches) {
    out.patches += static_cast<int>(b.patches.size());
    for (const Eigen::VectorXd& U : b.samples(0.01 * out.scale)) {
      out.max_residual = std::max(out.max_residual, residual(U).lpNorm<Eigen::Infinity>());
    }
    if (b.end == BranchEnd::kFailed || b.end == BranchEnd::kPatchLimit) {
      out.failure +=
          (out.failure.empty() ? "" : "\n") + std::string("a branch ended early (") + b.message +
          "); the graph may be incomplete. Try a lower order or a larger tolerance (--order, --tol).";
    }
  }
  // The engine promises |R| <= bound along every patch; samples between its checks may exceed it a little,
  // and the first-order method only puts the ends of its steps on the curve.
  const double bound = out.anm.tolerance * out.scale;
  if (out.max_residual > bound) {
    char what_text[160];
    std::snprintf(what_text, sizeof what_text,
                  "the largest residual at samples of the branches is %.2e, above the bound %.2e",
                  out.max_residual, bound);
    const std::string what = what_text;
    if (out.max_residual > 100 * bound) {
      out.failure += (out.failure.empty() ? "" : "\n") + what +
                     (out.anm.order == 1
                          ? ": with order 1 only the ends of the steps are on the curve; use order 2 or more"
                          : ": try a smaller tolerance or a lower order");
    } else {
      out.notes.push_back(what + " (between the points where each patch is checked)");
    }
  }
  for (const std::string& n : out.graph.notes) out.notes.push_back(n);
  say(std::to_string(out.graph.branches.size()) + " branches, " + std::to_string(out.graph.nodes.size()) +
      " points, " + std::to_string(out.patches) + " patches");

  // Outer boundary and interior barriers.
  if (nu == 2 && request.classify) {
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<PlanarCurve> curves;
    for (std::size_t i = 0; i < out.graph.branches.size(); ++i) {
      const Branch& b = out.graph.branches[i];
      if (b.patches.empty() || !(b.length() > 0)) continue;  // a start that went nowhere
      curves.push_back(planar_curve(b, static_cast<int>(i), 0, nu, nv).curve);
      out.planar_curves.push_back(static_cast<int>(i));
    }
    InverseKinematicsOptions ik_options;
    ik_options.tolerance = 1e-10 * out.scale;
    const InverseKinematics ik(loop, nu, nv, ne, ik_options);
    PlanarReachability reachable = [&ik](const Eigen::Vector2d& p, const Eigen::VectorXd* hint) {
      return ik.reachable(Eigen::VectorXd(p), hint);
    };
    try {
      out.planar = analyse_planar_workspace(curves, reachable);
      for (const std::string& n : out.planar->notes) out.notes.push_back(n);
      say("area " + std::to_string(out.planar->area) + " in " + std::to_string(out.planar->loops.size()) +
          " loops");
    } catch (const std::exception& e) {
      out.failure += (out.failure.empty() ? "" : "\n") +
                     std::string("the outer boundary could not be told from ") + "interior barriers (" +
                     e.what() + "); the branches are written unclassified";
    }
    out.seconds_classification = seconds_since(t1);
  }
  return out;
}

}  // namespace frontier
