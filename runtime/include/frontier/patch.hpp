// One step of the Asymptotic Numerical Method: a Taylor patch U(a) = U_0 + Σ_{k=1..K} a^k U_k of a solution
// curve of R(U) = 0, valid for a in [0, a_max].
//
//   order 1:  J U_1 = 0, |U_1| = 1, oriented along the previous tangent (J = R'(U_0));
//   order k:  [J; U_1^T] U_k = [-F_k; 0], F_k the order-k coefficient of R(U(a)) with U_k = 0.
//
// The bordered matrix is the same at every order: one LU factorisation per patch, K - 1 back-substitutions;
// F_k comes from the tape (taylor.hpp) at O(k) per operation. a is the pseudo-arclength <U(a) - U_0, U_1>.
//
// Validity range: the residual criterion (ε / |F_{K+1}|)^(1/(K+1)), the coefficient criterion
// (δ |U_1| / |U_K|)^(1/(K-1)), or the smaller of the two; where the odd or even coefficients vanish
// (symmetric points, or a circle, whose pseudo-arclength series is even) U_{K-1} and F_K stand in for U_K and
// F_{K+1}, so that a vanishing coefficient cannot inflate the range. Then |R(U(a))|∞ is evaluated at points
// of the patch and a_max shrinks until every one meets the tolerance ε.
//
// Padé approximants (AnmOptions::pade, pade.hpp): the series is recast as U_0 + N(a)/Q(a) with one scalar
// denominator; its range is capped before the first positive real root of Q (times pade_pole_margin) and
// grown from there, shrinking until the residual check passes; it replaces the polynomial only when that
// range is longer than the polynomial's. The patch keeps its Taylor coefficients (the bifurcation
// detectors read them) and adds the numerator and denominator, which at(), evaluate() and the rest use.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "frontier/residual.hpp"

namespace frontier {

/// Which estimate of the validity range a patch uses before its residual is checked along it.
enum class RangeCriterion {
  kResidual,     // (ε / |F_{K+1}|)^(1/(K+1)): the tolerance itself decides (default)
  kCoefficient,  // (δ |U_1| / |U_K|)^(1/(K-1)): the classical criterion of Cochelin et al.
  kBoth,         // the smaller of the two
};

struct AnmOptions {
  int order = 20;  // K; 1 selects the classical first-order method (Euler predictor, Newton corrector)
  RangeCriterion criterion = RangeCriterion::kResidual;
  double tolerance = 1e-10;         // ε: |R|∞ at every point of every patch, times `scale`
  double coefficient_delta = 1e-8;  // δ of the coefficient criterion
  double scale = 1.0;               // problem scale multiplying the tolerance
  int residual_checks = 8;          // points of each patch where |R| is evaluated
  int max_shrinks = 30;             // factor 0.7 each
  double first_order_step = 0.05;   // first-order method: initial step, grown or halved by the corrector
  bool pade = false;                // Padé approximants where they extend a patch's range (pade.hpp)
  // The Padé range stays below this fraction of the first positive real root of the denominator: near a
  // pole the rational function is steep, and a spurious pole between the residual checks would go unseen.
  double pade_pole_margin = 0.8;
  double pade_max_growth = 4.0;  // the Padé range is first tried at this many times the polynomial's
};

struct Patch {
  /// A Taylor patch of the ANM; a step of the first-order method; or a bridge over a bifurcation point or
  /// off a node. Steps and bridges are cubic Hermite pieces between two points of the curve.
  enum class Kind { kSeries, kStep, kBridge };
  Kind kind = Kind::kSeries;
  Eigen::MatrixXd coefficients;  // n x (K + 1), column k is U_k
  double a_max = 0.0;            // validity range
  double determinant = 0.0;      // det [J; U_1^T] at U_0
  double residual_max = 0.0;     // max |R|∞ found at the checked points
  // The Padé form (AnmOptions::pade): U(a) = U_0 + N(a)/Q(a), column m of `numerator` is N_m, `denominator`
  // holds Q_0 = 1, Q_1, ..., Q_L; both empty for a polynomial patch. `denominator_floor` is a lower bound
  // of Q on [0, a_max] (positive: the range ends before Q's first root), for reach().
  Eigen::MatrixXd numerator;
  Eigen::VectorXd denominator;
  double denominator_floor = 1.0;

  int order() const { return static_cast<int>(coefficients.cols()) - 1; }
  bool rational() const { return denominator.size() > 0; }
  Eigen::VectorXd start() const { return coefficients.col(0); }
  Eigen::VectorXd tangent() const { return coefficients.col(1); }
  /// U(a) by Horner's scheme.
  Eigen::VectorXd at(double a) const;
  /// dU/da.
  Eigen::VectorXd derivative(double a) const;
  Eigen::VectorXd end() const { return at(a_max); }
  /// U(a), and dU/da and d²U/da² when asked for, into caller-owned storage of n values each: no allocation,
  /// for the searches that evaluate a patch hundreds of times.
  void evaluate(double a, double* U, double* dU = nullptr, double* d2U = nullptr) const;
  /// A bound on the distance from the start of any point of the patch: Σ_{k>=1} a_max^k |U_k| (or the
  /// chord bound of a Hermite piece, which is the same sum; for a Padé patch Σ a_max^k |N_k| over the
  /// floor of the denominator). A point farther than this from start() plus a
  /// margin cannot be near the patch, which spares the closest-point search.
  double reach() const;
  /// The same bound component by component: entry i bounds |U_i(a) - U_i(0)| on [0, a_max]. Far tighter than
  /// reach() for a box on a few unknowns (the joints' v), where the others (ξ) move much.
  Eigen::VectorXd component_reach() const;
  /// The parameter in [lo, hi] of the patch point closest to `point`: a scan, then Newton's method on
  /// <U(a) - point, U'(a)> = 0 inside the bracket around the best sample (golden-section search where the
  /// bracket does not hold a sign change).
  double closest_parameter(const Eigen::VectorXd& point, double lo, double hi, int scan = 32) const;
};

/// The unit tangent of the solution curve at U0: the null vector of J, oriented along `previous` (which
/// may be zero: then the sign is that of the largest component). Empty when J is rank deficient, i.e.
/// when U0 is a singular point of the curve.
std::optional<Eigen::VectorXd> tangent_at(const Eigen::MatrixXd& J, const Eigen::VectorXd& previous);

/// Newton's method on [R(U); <U - U_guess, t>] = 0: moves U onto the curve across it, also at folds.
/// Returns false when it does not converge to `tolerance` in `max_iterations`. `jacobian_at_start`, when
/// given, receives J at the U passed in (its first iteration computes it anyway; empty when R is not
/// finite there), for a caller that also needs the Jacobian at that point.
bool correct(const Residual& residual, Eigen::VectorXd& U, const Eigen::VectorXd& t, double tolerance,
             int max_iterations = 12, Eigen::MatrixXd* jacobian_at_start = nullptr);

/// Minimum-norm Gauss-Newton from `sample`: U <- U - J^+ R(U), which lands on the solution set near the
/// sample. Used to find seeds on components that no other start reaches. Empty when it does not converge.
std::optional<Eigen::VectorXd> project(const Residual& residual, const Eigen::VectorXd& sample,
                                       double tolerance, int max_iterations = 30);

/// The patch at U0 (on the curve), with U_1 oriented along `previous_tangent`. Throws
/// std::runtime_error with the reason when the patch cannot be computed (singular J, NaN in R).
Patch compute_patch(const Residual& residual, const Eigen::VectorXd& U0,
                    const Eigen::VectorXd& previous_tangent, const AnmOptions& options);

}  // namespace frontier
