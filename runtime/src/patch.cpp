// ANM patches: series coefficients, validity range, Newton correction.
#include "frontier/patch.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace frontier {

Eigen::VectorXd Patch::at(double a) const {
  Eigen::VectorXd U = coefficients.col(coefficients.cols() - 1);
  for (Eigen::Index k = coefficients.cols() - 2; k >= 0; --k) U = U * a + coefficients.col(k);
  return U;
}

Eigen::VectorXd Patch::derivative(double a) const {
  const Eigen::Index K = coefficients.cols() - 1;
  Eigen::VectorXd d = static_cast<double>(K) * coefficients.col(K);
  for (Eigen::Index k = K - 1; k >= 1; --k) d = d * a + static_cast<double>(k) * coefficients.col(k);
  return d;
}

double Patch::closest_parameter(const Eigen::VectorXd& point, double lo, double hi, int scan) const {
  double best_a = lo, best_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= scan; ++j) {
    const double a = lo + (hi - lo) * j / scan;
    const double d = (at(a) - point).norm();
    if (d < best_d) best_d = d, best_a = a;
  }
  const double step = (hi - lo) / scan;
  double left = std::max(lo, best_a - step), right = std::min(hi, best_a + step);
  for (int it = 0; it < 100 && right - left > 1e-16 * (1.0 + std::fabs(right)); ++it) {
    const double m1 = left + 0.381966 * (right - left), m2 = left + 0.618034 * (right - left);
    if ((at(m1) - point).norm() < (at(m2) - point).norm()) {
      right = m2;
    } else {
      left = m1;
    }
  }
  return 0.5 * (left + right);
}

std::optional<Eigen::VectorXd> tangent_at(const Eigen::MatrixXd& J, const Eigen::VectorXd& previous) {
  // The null space of the (n-1) x n Jacobian from a full QR of J^T: its last column.
  const Eigen::Index n = J.cols();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J.transpose());
  if (qr.rank() < n - 1) return std::nullopt;
  Eigen::MatrixXd Q = qr.householderQ();
  Eigen::VectorXd t = Q.col(n - 1);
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
             int max_iterations) {
  const Eigen::Index n = U.size();
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd rhs(n);
  for (int it = 0; it < max_iterations; ++it) {
    const Eigen::VectorXd R = residual(U);
    if (!R.allFinite()) return false;
    if (R.lpNorm<Eigen::Infinity>() <= tolerance) {
      // One more step at no risk: it brings the residual to rounding level, which the next patch inherits.
      if (it > 0) return true;
    }
    A.topRows(n - 1) = residual.jacobian(U);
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

Patch compute_patch(const Residual& residual, const Eigen::VectorXd& U0,
                    const Eigen::VectorXd& previous_tangent, const AnmOptions& options) {
  const int n = residual.unknowns();
  const int K = options.order;
  if (U0.size() != n) {
    throw std::invalid_argument("compute_patch: expected a point of " + std::to_string(n) +
                                " unknowns, got " + std::to_string(U0.size()));
  }
  if (K < 1) throw std::invalid_argument("compute_patch: the order must be at least 1");
  Tape tape;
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
  for (int shrink = 0;; ++shrink) {
    double worst = 0.0;
    for (int i = 1; i <= options.residual_checks; ++i) {
      const Eigen::VectorXd R = residual(patch.at(a * i / options.residual_checks));
      worst = std::max(worst,
                       R.allFinite() ? R.lpNorm<Eigen::Infinity>() : std::numeric_limits<double>::infinity());
    }
    patch.residual_max = worst;
    if (worst <= eps || shrink == options.max_shrinks) break;
    a *= 0.7;
  }
  patch.a_max = a;
  if (patch.residual_max > eps) {
    throw std::runtime_error("no patch meets the tolerance here (the residual stays at " +
                             std::to_string(patch.residual_max) + ")");
  }
  return patch;
}

}  // namespace frontier
