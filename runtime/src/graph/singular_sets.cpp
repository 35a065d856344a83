// Singular sets of the boundary system: the held coordinates, the pinned systems, and the moves onto the
// sets from points near them.
#include "graph/singular_sets.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "frontier/bifurcation.hpp"

namespace frontier::graph {

Eigen::VectorXd configuration_motion(const GraphOptions& options, const Eigen::VectorXd& U,
                                     const Eigen::VectorXd& t, double scale) {
  const double h = options.start_offset * scale;
  return (options.configuration(U + h * t) - options.configuration(U)) / h;
}

// The null space of a Jacobian (n - 1 rows, or more with equations added), as orthonormal columns: singular
// values below 1e-7 of the largest (or of 1) count as zero.
// From J's SVD (with the full V), where the caller needs the SVD as well.
Eigen::MatrixXd null_space(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd) {
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double small = 1e-7 * std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  Eigen::Index rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma[i] > small ? 1 : 0;
  return svd.matrixV().rightCols(svd.cols() - rank);
}
Eigen::MatrixXd null_space(const Eigen::MatrixXd& J) {
  return null_space(Eigen::JacobiSVD<Eigen::MatrixXd>(J, Eigen::ComputeFullV));
}

namespace {

// On a surface of solutions the null directions of J other than the one of the curve of configurations
// move only ξ; near a degenerate node the null space computed is tilted towards the configuration by up to
// the distance to it (0.5 % one offset away from a node where a leg is also at its limit and orthogonal).
// Any direction across the curve pins the system as well, so the tilt is allowed up to this.
constexpr double kSheetMotion = 1e-2;

// A column of J below this (relative to the largest singular value, or to 1) is zero: the coordinate sits
// at a multiple root (held_coordinates below).
constexpr double kZeroColumn = 1e-8;
// The gradient of a derivative ∂R_i/∂U_j beyond J's rows below this (relative as above) is zero.
constexpr double kFoldGradient = 1e-3;
// The step of the central difference that gives a fold's equation (Residual::Fold), times the scale.
constexpr double kFoldStep = 1e-4;

// The coordinates of the configuration that every equation ignores at U to first order (their columns of J
// vanish), and what holds each on the curve through U. Two cases:
// - a double root that the curve moves along: some ∂R_i/∂U_j has a non-zero second derivative in U_j and a
//   gradient beyond the rows of J and e_j, so that its equation gives U_j from the other unknowns. Where two
//   legs of a parallel mechanism are orthogonal to their axes along one curve of a slice, the two roots of
//   each leg's joint meet all along it: ∂R_i/∂U_j = 0 joins the system (a fold, Residual::Fold);
// - a root that stays put: a joint at its limit, where the derivative's gradient lies along e_j alone (a
//   double root at the limit: θ stationary in v), or vanishes (a triple root, where the leg is also
//   orthogonal to its axis at the limit: ρ - z and cos v vanish together, and R is flat in v to third
//   order along a whole curve of configurations). The coordinate is pinned.
// Either way J is rank deficient all along the curve and the system with them is regular. ξ's coordinates
// are left to the manifold's own logic (sheet_system).
struct HeldCoordinates {
  Eigen::MatrixXd pins;               // n x k, unit columns: the coordinates that stay put
  std::vector<Residual::Fold> folds;  // the derivatives that join the system
  Eigen::MatrixXd fold_rows;          // their gradients at U, one row each (0 x n without folds)
};
// `svd` is J's, with the full V.
HeldCoordinates held_coordinates(const Residual& residual, const Eigen::MatrixXd& J,
                                 const Eigen::JacobiSVD<Eigen::MatrixXd>& svd, const GraphOptions& options,
                                 const Eigen::VectorXd& U, double scale) {
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double big = std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  // An orthonormal basis of J's rows, to which each fold's gradient adds one.
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma[rank] > kZeroColumn * big) ++rank;
  Eigen::MatrixXd rows = svd.matrixV().leftCols(rank);
  HeldCoordinates held;
  held.fold_rows.resize(0, J.cols());
  std::vector<Eigen::Index> pinned;
  const double h = kFoldStep * scale;
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(J.cols(), j);
    if (J.col(j).norm() > kZeroColumn * big || configuration_motion(options, U, e, scale).norm() < kStill)
      continue;
    // Row i of D is the gradient of ∂R_i/∂U_j.
    const Eigen::MatrixXd D = (residual.jacobian(U + h * e) - residual.jacobian(U - h * e)) / (2 * h);
    // e_j across the basis: a gradient along it and the rows alone only holds U_j where it is.
    Eigen::VectorXd q = e - rows * (rows.transpose() * e);
    q = q.norm() > 1e-12 ? Eigen::VectorXd(q.normalized()) : Eigen::VectorXd(Eigen::VectorXd::Zero(e.size()));
    Eigen::Index best = -1;
    double largest = kFoldGradient * big;
    Eigen::VectorXd best_across;  // the best gradient's part across J's rows (and the folds' so far)
    for (Eigen::Index i = 0; i < D.rows(); ++i) {
      if (std::fabs(D(i, j)) <= kFoldGradient * big) continue;  // no double root in U_j
      const Eigen::VectorXd g = D.row(i).transpose();
      Eigen::VectorXd across = g - rows * (rows.transpose() * g);
      const double beyond = (across - q * q.dot(across)).norm();
      if (beyond > largest) {
        largest = beyond;
        best = i;
        best_across = std::move(across);
      }
    }
    if (best < 0) {
      pinned.push_back(j);
      continue;
    }
    held.folds.push_back(Residual::Fold{static_cast<int>(best), static_cast<int>(j), h});
    held.fold_rows.conservativeResize(held.fold_rows.rows() + 1, Eigen::NoChange);
    held.fold_rows.bottomRows(1) = D.row(best);
    rows.conservativeResize(Eigen::NoChange, rows.cols() + 1);
    rows.rightCols(1) = best_across.normalized();
  }
  held.pins = Eigen::MatrixXd::Zero(J.cols(), static_cast<Eigen::Index>(pinned.size()));
  for (std::size_t k = 0; k < pinned.size(); ++k) held.pins(pinned[k], static_cast<Eigen::Index>(k)) = 1.0;
  return held;
}

}  // namespace

// Where the solutions through U are not a regular curve of R, the system that traces its curve through U
// regularly: R with the directions that fix the position on the solution set pinned, and derivatives of R
// added as equations (Residual::pinned). Two cases, which may come together:
// - a curve of singular points: coordinates of the configuration held at a multiple root, pinned where the
//   root stays put and by the derivative of their equation where it moves (held_coordinates); the
//   solutions there are that curve alone, and J is rank deficient all along it;
// - a manifold of solutions (J of rank n - 1 - p, p >= 1 once the held coordinates are set aside) on which
//   exactly one null direction moves the configuration and the other p move only the auxiliary unknowns (ξ
//   free along a whole curve of configurations: on a circle where two legs of a mechanism sit at their
//   limits on one sphere, p = 1; on a sphere where three do, p = 2). Its curves through U are the curve of
//   configurations with ξ held (`turn_xi` false: the p directions of ξ pinned), or on a surface (p = 1) the
//   circle of ξ at the configuration held (`turn_xi` true).
// R alone has no tangent there and its corrections are singular; these systems are regular there. nullopt
// where U is no such point. The pinned coordinates keep their values at `held_at`: U itself, or for a
// branch stepping off a node, the node. R is flat in them (a multiple root), so the point U projected one
// step away has them off the node's by up to the square root of the tolerance; held at U's values, a
// closed curve through the node would miss it by that much and never close.
std::optional<Residual> sheet_system(const Residual& residual, const GraphOptions& options,
                                     const Eigen::VectorXd& U, double scale, bool turn_xi,
                                     const Eigen::VectorXd& held_at) {
  const Eigen::MatrixXd J = residual.jacobian(U);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  if (null_space(svd).cols() < 2) return std::nullopt;
  const HeldCoordinates held = held_coordinates(residual, J, svd, options, U, scale);
  const Eigen::MatrixXd& Z = held.pins;
  const Eigen::Index f = static_cast<Eigen::Index>(held.folds.size());
  // The null directions of J with the folds' gradients, across the held coordinates.
  Eigen::MatrixXd JF(J.rows() + f, J.cols());
  JF.topRows(J.rows()) = J;
  JF.bottomRows(f) = held.fold_rows;
  const Eigen::MatrixXd N0 = null_space(JF);
  Eigen::MatrixXd N = N0 - Z * (Z.transpose() * N0);
  if (Z.cols() > 0) {
    const Eigen::JacobiSVD<Eigen::MatrixXd> rest(N, Eigen::ComputeThinU);
    Eigen::Index k = 0;
    while (k < rest.singularValues().size() && rest.singularValues()[k] > 0.5) ++k;
    N = rest.matrixU().leftCols(k);
  }
  const Eigen::Index p = N.cols() - 1;
  if (p < 0 || (turn_xi && p != 1) || (p == 0 && Z.cols() == 0 && f == 0)) return std::nullopt;
  Eigen::MatrixXd W = Z;
  if (p >= 1) {
    Eigen::MatrixXd M(options.configuration(U).size(), N.cols());
    for (Eigen::Index k = 0; k < N.cols(); ++k) M.col(k) = configuration_motion(options, U, N.col(k), scale);
    Eigen::JacobiSVD<Eigen::MatrixXd> moved(M, Eigen::ComputeFullV);
    const Eigen::VectorXd& sigma = moved.singularValues();
    if (sigma[0] < kStill || (sigma.size() > 1 && sigma[1] >= kSheetMotion)) return std::nullopt;
    const Eigen::MatrixXd sheet = turn_xi ? Eigen::MatrixXd(N * moved.matrixV().col(0))
                                          : Eigen::MatrixXd(N * moved.matrixV().rightCols(p));
    W.conservativeResize(Eigen::NoChange, Z.cols() + sheet.cols());
    W.rightCols(sheet.cols()) = sheet;
  }
  Eigen::MatrixXd A(JF.rows() + W.cols(), J.cols());
  A.topRows(JF.rows()) = JF;
  A.bottomRows(W.cols()) = W.transpose();
  Eigen::JacobiSVD<Eigen::MatrixXd> range(A, Eigen::ComputeFullU);
  const Eigen::VectorXd U0 = U + Z * (Z.transpose() * (held_at - U));
  return residual.pinned(W, U0, range.matrixU().leftCols(J.rows()), held.folds);
}

// Below this singular value (relative to the largest, or to 1) a start is taken to be near a singular set.
constexpr double kNearlySingular = 1e-5;

// How many singular values of J are below kNearlySingular (relative to the largest, or to 1).
int nearly_singular(const Eigen::MatrixXd& J) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double big = std::max(1.0, sigma.size() > 0 ? sigma[0] : 0.0);
  int count = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) count += sigma[k] <= kNearlySingular * big ? 1 : 0;
  return count;
}

namespace {

// Whether R vanishes to eps all along the segment from U to P (at seven points between them): P is on the
// same flat stretch of the solution set as U, not on another part of it.
bool flat_between(const Residual& residual, const Eigen::VectorXd& U, const Eigen::VectorXd& P, double eps) {
  constexpr int kProbes = 8;
  for (int k = 1; k < kProbes; ++k) {
    if (residual(U + (P - U) * (static_cast<double>(k) / kProbes)).lpNorm<Eigen::Infinity>() > eps)
      return false;
  }
  return true;
}

}  // namespace

// Whether the point P that Gauss-Newton reached from U, read there as of co-rank `corank`, is U itself,
// refined: within kRefinedDistance, or farther, up to kFlatDistance, where P's co-rank exceeds the one read
// at U by two or more and R vanishes to the tolerance all along the segment between them. The co-rank read
// at an estimate is commonly one short; far short, and that far off, it is where R is flat to high order
// around a more degenerate point: where every leg of a parallel mechanism is at a limit, R can be quartic in
// the joints, and a point that solves R to 1e-10 sit some 1e-3 off it in v.
bool same_point(const Residual& residual, const Eigen::VectorXd& U, int corank, const Eigen::VectorXd& P,
                double eps, double scale) {
  const double d = (P - U).norm();
  if (d <= kRefinedDistance * scale) return true;
  return d <= kFlatDistance * scale && nearly_singular(residual.jacobian(P)) >= corank + 2 &&
         flat_between(residual, U, P, eps);
}

// Whether P is inside the graph's box, where there is one: a point that a refinement reached may not be, a
// way from where it began.
bool inside_box(const GraphOptions& options, const Eigen::VectorXd& P) {
  return !options.branch.box || options.branch.box->contains(P);
}

// A start found by sampling near a curve of singular points solves R to the tolerance some way off it (R is
// flat across such a curve to high order: at 1e-10, v within 5e-4 of a limit), where J is merely ill
// conditioned. Gauss-Newton on the extended system of each co-rank up to the one seen there moves it onto
// the set, where the held coordinates are exact; the points reached, nearest configuration first. They may
// lie some way along the set, which for a start is no loss: they are on the solution set all the same,
// as long as they are inside the box (one outside would fail at once, or leave it). Empty where J is not
// nearly singular.
std::vector<Eigen::VectorXd> onto_singular_set(const Residual& residual, const Eigen::VectorXd& U,
                                               double scale, const GraphOptions& options) {
  std::vector<std::pair<double, Eigen::VectorXd>> reached;
  for (int c = nearly_singular(residual.jacobian(U)); c >= 1; --c) {
    std::optional<Eigen::VectorXd> P = refine_singular_point(residual, U, c, kRefinedResidual * scale);
    if (P && inside_box(options, *P)) {
      reached.emplace_back((options.configuration(*P) - options.configuration(U)).norm(), std::move(*P));
    }
  }
  std::stable_sort(reached.begin(), reached.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Eigen::VectorXd> points;
  for (auto& r : reached) points.push_back(std::move(r.second));
  return points;
}

// The first of `points` where R has a pinned system (sheet_system, ξ held) with a tangent, the tangent
// oriented along `direction`; nullopt where none has.
std::optional<PinnedStart> pinned_start(const Residual& residual, const GraphOptions& options,
                                        const std::vector<Eigen::VectorXd>& points,
                                        const Eigen::VectorXd& direction, double scale) {
  for (const Eigen::VectorXd& P : points) {
    std::optional<Residual> system = sheet_system(residual, options, P, scale, false, P);
    if (!system) continue;
    if (const std::optional<Eigen::VectorXd> t = tangent_at(system->jacobian(P), direction))
      return PinnedStart{std::move(*system), P, *t};
  }
  return std::nullopt;
}

}  // namespace frontier::graph
