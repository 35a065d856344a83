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

  /// A derivative of R that joins the system as an equation of its own: ∂R_row/∂U_column, by the central
  /// difference (R_row(U + h e_column) - R_row(U - h e_column)) / 2h. Where a coordinate sits at a double
  /// root of R_row all along a curve (two roots that stay together), R alone is singular along the curve
  /// and this equation, which holds all along it, makes it regular (deflation). The difference is exact for
  /// R quadratic in U_column and otherwise O(h²) off the derivative: the traced curve has U_column O(h²)
  /// off the double root, where R_row differs from its value there by O(h⁴), and it solves R = 0 all the
  /// same.
  struct Fold {
    int row = 0, column = 0;
    double step = 0;  // h: the caller's choice (branch_graph.cpp takes 1e-4 x the scale)
  };

  /// B^T [R(U); F(U); W^T (U - U0)], F the `folds` (Fold above, f of them), W an n x p matrix and B an
  /// (n - 1 + f + p) x (n - 1) one: R with f derivatives and p linear equations added and the stack combined
  /// into n - 1 equations. Where the solutions of R form a manifold of dimension p + 1 (J of rank
  /// n - 1 - p) and the columns of W fix the position on it but for one direction, or where folds give the
  /// rank that J lacks along a curve on which R has a double root in a coordinate, the stack has rank n - 1;
  /// B spans its range at U0, so that this system is regular there and its curve through U0 is the curve of
  /// R on which W^T U stays put and the folds' derivatives vanish (branch_graph.cpp). B is fixed: along a
  /// long curve the stack's range turns, and where B no longer spans it the system is singular although
  /// the curve is not, and its solutions drift off R = 0 (about a quarter turn round a circle where legs
  /// sit at their limits); the graph cuts such a branch back and goes on
  /// from its end on a system pinned afresh. A B that followed the range along the branch would avoid it.
  Residual pinned(const Eigen::MatrixXd& W, const Eigen::VectorXd& U0, const Eigen::MatrixXd& B,
                  const std::vector<Fold>& folds = {}) const {
    const int m = equations();
    const int p = static_cast<int>(W.cols());
    const int f = static_cast<int>(folds.size());
    if (W.rows() != unknowns_ || p + f < 1 || U0.size() != unknowns_ || B.rows() != m + f + p ||
        B.cols() != m) {
      throw std::invalid_argument("Residual::pinned: wrong sizes");
    }
    for (const Fold& fold : folds) {
      if (fold.row < 0 || fold.row >= m || fold.column < 0 || fold.column >= unknowns_ || !(fold.step > 0))
        throw std::invalid_argument("Residual::pinned: a fold outside R");
    }
    const int n = unknowns_;
    DoubleFn value = value_;
    TaylorFn series = series_;
    return Residual(
        n,
        [value, W, U0, B, folds, m, f, p, n](const double* U, double* R) {
          Eigen::VectorXd full(m + f + p), plus(m), minus(m);
          value(U, full.data());
          Eigen::VectorXd V = Eigen::Map<const Eigen::VectorXd>(U, n);
          for (int k = 0; k < f; ++k) {
            const Fold& fold = folds[static_cast<std::size_t>(k)];
            const double u = V[fold.column];
            V[fold.column] = u + fold.step;
            value(V.data(), plus.data());
            V[fold.column] = u - fold.step;
            value(V.data(), minus.data());
            V[fold.column] = u;
            full[m + k] = (plus[fold.row] - minus[fold.row]) / (2 * fold.step);
          }
          full.tail(p) = W.transpose() * (V - U0);
          Eigen::Map<Eigen::VectorXd>(R, m) = B.transpose() * full;
        },
        [series, W, U0, B, folds, m, f, p, n](const Taylor* U, Taylor* R) {
          std::vector<Taylor> full(static_cast<std::size_t>(m + f + p));
          series(U, full.data());
          std::vector<Taylor> V(U, U + n), plus(static_cast<std::size_t>(m)), minus(plus);
          for (int k = 0; k < f; ++k) {
            const Fold& fold = folds[static_cast<std::size_t>(k)];
            const auto c = static_cast<std::size_t>(fold.column);
            V[c] = U[c] + Taylor(fold.step);
            series(V.data(), plus.data());
            V[c] = U[c] - Taylor(fold.step);
            series(V.data(), minus.data());
            V[c] = U[c];
            const auto r = static_cast<std::size_t>(fold.row);
            full[static_cast<std::size_t>(m + k)] = (plus[r] - minus[r]) * Taylor(0.5 / fold.step);
          }
          for (int k = 0; k < p; ++k) {
            Taylor pin(-W.col(k).dot(U0));
            for (Eigen::Index j = 0; j < W.rows(); ++j) pin = pin + Taylor(W(j, k)) * U[j];
            full[static_cast<std::size_t>(m + f + k)] = pin;
          }
          for (int i = 0; i < m; ++i) {
            Taylor r(0.0);
            for (int j = 0; j < m + f + p; ++j) r = r + Taylor(B(j, i)) * full[static_cast<std::size_t>(j)];
            R[i] = r;
          }
        },
        jacobian_ ? JacobianFn([jacobian = jacobian_, W, U0, B, folds, m, f, p, n](const double* U, double* R,
                                                                                   double* J) {
          Eigen::VectorXd full(m + f + p), Rplus(m), Rminus(m);
          Eigen::MatrixXd Jfull(m + f + p, n), Jm(m, n), Jplus(m, n), Jminus(m, n);
          jacobian(U, full.data(), Jm.data());
          Jfull.topRows(m) = Jm;
          Eigen::VectorXd V = Eigen::Map<const Eigen::VectorXd>(U, n);
          for (int k = 0; k < f; ++k) {
            const Fold& fold = folds[static_cast<std::size_t>(k)];
            const double u = V[fold.column];
            V[fold.column] = u + fold.step;
            jacobian(V.data(), Rplus.data(), Jplus.data());
            V[fold.column] = u - fold.step;
            jacobian(V.data(), Rminus.data(), Jminus.data());
            V[fold.column] = u;
            full[m + k] = (Rplus[fold.row] - Rminus[fold.row]) / (2 * fold.step);
            Jfull.row(m + k) = (Jplus.row(fold.row) - Jminus.row(fold.row)) / (2 * fold.step);
          }
          Jfull.bottomRows(p) = W.transpose();
          full.tail(p) = W.transpose() * (V - U0);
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
