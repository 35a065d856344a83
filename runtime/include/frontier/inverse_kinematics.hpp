// Inverse kinematics by the mechanism's own loop equations: is an output point u reachable, and by which
// inputs v?
//
// A mechanism is its loop residual R(u, v) = 0 (n_e equations, n_u outputs, n_v inputs). Joint ranges are
// built into v by the smooth map theta = c + r sin v, so every real v is admissible and u is reachable
// exactly when R(u, .) has a real zero. This is the independent test that tells the outer boundary from
// interior barriers (planar_workspace.hpp): it never looks at the boundary equations, so it cannot inherit
// their mistakes.
//
// The solve is a Levenberg-Marquardt iteration in v, minimum-norm when the mechanism is redundant (n_e <
// n_v):
//     dv = -J^T (J J^T + lambda I)^-1 R    (n_e <= n_v),      dv = -(J^T J + lambda I)^-1 J^T R    (n_e >
//     n_v),
// with J = R_v by central differences (step 6e-6 max(1, |v_j|): truncation and rounding errors both near
// 1e-11, far below what the iteration needs, since a Jacobian error only slows Newton to linear convergence
// at that rate). lambda is relative to the mean squared singular value of J, shrinks tenfold after a step
// that lowers |R| and grows tenfold until one does; near a boundary the smallest singular value tends to 0
// and the damping keeps the steps finite.
//
// Starts: the hint (when given) and a few deterministic perturbations of it, then v = 0 (the middle of every
// joint range), then `starts - 1` pseudo-random points of [-pi, pi]^n_v from a fixed seed (splitmix64, so the
// answer is the same on every platform). A hint that sits on a singular configuration (a boundary sample) is
// a stationary point of |R|^2 for an output moved off the boundary along the impeded direction: the gradient
// J^T R vanishes there, which is why perturbed copies of it are tried too.
//
// A point is reported reachable only with a v that satisfies |R(u, v)|_inf <= tolerance: a least-squares
// minimum just outside the workspace (residual about the distance to the boundary) is never taken for a
// solution. A point missed from every start is reported unreachable; the number of starts buys robustness.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace frontier {

/// R(u, v): writes the n_e residuals from the n_u outputs and the n_v inputs.
using LoopResidual = std::function<void(const double* u, const double* v, double* R)>;
/// R(u, v) and ∂R/∂v into J (column-major, equations x inputs); without it the Jacobian is taken by central
/// differences of the residual.
using LoopJacobian = std::function<void(const double* u, const double* v, double* R, double* J)>;

struct InverseKinematicsOptions {
  int starts = 64;             // v = 0 and starts - 1 pseudo-random points of [-pi, pi]^n_v
  double tolerance = 1e-10;    // |R|_inf for a solution, in the residual's units
  int max_iterations = 40;     // Jacobian evaluations per start
  std::uint64_t seed = 1;      // of the pseudo-random starts
  int hint_perturbations = 8;  // perturbed copies of a hint tried after it
  double hint_spread = 0.1;    // size of those perturbations, per input (radians for the sin map)
  // A start is also abandoned when |R|^2 has not fallen below `min_progress` times its value
  // `progress_window` iterations earlier (0: never). Near a zero the iteration converges quadratically,
  // by orders of magnitude per step; towards a least-squares minimum that is not a zero (a point outside
  // the workspace) it creeps, by a few percent or less, and would otherwise run to max_iterations. For
  // searches where a point wrongly taken as unreachable costs little (the ray seeds of compute_boundary).
  double min_progress = 0.0;
  int progress_window = 3;
};

class InverseKinematics {
 public:
  /// Throws std::invalid_argument for an empty residual, non-positive sizes or meaningless options.
  InverseKinematics(LoopResidual residual, int outputs, int inputs, int equations,
                    InverseKinematicsOptions options = {}, LoopJacobian jacobian = {});

  /// Some v with |R(u, v)|_inf <= tolerance, or nothing when no start converges. `hint`, when given, is a v
  /// near the answer (for a point just off a boundary sample: that sample's v) and is tried first.
  /// Throws std::invalid_argument when u (or the hint) has the wrong size or is not finite.
  std::optional<Eigen::VectorXd> solve(const Eigen::VectorXd& u, const Eigen::VectorXd* hint = nullptr) const;
  bool reachable(const Eigen::VectorXd& u, const Eigen::VectorXd* hint = nullptr) const {
    return solve(u, hint).has_value();
  }
  /// Whether u is reached from `hint` or its perturbed copies alone, without the other starts: a cheap test
  /// that finds a point near a known solution and may miss one far from it. Throws as solve().
  bool reachable_near(const Eigen::VectorXd& u, const Eigen::VectorXd& hint) const {
    return search(u, &hint, false).has_value();
  }

  int outputs() const { return outputs_; }
  int inputs() const { return inputs_; }
  int equations() const { return equations_; }
  const InverseKinematicsOptions& options() const { return options_; }

 private:
  // solve(), with the fixed starts tried after the hint only when `all_starts`.
  std::optional<Eigen::VectorXd> search(const Eigen::VectorXd& u, const Eigen::VectorXd* hint,
                                        bool all_starts) const;

  LoopResidual residual_;
  LoopJacobian jacobian_;  // may be empty
  int outputs_, inputs_, equations_;
  InverseKinematicsOptions options_;
  std::vector<Eigen::VectorXd> starts_;              // fixed at construction
  std::vector<Eigen::VectorXd> hint_perturbations_;  // unit-spread offsets added to a hint
};

}  // namespace frontier
