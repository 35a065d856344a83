// compute_boundary: scale, starts and seeds, the branch graph, and the planar classification, each a stage
// over one BoundaryJob.
#include "frontier/workspace_boundary.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "boundary_checks.hpp"
#include "frontier/inverse_kinematics.hpp"
#include "frontier/seconds_since.hpp"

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

constexpr int kLoopProjectionIterations = 50;
// Configurations sampled with each limited joint at each of its limits (compute_boundary).
constexpr int kLimitSamples = 2;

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

// A configuration (u, v) with RW(u, v) = 0 near (guess, v) by minimum-norm Gauss-Newton in u and v
// together: where there are more loop equations than outputs (a platform with more legs than outputs) a
// sampled v fixes u over-determined and solves nothing, and where v alone cannot be assembled the loop
// equations still pass near it. Central differences, as in solve_outputs.
std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>> project_onto_loops(
    const std::function<void(const double*, const double*, double*)>& loop, Eigen::VectorXd u,
    Eigen::VectorXd v, int equations) {
  const Eigen::Index nu = u.size(), nv = v.size();
  Eigen::VectorXd R(equations), Rp(equations), Rm(equations);
  for (int it = 0; it < kLoopProjectionIterations; ++it) {
    loop(u.data(), v.data(), R.data());
    if (!R.allFinite()) return std::nullopt;
    if (R.lpNorm<Eigen::Infinity>() <= 1e-12 * (1 + u.lpNorm<Eigen::Infinity>())) return std::pair(u, v);
    Eigen::MatrixXd J(equations, nu + nv);
    for (Eigen::Index j = 0; j < nu + nv; ++j) {
      Eigen::VectorXd up = u, um = u, vp = v, vm = v;
      double& xp = j < nu ? up[j] : vp[j - nu];
      double& xm = j < nu ? um[j] : vm[j - nu];
      const double h = 1e-6 * std::max(1.0, std::fabs(xp));
      xp += h;
      xm -= h;
      loop(up.data(), vp.data(), Rp.data());
      loop(um.data(), vm.data(), Rm.data());
      J.col(j) = (Rp - Rm) / (2 * h);
    }
    const Eigen::VectorXd step = J.completeOrthogonalDecomposition().solve(R);
    u -= step.head(nu);
    v -= step.tail(nv);
  }
  return std::nullopt;
}

// Restarts of a failed projection onto the loop equations (sample_configuration).
constexpr int kLoopProjectionRestarts = 3;

// A configuration from the sampled inputs v: where the loop equations are as many as the outputs, the
// outputs solved for at v (none where v cannot be assembled: the samples stay uniform in the joint
// space); else the nearest point of the loop equations in (u, v). There the outputs' start matters: from
// a point of symmetry of the equations (u = 0, for legs that see the height only through its square)
// Gauss-Newton never leaves the plane of symmetry and stops at a least-squares point off the equations, so a
// failed projection is tried again from outputs moved at random (`restarts`, a stream of its own, so that
// the joint samples stay the same) by up to the guess's size, at least 1.
std::optional<std::pair<Eigen::VectorXd, Eigen::VectorXd>> sample_configuration(
    const std::function<void(const double*, const double*, double*)>& loop, const Eigen::VectorXd& v,
    const Eigen::VectorXd& guess, int equations, Samples& restarts) {
  if (equations == guess.size()) {
    if (const auto u = solve_outputs(loop, v, guess, equations)) return std::pair(*u, v);
    return std::nullopt;
  }
  if (auto c = project_onto_loops(loop, guess, v, equations)) return c;
  const double size = std::max(1.0, guess.lpNorm<Eigen::Infinity>());
  for (int k = 0; k < kLoopProjectionRestarts; ++k) {
    Eigen::VectorXd u = guess;
    for (Eigen::Index i = 0; i < u.size(); ++i) u[i] += restarts.uniform(-size, size);
    if (auto c = project_onto_loops(loop, u, v, equations)) return c;
  }
  return std::nullopt;
}

// R_v (or, for the parallel system, R_u) at (u, v) by central differences, for the normal of a sample.
Eigen::MatrixXd loop_jacobian(const std::function<void(const double*, const double*, double*)>& loop,
                              const Eigen::VectorXd& u, const Eigen::VectorXd& v, int equations,
                              Singularity kind) {
  const bool outputs = kind == Singularity::kParallel;
  const Eigen::Index n = outputs ? u.size() : v.size();
  Eigen::MatrixXd J(equations, n);
  Eigen::VectorXd Rp(equations), Rm(equations);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd up = u, um = u, vp = v, vm = v;
    const double h = 1e-6 * (outputs ? std::max(1.0, std::fabs(u[j])) : 1.0);
    (outputs ? up : vp)[j] += h;
    (outputs ? um : vm)[j] -= h;
    loop(up.data(), vp.data(), Rp.data());
    loop(um.data(), vm.data(), Rm.data());
    J.col(j) = (Rp - Rm) / (2 * h);
  }
  return J;
}

// The inputs v with R(u, v) = 0 nearest `hint`, by Newton's method from it (minimum-norm steps): the same
// assembly of the mechanism as at the hint, for a u near the hint's. nullopt when Newton does not converge
// or moves v by more than `reach` (it went to another assembly).
std::optional<Eigen::VectorXd> continued_inputs(
    const std::function<void(const double*, const double*, double*)>& loop,
    const std::function<void(const double*, const double*, double*, double*)>& loop_rv,
    const Eigen::VectorXd& u, const Eigen::VectorXd& hint, int equations, double tolerance, double reach) {
  Eigen::VectorXd v = hint, R(equations);
  Eigen::MatrixXd Rv(equations, v.size());
  for (int it = 0; it < 12; ++it) {
    if (loop_rv) {
      loop_rv(u.data(), v.data(), R.data(), Rv.data());
    } else {
      loop(u.data(), v.data(), R.data());
      Rv = loop_jacobian(loop, u, v, equations, Singularity::kSerial);
    }
    if (!R.allFinite() || !Rv.allFinite()) return std::nullopt;
    if (R.lpNorm<Eigen::Infinity>() <= tolerance) {
      return (v - hint).norm() <= reach ? std::optional<Eigen::VectorXd>(v) : std::nullopt;
    }
    v -= Rv.completeOrthogonalDecomposition().solve(R);
  }
  return std::nullopt;
}

// v with every limited joint's value brought into [-π/2, π/2] (the same θ = c + r sin v) and every free one
// into [-π, π]: the period that the bounding box of the graph holds. Inverse kinematics, and Newton from
// step to step along a ray, may leave it, and a seed outside the box ends its branch at once.
Eigen::VectorXd principal_inputs(const MechanismModel& mechanism, Eigen::VectorXd v) {
  // Values inside their period are kept as they are, to the bit.
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (mechanism.spec().joints[static_cast<std::size_t>(i)].limited) {
      if (std::fabs(v[i]) > M_PI / 2) v[i] = std::asin(std::sin(v[i]));
    } else if (std::fabs(v[i]) > M_PI) {
      v[i] = std::remainder(v[i], 2 * M_PI);
    }
  }
  return v;
}

// The step of the parallel-singularity rays (times the scale), and how far Newton may move v from one step to
// the next and still be taken for the same assembly.
constexpr double kParallelRayStep = 0.02;
constexpr double kSameAssembly = 0.5;

// How close to the boundary system (times the scale) a declared start must be to be taken as it is.
constexpr double kDeclaredStartTolerance = 1e-8;

// Witnesses (sample_witnesses): configurations sampled in a slice plane, the stream they are drawn from, the
// distance (times the scale) within which a witness counts as on the region's outline (twice the planar
// analysis's flatness, the most its outlines stray from the curves), the witnesses outside the region that
// rays are shot from, and the rounds of new starts before the region is reported incomplete.
constexpr int kSliceWitnesses = 64;
constexpr std::uint64_t kWitnessStream = 0x5851F42D4C957F2Dull;
constexpr double kWitnessMargin = 2e-3;
constexpr int kWitnessCentres = 4;
constexpr int kWitnessRounds = 2;

// A slice on which no start was found. The sampled configurations say what was searched: without any,
// nothing is known and the slice is incomplete; where some lie on either side of the plane, the plane cuts
// the workspace (the image of a connected configuration space is connected), and the slice is reported
// incomplete; where all lie on one side, it is taken as empty, with the distances that say how far the
// samples stayed from it. Nothing here proves a slice empty.
void report_no_start_on_slice(
    WorkspaceBoundary& out, const SlicePlane& plane,
    const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& configurations) {
  if (configurations.empty()) {
    out.failure = fmt::format(
        "no start on the slice {}: no sampled configuration of the mechanism could be assembled, so "
        "nothing is known of the slice, and it is incomplete. Try more samples (--seeds)",
        plane.label());
    return;
  }
  double below = std::numeric_limits<double>::infinity(), above = -below;
  for (const auto& [u, v] : configurations) {
    const double d = plane.normal.dot(u.head<3>() - plane.origin);
    below = std::min(below, d);
    above = std::max(above, d);
  }
  if (below < 0 && above > 0) {
    out.failure = fmt::format(
        "no start was found on the slice {}, although {} sampled configurations lie on both sides of its "
        "plane (signed distances {:.3g} to {:.3g}): the plane cuts the workspace, and the slice is "
        "incomplete. Try more samples (--seeds)",
        plane.label(), configurations.size(), below, above);
    return;
  }
  out.notes.push_back(fmt::format(
      "no start on the slice {}: all {} sampled configurations lie on one side of its plane (signed "
      "distances {:.3g} to {:.3g}), and none of their projections reached it; the slice is taken as empty",
      plane.label(), configurations.size(), below, above));
}

}  // namespace

OutputRange sampled_output_range(const MechanismModel& mechanism, const std::vector<double>& parameters,
                                 int samples, std::uint64_t seed) {
  const auto loop = mechanism.loop(parameters);
  const int nu = mechanism.sizes().outputs, ne = mechanism.sizes().equations;
  OutputRange range{Eigen::VectorXd::Constant(nu, std::numeric_limits<double>::infinity()),
                    Eigen::VectorXd::Constant(nu, -std::numeric_limits<double>::infinity())};
  Samples rng(seed), restarts(~seed);
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(nu);
  for (int k = 0; k < samples; ++k) {
    if (const auto c = sample_configuration(loop, sample_inputs(mechanism, rng), guess, ne, restarts)) {
      range.lower = range.lower.cwiseMin(c->first);
      range.upper = range.upper.cwiseMax(c->first);
      guess = c->first;
    }
  }
  if (!(range.lower.array() <= range.upper.array()).all()) {
    throw MechanismError(fmt::format(
        "none of {} joint-space samples of '{}' could be assembled: the outputs have no sampled range",
        samples, mechanism.name()));
  }
  return range;
}

namespace {

using LoopFunction = std::function<void(const double* u, const double* v, double* RW)>;
using LoopJacobianFunction = std::function<void(const double* u, const double* v, double* RW, double* Rv)>;

// The boundary's parameters, kind and slice from the request, which must fit the mechanism.
WorkspaceBoundary requested_boundary(const MechanismModel& mechanism, const BoundaryRequest& request) {
  WorkspaceBoundary out;
  out.parameters = mechanism.parameters(request.parameters);
  out.kind = request.kind;
  out.slice = request.slice;
  if (request.slice && mechanism.sizes().outputs != 3) {
    throw MechanismError("a slice cuts a workspace with three outputs; '" + mechanism.name() + "' has " +
                         std::to_string(mechanism.sizes().outputs));
  }
  return out;
}

std::vector<MechanismModel::Slice> slice_equations(const BoundaryRequest& request) {
  std::vector<MechanismModel::Slice> slices;
  if (request.slice) slices.push_back(request.slice->equation());
  return slices;
}

// The state of one boundary job: the request, the mechanism's functions at its parameters, and what the
// stages of compute_boundary() have found so far.
struct BoundaryJob {
  BoundaryJob(const MechanismModel& model, const BoundaryRequest& given)
      : mechanism(model),
        request(given),
        out(requested_boundary(model, given)),
        residual(model.boundary(out.parameters, slice_equations(given), given.kind)),
        serial(given.kind == Singularity::kSerial),
        planar(model.sizes().outputs == 2 || given.slice.has_value()),
        loop(model.loop(out.parameters)),
        loop_rv(model.loop_jacobian(out.parameters)),
        nu(model.sizes().outputs),
        nv(model.sizes().inputs),
        ne(model.sizes().equations),
        rng(given.seed),
        restarts(~given.seed),
        witness_rng(given.seed ^ kWitnessStream) {}

  void say(const std::string& line) const {
    if (request.progress) request.progress(line);
  }

  const MechanismModel& mechanism;
  const BoundaryRequest& request;
  WorkspaceBoundary out;
  const Residual residual;
  const bool serial;
  const bool planar;  // the boundary is a region of a plane: two outputs, or a slice
  const LoopFunction loop;
  const LoopJacobianFunction loop_rv;
  const int nu, nv, ne;
  Samples rng;
  Samples restarts;     // outputs for a failed projection onto the loop equations (sample_configuration)
  Samples witness_rng;  // the witnesses' own stream, so that the other samples stay as they are
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> configurations;  // sampled (u, v)
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> witnesses;       // (u, v) with u in the plane
  double eps = 0;                                                           // the ANM's tolerance, absolute
  std::vector<Seed> seeds;
  int projected = 0, shot = 0;  // seeds from joint-space samples and from rays
};

// Samples of the joint space: the scale of the workspace, and with it the ANM's settings.
void sample_joint_space(BoundaryJob& job) {
  WorkspaceBoundary& out = job.out;
  double extent = 0;
  for (int k = 0; k < std::max(job.request.sample_seeds, 16); ++k) {
    const Eigen::VectorXd v = sample_inputs(job.mechanism, job.rng);
    const Eigen::VectorXd guess = job.configurations.empty() ? Eigen::VectorXd(Eigen::VectorXd::Zero(job.nu))
                                                             : job.configurations.back().first;
    if (auto c = sample_configuration(job.loop, v, guess, job.ne, job.restarts)) {
      extent = std::max(extent, c->first.lpNorm<Eigen::Infinity>());
      job.configurations.push_back(*std::move(c));
    }
  }
  out.scale = extent > 0 ? extent : 1.0;
  out.anm.order = job.request.order > 0 ? job.request.order : job.mechanism.spec().order;
  out.anm.tolerance = job.request.tolerance > 0 ? job.request.tolerance : job.mechanism.spec().tolerance;
  out.anm.scale = out.scale;
  job.eps = out.anm.tolerance * out.scale;
}

// Witnesses: reachable points of the plane found without the continuation, every one of which must lie in
// the region the classification finds; one outside it shows a component that no start reached. For two
// outputs they are the sampled configurations. For a slice, configurations sampled on it: outputs spread
// over the plane and inputs over the joints, projected together onto the loop equations and the slice's.
// The projection lands on whichever part of the slice is nearest, so small components far from the others
// are reached from the outputs around them.
void sample_witnesses(BoundaryJob& job) {
  if (!job.request.slice) {
    job.witnesses = job.configurations;
    return;
  }
  const SlicePlane& plane = *job.request.slice;
  const MechanismModel::Slice equation = plane.equation();
  const LoopFunction& loop = job.loop;
  const int ne = job.ne;
  const LoopFunction on_plane = [&loop, &equation, ne](const double* u, const double* v, double* R) {
    loop(u, v, R);
    R[ne] = equation.a.dot(Eigen::Map<const Eigen::VectorXd>(u, equation.a.size())) - equation.c;
  };
  const double reach = job.out.scale;
  for (int k = 0; k < kSliceWitnesses; ++k) {
    const Eigen::Vector2d st(job.witness_rng.uniform(-reach, reach), job.witness_rng.uniform(-reach, reach));
    const Eigen::VectorXd v = sample_inputs(job.mechanism, job.witness_rng);
    if (auto c = project_onto_loops(on_plane, plane.point(st), v, ne + 1))
      job.witnesses.push_back(*std::move(c));
  }
}

// A seed at U, a point of the system: its tangent, or at a singular point of the curve (a bifurcation) a
// direction of the null space.
void seed_at(BoundaryJob& job, const Eigen::VectorXd& U) {
  const std::optional<Eigen::VectorXd> t =
      tangent_at(job.residual.jacobian(U), Eigen::VectorXd::Zero(U.size()));
  Eigen::VectorXd direction = t ? *t : Eigen::VectorXd::Unit(U.size(), 0);
  if (!t) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(job.residual.jacobian(U), Eigen::ComputeFullV);
    direction = svd.matrixV().col(U.size() - 1);
  }
  job.seeds.push_back(Seed{U, direction});
}

// A declared start is a hint: at other parameters than the ones it was written for it may solve nothing,
// and the starts are then searched for as if none were declared.
void seed_from_declared_start(BoundaryJob& job) {
  WorkspaceBoundary& out = job.out;
  if (job.mechanism.spec().start.empty() || !job.serial || job.request.slice) return;
  const double off = job.mechanism.start_residual(out.parameters);
  if (off <= kDeclaredStartTolerance * out.scale) {
    Eigen::VectorXd U = job.mechanism.checked_start(out.parameters, kDeclaredStartTolerance * out.scale);
    correct(job.residual, U, Eigen::VectorXd::Unit(U.size(), 0), job.eps);
    out.start = U;
    seed_at(job, U);
  } else {
    out.notes.push_back(fmt::format(
        "the declared start point does not solve the boundary system at these parameters (|R| = {:.3g}); "
        "starts were searched for as if none were declared",
        off));
    job.say(out.notes.back());
  }
}

// A configuration (u, v) made a point of the system and seeded: ξ the left singular vector of the smallest
// singular value of R_v (the direction in which the outputs move least) or of R_u, then projected. False
// where the projection fails.
bool project_configuration(BoundaryJob& job, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  const int nu = job.nu, nv = job.nv, ne = job.ne;
  Eigen::VectorXd U(job.mechanism.unknowns());
  U.head(nu) = u;
  U.segment(nu, nv) = principal_inputs(job.mechanism, v);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(loop_jacobian(job.loop, u, U.segment(nu, nv), ne, job.request.kind),
                                        Eigen::ComputeFullU);
  U.tail(ne) = svd.matrixU().col(ne - 1);
  const auto on = project(job.residual, U, job.eps);
  if (on) {
    if (job.out.start.size() == 0) job.out.start = *on;
    seed_at(job, *on);
  }
  return on.has_value();
}

// The sampled configurations projected onto the system, and configurations with a joint at a limit.
void seed_from_samples(BoundaryJob& job) {
  for (std::size_t k = 0; k < job.configurations.size() && static_cast<int>(k) < job.request.sample_seeds;
       ++k) {
    job.projected +=
        project_configuration(job, job.configurations[k].first, job.configurations[k].second) ? 1 : 0;
  }
  // A joint at a limit (v = ±π/2, where dθ/dv = 0) empties a column of R_v; where R_v has no more columns
  // than rows, that alone makes it rank deficient, and the configurations with the joint there form curves
  // of the serial system that may touch nothing else: a leg of a platform at its shortest all round a hole
  // inside the workspace. Uniform samples come near such a curve only by chance, so each limit of each joint
  // is sampled on its own. Not yet on slices: there a seed with its joints at their limits may lie at a point
  // where every joint is, and the graph does not yet leave every node it then finds there.
  if (!job.serial || job.nv > job.ne || job.request.slice) return;
  for (int k = 0; k < kLimitSamples; ++k) {
    for (int i = 0; i < job.nv; ++i) {
      if (!job.mechanism.spec().joints[static_cast<std::size_t>(i)].limited) continue;
      for (const double limit : {-M_PI / 2, M_PI / 2}) {
        Eigen::VectorXd v = sample_inputs(job.mechanism, job.rng);
        v[i] = limit;
        const Eigen::VectorXd guess = job.configurations.empty()
                                          ? Eigen::VectorXd(Eigen::VectorXd::Zero(job.nu))
                                          : job.configurations.front().first;
        if (const auto c = sample_configuration(job.loop, v, guess, job.ne, job.restarts))
          job.projected += project_configuration(job, c->first, c->second) ? 1 : 0;
      }
    }
  }
}

// Inverse kinematics for the rays: the bisection only needs to come near the boundary, since the projection
// puts the point on it. Few starts keep the unreachable half of the steps cheap; a point wrongly taken as
// unreachable only moves the seed along the ray. Points beyond the boundary are most of the bisection's
// solves, and each start crept towards its least-squares minimum for all 20 iterations; from the hint a
// reachable point converges quadratically, so a start whose |R|^2 has not halved in three iterations is
// given up.
InverseKinematicsOptions ray_options(InverseKinematicsOptions options) {
  options.starts = 4;
  options.hint_perturbations = 4;
  options.max_iterations = 20;
  options.min_progress = 0.5;
  options.progress_window = 3;
  return options;
}

// Rays: from a reachable point of the plane, bisection on reachability (inverse kinematics) along evenly
// spaced directions finds points where reachability changes, which are on the boundary. Joint-space samples
// project onto whichever singular curve is nearest in (u, v, ξ), and may all miss a component (whole circles
// of a closed chain, from a few dozen samples); every ray ends on the boundary of the region it starts in, so
// the outer boundary is always seeded. These are the rays from one reachable point p (inputs v there).
void shoot_rays(BoundaryJob& job, const InverseKinematics& ray_ik, const Eigen::Vector2d& p,
                const Eigen::VectorXd& v) {
  const WorkspaceBoundary& out = job.out;
  auto to_u = [&out](const Eigen::Vector2d& q) { return out.output_point(q); };
  const double reach = 4 * out.scale + p.norm();
  for (int r = 0; r < job.request.ray_seeds; ++r) {
    const double angle = 2 * M_PI * (r + 0.5) / job.request.ray_seeds;
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double lo = 0, hi = reach;
    Eigen::VectorXd v_lo = v;
    if (ray_ik.reachable(to_u(p + hi * d), &v_lo)) continue;  // the region does not end on it
    while (hi - lo > 1e-2 * out.scale) {
      const double mid = 0.5 * (lo + hi);
      if (auto w = ray_ik.solve(to_u(p + mid * d), &v_lo)) {
        lo = mid;
        v_lo = *w;
      } else {
        hi = mid;
      }
    }
    job.shot += project_configuration(job, to_u(p + lo * d), v_lo) ? 1 : 0;
  }
}

// The rays from the first sampled configuration whose point of the plane is reachable, or else from the
// first witness.
void seed_from_rays(BoundaryJob& job, const InverseKinematicsOptions& ik_options) {
  const WorkspaceBoundary& out = job.out;
  const InverseKinematics ray_ik(job.loop, job.nu, job.nv, job.ne, ray_options(ik_options), job.loop_rv);
  for (const auto& [u, v] : job.configurations) {
    const Eigen::Vector2d p = out.plane_point(u);
    if (auto w = ray_ik.solve(out.output_point(p), &v)) {
      shoot_rays(job, ray_ik, p, *w);
      return;
    }
  }
  if (!job.witnesses.empty())
    shoot_rays(job, ray_ik, out.plane_point(job.witnesses.front().first), job.witnesses.front().second);
}

// Along one ray of the plane from p0 (a configuration v0 there), Newton from step to step keeps to one
// assembly of the mechanism; wherever det R_u changes sign between two steps, bisection finds a configuration
// of the parallel singularity set, which is projected. The ray ends where its assembly ends.
void shoot_parallel_ray(BoundaryJob& job, const Eigen::Vector2d& p0, const Eigen::VectorXd& v0,
                        const Eigen::Vector2d& d) {
  const WorkspaceBoundary& out = job.out;
  const double step = kParallelRayStep * out.scale, tolerance = 1e-12 * out.scale;
  const int steps = static_cast<int>(std::ceil(4 / kParallelRayStep));
  auto inputs_at = [&](const Eigen::Vector2d& p, const Eigen::VectorXd& hint) {
    return continued_inputs(job.loop, job.loop_rv, out.output_point(p), hint, job.ne, tolerance,
                            kSameAssembly);
  };
  auto det_ru = [&](const Eigen::Vector2d& p, const Eigen::VectorXd& v) {
    return loop_jacobian(job.loop, out.output_point(p), v, job.ne, Singularity::kParallel).determinant();
  };
  Eigen::Vector2d p = p0;
  Eigen::VectorXd v = v0;
  double f = det_ru(p, v);
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector2d q = p + step * d;
    const std::optional<Eigen::VectorXd> w = inputs_at(q, v);
    if (!w) break;
    const double g = det_ru(q, *w);
    if ((f > 0) != (g > 0)) {
      Eigen::Vector2d lo = p, hi = q;
      Eigen::VectorXd v_lo = v;
      for (int b = 0; b < 40 && (hi - lo).norm() > tolerance; ++b) {
        const Eigen::Vector2d mid = 0.5 * (lo + hi);
        const std::optional<Eigen::VectorXd> v_mid = inputs_at(mid, v_lo);
        if (!v_mid) break;
        if ((det_ru(mid, *v_mid) > 0) == (f > 0)) {
          lo = mid;
          v_lo = *v_mid;
        } else {
          hi = mid;
        }
      }
      job.shot += project_configuration(job, out.output_point(lo), v_lo) ? 1 : 0;
    }
    p = q;
    v = *w;
    f = g;
  }
}

// Parallel singularities, where R_u is square: joint-space samples project onto whichever curve is nearest
// and miss whole components (an assembly that no sample is near). Rays of the plane from every sampled
// configuration brought onto it find them.
void seed_from_parallel_rays(BoundaryJob& job, const InverseKinematics& ik) {
  const WorkspaceBoundary& out = job.out;
  for (std::size_t k = 0; k < job.configurations.size() && static_cast<int>(k) < job.request.sample_seeds;
       ++k) {
    const Eigen::Vector2d p0 = out.plane_point(job.configurations[k].first);
    const std::optional<Eigen::VectorXd> v0 = ik.solve(out.output_point(p0), &job.configurations[k].second);
    if (!v0) continue;
    for (int r = 0; r < job.request.ray_seeds; ++r) {
      const double angle = 2 * M_PI * (r + 0.5) / job.request.ray_seeds;
      shoot_parallel_ray(job, p0, *v0, Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    }
  }
}

// Without seeds there is no graph: said (and true) where the system has no solutions near the samples,
// an error for the serial boundary of a whole workspace.
void report_no_seeds(BoundaryJob& job) {
  WorkspaceBoundary& out = job.out;
  if (job.serial && job.request.slice) {
    report_no_start_on_slice(out, *job.request.slice, job.configurations);
    job.say(out.failure.empty() ? out.notes.back() : out.failure);
    return;
  }
  if (!job.serial) {
    // Not an error: a serial arm has no parallel singularities.
    out.notes.push_back(fmt::format(
        "no joint-space sample projects onto the {} system: it has no solutions near them, and maybe "
        "none at all",
        to_string(job.request.kind)));
    job.say(out.notes.back());
    return;
  }
  throw MechanismError("no start point for '" + job.mechanism.name() +
                       "': none is declared and no joint-space sample projects onto the boundary system; "
                       "declare one in describe()");
}

// The graph from the seeds, with what it says of itself: early ends, its residual, a stop at a limit.
void trace_graph(BoundaryJob& job) {
  WorkspaceBoundary& out = job.out;
  GraphOptions options;
  options.branch.anm = out.anm;
  options.branch.box = job.mechanism.box();
  options.branch.periods = job.mechanism.periods();
  options.max_branches = job.request.max_branches;
  const MechanismModel& mechanism = job.mechanism;
  options.identity = [&mechanism](const Eigen::VectorXd& U) { return mechanism.identity(U); };
  options.configuration = [&mechanism](const Eigen::VectorXd& U) { return mechanism.configuration(U); };
  const auto t0 = std::chrono::steady_clock::now();
  out.graph = explore(job.residual, job.seeds, options);
  out.seconds_graph = seconds_since(t0);
  for (const Branch& b : out.graph.branches) out.patches += static_cast<int>(b.patches.size());
  out.max_residual = largest_residual(job.residual, out.graph);
  // Branches that ended early, counted by reason: one line of failure, with its advice once.
  if (const std::string early = early_ends(out.graph); !early.empty()) {
    out.failure += (out.failure.empty() ? "" : "\n") + early +
                   "; the graph may be incomplete. Try a lower order or a larger tolerance (--order, --tol).";
  }
  check_residual(out);
  if (!out.graph.stopped.empty()) {
    out.failure +=
        std::string(out.failure.empty() ? "" : "\n") + "the graph was " + out.graph.stopped +
        ": it is incomplete" +
        (job.request.slice ? " (a slice through a degenerate configuration, where the boundary surfaces "
                             "are singular all along it, can do this: try a level a little off it)"
                           : "");
  }
  for (const std::string& n : out.graph.notes) out.notes.push_back(n);
  job.say(std::to_string(out.graph.branches.size()) + " branches, " + std::to_string(out.graph.nodes.size()) +
          " points, " + std::to_string(out.patches) + " patches");
}

// Outer boundary and interior barriers: the planar analysis of the branches' curves, reachability told by
// inverse kinematics.
void classify(BoundaryJob& job, const InverseKinematics& ik) {
  WorkspaceBoundary& out = job.out;
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<PlanarCurve> curves;
  for (std::size_t i = 0; i < out.graph.branches.size(); ++i) {
    const Branch& b = out.graph.branches[i];
    if (b.patches.empty() || !(b.length() > 0)) continue;  // a start that went nowhere
    curves.push_back(figure_curve(out, static_cast<int>(i), job.nu, job.nv).curve);
    out.planar_curves.push_back(static_cast<int>(i));
  }
  PlanarReachability reachable = [&ik, &out](const Eigen::Vector2d& p, const Eigen::VectorXd* hint,
                                             ReachSearch search) {
    if (search == ReachSearch::kNearHint && hint != nullptr)
      return ik.reachable_near(out.output_point(p), *hint);
    return ik.reachable(out.output_point(p), hint);
  };
  try {
    out.planar = analyse_planar_workspace(curves, reachable);
    for (const std::string& n : out.planar->notes) out.notes.push_back(n);
    bool outer = false;
    for (const auto& piece : out.planar->pieces) outer = outer || piece.kind == PieceKind::kOuter;
    if (outer && out.planar->loops.empty()) {
      out.failure += (out.failure.empty() ? "" : "\n") +
                     std::string(
                         "the outer pieces close into no loop that encloses an area (overlapping "
                         "traces of one curve?): the area is missing");
    }
    job.say("area " + std::to_string(out.planar->area) + " in " + std::to_string(out.planar->loops.size()) +
            " loops");
  } catch (const std::exception& e) {
    out.failure += (out.failure.empty() ? "" : "\n") +
                   std::string("the outer boundary could not be told from ") + "interior barriers (" +
                   e.what() + "); the branches are written unclassified";
  }
  out.seconds_classification = seconds_since(t1);
}

// The witnesses that neither the region nor a traced curve holds.
std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> witnesses_outside(const BoundaryJob& job) {
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> outside;
  if (!job.out.planar) return outside;
  const double margin = kWitnessMargin * job.out.scale;
  for (const auto& w : job.witnesses) {
    const Eigen::Vector2d p = job.out.plane_point(w.first);
    if (!holds(job.out, p, margin)) outside.push_back(w);
  }
  return outside;
}

// Every witness in the region: where some are not, rays from them seed the components they lie in, and the
// graph and its classification are made again from all the starts (the first ones first, so that nothing
// found before changes). What is still outside after kWitnessRounds makes the region incomplete.
void reach_every_witness(BoundaryJob& job, const InverseKinematicsOptions& ik_options,
                         const InverseKinematics& ik, const WorkspaceBoundary& before_graph) {
  const InverseKinematics ray_ik(job.loop, job.nu, job.nv, job.ne, ray_options(ik_options), job.loop_rv);
  auto outside = witnesses_outside(job);
  int added = 0;
  for (int round = 0; round < kWitnessRounds && !outside.empty(); ++round) {
    const std::size_t seeds = job.seeds.size();
    for (std::size_t k = 0; k < outside.size() && k < static_cast<std::size_t>(kWitnessCentres); ++k)
      shoot_rays(job, ray_ik, job.out.plane_point(outside[k].first), outside[k].second);
    if (job.seeds.size() == seeds) break;
    added += static_cast<int>(job.seeds.size() - seeds);
    job.say(
        fmt::format("{} of {} reachable points sampled in the plane lie outside the region: {} starts "
                    "added from rays around them",
                    outside.size(), job.witnesses.size(), job.seeds.size() - seeds));
    job.out = before_graph;
    trace_graph(job);
    classify(job, ik);
    outside = witnesses_outside(job);
  }
  WorkspaceBoundary& out = job.out;
  if (added > 0) {
    out.notes.push_back(
        fmt::format("{} starts were added from rays around reachable points sampled in the "
                    "plane that the first region did not hold",
                    added));
  }
  if (!outside.empty()) {
    out.failure += (out.failure.empty() ? "" : "\n") +
                   fmt::format(
                       "{} of the {} reachable points sampled in the plane lie outside the region, "
                       "e.g. ({:.6g}, {:.6g}): it misses a part of the workspace",
                       outside.size(), job.witnesses.size(), out.plane_point(outside[0].first).x(),
                       out.plane_point(outside[0].first).y());
  }
  out.witnesses = static_cast<int>(job.witnesses.size());
  out.witnesses_outside = static_cast<int>(outside.size());
}

}  // namespace

WorkspaceBoundary compute_boundary(const MechanismModel& mechanism, const BoundaryRequest& request) {
  BoundaryJob job(mechanism, request);
  sample_joint_space(job);
  if (job.serial && job.planar) sample_witnesses(job);
  seed_from_declared_start(job);
  seed_from_samples(job);
  InverseKinematicsOptions ik_options;
  ik_options.tolerance = 1e-10 * job.out.scale;
  const InverseKinematics ik(job.loop, job.nu, job.nv, job.ne, ik_options, job.loop_rv);
  if (job.serial && job.planar && request.ray_seeds > 0) seed_from_rays(job, ik_options);
  if (!job.serial && job.nu == job.ne && job.planar && request.ray_seeds > 0)
    seed_from_parallel_rays(job, ik);
  if (job.seeds.empty()) {
    report_no_seeds(job);
    return std::move(job.out);
  }
  job.say(fmt::format("scale {:g}, {} starts ({} projected from joint-space samples, {} from rays)",
                      job.out.scale, job.seeds.size(), job.projected, job.shot));
  const WorkspaceBoundary before_graph = job.out;
  trace_graph(job);
  if (job.serial && job.planar && request.classify) {
    classify(job, ik);
    reach_every_witness(job, ik_options, ik, before_graph);
  }
  return std::move(job.out);
}

}  // namespace frontier
