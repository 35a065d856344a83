// Padé approximants of ANM patches: the common denominator from the orthogonalisation of the last
// coefficient against the lower ones, the numerator, and the denominator's first positive real root.
#include "frontier/pade.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace frontier {

namespace {

// Below this fraction of the geometric mean of its neighbours a coefficient counts as zero: the odd or even
// coefficients at a symmetric point are rounding noise, some 1e-16 of the others, never a direction.
constexpr double kVanishing = 1e-10;
// A lower coefficient adds a direction when its part orthogonal to the ones kept is above this fraction of
// it (unit columns): below, the least-squares coefficients would be ill-conditioned.
constexpr double kIndependent = 1e-8;
// U_K is in the span of the kept coefficients when its remainder is below this fraction of it.
constexpr double kInSpan = 1e-13;

bool vanishing(const Eigen::MatrixXd& C, int k) {
  const int K = static_cast<int>(C.cols()) - 1;
  const double s = C.col(k).norm();
  if (s == 0) return true;
  if (k <= 1) return false;
  if (k < K) return s <= kVanishing * std::sqrt(C.col(k - 1).norm() * C.col(k + 1).norm());
  // The last one: compared with the continuation of the two before it.
  const double s1 = C.col(k - 1).norm(), s2 = C.col(k - 2).norm();
  return s2 > 0 && s <= kVanishing * s1 * s1 / s2;
}

}  // namespace

std::optional<PadeApproximant> pade_approximant(const Eigen::MatrixXd& coefficients) {
  const Eigen::Index n = coefficients.rows();
  const int K = static_cast<int>(coefficients.cols()) - 1;
  if (K < 3) return std::nullopt;
  // The last coefficient that carries information: where U_K vanishes by symmetry, U_{K-1} stands in.
  int last = K;
  if (vanishing(coefficients, last)) --last;
  if (last < 3 || vanishing(coefficients, last)) return std::nullopt;

  // Gram-Schmidt (twice, for orthogonality to rounding) of U_{last-1}, U_{last-2}, ... on unit columns.
  const Eigen::VectorXd target = coefficients.col(last).normalized();
  Eigen::MatrixXd basis(n, 0);
  std::vector<int> lags;
  for (int i = 1; i < last && basis.cols() < n; ++i) {
    if (vanishing(coefficients, last - i)) continue;
    Eigen::VectorXd v = coefficients.col(last - i).normalized();
    for (int pass = 0; pass < 2; ++pass) v -= basis * (basis.transpose() * v);
    const double remainder = v.norm();
    if (remainder < kIndependent) continue;
    basis.conservativeResize(n, basis.cols() + 1);
    basis.col(basis.cols() - 1) = v / remainder;
    lags.push_back(i);
    Eigen::VectorXd r = target - basis * (basis.transpose() * target);
    r -= basis * (basis.transpose() * r);
    if (r.norm() <= kInSpan) break;
  }
  if (lags.empty()) return std::nullopt;

  // c: U_last ≈ Σ c_i U_{last - i}, least squares on the scaled columns (the kept ones are independent to
  // kIndependent, so the problem is well conditioned).
  Eigen::MatrixXd A(n, static_cast<Eigen::Index>(lags.size()));
  Eigen::VectorXd norms(static_cast<Eigen::Index>(lags.size()));
  for (std::size_t j = 0; j < lags.size(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    norms[col] = coefficients.col(last - lags[j]).norm();
    A.col(col) = coefficients.col(last - lags[j]) / norms[col];
  }
  const Eigen::VectorXd y = A.colPivHouseholderQr().solve(Eigen::VectorXd(coefficients.col(last)));
  if (!y.allFinite()) return std::nullopt;

  PadeApproximant p;
  const int L = lags.back();
  std::vector<double> q{1.0};  // (not q(L + 1) then q[0] = 1: GCC's null-dereference check misfires there)
  q.resize(static_cast<std::size_t>(L + 1), 0.0);
  for (std::size_t j = 0; j < lags.size(); ++j) {
    q[static_cast<std::size_t>(lags[j])] =
        -y[static_cast<Eigen::Index>(j)] / norms[static_cast<Eigen::Index>(j)];
  }
  p.denominator = Eigen::Map<const Eigen::VectorXd>(q.data(), L + 1);
  // N = Q (U - U_0) up to order K: N_m = Σ_{i=0..min(m-1, L)} Q_i U_{m-i}. Its order-`last` coefficient is
  // the remainder r (zero when U_last is in the span), so N/Q equals the series to order K.
  p.numerator = Eigen::MatrixXd::Zero(n, K + 1);
  for (int m = 1; m <= K; ++m) {
    for (int i = 0; i <= std::min(m - 1, L); ++i)
      p.numerator.col(m) += p.denominator[i] * coefficients.col(m - i);
  }
  if (!p.numerator.allFinite()) return std::nullopt;
  return p;
}

double smallest_positive_real_root(const Eigen::VectorXd& q) {
  Eigen::Index L = q.size() - 1;
  while (L > 0 && q[L] == 0) --L;  // the actual degree
  if (L <= 0) return std::numeric_limits<double>::infinity();
  // z^L q(1/z) = z^L + q_1 z^(L-1) + ... + q_L is monic (q_0 = 1); its roots are 1/a for the roots a of q.
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(L, L);
  for (Eigen::Index j = 0; j < L; ++j) companion(0, j) = -q[j + 1];
  for (Eigen::Index i = 1; i < L; ++i) companion(i, i - 1) = 1.0;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  double largest = 0.0;  // the largest positive real z is the smallest positive real a
  for (Eigen::Index i = 0; i < L; ++i) {
    const std::complex<double> z = solver.eigenvalues()[i];
    if (z.real() > 0 && std::fabs(z.imag()) <= 1e-6 * std::abs(z)) largest = std::max(largest, z.real());
  }
  return largest > 0 ? 1.0 / largest : std::numeric_limits<double>::infinity();
}

}  // namespace frontier
