// A residual R: R^n -> R^(n-1) whose solution set is made of curves, as the continuation engine sees it.
//
// The user writes R once, as a function template on its scalar type (the code frontier-ad generates is of
// this kind); `Residual::from` instantiates it twice, on double (values, Newton corrections, residual checks)
// and on Taylor (series coefficients and Jacobians, through the tape of taylor.hpp).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "frontier/taylor.hpp"

namespace frontier {

class Residual {
 public:
  using DoubleFn = std::function<void(const double* U, double* R)>;
  using TaylorFn = std::function<void(const Taylor* U, Taylor* R)>;

  Residual(int unknowns, DoubleFn value, TaylorFn series)
      : unknowns_(unknowns), value_(std::move(value)), series_(std::move(series)) {
    if (unknowns < 2) {
      throw std::invalid_argument("a residual for curve continuation needs at least 2 unknowns, got " +
                                  std::to_string(unknowns));
    }
  }

  /// `f` is a generic callable `f(const T* U, T* R)`, called with T = double and T = Taylor.
  template <class F>
  static Residual from(int unknowns, F f) {
    return Residual(
        unknowns, [f](const double* U, double* R) { f(U, R); }, [f](const Taylor* U, Taylor* R) { f(U, R); });
  }

  int unknowns() const { return unknowns_; }
  int equations() const { return unknowns_ - 1; }

  Eigen::VectorXd operator()(const Eigen::VectorXd& U) const {
    Eigen::VectorXd R(equations());
    value_(U.data(), R.data());
    return R;
  }
  /// R(U) into caller-owned storage (no allocation), for the loops that evaluate it many times.
  void evaluate(const double* U, double* R) const { value_(U, R); }

  /// R(U) + shift, a constant vector of n - 1 values: the perturbed system of the branch-switching
  /// fallback (branch_graph.cpp), which unfolds a singular point into regular curves.
  Residual shifted(const Eigen::VectorXd& shift) const {
    if (shift.size() != equations()) throw std::invalid_argument("Residual::shifted: wrong size");
    DoubleFn value = value_;
    TaylorFn series = series_;
    return Residual(
        unknowns_,
        [value, shift](const double* U, double* R) {
          value(U, R);
          for (Eigen::Index i = 0; i < shift.size(); ++i) R[i] += shift[i];
        },
        [series, shift](const Taylor* U, Taylor* R) {
          series(U, R);
          for (Eigen::Index i = 0; i < shift.size(); ++i) R[i] = R[i] + Taylor(shift[i]);
        });
  }

  /// Records R at U0 on `tape` (inputs: U, outputs: R).
  void record(const Eigen::VectorXd& U0, Tape& tape) const;

  /// The Jacobian R'(U0), (n-1) x n.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& U0) const;

 private:
  int unknowns_;
  DoubleFn value_;
  TaylorFn series_;
};

inline void Residual::record(const Eigen::VectorXd& U0, Tape& tape) const {
  Tape::Recording recording(tape);
  std::vector<Taylor> U(static_cast<std::size_t>(unknowns_)), R(static_cast<std::size_t>(equations()));
  for (int i = 0; i < unknowns_; ++i) U[static_cast<std::size_t>(i)] = tape.input(U0[i]);
  series_(U.data(), R.data());
  for (const Taylor& r : R) tape.output(r);
}

/// The Jacobian of a recorded tape.
inline Eigen::MatrixXd jacobian_of(const Tape& tape) {
  Eigen::MatrixXd J(tape.num_outputs(), tape.num_inputs());
  tape.jacobian(J.data());
  return J;
}

inline Eigen::MatrixXd Residual::jacobian(const Eigen::VectorXd& U0) const {
  // Newton corrections and determinants ask for thousands of Jacobians per branch: a pooled tape is
  // re-recorded, so that its storage is allocated once.
  ScratchTape tape;
  record(U0, *tape);
  return jacobian_of(*tape);
}

}  // namespace frontier
