// The plane a boundary lies in: the slice planes of a spatial workspace (z and phi), the coordinates of
// points in them, and the branches of a boundary as curves of that plane, for the figures and the files.
#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "frontier/workspace_boundary.hpp"

namespace frontier {

MechanismModel::Slice SlicePlane::equation() const {
  return MechanismModel::Slice{normal, normal.dot(origin)};
}

Eigen::Vector2d SlicePlane::coordinates(const Eigen::Vector3d& u) const {
  return {e1.dot(u - origin), e2.dot(u - origin)};
}

Eigen::Vector3d SlicePlane::point(const Eigen::Vector2d& st) const {
  return origin + st[0] * e1 + st[1] * e2;
}

std::string SlicePlane::label() const {
  if (family == "phi") return fmt::format("phi = {:g} deg", level * 180 / M_PI);
  return fmt::format("{} = {:g}", family, level);
}

namespace {

std::string output_name(const std::vector<std::string>& outputs, std::size_t i, const char* fallback) {
  return i < outputs.size() ? outputs[i] : fallback;
}

}  // namespace

SlicePlane z_slice(double z, const std::vector<std::string>& outputs) {
  SlicePlane p;
  p.family = output_name(outputs, 2, "z");
  p.level = z;
  p.origin = Eigen::Vector3d(0, 0, z);
  p.axes[0] = output_name(outputs, 0, "x");
  p.axes[1] = output_name(outputs, 1, "y");
  return p;
}

SlicePlane phi_slice(double phi, const std::vector<std::string>& outputs) {
  SlicePlane p;
  p.family = "phi";
  p.level = phi;
  p.e1 = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0);
  p.e2 = Eigen::Vector3d::UnitZ();
  p.normal = Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0);
  p.axes[0] = "r";
  p.axes[1] = output_name(outputs, 2, "z");
  return p;
}

Eigen::Vector2d WorkspaceBoundary::plane_point(const Eigen::VectorXd& U) const {
  if (slice) return slice->coordinates(U.head<3>());
  return U.head<2>();
}

Eigen::VectorXd WorkspaceBoundary::output_point(const Eigen::Vector2d& st) const {
  if (slice) return slice->point(st);
  return st;
}

BranchPlanarCurve figure_curve(const WorkspaceBoundary& boundary, int branch, int first_input, int inputs) {
  const Branch& b = boundary.graph.branches.at(static_cast<std::size_t>(branch));
  const Eigen::Index n = b.patches.empty() ? 0 : b.patches.front().coefficients.rows();
  Eigen::MatrixXd plane = Eigen::MatrixXd::Zero(2, n);
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
  if (boundary.slice) {
    plane.block<1, 3>(0, 0) = boundary.slice->e1.transpose();
    plane.block<1, 3>(1, 0) = boundary.slice->e2.transpose();
    offset = boundary.slice->coordinates(Eigen::Vector3d::Zero());
  } else if (n >= 2) {
    plane(0, 0) = plane(1, 1) = 1;
  }
  return planar_curve(b, branch, plane, offset, first_input, inputs);
}

std::vector<Eigen::Vector2d> piece_polyline(const WorkspaceBoundary& boundary, const PlanarPiece& piece,
                                            int points) {
  const int branch = boundary.planar_curves.at(static_cast<std::size_t>(piece.curve));
  const BranchPlanarCurve c = figure_curve(boundary, branch);
  // s_begin > s_end (or equal, on a closed curve) runs through the curve's start.
  double span = piece.s_end - piece.s_begin;
  if (span <= 0) span += c.curve.length;
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < points; ++i) {
    double t = piece.s_begin + span * i / (points - 1);
    if (t > c.curve.length) t -= c.curve.length;
    out.push_back(c.curve.point(t));
  }
  return out;
}

}  // namespace frontier
