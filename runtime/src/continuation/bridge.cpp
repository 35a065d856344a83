// Bridges: the short patches that join two points of a curve where no series reaches from one to the other
// (over a bifurcation point, off a node), each carrying the largest residual along it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "frontier/branch.hpp"

namespace frontier {
namespace {

// The largest |R| at evenly spaced points of a bridge, its ends included. Off the curve a bridge's residual
// is a smooth bump between its two ends (O(h^4) for a cubic where the tangents are exact), so this many
// checks find its largest value.
double largest_residual(const Residual& residual, const Patch& bridge) {
  constexpr int kChecks = 16;
  double largest = bridge.residual_max;
  for (int i = 0; i <= kChecks; ++i)
    largest = std::max(largest, residual(bridge.at(bridge.a_max * i / kChecks)).lpNorm<Eigen::Infinity>());
  return largest;
}

}  // namespace

Patch hermite_bridge(const Residual& residual, const Eigen::VectorXd& P, const Eigen::VectorXd& tP,
                     const Eigen::VectorXd& Q, const Eigen::VectorXd& tQ) {
  const double h = (Q - P).norm();
  Patch bridge;
  bridge.coefficients.resize(P.size(), 4);
  bridge.coefficients.col(0) = P;
  bridge.coefficients.col(1) = tP;
  bridge.coefficients.col(2) = (3 * (Q - P) / h - 2 * tP - tQ) / h;
  bridge.coefficients.col(3) = (tP + tQ - 2 * (Q - P) / h) / (h * h);
  bridge.a_max = h;
  bridge.residual_max = largest_residual(residual, bridge);
  return bridge;
}

Patch bridge_from_point(const Residual& residual, const Eigen::VectorXd& N, const Patch& series, int order) {
  const Eigen::VectorXd V = series.start();
  const Eigen::VectorXd U1 = series.tangent();
  const int m = std::clamp(order, 1, series.order());
  // p(a) = sum_{k <= m} a^k U_k + a^(m+1) c reaches N at a = h, its projection on U_1 (the U_k of higher
  // order are orthogonal to U_1, so c is too); q(b) = p(h - b) runs from N to V.
  const double h = (N - V).dot(U1);
  Eigen::MatrixXd c(V.size(), m + 2);
  c.leftCols(m + 1) = series.coefficients.leftCols(m + 1);
  Eigen::VectorXd reached = Eigen::VectorXd::Zero(V.size());
  for (int k = m; k >= 0; --k) reached = reached * h + c.col(k);
  c.col(m + 1) = (N - reached) / std::pow(h, m + 1);
  // The Taylor shift: q's coefficient j is (-1)^j sum_{k >= j} binomial(k, j) h^(k - j) c_k.
  Patch bridge;
  bridge.coefficients = Eigen::MatrixXd::Zero(V.size(), m + 2);
  for (int j = 0; j <= m + 1; ++j) {
    double binomial = 1.0, power = 1.0;  // binomial(k, j), h^(k - j) for k = j
    for (int k = j; k <= m + 1; ++k) {
      bridge.coefficients.col(j) += binomial * power * c.col(k);
      binomial = binomial * (k + 1) / (k + 1 - j);
      power *= h;
    }
    if (j % 2 == 1) bridge.coefficients.col(j) *= -1.0;
  }
  bridge.a_max = h;
  bridge.kind = Patch::Kind::kBridge;
  bridge.residual_max = largest_residual(residual, bridge);
  return bridge;
}

}  // namespace frontier
