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

  /// B^T [R(U); w . (U - U0)], B an n x (n - 1) matrix: R with one linear equation added and the n
  /// equations combined into n - 1. Where the solutions of R are a surface (J of rank n - 2) and w fixes
  /// the position on it, the pair has rank n - 1; B spans its range at U0, so that this system is regular
  /// there and its curve through U0 is the curve of R on which w . U stays put (branch_graph.cpp).
  Residual pinned(const Eigen::VectorXd& w, const Eigen::VectorXd& U0, const Eigen::MatrixXd& B) const {
    if (w.size() != unknowns_ || U0.size() != unknowns_ || B.rows() != unknowns_ || B.cols() != equations()) {
      throw std::invalid_argument("Residual::pinned: wrong sizes");
    }
    DoubleFn value = value_;
    TaylorFn series = series_;
    const int m = equations();
    return Residual(
        unknowns_,
        [value, w, U0, B, m](const double* U, double* R) {
          Eigen::VectorXd full(m + 1);
          value(U, full.data());
          full[m] = w.dot(Eigen::Map<const Eigen::VectorXd>(U, U0.size()) - U0);
          Eigen::Map<Eigen::VectorXd>(R, m) = B.transpose() * full;
        },
        [series, w, U0, B, m](const Taylor* U, Taylor* R) {
          std::vector<Taylor> full(static_cast<std::size_t>(m + 1));
          series(U, full.data());
          Taylor pin(-w.dot(U0));
          for (Eigen::Index j = 0; j < w.size(); ++j) pin = pin + Taylor(w[j]) * U[j];
          full[static_cast<std::size_t>(m)] = pin;
          for (int i = 0; i < m; ++i) {
            Taylor r(0.0);
            for (int j = 0; j <= m; ++j) r = r + Taylor(B(j, i)) * full[static_cast<std::size_t>(j)];
            R[i] = r;
          }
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
