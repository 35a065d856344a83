// Inverse kinematics: damped, minimum-norm Gauss-Newton (Levenberg-Marquardt) on the loop residual from
// several deterministic starts. The method and its choices are explained in inverse_kinematics.hpp.
#include "frontier/inverse_kinematics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace frontier {

namespace {

// splitmix64: a tiny generator whose output is fixed by its definition, unlike the distributions of <random>,
// whose results may differ between standard libraries.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi), from the top 53 bits.
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

// Relative step of the central differences: about cbrt(machine epsilon), which balances the O(h^2) truncation
// error against the O(eps / h) rounding error.
constexpr double kDifferenceStep = 6e-6;
// The damping is relative to the mean squared singular value of J; these are its start and its bounds. The
// lower bound keeps J J^T + lambda I positive definite when J is rank deficient; it is far below the squared
// smallest singular value at a point 1e-6 (relative) inside a boundary, so it does not slow the convergence
// there.
constexpr double kInitialDamping = 1e-3;
constexpr double kMinDamping = 1e-14;
constexpr double kMaxDamping = 1e12;
// A start is abandoned when an iteration lowers |R|^2 by less than this fraction: it is creeping towards a
// least-squares minimum that is not a zero (a point outside the workspace, or a local minimum), and at that
// rate the tolerance is out of reach within max_iterations. Beside a fold the minimum is a singular
// configuration, where Gauss-Newton converges slowly: a smaller fraction let those starts run to the
// iteration cap, most of the classification's cost.
constexpr double kStagnation = 1e-6;

// What one search needs of the solver: the residual, its Jacobian (may be empty), the options and starts.
struct Problem {
  const LoopResidual& residual;
  const LoopJacobian& jacobian;
  const InverseKinematicsOptions& options;
  int equations, inputs;
  const std::vector<Eigen::VectorXd>& starts;
  const std::vector<Eigen::VectorXd>& hint_perturbations;
};

// A matrix of r x c, whether its sizes are fixed (then r and c are those sizes) or dynamic.
template <class Matrix>
Matrix sized(Eigen::Index rows, Eigen::Index cols = 1) {
  Matrix m;
  m.resize(rows, cols);
  return m;
}

// The vectors and matrices of one Levenberg-Marquardt run, sized once per solve: the ray seeds and the
// classification call solve() thousands of times. For systems of up to three equations and three inputs
// (E and V) their sizes are fixed at compile time, so that nothing is allocated and Eigen unrolls the small
// products and the LDLT factorisation, which otherwise cost as much as the residual and its Jacobian.
template <int E, int V>
struct Workspace {
  static constexpr int kSmall =
      (E == Eigen::Dynamic || V == Eigen::Dynamic) ? Eigen::Dynamic : (E < V ? E : V);
  using Residuals = Eigen::Matrix<double, E, 1>;
  using Inputs = Eigen::Matrix<double, V, 1>;
  using Square = Eigen::Matrix<double, kSmall, kSmall>;

  Workspace(int equations, int inputs)
      : R(sized<Residuals>(equations)),
        R_new(sized<Residuals>(equations)),
        Rp(sized<Residuals>(equations)),
        Rm(sized<Residuals>(equations)),
        y(sized<Eigen::Matrix<double, kSmall, 1>>(std::min(equations, inputs))),
        v(sized<Inputs>(inputs)),
        vp(sized<Inputs>(inputs)),
        vm(sized<Inputs>(inputs)),
        v_new(sized<Inputs>(inputs)),
        dv(sized<Inputs>(inputs)),
        J(sized<Eigen::Matrix<double, E, V>>(equations, inputs)),
        A(sized<Square>(std::min(equations, inputs), std::min(equations, inputs))),
        ldlt(std::min(equations, inputs)) {}
  Residuals R, R_new, Rp, Rm;
  Eigen::Matrix<double, kSmall, 1> y;
  Inputs v, vp, vm, v_new, dv;
  Eigen::Matrix<double, E, V> J;
  Square A;
  Eigen::LDLT<Square> ldlt;
  std::vector<double> history;  // |R|^2 at the start of each iteration, for min_progress
};

// R(u, v) into R (NaN where the residual writes nothing).
template <class Residuals, class Inputs>
void evaluate(const Problem& problem, const double* u, const Inputs& v, Residuals& R) {
  R.setConstant(std::numeric_limits<double>::quiet_NaN());
  problem.residual(u, v.data(), R.data());
}

// J = R_v at w.v: the mechanism's own Jacobian, or central differences of the residual.
template <int E, int V>
void jacobian(const Problem& problem, const double* u, Workspace<E, V>& w) {
  if (problem.jacobian) {
    problem.jacobian(u, w.v.data(), w.Rp.data(), w.J.data());
    return;
  }
  for (int j = 0; j < problem.inputs; ++j) {
    const double h = kDifferenceStep * std::max(1.0, std::fabs(w.v[j]));
    w.vp = w.v;
    w.vm = w.v;
    w.vp[j] += h;
    w.vm[j] -= h;
    evaluate(problem, u, w.vp, w.Rp);
    evaluate(problem, u, w.vm, w.Rm);
    w.J.col(j) = (w.Rp - w.Rm) / (w.vp[j] - w.vm[j]);
  }
}

// The damped step dv for damping lambda: minimum-norm when the mechanism is redundant. With fixed sizes
// only the branch that fits them is compiled.
template <int E, int V>
void damped_step(const Problem& problem, double lambda, Workspace<E, V>& w) {
  constexpr bool kFixed = E != Eigen::Dynamic && V != Eigen::Dynamic;
  if constexpr (!kFixed || E <= V) {
    if (problem.equations <= problem.inputs) {
      w.A.noalias() = w.J * w.J.transpose();
      w.A.diagonal().array() += lambda;
      w.ldlt.compute(w.A);
      w.y = w.ldlt.solve(w.R);
      w.dv.noalias() = -w.J.transpose() * w.y;
      return;
    }
  }
  if constexpr (!kFixed || E > V) {
    w.A.noalias() = w.J.transpose() * w.J;
    w.A.diagonal().array() += lambda;
    w.ldlt.compute(w.A);
    w.y.noalias() = w.J.transpose() * w.R;
    w.dv = -w.ldlt.solve(w.y);
  }
}

// Levenberg-Marquardt from w.v (updated in place); true when it reaches the tolerance.
template <int E, int V>
bool iterate(const Problem& problem, const double* u, Workspace<E, V>& w) {
  const InverseKinematicsOptions& options = problem.options;
  evaluate(problem, u, w.v, w.R);
  if (!w.R.allFinite()) return false;
  double f = w.R.squaredNorm();
  double damping = kInitialDamping;
  const bool watch_progress = options.min_progress > 0 && options.progress_window > 0;
  if (watch_progress) {
    w.history.clear();
    w.history.push_back(f);
  }
  for (int it = 0; it < options.max_iterations; ++it) {
    if (w.R.template lpNorm<Eigen::Infinity>() <= options.tolerance) return true;
    jacobian(problem, u, w);
    if (!w.J.allFinite()) return false;
    const double scale = w.J.squaredNorm() / std::min(problem.equations, problem.inputs);
    if (!(scale > 0)) return false;  // R does not depend on v here: no direction to move in
    bool accepted = false;
    double f_new = f;
    while (damping <= kMaxDamping) {
      damped_step(problem, damping * scale, w);
      if (w.dv.allFinite()) {
        w.v_new = w.v + w.dv;
        evaluate(problem, u, w.v_new, w.R_new);
        if (w.R_new.allFinite() && w.R_new.squaredNorm() < f) {
          w.v.swap(w.v_new);
          w.R.swap(w.R_new);
          f_new = w.R.squaredNorm();
          damping = std::max(damping / 10, kMinDamping);
          accepted = true;
          break;
        }
      }
      damping *= 10;
    }
    if (!accepted) return w.R.template lpNorm<Eigen::Infinity>() <= options.tolerance;
    if (w.R.template lpNorm<Eigen::Infinity>() <= options.tolerance) return true;
    if (f - f_new <= kStagnation * f) return false;
    f = f_new;
    if (watch_progress) {
      w.history.push_back(f);
      const std::size_t n = w.history.size(), window = static_cast<std::size_t>(options.progress_window);
      if (n > window && f > options.min_progress * w.history[n - 1 - window]) return false;
    }
  }
  return w.R.template lpNorm<Eigen::Infinity>() <= options.tolerance;
}

// The hint and its perturbations, then (when `all_starts`) the fixed starts, until one converges.
template <int E, int V>
std::optional<Eigen::VectorXd> search_from_starts(const Problem& problem, const double* u,
                                                  const Eigen::VectorXd* hint, bool all_starts) {
  Workspace<E, V> w(problem.equations, problem.inputs);
  if (hint != nullptr) {
    w.v = *hint;
    if (iterate(problem, u, w)) return Eigen::VectorXd(w.v);
    for (const Eigen::VectorXd& dv : problem.hint_perturbations) {
      w.v = *hint + dv;
      if (iterate(problem, u, w)) return Eigen::VectorXd(w.v);
    }
  }
  for (std::size_t k = 0; all_starts && k < problem.starts.size(); ++k) {
    w.v = problem.starts[k];
    if (iterate(problem, u, w)) return Eigen::VectorXd(w.v);
  }
  return std::nullopt;
}

using Search = std::optional<Eigen::VectorXd> (*)(const Problem&, const double*, const Eigen::VectorXd*,
                                                  bool);

template <int E>
Search search_for_inputs(int inputs) {
  switch (inputs) {
    case 1:
      return &search_from_starts<E, 1>;
    case 2:
      return &search_from_starts<E, 2>;
    case 3:
      return &search_from_starts<E, 3>;
    default:
      return &search_from_starts<Eigen::Dynamic, Eigen::Dynamic>;
  }
}

// The search with fixed sizes for up to three equations and inputs, dynamic sizes otherwise.
Search search_for(int equations, int inputs) {
  switch (equations) {
    case 1:
      return search_for_inputs<1>(inputs);
    case 2:
      return search_for_inputs<2>(inputs);
    case 3:
      return search_for_inputs<3>(inputs);
    default:
      return &search_from_starts<Eigen::Dynamic, Eigen::Dynamic>;
  }
}

}  // namespace

InverseKinematics::InverseKinematics(LoopResidual residual, int outputs, int inputs, int equations,
                                     InverseKinematicsOptions options, LoopJacobian jacobian)
    : residual_(std::move(residual)),
      jacobian_(std::move(jacobian)),
      outputs_(outputs),
      inputs_(inputs),
      equations_(equations),
      options_(options) {
  if (!residual_) throw std::invalid_argument("InverseKinematics: the loop residual is empty");
  if (outputs <= 0 || inputs <= 0 || equations <= 0) {
    throw std::invalid_argument("InverseKinematics: expected positive sizes, got " + std::to_string(outputs) +
                                " outputs, " + std::to_string(inputs) + " inputs, " +
                                std::to_string(equations) + " equations");
  }
  if (options_.starts < 1) throw std::invalid_argument("InverseKinematics: expected at least 1 start");
  if (options_.max_iterations < 1)
    throw std::invalid_argument("InverseKinematics: expected at least 1 iteration");
  if (!(options_.tolerance > 0) || !std::isfinite(options_.tolerance)) {
    throw std::invalid_argument("InverseKinematics: the tolerance must be positive and finite");
  }
  if (options_.hint_perturbations < 0 || !(options_.hint_spread >= 0) ||
      !std::isfinite(options_.hint_spread)) {
    throw std::invalid_argument(
        "InverseKinematics: hint perturbations must be >= 0 with a finite spread >= 0");
  }
  if (!(options_.min_progress >= 0 && options_.min_progress < 1) || options_.progress_window < 1) {
    throw std::invalid_argument("InverseKinematics: expected min_progress in [0, 1) and a window >= 1");
  }
  SplitMix64 random(options_.seed);
  starts_.push_back(Eigen::VectorXd::Zero(inputs_));
  for (int k = 1; k < options_.starts; ++k) {
    Eigen::VectorXd v(inputs_);
    for (int j = 0; j < inputs_; ++j) v[j] = random.uniform(-M_PI, M_PI);
    starts_.push_back(std::move(v));
  }
  for (int k = 0; k < options_.hint_perturbations; ++k) {
    Eigen::VectorXd dv(inputs_);
    for (int j = 0; j < inputs_; ++j) dv[j] = random.uniform(-1.0, 1.0);
    hint_perturbations_.push_back(options_.hint_spread * dv);
  }
}

std::optional<Eigen::VectorXd> InverseKinematics::solve(const Eigen::VectorXd& u,
                                                        const Eigen::VectorXd* hint) const {
  return search(u, hint, true);
}

std::optional<Eigen::VectorXd> InverseKinematics::search(const Eigen::VectorXd& u,
                                                         const Eigen::VectorXd* hint, bool all_starts) const {
  if (u.size() != outputs_) {
    throw std::invalid_argument("InverseKinematics::solve: expected " + std::to_string(outputs_) +
                                " outputs, got " + std::to_string(u.size()));
  }
  if (!u.allFinite()) throw std::invalid_argument("InverseKinematics::solve: the output point is not finite");
  if (hint != nullptr) {
    if (hint->size() != inputs_) {
      throw std::invalid_argument("InverseKinematics::solve: expected a hint of " + std::to_string(inputs_) +
                                  " inputs, got " + std::to_string(hint->size()));
    }
    if (!hint->allFinite()) throw std::invalid_argument("InverseKinematics::solve: the hint is not finite");
  }
  const Problem problem{residual_, jacobian_, options_, equations_, inputs_, starts_, hint_perturbations_};
  return search_for(equations_, inputs_)(problem, u.data(), hint, all_starts);
}

}  // namespace frontier
