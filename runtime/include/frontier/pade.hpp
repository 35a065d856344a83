// Padé approximants of an ANM patch (AnmOptions::pade): the vector series U(a) - U_0 = Σ_{k=1..K} a^k U_k
// replaced by N(a) / Q(a), one scalar denominator Q common to every component, as in the ANM work of
// Cochelin, Damil and Potier-Ferry (1994) and Elhage-Hussein, Potier-Ferry and Damil (2000).
//
// The denominator comes from the orthogonalisation of the last coefficient against the lower ones: U_K is
// split into its projection Σ_i c_i U_{K-i} on the lower coefficients and a remainder r orthogonal to them,
// and Q(a) = 1 - Σ_i c_i a^i. With that Q, the order-K coefficient of Q(a) (U(a) - U_0) is r, so the
// numerator N = Q (U - U_0) truncated at order K keeps the rational function equal to the series up to
// order K: where the series is dominated by a singularity (a geometric series U_k ≈ α^-k u, a branch point)
// Q carries it, and N/Q stays accurate beyond the series' radius of validity.
//
// The published construction orthogonalises U_K against all of U_1..U_{K-1} (finite-element systems, where
// n >> K). Here n is small (2 for a planar curve, 7 for a 3R arm's system) and K - 1 > n coefficients
// are linearly dependent: the lower coefficients are taken from the top (U_{K-1}, U_{K-2}, ...) by
// Gram-Schmidt, each kept only if it adds a direction (so at most n of them), and the construction stops
// once U_K is in their span. The degree of Q is the largest lag kept; lags that add nothing have c_i = 0
// (a circle's even series, for instance, gives Q(a) = 1 - c_2 a²).
//
// Spurious poles: the caller (compute_patch) limits the range to before the smallest positive real root of Q,
// with a margin, and keeps the rational form only where the residual check along it extends the range.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace frontier {

struct PadeApproximant {
  Eigen::MatrixXd numerator;    // n x (K + 1); column m is N_m, column 0 is zero
  Eigen::VectorXd denominator;  // Q_0 = 1, Q_1, ..., Q_L
};

/// The approximant of the series whose columns are U_0..U_K (K >= 3). Empty when U_K is zero or no lower
/// coefficient adds a direction (there is nothing for a denominator to carry).
std::optional<PadeApproximant> pade_approximant(const Eigen::MatrixXd& coefficients);

/// The smallest real root of the polynomial q (q_0 = 1, so 0 is not a root) in (0, +inf); +inf when there
/// is none. From the eigenvalues of the companion matrix of the reversed, monic polynomial, whose roots are
/// the reciprocals of q's; a root whose imaginary part is below 1e-6 of its modulus counts as real (a
/// double real root comes out of the eigenvalue solver as a pair split by about the square root of the
/// rounding).
double smallest_positive_real_root(const Eigen::VectorXd& q);

}  // namespace frontier
