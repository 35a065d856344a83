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

// The vectors and matrices of one Levenberg-Marquardt run, sized once per solve: the ray seeds and the
// classification call solve() thousands of times, and per-evaluation temporaries were most of their cost.
struct InverseKinematics::Workspace {
  Workspace(int equations, int inputs)
      : R(equations),
        R_new(equations),
        Rp(equations),
        Rm(equations),
        y(equations <= inputs ? equations : inputs),
        vp(inputs),
        vm(inputs),
        v_new(inputs),
        dv(inputs),
        J(equations, inputs),
        A(std::min(equations, inputs), std::min(equations, inputs)),
        ldlt(std::min(equations, inputs)) {}
  Eigen::VectorXd R, R_new, Rp, Rm, y, vp, vm, v_new, dv;
  Eigen::MatrixXd J, A;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  std::vector<double> history;  // |R|^2 at the start of each iteration, for min_progress
};

void InverseKinematics::evaluate(const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                                 Eigen::VectorXd& R) const {
  R.setConstant(std::numeric_limits<double>::quiet_NaN());
  residual_(u.data(), v.data(), R.data());
}

bool InverseKinematics::iterate(const Eigen::VectorXd& u, Eigen::VectorXd& v, Workspace& w) const {
  Eigen::VectorXd& R = w.R;
  Eigen::MatrixXd& J = w.J;
  evaluate(u, v, R);
  if (!R.allFinite()) return false;
  double f = R.squaredNorm();
  double damping = kInitialDamping;
  const bool watch_progress = options_.min_progress > 0 && options_.progress_window > 0;
  if (watch_progress) {
    w.history.clear();
    w.history.push_back(f);
  }
  for (int it = 0; it < options_.max_iterations; ++it) {
    if (R.lpNorm<Eigen::Infinity>() <= options_.tolerance) return true;
    if (jacobian_) {
      jacobian_(u.data(), v.data(), w.Rp.data(), J.data());
    }
    for (int j = 0; !jacobian_ && j < inputs_; ++j) {
      const double h = kDifferenceStep * std::max(1.0, std::fabs(v[j]));
      w.vp = v;
      w.vm = v;
      w.vp[j] += h;
      w.vm[j] -= h;
      evaluate(u, w.vp, w.Rp);
      evaluate(u, w.vm, w.Rm);
      J.col(j) = (w.Rp - w.Rm) / (w.vp[j] - w.vm[j]);
    }
    if (!J.allFinite()) return false;
    const double scale = J.squaredNorm() / std::min(equations_, inputs_);
    if (!(scale > 0)) return false;  // R does not depend on v here: no direction to move in
    bool accepted = false;
    double f_new = f;
    while (damping <= kMaxDamping) {
      const double lambda = damping * scale;
      if (equations_ <= inputs_) {
        w.A.noalias() = J * J.transpose();
        w.A.diagonal().array() += lambda;
        w.ldlt.compute(w.A);
        w.y = w.ldlt.solve(R);
        w.dv.noalias() = -J.transpose() * w.y;
      } else {
        w.A.noalias() = J.transpose() * J;
        w.A.diagonal().array() += lambda;
        w.ldlt.compute(w.A);
        w.y.noalias() = J.transpose() * R;
        w.dv = -w.ldlt.solve(w.y);
      }
      if (w.dv.allFinite()) {
        w.v_new = v + w.dv;
        evaluate(u, w.v_new, w.R_new);
        if (w.R_new.allFinite() && w.R_new.squaredNorm() < f) {
          v.swap(w.v_new);
          R.swap(w.R_new);
          f_new = R.squaredNorm();
          damping = std::max(damping / 10, kMinDamping);
          accepted = true;
          break;
        }
      }
      damping *= 10;
    }
    if (!accepted) return R.lpNorm<Eigen::Infinity>() <= options_.tolerance;
    if (R.lpNorm<Eigen::Infinity>() <= options_.tolerance) return true;
    if (f - f_new <= kStagnation * f) return false;
    f = f_new;
    if (watch_progress) {
      w.history.push_back(f);
      const std::size_t n = w.history.size(), window = static_cast<std::size_t>(options_.progress_window);
      if (n > window && f > options_.min_progress * w.history[n - 1 - window]) return false;
    }
  }
  return R.lpNorm<Eigen::Infinity>() <= options_.tolerance;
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
  Workspace w(equations_, inputs_);
  Eigen::VectorXd v(inputs_);
  if (hint != nullptr) {
    v = *hint;
    if (iterate(u, v, w)) return v;
    for (const Eigen::VectorXd& dv : hint_perturbations_) {
      v = *hint + dv;
      if (iterate(u, v, w)) return v;
    }
  }
  for (std::size_t k = 0; all_starts && k < starts_.size(); ++k) {
    v = starts_[k];
    if (iterate(u, v, w)) return v;
  }
  return std::nullopt;
}

}  // namespace frontier
