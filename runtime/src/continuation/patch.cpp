// ANM patches: series coefficients, validity range (polynomial or Padé), Newton correction.
#include "frontier/patch.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "frontier/pade.hpp"
#include "numerics/golden_section.hpp"

namespace frontier {

namespace {

// Q(a), Q'(a), Q''(a) of a scalar polynomial, by Horner's scheme.
void scalar_horner(const Eigen::VectorXd& q, double a, double& v, double& d, double& d2) {
  v = d = d2 = 0.0;
  for (Eigen::Index k = q.size() - 1; k >= 0; --k) {
    d2 = d2 * a + 2.0 * d;
    d = d * a + v;
    v = v * a + q[k];
  }
}

// The Padé form: U = U_0 + W, W = N/Q, W' = (N' - W Q')/Q, W'' = (N'' - 2 W' Q' - W Q'')/Q.
void evaluate_rational(const Patch& p, double a, double* U, double* dU, double* d2U) {
  const Eigen::Index n = p.numerator.rows(), K = p.numerator.cols() - 1;
  const double* c = p.numerator.data();
  // W, W', W'' start as N, N', N'' (Horner on the numerator's columns).
  for (Eigen::Index i = 0; i < n; ++i) U[i] = c[K * n + i];
  double stack_d[16], stack_d2[16];
  std::vector<double> heap;
  double* d = stack_d;
  double* d2 = stack_d2;
  if (n > 16) {
    heap.resize(static_cast<std::size_t>(2 * n));
    d = heap.data();
    d2 = heap.data() + n;
  }
  std::fill(d, d + n, 0.0);
  std::fill(d2, d2 + n, 0.0);
  for (Eigen::Index k = K - 1; k >= 0; --k) {
    const double* ck = c + k * n;
    for (Eigen::Index i = 0; i < n; ++i) {
      d2[i] = d2[i] * a + 2.0 * d[i];
      d[i] = d[i] * a + U[i];
      U[i] = U[i] * a + ck[i];
    }
  }
  double q, qd, qd2;
  scalar_horner(p.denominator, a, q, qd, qd2);
  const double* U0 = p.coefficients.data();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double w = U[i] / q;
    const double wd = (d[i] - w * qd) / q;
    if (d2U) d2U[i] = (d2[i] - 2.0 * wd * qd - w * qd2) / q;
    if (dU) dU[i] = wd;
    U[i] = U0[i] + w;
  }
}

}  // namespace

namespace {

// Horner's scheme for components i0 .. i0 + B - 1 of a polynomial patch, with D derivatives (0, 1 or 2).
// Each component keeps its value and derivatives in registers through the whole recurrence, and the B
// components are independent chains that the processor overlaps; the operations on each component are
// those of the textbook recurrence, in the same order, so the result does not depend on B.
template <int B, int D>
void horner_block(const double* c, Eigen::Index n, Eigen::Index K, double a, Eigen::Index i0, double* U,
                  double* dU, double* d2U) {
  double u[B], d[B], d2[B];
  for (int b = 0; b < B; ++b) {
    u[b] = c[K * n + i0 + b];
    d[b] = 0.0;
    d2[b] = 0.0;
  }
  for (Eigen::Index k = K - 1; k >= 0; --k) {
    const double* ck = c + k * n + i0;
    for (int b = 0; b < B; ++b) {
      if constexpr (D >= 2) d2[b] = d2[b] * a + 2.0 * d[b];
      if constexpr (D >= 1) d[b] = d[b] * a + u[b];
      u[b] = u[b] * a + ck[b];
    }
  }
  for (int b = 0; b < B; ++b) {
    U[i0 + b] = u[b];
    if constexpr (D >= 1) dU[i0 + b] = d[b];
    if constexpr (D >= 2) d2U[i0 + b] = d2[b];
  }
}

template <int D>
void horner_all(const double* c, Eigen::Index n, Eigen::Index K, double a, double* U, double* dU,
                double* d2U) {
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) horner_block<4, D>(c, n, K, a, i, U, dU, d2U);
  for (; i + 2 <= n; i += 2) horner_block<2, D>(c, n, K, a, i, U, dU, d2U);
  for (; i < n; ++i) horner_block<1, D>(c, n, K, a, i, U, dU, d2U);
}

}  // namespace

void Patch::evaluate(double a, double* U, double* dU, double* d2U) const {
  if (rational()) {
    evaluate_rational(*this, a, U, dU, d2U);
    return;
  }
  // Horner's scheme on the columns of the coefficient matrix (column-major: column k is contiguous), with
  // the first and second derivatives carried along the same recurrence. The searches along a patch call
  // this tens of thousands of times per graph: components go in register blocks (horner_block).
  const Eigen::Index n = coefficients.rows(), K = coefficients.cols() - 1;
  const double* c = coefficients.data();
  if (d2U && !dU) {
    // The second derivative needs the first: computed into scratch storage.
    double stack[16];
    std::vector<double> heap;
    double* d = stack;
    if (n > 16) {
      heap.resize(static_cast<std::size_t>(n));
      d = heap.data();
    }
    horner_all<2>(c, n, K, a, U, d, d2U);
  } else if (d2U) {
    horner_all<2>(c, n, K, a, U, dU, d2U);
  } else if (dU) {
    horner_all<1>(c, n, K, a, U, dU, nullptr);
  } else {
    horner_all<0>(c, n, K, a, U, nullptr, nullptr);
  }
}

Eigen::VectorXd Patch::at(double a) const {
  Eigen::VectorXd U(coefficients.rows());
  evaluate(a, U.data());
  return U;
}

Eigen::VectorXd Patch::derivative(double a) const {
  Eigen::VectorXd U(coefficients.rows()), d(coefficients.rows());
  evaluate(a, U.data(), d.data());
  return d;
}

double Patch::reach() const {
  const Eigen::MatrixXd& c = rational() ? numerator : coefficients;
  double r = 0.0, power = 1.0;
  for (Eigen::Index k = 1; k < c.cols(); ++k) {
    power *= a_max;
    r += power * c.col(k).norm();
  }
  // |N(a)/Q(a)| <= Σ a^k |N_k| / min Q on [0, a_max].
  return rational() ? r / denominator_floor : r;
}

Eigen::VectorXd Patch::component_reach() const {
  const Eigen::MatrixXd& c = rational() ? numerator : coefficients;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(c.rows());
  double power = 1.0;
  for (Eigen::Index k = 1; k < c.cols(); ++k) {
    power *= a_max;
    r += power * c.col(k).cwiseAbs();
  }
  return rational() ? Eigen::VectorXd(r / denominator_floor) : r;
}

double Patch::closest_parameter(const Eigen::VectorXd& point, double lo, double hi, int scan) const {
  const Eigen::Index n = coefficients.rows();
  // Stack storage for the usual sizes; the heap only for large systems.
  constexpr Eigen::Index kStack = 16;
  double stack[3 * kStack];
  std::vector<double> heap;
  double* buffer = stack;
  if (n > kStack) {
    heap.resize(static_cast<std::size_t>(3 * n));
    buffer = heap.data();
  }
  double *U = buffer, *dU = buffer + n, *d2U = buffer + 2 * n;
  const double* P = point.data();
  auto distance2 = [&](double a) {
    evaluate(a, U);
    double d = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) d += (U[i] - P[i]) * (U[i] - P[i]);
    return d;
  };
  // g(a) = <U(a) - P, U'(a)>, half the derivative of the squared distance, and g'(a).
  auto slope = [&](double a, double* g_prime) {
    evaluate(a, U, dU, d2U);
    double g = 0.0, gp = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      g += (U[i] - P[i]) * dU[i];
      gp += dU[i] * dU[i] + (U[i] - P[i]) * d2U[i];
    }
    if (g_prime) *g_prime = gp;
    return g;
  };

  double best_a = lo, best_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= scan; ++j) {
    const double a = lo + (hi - lo) * j / scan;
    const double d = distance2(a);
    if (d < best_d) best_d = d, best_a = a;
  }
  const double step = (hi - lo) / scan;
  double left = std::max(lo, best_a - step), right = std::min(hi, best_a + step);
  const double g_left = slope(left, nullptr), g_right = slope(right, nullptr);
  // The closest sample is an end of the range and the distance grows into the range from there: the end
  // itself (the usual answer when a point lies behind or beyond the patch).
  if (best_a == lo && g_left >= 0) return lo;
  if (best_a == hi && g_right <= 0) return hi;
  if (g_left < 0 && g_right > 0) {
    // A minimum inside the bracket: Newton's method, kept inside the shrinking bracket (bisection when a
    // step would leave it). Converges quadratically; the bracket guarantees it converges at all.
    double a = best_a;
    for (int it = 0; it < 60; ++it) {
      double gp = 0.0;
      const double g = slope(a, &gp);
      if (g == 0) return a;
      if (g < 0) {
        left = a;
      } else {
        right = a;
      }
      double next = gp > 0 ? a - g / gp : 0.5 * (left + right);
      if (!(next > left && next < right)) next = 0.5 * (left + right);
      const double change = std::fabs(next - a);
      a = next;
      if (change <= 1e-16 * (1.0 + std::fabs(a)) || right - left <= 1e-16 * (1.0 + std::fabs(right))) break;
    }
    return a;
  }
  // No sign change of the slope: the minimum is at an end of the bracket, or the distance is not unimodal
  // there. Golden-section search, one new evaluation per step.
  numerics::GoldenSection search;
  search.width = 1e-16;
  return numerics::golden_section_minimum(distance2, left, right, search);
}

std::optional<Eigen::VectorXd> tangent_at(const Eigen::MatrixXd& J, const Eigen::VectorXd& previous) {
  // The null space of the (n-1) x n Jacobian from a full QR of J^T: its last column.
  const Eigen::Index n = J.cols();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J.transpose());
  if (qr.rank() < n - 1) return std::nullopt;
  // Only the last column of Q: applying the Householder reflections to e_n is cheaper than forming Q.
  Eigen::VectorXd t = qr.householderQ() * Eigen::VectorXd::Unit(n, n - 1);
  if (previous.size() == n && previous.squaredNorm() > 0) {
    if (t.dot(previous) < 0) t = -t;
  } else {
    Eigen::Index i;
    t.cwiseAbs().maxCoeff(&i);
    if (t[i] < 0) t = -t;
  }
  return t.normalized();
}

bool correct(const Residual& residual, Eigen::VectorXd& U, const Eigen::VectorXd& t, double tolerance,
             int max_iterations, Eigen::MatrixXd* jacobian_at_start) {
  const Eigen::Index n = U.size();
  if (jacobian_at_start) jacobian_at_start->resize(0, 0);
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd rhs(n);
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd R = residual(U);
    if (!R.allFinite()) return false;
    if (R.lpNorm<Eigen::Infinity>() <= tolerance) {
      // One more step at no risk: it brings the residual to rounding level, which the next patch inherits.
      if (it > 0) return true;
    }
    if (it == 0 && jacobian_at_start) {
      *jacobian_at_start = residual.jacobian(U);
      A.topRows(n - 1) = *jacobian_at_start;
    } else {
      A.topRows(n - 1) = residual.jacobian(U);
    }
    A.row(n - 1) = t.transpose();
    rhs.head(n - 1) = -R;
    rhs[n - 1] = 0.0;
    const Eigen::VectorXd dU = A.partialPivLu().solve(rhs);
    if (!dU.allFinite()) return false;
    U += dU;
    if (dU.lpNorm<Eigen::Infinity>() <= 1e-15 * (1.0 + U.lpNorm<Eigen::Infinity>())) {
      return residual(U).lpNorm<Eigen::Infinity>() <= tolerance;
    }
  }
  return residual(U).lpNorm<Eigen::Infinity>() <= tolerance;
}

std::optional<Eigen::VectorXd> project(const Residual& residual, const Eigen::VectorXd& sample,
                                       double tolerance, int max_iterations) {
  Eigen::VectorXd U = sample;
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd R = residual(U);
    if (!R.allFinite()) return std::nullopt;
    if (R.lpNorm<Eigen::Infinity>() <= tolerance) return U;
    const Eigen::MatrixXd J = residual.jacobian(U);
    // J^+ R for a full-row-rank J: J^T (J J^T)^-1 R, through a complete orthogonal decomposition.
    const Eigen::VectorXd step = J.completeOrthogonalDecomposition().solve(R);
    if (!step.allFinite()) return std::nullopt;
    U -= step;
  }
  if (residual(U).lpNorm<Eigen::Infinity>() <= tolerance) return U;
  return std::nullopt;
}

namespace {

// A lower bound of the polynomial q on [0, h]: the smallest of `samples` + 1 equally spaced values minus half
// the spacing times a bound of |q'| on the interval.
double polynomial_floor(const Eigen::VectorXd& q, double h, int samples) {
  double slope = 0.0, power = 1.0;
  for (Eigen::Index i = 1; i < q.size(); ++i) {
    slope += static_cast<double>(i) * std::fabs(q[i]) * power;
    power *= h;
  }
  double smallest = std::numeric_limits<double>::infinity(), v, d, d2;
  for (int j = 0; j <= samples; ++j) {
    scalar_horner(q, h * j / samples, v, d, d2);
    smallest = std::min(smallest, v);
  }
  return smallest - 0.5 * (h / samples) * slope;
}

// Replaces the polynomial of `patch` by its Padé approximant where that reaches farther: the range starts at
// pade_max_growth times the polynomial's, capped at pade_pole_margin times the first positive real root of
// the denominator, and shrinks by 0.85 until the residual at twice as many points as the polynomial's check
// meets the tolerance; below the polynomial's range the polynomial is kept.
void try_pade(const Residual& residual, Patch& patch, const AnmOptions& options, double eps) {
  const std::optional<PadeApproximant> pade = pade_approximant(patch.coefficients);
  if (!pade) return;
  const double pole = smallest_positive_real_root(pade->denominator);
  const double polynomial = patch.residual_max <= eps ? patch.a_max : 0.0;
  double a = std::min(options.pade_max_growth * patch.a_max, options.pade_pole_margin * pole);
  Patch candidate = patch;
  candidate.numerator = pade->numerator;
  candidate.denominator = pade->denominator;
  const int n = static_cast<int>(patch.coefficients.rows());
  Eigen::VectorXd point(n), R(n - 1);
  const int checks = 2 * options.residual_checks;
  for (int shrink = 0; a > polynomial && shrink <= options.max_shrinks; ++shrink, a *= 0.85) {
    double worst = 0.0;
    // From the far end: a range that is too long nearly always fails there first, after one evaluation.
    for (int i = checks; i >= 1 && worst <= eps; --i) {
      candidate.evaluate(a * i / checks, point.data());
      residual.evaluate(point.data(), R.data());
      worst = R.allFinite() ? std::max(worst, R.lpNorm<Eigen::Infinity>())
                            : std::numeric_limits<double>::infinity();
    }
    if (worst > eps) continue;
    const double floor = polynomial_floor(pade->denominator, a, 256);
    if (!(floor > 0)) continue;
    candidate.a_max = a;
    candidate.residual_max = worst;
    candidate.denominator_floor = std::min(1.0, floor);
    patch = std::move(candidate);
    return;
  }
}

}  // namespace

Patch compute_patch(const Residual& residual, const Eigen::VectorXd& U0,
                    const Eigen::VectorXd& previous_tangent, const AnmOptions& options) {
  const int n = residual.unknowns();
  const int K = options.order;
  if (U0.size() != n) {
    throw std::invalid_argument("compute_patch: expected a point of " + std::to_string(n) +
                                " unknowns, got " + std::to_string(U0.size()));
  }
  if (K < 1) throw std::invalid_argument("compute_patch: the order must be at least 1");
  ScratchTape scratch;
  Tape& tape = *scratch;
  residual.record(U0, tape);
  const Eigen::MatrixXd J = jacobian_of(tape);
  if (!J.allFinite()) throw std::runtime_error("the Jacobian of the residual is not finite at this point");
  const std::optional<Eigen::VectorXd> t = tangent_at(J, previous_tangent);
  if (!t) throw std::runtime_error("the Jacobian is rank deficient: a singular point of the solution set");

  Eigen::MatrixXd A(n, n);
  A.topRows(n - 1) = J;
  A.row(n - 1) = t->transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);

  Patch patch;
  patch.determinant = lu.determinant();
  patch.coefficients.resize(n, K + 1);
  patch.coefficients.col(0) = U0;
  patch.coefficients.col(1) = *t;
  tape.prepare(K + 1);
  tape.sweep(1);
  tape.add_linear(1, t->data());
  Eigen::VectorXd rhs(n);
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n - 1);
  Eigen::VectorXd F_previous = F;  // F_K, the stand-in for F_{K+1} where it vanishes
  for (int k = 2; k <= K + 1; ++k) {
    tape.sweep(k);  // the inputs' order-k coefficients are 0: the outputs hold F_k
    F_previous = F;
    for (int i = 0; i < n - 1; ++i) F[i] = tape.output_coefficient(i, k);
    if (k == K + 1) break;
    rhs.head(n - 1) = -F;
    rhs[n - 1] = 0.0;
    const Eigen::VectorXd Uk = lu.solve(rhs);
    if (!Uk.allFinite())
      throw std::runtime_error("the series coefficients are not finite (NaN in the residual?)");
    patch.coefficients.col(k) = Uk;
    tape.add_linear(k, Uk.data());
  }

  // Validity range.
  const double eps = options.tolerance * options.scale;
  const double u1 = patch.coefficients.col(1).norm();
  double a_coefficient = std::numeric_limits<double>::infinity();
  if (K >= 2) {
    const double uK = patch.coefficients.col(K).norm();
    const double uK1 = K >= 3 ? patch.coefficients.col(K - 1).norm() : 0.0;
    if (K >= 3 && uK < 1e-3 * uK1) {
      a_coefficient = std::pow(options.coefficient_delta * u1 / uK1, 1.0 / (K - 2));
    } else if (uK > 0) {
      a_coefficient = std::pow(options.coefficient_delta * u1 / uK, 1.0 / (K - 1));
    }
  }
  double a_residual = std::numeric_limits<double>::infinity();
  const double fK1 = F.lpNorm<Eigen::Infinity>();
  const double fK = F_previous.lpNorm<Eigen::Infinity>();
  if (fK1 < 1e-3 * fK && K >= 2) {
    a_residual = std::pow(eps / fK, 1.0 / K);
  } else if (fK1 > 0) {
    a_residual = std::pow(eps / fK1, 1.0 / (K + 1));
  }
  double a = a_residual;
  if (options.criterion == RangeCriterion::kCoefficient) a = a_coefficient;
  if (options.criterion == RangeCriterion::kBoth) a = std::min(a_residual, a_coefficient);
  if (!std::isfinite(a)) a = 1.0;  // an exact polynomial curve (a straight line): any range; bounded here

  // The residual at points of the patch, shrinking the range until all meet the tolerance.
  Eigen::VectorXd point(n), R(n - 1);
  for (int shrink = 0;; ++shrink) {
    double worst = 0.0;
    for (int i = 1; i <= options.residual_checks; ++i) {
      patch.evaluate(a * i / options.residual_checks, point.data());
      residual.evaluate(point.data(), R.data());
      worst = std::max(worst,
                       R.allFinite() ? R.lpNorm<Eigen::Infinity>() : std::numeric_limits<double>::infinity());
    }
    patch.residual_max = worst;
    if (worst <= eps || shrink == options.max_shrinks) break;
    a *= 0.7;
  }
  patch.a_max = a;
  if (options.pade && K >= 3) try_pade(residual, patch, options, eps);
  if (patch.residual_max > eps) {
    throw std::runtime_error("no patch meets the tolerance here (the residual stays at " +
                             std::to_string(patch.residual_max) + ")");
  }
  return patch;
}

}  // namespace frontier
