// Simple bifurcation points of R(U) = 0: detection, location, and the tangents of every branch through them.
//
// At a simple bifurcation point U_b the (n-1) x n Jacobian J loses one rank: its null space is spanned by
// φ_1, φ_2 and its left null space by ψ. A branch through U_b has a tangent t = ξ_1 φ_1 + ξ_2 φ_2 that solves
// the algebraic bifurcation equation ψ^T R''(U_b)[t, t] = 0: a quadratic form in (ξ_1, ξ_2) with two real
// root directions when two branches cross transversally. The second derivatives come from the Taylor tape:
// the order-2 coefficient of R(U_b + a d) is R''[d, d] / 2, and polarisation gives the mixed term.
//
// At a point of co-rank c >= 2 (a null space of dimension c + 1, such as a workspace corner where every joint
// is at a limit) the same construction gives c quadratic equations on the unit sphere of the null space,
// solved by Newton's method from points spread over the sphere: every branch leaving the point gets its
// tangent.
//
// Detection, two independent ways:
//  * the sign of det [J; U_1^T] changes across the point (not at a fold);
//  * Cochelin & Medale's power-series analysis: approaching the point, the last coefficients of a patch
//    form a geometric series U_k ≈ α^-k u_b, whose ratio α is the distance (in a) to the point.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "frontier/patch.hpp"

namespace frontier {

/// α when the last three coefficients of the patch are collinear with a constant ratio (a geometric series
/// within `tolerance`), as they become when a simple bifurcation point is at distance α.
std::optional<double> geometric_series_ratio(const Patch& patch, double tolerance = 0.05);

/// det [J(U); t^T] for the unit tangent t of the curve at U along `direction`.
double bordered_determinant(const Residual& residual, const Eigen::VectorXd& U,
                            const Eigen::VectorXd& direction);

/// A piece of one branch as a function of a parameter, with its derivative (a patch, or a bridge).
using CurvePiece = std::function<Eigen::VectorXd(double)>;

/// The simple bifurcation point on `curve` between parameters lo and hi, where det [J; t^T] changes sign:
/// bisection on the curve's points (each corrected onto the branch), then Gauss-Newton on the extended
/// system R(U) = 0, J(U)^T ψ = 0, |ψ| = 1, which converges quadratically to the point itself. Where that
/// ends off the curve (|R| above `tolerance` and above the bisection's point, as it may beside a point of
/// higher co-rank), the bisection's point is returned instead: each bisection point is the piece's point
/// corrected onto the curve, or the piece's own where Newton from it fails.
Eigen::VectorXd locate_bifurcation(const Residual& residual, const CurvePiece& curve,
                                   const CurvePiece& derivative, double lo, double hi, double tolerance);

/// Gauss-Newton on the extended system from an estimate of a simple bifurcation point.
Eigen::VectorXd refine_bifurcation(const Residual& residual, const Eigen::VectorXd& estimate);

/// A point of co-rank `corank` >= 1 (J has `corank` left null vectors) from an estimate: Gauss-Newton, with
/// minimum-norm steps, on R(U) = 0, J(U)^T ψ_i = 0, ψ_i · ψ_j = δ_ij (i <= j), the ψ_i started at the left
/// singular vectors of the smallest singular values. The system is overdetermined for corank >= 2 (such
/// points are isolated on a curve only because the curves are special), and its solution is a whole
/// orthogonal family Ψ Q, hence the minimum-norm steps; it converges quadratically to the point. Empty
/// when it does not reach |R|∞ <= tolerance with every J^T ψ_i at rounding.
std::optional<Eigen::VectorXd> refine_singular_point(const Residual& residual,
                                                     const Eigen::VectorXd& estimate, int corank,
                                                     double tolerance = 1e-12);

struct BifurcationAnalysis {
  int corank = 0;                         // dimension of the null space of J minus one
  std::vector<Eigen::VectorXd> tangents;  // unit tangents of the branches, both orientations
  bool perturbation_used = false;         // the bifurcation equation had no usable roots
  /// At a point of co-rank >= 2 where the roots of the bifurcation equations form a continuum (a surface
  /// of solutions passes through the point), an orthonormal basis of the directions they span: its
  /// directions are not in `tangents`. Empty (no columns) elsewhere.
  Eigen::MatrixXd continuum;
};

/// The tangents of all branches through the singular point U_b, from the bifurcation equation(s), and
/// where their roots form a continuum, the directions it spans.
BifurcationAnalysis analyse_bifurcation(const Residual& residual, const Eigen::VectorXd& Ub);

}  // namespace frontier
