// area_sensitivities: the normal velocity of the region's boundary, integrated along its loops.
#include "frontier/area_sensitivity.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frontier/gauss_legendre.hpp"

namespace frontier {

namespace {

// What the integration needs of the boundary system: R at the boundary's parameters for J, and the
// mechanism, parameters and slice for dR/dp (exact, on Jets seeded on p: mechanism_model.hpp).
struct Systems {
  Residual at;
  const MechanismModel& mechanism;
  std::vector<double> parameters;
  std::vector<MechanismModel::Slice> slices;
  Singularity kind;
};

Systems systems_of(const MechanismModel& mechanism, const WorkspaceBoundary& boundary) {
  std::vector<MechanismModel::Slice> slices;
  if (boundary.slice) slices.push_back(boundary.slice->equation());
  return Systems{mechanism.boundary(boundary.parameters, slices, boundary.kind), mechanism,
                 boundary.parameters, slices, boundary.kind};
}

// The plane velocity of the outputs, d(plane point)/dp_k, at U, for every k.
std::vector<Eigen::Vector2d> plane_velocities(const Systems& s, const WorkspaceBoundary& boundary,
                                              const Eigen::VectorXd& U) {
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> J(s.at.jacobian(U));
  const Eigen::MatrixXd Rp = s.mechanism.boundary_parameter_jacobian(s.parameters, s.slices, s.kind, U);
  std::vector<Eigen::Vector2d> out;
  for (Eigen::Index k = 0; k < Rp.cols(); ++k) {
    const Eigen::VectorXd Up = J.solve(-Rp.col(k));
    out.push_back(boundary.plane_point(U + Up) - boundary.plane_point(U));  // plane_point is affine
  }
  return out;
}

// Adds ∫ (u_p × P') over [a0, a1] of one patch, traversed forwards (sign 1) or backwards (-1), to `sums`.
void integrate_patch(const Systems& s, const WorkspaceBoundary& boundary, const Patch& p, double a0,
                     double a1, double sign, std::vector<double>& sums) {
  const double half = 0.5 * (a1 - a0), mid = 0.5 * (a0 + a1);
  for (int i = 0; i < kGaussLegendrePoints; ++i) {
    const double a = mid + half * kGaussLegendreNodes[i];
    const Eigen::VectorXd U = p.at(a);
    const Eigen::Vector2d dP = boundary.plane_point(U + p.derivative(a)) - boundary.plane_point(U);
    const std::vector<Eigen::Vector2d> up = plane_velocities(s, boundary, U);
    // Reachable side on the left: the outward normal is the right one, (P'_y, -P'_x) / |P'|.
    for (std::size_t k = 0; k < up.size(); ++k)
      sums[k] += sign * kGaussLegendreWeights[i] * half * (up[k].x() * dP.y() - up[k].y() * dP.x());
  }
}

// Adds the integral over the curve parameter range [t0, t1] of a branch (the patches' own parameters laid
// end to end, as planar_curve has them).
void integrate_range(const Systems& s, const WorkspaceBoundary& boundary, const Branch& branch, double t0,
                     double t1, double sign, std::vector<double>& sums) {
  double offset = 0;
  for (const Patch& p : branch.patches) {
    const double lo = std::max(t0, offset), hi = std::min(t1, offset + p.a_max);
    if (hi > lo) integrate_patch(s, boundary, p, lo - offset, hi - offset, sign, sums);
    offset += p.a_max;
  }
}

}  // namespace

std::vector<double> area_sensitivities(const MechanismModel& mechanism, const WorkspaceBoundary& boundary) {
  if (!boundary.planar) throw std::invalid_argument("area_sensitivities: the boundary has no region");
  const Systems s = systems_of(mechanism, boundary);
  std::vector<double> sums(boundary.parameters.size(), 0.0);
  for (const RegionLoop& loop : boundary.planar->loops) {
    for (std::size_t j = 0; j < loop.pieces.size(); ++j) {
      const PlanarPiece& piece = boundary.planar->pieces[static_cast<std::size_t>(loop.pieces[j])];
      const Branch& branch = boundary.graph.branches[static_cast<std::size_t>(
          boundary.planar_curves[static_cast<std::size_t>(piece.curve)])];
      const double sign = loop.reversed[j] ? -1.0 : 1.0;
      if (piece.s_end > piece.s_begin) {
        integrate_range(s, boundary, branch, piece.s_begin, piece.s_end, sign, sums);
      } else {  // through the start of a closed curve
        integrate_range(s, boundary, branch, piece.s_begin, std::numeric_limits<double>::infinity(), sign,
                        sums);
        integrate_range(s, boundary, branch, 0.0, piece.s_end, sign, sums);
      }
    }
  }
  return sums;
}

}  // namespace frontier
