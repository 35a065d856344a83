// A residual R: R^n -> R^(n-1) whose solution set is made of curves, as the continuation engine sees it.
//
// The user writes R once, as a function template on its scalar type (the code frontier-ad generates is of
// this kind); `Residual::from` instantiates it three times: on double (values, residual checks), on Taylor
// (series coefficients and second derivatives, through the tape of taylor.hpp) and on Jet (R with its
// Jacobian in one evaluation, jet.hpp, for the Newton corrections, tangents and determinants). A residual
// with more than 16 unknowns, or one built without the Jet route, takes its Jacobian from the tape.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "frontier/jet.hpp"
#include "frontier/taylor.hpp"

namespace frontier {

class Residual {
 public:
  using DoubleFn = std::function<void(const double* U, double* R)>;
  using TaylorFn = std::function<void(const Taylor* U, Taylor* R)>;
  /// R(U) into R and R'(U) into J, column-major (n - 1) x n.
  using JacobianFn = std::function<void(const double* U, double* R, double* J)>;

  /// The largest number of unknowns whose Jacobian `from` computes on Jets.
  static constexpr int kMaxJetUnknowns = kLargeJet;

  Residual(int unknowns, DoubleFn value, TaylorFn series, JacobianFn jacobian = nullptr)
      : unknowns_(unknowns),
        value_(std::move(value)),
        series_(std::move(series)),
        jacobian_(std::move(jacobian)) {
    if (unknowns < 2) {
      throw std::invalid_argument("a residual for curve continuation needs at least 2 unknowns, got " +
                                  std::to_string(unknowns));
    }
  }

  /// `f` is a generic callable `f(const T* U, T* R)`, called with T = double, Taylor and Jet<N>.
  template <class F>
  static Residual from(int unknowns, F f) {
    return Residual(
        unknowns, [f](const double* U, double* R) { f(U, R); }, [f](const Taylor* U, Taylor* R) { f(U, R); },
        jet_route(unknowns, unknowns - 1, f));
  }

  /// The Jacobian route on Jets of a generic `f(const T* U, T* R)` with n unknowns and m equations;
  /// nullptr beyond kMaxJetUnknowns.
  template <class F>
  static JacobianFn jet_route(int n, int m, F f) {
    return for_jet_size<JacobianFn>(n, [f, n, m](auto size) -> JacobianFn {
      return [f, n, m](const double* U, double* R, double* J) {
        jet_jacobian<decltype(size)::value>(f, n, m, U, R, J, m);
      };
    });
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
        },
        jacobian_ ? JacobianFn([jacobian = jacobian_, shift](const double* U, double* R, double* J) {
          jacobian(U, R, J);
          for (Eigen::Index i = 0; i < shift.size(); ++i) R[i] += shift[i];
        })
                  : JacobianFn());
  }

  /// B^T [R(U); W^T (U - U0)], W an n x p matrix and B an (n - 1 + p) x (n - 1) one: R with p linear
  /// equations added and the n - 1 + p equations combined into n - 1. Where the solutions of R form a
  /// manifold of dimension p + 1 (J of rank n - 1 - p) and the columns of W fix the position on it but for
  /// one direction, the stack has rank n - 1; B spans its range at U0, so that this system is regular there
  /// and its curve through U0 is the curve of R on which W^T U stays put (branch_graph.cpp).
  Residual pinned(const Eigen::MatrixXd& W, const Eigen::VectorXd& U0, const Eigen::MatrixXd& B) const {
    const int m = equations();
    const int p = static_cast<int>(W.cols());
    if (W.rows() != unknowns_ || p < 1 || U0.size() != unknowns_ || B.rows() != m + p || B.cols() != m) {
      throw std::invalid_argument("Residual::pinned: wrong sizes");
    }
    DoubleFn value = value_;
    TaylorFn series = series_;
    return Residual(
        unknowns_,
        [value, W, U0, B, m, p](const double* U, double* R) {
          Eigen::VectorXd full(m + p);
          value(U, full.data());
          full.tail(p) = W.transpose() * (Eigen::Map<const Eigen::VectorXd>(U, U0.size()) - U0);
          Eigen::Map<Eigen::VectorXd>(R, m) = B.transpose() * full;
        },
        [series, W, U0, B, m, p](const Taylor* U, Taylor* R) {
          std::vector<Taylor> full(static_cast<std::size_t>(m + p));
          series(U, full.data());
          for (int k = 0; k < p; ++k) {
            Taylor pin(-W.col(k).dot(U0));
            for (Eigen::Index j = 0; j < W.rows(); ++j) pin = pin + Taylor(W(j, k)) * U[j];
            full[static_cast<std::size_t>(m + k)] = pin;
          }
          for (int i = 0; i < m; ++i) {
            Taylor r(0.0);
            for (int j = 0; j < m + p; ++j) r = r + Taylor(B(j, i)) * full[static_cast<std::size_t>(j)];
            R[i] = r;
          }
        },
        jacobian_ ? JacobianFn([jacobian = jacobian_, W, U0, B, m, p](const double* U, double* R, double* J) {
          const Eigen::Index n = U0.size();
          Eigen::VectorXd full(m + p);
          Eigen::MatrixXd Jfull(m + p, n);
          Eigen::MatrixXd Jm(m, n);
          jacobian(U, full.data(), Jm.data());
          Jfull.topRows(m) = Jm;
          Jfull.bottomRows(p) = W.transpose();
          full.tail(p) = W.transpose() * (Eigen::Map<const Eigen::VectorXd>(U, n) - U0);
          Eigen::Map<Eigen::VectorXd>(R, m) = B.transpose() * full;
          Eigen::Map<Eigen::MatrixXd>(J, m, n) = B.transpose() * Jfull;
        })
                  : JacobianFn());
  }

  /// Records R at U0 on `tape` (inputs: U, outputs: R).
  void record(const Eigen::VectorXd& U0, Tape& tape) const;

  /// The Jacobian R'(U0), (n-1) x n: on Jets where the residual has that route, else from the tape.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& U0) const;
  /// The same from a recorded Taylor tape, whatever the residual has: the independent route.
  Eigen::MatrixXd tape_jacobian(const Eigen::VectorXd& U0) const;
  /// Whether jacobian() evaluates on Jets.
  bool has_jet_jacobian() const { return static_cast<bool>(jacobian_); }

 private:
  int unknowns_;
  DoubleFn value_;
  TaylorFn series_;
  JacobianFn jacobian_;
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

inline Eigen::MatrixXd Residual::tape_jacobian(const Eigen::VectorXd& U0) const {
  // A pooled tape is re-recorded, so that its storage is allocated once.
  ScratchTape tape;
  record(U0, *tape);
  return jacobian_of(*tape);
}

inline Eigen::MatrixXd Residual::jacobian(const Eigen::VectorXd& U0) const {
  if (!jacobian_) return tape_jacobian(U0);
  Eigen::MatrixXd J(equations(), unknowns_);
  // The value comes with the Jacobian and is not needed here: on the stack for the sizes of the Jet route.
  double local[kMaxJetUnknowns];
  std::vector<double> heap(equations() > kMaxJetUnknowns ? static_cast<std::size_t>(equations()) : 0);
  jacobian_(U0.data(), heap.empty() ? local : heap.data(), J.data());
  return J;
}

}  // namespace frontier
