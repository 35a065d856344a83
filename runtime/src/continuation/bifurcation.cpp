// Simple bifurcation points: geometric-series detector, location on the curve, bifurcation equation.
#include "frontier/bifurcation.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace frontier {

std::optional<double> geometric_series_ratio(const Patch& patch, double tolerance) {
  const int K = patch.order();
  if (K < 4) return std::nullopt;
  const Eigen::VectorXd u = patch.coefficients.col(K), v = patch.coefficients.col(K - 1),
                        w = patch.coefficients.col(K - 2);
  const double nu = u.norm(), nv = v.norm(), nw = w.norm();
  if (nu == 0 || nv == 0 || nw == 0) return std::nullopt;
  const double c1 = u.dot(v) / (nu * nv), c2 = v.dot(w) / (nv * nw);
  if (std::fabs(c1) < 1 - tolerance || std::fabs(c2) < 1 - tolerance) return std::nullopt;
  const double r1 = nv / nu, r2 = nw / nv;
  if (std::fabs(r1 / r2 - 1) > tolerance) return std::nullopt;
  return c1 > 0 ? r1 : -r1;
}

double bordered_determinant(const Residual& residual, const Eigen::VectorXd& U,
                            const Eigen::VectorXd& direction) {
  const Eigen::MatrixXd J = residual.jacobian(U);
  const std::optional<Eigen::VectorXd> t = tangent_at(J, direction);
  if (!t) return 0.0;
  Eigen::MatrixXd A(U.size(), U.size());
  A.topRows(U.size() - 1) = J;
  A.row(U.size() - 1) = t->transpose();
  return A.partialPivLu().determinant();
}

namespace {

// R recorded once at U, for the many second directional derivatives that the bifurcation equations and
// the extended system need: recording is the expensive part, an order-2 sweep of the tape is cheap.
class SecondOrder {
 public:
  SecondOrder(const Residual& residual, const Eigen::VectorXd& U) { residual.record(U, *tape_); }

  Eigen::MatrixXd jacobian() const { return jacobian_of(*tape_); }

  // R''(U)[d, d] / 2: the order-2 coefficient of R(U + a d).
  Eigen::VectorXd half_second_derivative(const Eigen::VectorXd& d) {
    tape_->prepare(2);
    for (int i = 0; i < tape_->num_inputs(); ++i) tape_->input_coefficient(i, 1) = d[i];
    tape_->sweep(1);
    tape_->sweep(2);
    Eigen::VectorXd c(tape_->num_outputs());
    for (int i = 0; i < tape_->num_outputs(); ++i) c[i] = tape_->output_coefficient(i, 2);
    return c;
  }

  // The Hessian of the scalar ψ · R(U), by polarisation of order-2 coefficients.
  Eigen::MatrixXd weighted_hessian(const Eigen::VectorXd& psi) {
    const Eigen::Index n = tape_->num_inputs();
    Eigen::VectorXd diag(n);
    Eigen::MatrixXd H(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      diag[j] = psi.dot(half_second_derivative(Eigen::VectorXd::Unit(n, j)));
      H(j, j) = 2 * diag[j];
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index k = j + 1; k < n; ++k) {
        const Eigen::VectorXd d = Eigen::VectorXd::Unit(n, j) + Eigen::VectorXd::Unit(n, k);
        H(j, k) = H(k, j) = psi.dot(half_second_derivative(d)) - diag[j] - diag[k];
      }
    }
    return H;
  }

 private:
  ScratchTape tape_;
};

// The unit roots ξ of ξ^T A_i ξ = 0 (i < m - 1) in R^m, mapped to tangents t = Φ ξ, equal up to sign kept
// once: Newton's method on (ξ^T A_i ξ, |ξ|² - 1) from points spread over the sphere. A root where that
// system's Jacobian has a null direction is no isolated root: it is a sample of a continuum of roots (or a
// double root), and is kept apart. MaxM bounds m at compile time (Eigen::Dynamic: no bound), so that the
// iteration's matrices live on the stack.
constexpr int kSmallSphere = 8;
// The Jacobian of the sphere system at a root is singular below this relative smallest singular value.
constexpr double kSingularRoot = 1e-6;
struct SphereRoots {
  std::vector<Eigen::VectorXd> isolated, singular;
};
template <int MaxM>
SphereRoots sphere_roots(const std::vector<Eigen::MatrixXd>& A, const Eigen::MatrixXd& Phi) {
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxM, 1>;
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxM, MaxM>;
  const Eigen::Index m = Phi.cols();
  std::vector<Matrix> quadrics;
  for (const Eigen::MatrixXd& a : A) quadrics.emplace_back(a);
  SphereRoots roots;
  constexpr int kStarts = 400;
  Vector xi(m), F(m), step(m), Axi(m);
  Matrix D(m, m);
  Eigen::ColPivHouseholderQR<Matrix> qr(m, m);
  auto evaluate = [&] {
    for (Eigen::Index i = 0; i + 1 < m; ++i) {
      Axi.noalias() = quadrics[static_cast<std::size_t>(i)] * xi;
      F[i] = xi.dot(Axi);
      D.row(i) = 2 * Axi.transpose();
    }
    F[m - 1] = xi.squaredNorm() - 1;
    D.row(m - 1) = 2 * xi.transpose();
  };
  for (int s = 0; s < kStarts; ++s) {
    // Points spread over the sphere: a deterministic low-discrepancy sequence of directions.
    for (Eigen::Index j = 0; j < m; ++j) {
      const double r = std::fmod((s + 1) * std::sqrt(2.0 + 3.0 * static_cast<double>(j)), 1.0);
      xi[j] = 2 * r - 1;
    }
    if (xi.norm() < 1e-3) continue;
    xi.normalize();
    bool converged = false;
    for (int it = 0; it < 50; ++it) {
      evaluate();
      // Near a continuum of roots Newton converges only linearly, and the steps would not fall below the
      // threshold below within the iterations: a root is taken once the equations hold to rounding.
      if (F.norm() <= 1e-13) {
        converged = true;
        break;
      }
      qr.compute(D);
      step = qr.solve(-F);
      if (!step.allFinite()) break;
      xi += step;
      if (step.norm() < 1e-14) {
        converged = F.norm() < 1e-10;
        break;
      }
    }
    if (!converged) continue;
    const Eigen::VectorXd t = (Phi * xi).normalized();
    bool known = false;
    for (const std::vector<Eigen::VectorXd>* kind : {&roots.isolated, &roots.singular}) {
      for (const Eigen::VectorXd& r : *kind) known = known || std::fabs(std::fabs(r.dot(t)) - 1) < 1e-8;
    }
    if (known) continue;
    evaluate();
    const Eigen::JacobiSVD<Matrix> svd(D);
    const bool singular = svd.singularValues()[m - 1] <= kSingularRoot * svd.singularValues()[0];
    (singular ? roots.singular : roots.isolated).push_back(t);
  }
  return roots;
}

// Branch tangents at a point of co-rank c >= 2: t = Φ ξ with |ξ| = 1 and ψ_i^T R''[t, t] = 0 for each of the
// c left null vectors, i.e. c quadratic forms ξ^T A_i ξ = 0 on the unit sphere of R^(c+1). Newton's method on
// (ξ^T A_i ξ = 0, |ξ|² = 1) from points spread over the sphere finds every root; roots equal up to sign are
// kept once (both orientations are returned).
//
// Where the roots form a continuum (a manifold of solutions through the point: every direction of its
// tangent space solves the equations to second order), the continuum is returned as an orthonormal basis
// of the directions its roots span, not as tangents: which curves of the manifold matter, and their
// tangents, the caller finds (branch_graph.cpp).
void degenerate_tangents(const Residual& residual, const Eigen::VectorXd& Ub, const Eigen::MatrixXd& Phi,
                         const Eigen::MatrixXd& Psi, BifurcationAnalysis& result) {
  const Eigen::Index m = Phi.cols();
  std::vector<Eigen::MatrixXd> A(static_cast<std::size_t>(Psi.cols()), Eigen::MatrixXd::Zero(m, m));
  std::vector<Eigen::VectorXd> diag(static_cast<std::size_t>(m));
  SecondOrder second(residual, Ub);
  for (Eigen::Index j = 0; j < m; ++j)
    diag[static_cast<std::size_t>(j)] = second.half_second_derivative(Phi.col(j));
  for (Eigen::Index j = 0; j < m; ++j) {
    for (Eigen::Index k = j; k < m; ++k) {
      const Eigen::VectorXd mixed =
          j == k ? Eigen::VectorXd(diag[static_cast<std::size_t>(j)])
                 : Eigen::VectorXd(0.5 *
                                   (second.half_second_derivative(Phi.col(j) + Phi.col(k)) -
                                    diag[static_cast<std::size_t>(j)] - diag[static_cast<std::size_t>(k)]));
      for (Eigen::Index i = 0; i < Psi.cols(); ++i) {
        A[static_cast<std::size_t>(i)](j, k) = A[static_cast<std::size_t>(i)](k, j) = Psi.col(i).dot(mixed);
      }
    }
  }
  // Each start costs up to 50 small QR solves: with matrices of a bounded size on the stack the 400 starts
  // allocate nothing (they were a third of the time of a slice where the roots form a curve).
  SphereRoots roots =
      m <= kSmallSphere ? sphere_roots<kSmallSphere>(A, Phi) : sphere_roots<Eigen::Dynamic>(A, Phi);
  // Singular roots that all lie along one direction are a double root (two branches tangent there), an
  // isolated root like the others; spanning two or more directions, they sample a continuum.
  if (!roots.singular.empty()) {
    Eigen::MatrixXd S(Phi.rows(), static_cast<Eigen::Index>(roots.singular.size()));
    for (std::size_t k = 0; k < roots.singular.size(); ++k)
      S.col(static_cast<Eigen::Index>(k)) = roots.singular[k];
    const Eigen::JacobiSVD<Eigen::MatrixXd> span(S, Eigen::ComputeThinU);
    Eigen::Index rank = 0;
    for (Eigen::Index k = 0; k < span.singularValues().size(); ++k)
      rank += span.singularValues()[k] > kSingularRoot * span.singularValues()[0] ? 1 : 0;
    if (rank >= 2) {
      result.continuum = span.matrixU().leftCols(rank);
    } else {
      roots.isolated.push_back(roots.singular.front());
    }
  }
  for (const Eigen::VectorXd& r : roots.isolated) {
    result.tangents.push_back(r);
    result.tangents.push_back(-r);
  }
}

}  // namespace

Eigen::VectorXd refine_bifurcation(const Residual& residual, const Eigen::VectorXd& estimate) {
  const Eigen::Index n = estimate.size();
  Eigen::VectorXd U = estimate;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual.jacobian(U), Eigen::ComputeFullU);
  Eigen::VectorXd psi = svd.matrixU().col(n - 2);  // the left singular vector of the smallest value
  for (int it = 0; it < 20; ++it) {
    SecondOrder second(residual, U);
    const Eigen::MatrixXd J = second.jacobian();
    Eigen::VectorXd G(2 * n);
    G.head(n - 1) = residual(U);
    G.segment(n - 1, n) = J.transpose() * psi;
    G[2 * n - 1] = psi.squaredNorm() - 1;
    Eigen::MatrixXd DG = Eigen::MatrixXd::Zero(2 * n, 2 * n - 1);
    DG.block(0, 0, n - 1, n) = J;
    DG.block(n - 1, 0, n, n) = second.weighted_hessian(psi);
    DG.block(n - 1, n, n, n - 1) = J.transpose();
    DG.block(2 * n - 1, n, 1, n - 1) = 2 * psi.transpose();
    const Eigen::VectorXd step = DG.colPivHouseholderQr().solve(-G);
    U += step.head(n);
    psi += step.tail(n - 1);
    if (step.lpNorm<Eigen::Infinity>() <= 1e-15 * (1 + U.lpNorm<Eigen::Infinity>())) break;
  }
  return U;
}

std::optional<Eigen::VectorXd> refine_singular_point(const Residual& residual,
                                                     const Eigen::VectorXd& estimate, int corank,
                                                     double tolerance) {
  const Eigen::Index n = estimate.size(), m = n - 1, c = corank;
  if (c < 1 || c > m) return std::nullopt;
  Eigen::VectorXd U = estimate;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(residual.jacobian(U), Eigen::ComputeFullU);
  Eigen::MatrixXd Psi = svd.matrixU().rightCols(c);  // the left singular vectors of the c smallest values
  const Eigen::Index pairs = c * (c + 1) / 2;
  const Eigen::Index rows = m + n * c + pairs, cols = n + m * c;
  double scale = 1.0;  // of J^T ψ: the largest singular value at the estimate, for the convergence test
  if (svd.singularValues().size() > 0) scale = std::max(1.0, svd.singularValues()[0]);
  for (int it = 0; it < 30; ++it) {
    SecondOrder second(residual, U);
    const Eigen::MatrixXd J = second.jacobian();
    Eigen::VectorXd G(rows);
    Eigen::MatrixXd DG = Eigen::MatrixXd::Zero(rows, cols);
    G.head(m) = residual(U);
    DG.block(0, 0, m, n) = J;
    for (Eigen::Index i = 0; i < c; ++i) {
      G.segment(m + n * i, n) = J.transpose() * Psi.col(i);
      DG.block(m + n * i, 0, n, n) = second.weighted_hessian(Psi.col(i));
      DG.block(m + n * i, n + m * i, n, m) = J.transpose();
    }
    Eigen::Index row = m + n * c;
    for (Eigen::Index i = 0; i < c; ++i) {
      for (Eigen::Index j = i; j < c; ++j, ++row) {
        G[row] = Psi.col(i).dot(Psi.col(j)) - (i == j ? 1.0 : 0.0);
        DG.block(row, n + m * i, 1, m) += Psi.col(j).transpose();
        DG.block(row, n + m * j, 1, m) += Psi.col(i).transpose();
      }
    }
    if (!G.allFinite()) return std::nullopt;
    const bool converged = G.head(m).lpNorm<Eigen::Infinity>() <= tolerance &&
                           G.segment(m, n * c).lpNorm<Eigen::Infinity>() <= 1e-12 * scale;
    const Eigen::VectorXd step = DG.completeOrthogonalDecomposition().solve(-G);
    if (!step.allFinite()) return std::nullopt;
    if (converged && step.head(n).lpNorm<Eigen::Infinity>() <= 1e-13 * (1 + U.lpNorm<Eigen::Infinity>())) {
      return U;
    }
    U += step.head(n);
    for (Eigen::Index i = 0; i < c; ++i) Psi.col(i) += step.segment(n + m * i, m);
  }
  // Rounding may keep the last step above the threshold: the point is accepted on its residuals alone.
  const Eigen::MatrixXd J = residual.jacobian(U);
  if (residual(U).lpNorm<Eigen::Infinity>() <= tolerance &&
      (J.transpose() * Psi).lpNorm<Eigen::Infinity>() <= 1e-12 * scale)
    return U;
  return std::nullopt;
}

Eigen::VectorXd locate_bifurcation(const Residual& residual, const CurvePiece& curve,
                                   const CurvePiece& derivative, double lo, double hi, double tolerance) {
  // The piece's point corrected onto the curve; where Newton does not converge (next to a point of higher
  // co-rank) the piece's own point, which is on the curve to the piece's tolerance.
  auto point = [&](double theta) {
    const Eigen::VectorXd P = curve(theta);
    Eigen::VectorXd Q = P;
    return correct(residual, Q, derivative(theta).normalized(), tolerance, 30) ? Q : P;
  };
  // det is smooth with a simple root here: the Illinois variant of regula falsi brackets it superlinearly;
  // a rough root is enough, since the extended system then converges quadratically to the point itself.
  auto det = [&](double theta) { return bordered_determinant(residual, point(theta), derivative(theta)); };
  double f_lo = det(lo);
  double f_hi = det(hi);
  const double width = hi - lo;
  int side = 0;
  for (int it = 0; it < 60 && hi - lo > 1e-9 * width; ++it) {
    double mid = (f_lo * hi - f_hi * lo) / (f_lo - f_hi);
    if (!(mid > lo && mid < hi) || !std::isfinite(mid)) mid = 0.5 * (lo + hi);
    const double f = det(mid);
    if (f == 0) {
      lo = hi = mid;
      break;
    }
    if ((f < 0) == (f_lo < 0)) {
      lo = mid;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = mid;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  const Eigen::VectorXd bracketed = point(0.5 * (lo + hi));
  Eigen::VectorXd refined = refine_bifurcation(residual, bracketed);
  // Next to a point where more null directions meet, the extended system is nearly singular as well, and
  // its Gauss-Newton may settle on a least-squares point off R = 0 (beside a node of high co-rank): such a
  // point is no point of the curve, and the bracketed one is kept.
  const double on_curve = std::max(tolerance, residual(bracketed).lpNorm<Eigen::Infinity>());
  if (!(residual(refined).lpNorm<Eigen::Infinity>() <= on_curve)) return bracketed;
  return refined;
}

BifurcationAnalysis analyse_bifurcation(const Residual& residual, const Eigen::VectorXd& Ub) {
  BifurcationAnalysis result;
  const Eigen::MatrixXd J = residual.jacobian(Ub);
  const Eigen::Index n = J.cols();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd sigma = svd.singularValues();  // n - 1 values, decreasing
  const double largest = sigma.size() > 0 ? sigma[0] : 0.0;
  const double threshold = 1e-7 * (largest > 1.0 ? largest : 1.0);
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma[i] > threshold ? 1 : 0;
  const int nullity = static_cast<int>(n) - rank;
  result.corank = nullity - 1;
  if (nullity < 2) return result;  // a regular point
  if (nullity > 2) {
    degenerate_tangents(residual, Ub, svd.matrixV().rightCols(nullity), svd.matrixU().rightCols(nullity - 1),
                        result);
    result.perturbation_used = result.tangents.empty();
    return result;
  }

  const Eigen::VectorXd phi1 = svd.matrixV().col(n - 2), phi2 = svd.matrixV().col(n - 1);
  const Eigen::VectorXd psi = svd.matrixU().col(n - 2);
  SecondOrder second(residual, Ub);
  const double A = psi.dot(second.half_second_derivative(phi1));
  const double C = psi.dot(second.half_second_derivative(phi2));
  const double B = psi.dot(second.half_second_derivative(phi1 + phi2)) - A - C;  // R''[φ1, φ2]
  // A cos²θ + B cosθ sinθ + C sin²θ = (A + C)/2 + ((A - C)/2) cos 2θ + (B/2) sin 2θ = 0.
  const double amplitude = 0.5 * std::hypot(A - C, B);
  const double mean = 0.5 * (A + C);
  if (amplitude <= 1e-12 * (std::fabs(A) + std::fabs(B) + std::fabs(C)) || std::fabs(mean) > amplitude) {
    result.perturbation_used = true;  // no transversal crossing: the caller falls back to perturbation
    return result;
  }
  const double phase = std::atan2(B, A - C);
  const double spread = std::acos(-mean / amplitude);
  for (double two_theta : {phase + spread, phase - spread}) {
    const double theta = 0.5 * two_theta;
    const Eigen::VectorXd t = (std::cos(theta) * phi1 + std::sin(theta) * phi2).normalized();
    result.tangents.push_back(t);
    result.tangents.push_back(-t);
  }
  return result;
}

}  // namespace frontier
