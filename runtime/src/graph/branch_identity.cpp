// Branch identity: the polylines of kept branches in identity space and the test of a new branch against
// them.
#include "graph/branch_identity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace frontier::graph {

double distance_to(const Branch& branch, const Eigen::VectorXd& U, double limit) {
  double best = std::numeric_limits<double>::infinity();
  for (const Patch& p : branch.patches) {
    // A patch whose every point is farther than the limit, or than the best distance so far, cannot
    // improve it: the closest-point search, the costly part, is only run on patches that might.
    if ((p.coefficients.col(0) - U).norm() - p.reach() >= std::min(best, limit)) continue;
    best = std::min(best, (p.at(p.closest_parameter(U, 0.0, p.a_max, 16)) - U).norm());
  }
  return best <= limit ? best : std::numeric_limits<double>::infinity();
}

IdentityPolyline::IdentityPolyline(const Branch& branch, double spacing,
                                   const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& identity) {
  std::vector<int> pieces(branch.patches.size());
  Eigen::Index count = branch.patches.empty() ? 0 : 1;
  for (std::size_t i = 0; i < branch.patches.size(); ++i) {
    pieces[i] = std::max(1, static_cast<int>(std::ceil(branch.patch_length(i) / spacing)));
    count += pieces[i];
  }
  Eigen::VectorXd U(branch.patches.empty() ? 0 : branch.patches.front().coefficients.rows());
  Eigen::Index column = 0;
  auto add = [&](const Eigen::VectorXd& id) {
    if (column == 0) points.resize(id.size(), count);
    points.col(column++) = id;
  };
  for (std::size_t i = 0; i < branch.patches.size(); ++i) {
    const Patch& p = branch.patches[i];
    for (int j = 0; j < pieces[i]; ++j) {
      p.evaluate(p.a_max * j / pieces[i], U.data());
      add(identity(U));
    }
  }
  if (!branch.patches.empty()) {
    branch.patches.back().evaluate(branch.patches.back().a_max, U.data());
    add(identity(U));
  }
  const Eigen::Index n = points.cols();
  for (Eigen::Index c = 0; c + 1 < n; c += kChunk) {
    const Eigen::Index last = std::min(n - 1, c + kChunk);
    const Eigen::VectorXd center = points.middleCols(c, last - c + 1).rowwise().mean();
    const double radius = (points.middleCols(c, last - c + 1).colwise() - center).colwise().norm().maxCoeff();
    centers.push_back(center);
    radii.push_back(radius);
  }
}

bool IdentityPolyline::near(const Eigen::VectorXd& x, double distance) const {
  if (points.cols() == 0) return false;
  if (points.cols() == 1) return (points.col(0) - x).norm() <= distance;
  for (std::size_t c = 0; c < centers.size(); ++c) {
    if ((x - centers[c]).norm() > radii[c] + distance) continue;
    const Eigen::Index first = static_cast<Eigen::Index>(c) * kChunk,
                       last = std::min(points.cols() - 1, first + kChunk);
    const Eigen::Index dim = points.rows();
    for (Eigen::Index i = first; i < last; ++i) {
      // The closest point of the segment P Q to x, without temporaries: this loop runs for every probe.
      const double* P = points.col(i).data();
      const double* Q = points.col(i + 1).data();
      double len2 = 0.0, along = 0.0;
      for (Eigen::Index r = 0; r < dim; ++r) {
        len2 += (Q[r] - P[r]) * (Q[r] - P[r]);
        along += (x[r] - P[r]) * (Q[r] - P[r]);
      }
      const double t = len2 > 0 ? std::clamp(along / len2, 0.0, 1.0) : 0.0;
      double d2 = 0.0;
      for (Eigen::Index r = 0; r < dim; ++r) {
        const double e = P[r] + t * (Q[r] - P[r]) - x[r];
        d2 += e * e;
      }
      if (d2 <= distance * distance) return true;
    }
  }
  return false;
}

bool same_identity(const std::vector<Eigen::VectorXd>& probes, const IdentityPolyline& existing,
                   double distance) {
  if (probes.empty() || !existing.near(probes[probes.size() / 2], distance)) return false;
  for (const Eigen::VectorXd& x : probes) {
    if (!existing.near(x, distance)) return false;
  }
  return true;
}

}  // namespace frontier::graph
