// The workspace boundary of a mechanism, end to end: the complete branch graph of its boundary system, and
// for a planar workspace the pieces of every curve classified as outer boundary or interior barrier, the
// reachable region and its area. A spatial workspace (three outputs) is cut by a plane, a slice, which makes
// its boundary surfaces curves again, classified in the plane the same way. The parallel singularities
// (Singularity::kParallel) are traced by the same machinery and left unclassified: they are not a boundary
// of what the end-effector reaches.
//
// Starts: the mechanism's declared start point (checked), and points projected onto the boundary system from
// samples of the joint space (minimum-norm Gauss-Newton from a configuration and a normal ξ), so that parts
// of the graph that no bifurcation connects to the start are found without hand-given seeds. The scale of
// the problem, which multiplies the tolerance, is the size of the workspace estimated from the same samples.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frontier/branch_graph.hpp"
#include "frontier/mechanism_model.hpp"
#include "frontier/planar_workspace.hpp"

namespace frontier {

/// A plane through a spatial workspace: the points u = origin + s e1 + t e2, (s, t) its coordinates. Its
/// equation normal·u = normal·origin is appended to the boundary system.
struct SlicePlane {
  std::string family;  // "z" (u_3 = level) or "phi" (the plane through the u_3 axis at the angle level)
  double level = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), e1 = Eigen::Vector3d::UnitX(),
                  e2 = Eigen::Vector3d::UnitY(), normal = Eigen::Vector3d::UnitZ();
  std::string axes[2] = {"x", "y"};  // names of s and t

  MechanismModel::Slice equation() const;
  Eigen::Vector2d coordinates(const Eigen::Vector3d& u) const;
  Eigen::Vector3d point(const Eigen::Vector2d& st) const;
  /// "z = 0.4", "phi = 30 deg".
  std::string label() const;
};

/// u_3 = z: the plane is (u_1, u_2) at height z.
SlicePlane z_slice(double z, const std::vector<std::string>& outputs = {"x", "y", "z"});
/// The plane through the u_3 axis containing (cos phi, sin phi, 0), with coordinates (r, u_3): r > 0 is the
/// half-plane at phi of cylindrical coordinates, r < 0 the one at phi + pi.
SlicePlane phi_slice(double phi, const std::vector<std::string>& outputs = {"x", "y", "z"});

struct BoundaryRequest {
  std::map<std::string, double> parameters;  // overrides of the declared defaults
  int order = 0;                             // 0: the mechanism's own
  double tolerance = 0;                      // 0: the mechanism's own
  int sample_seeds = 24;                     // joint-space samples projected onto the boundary system
  int ray_seeds = 8;  // serial, in a plane: boundary points by bisection along rays from a reachable point
  std::uint64_t seed = 1;  // of those samples
  int max_branches = 400;
  Singularity kind = Singularity::kSerial;
  std::optional<SlicePlane> slice;                   // required for a system whose solutions are surfaces
  bool classify = true;                              // outer/interior pieces and the region (planar only)
  std::function<void(const std::string&)> progress;  // one line at a time, for a person watching
};

struct WorkspaceBoundary {
  Singularity kind = Singularity::kSerial;
  std::optional<SlicePlane> slice;
  std::vector<double> parameters;
  AnmOptions anm;  // the settings used, with the scale
  double scale = 1;
  Eigen::VectorXd start;
  BranchGraph graph;
  std::optional<PlanarWorkspace> planar;  // serial, for two outputs or a slice: in plane_point coordinates
  /// The branch of each curve of `planar` (PlanarPiece::curve). The curves are planar_curve(branch): their
  /// parameter, and the pieces' s_begin and s_end, are the patches' own parameter laid end to end;
  /// planar_curve(branch).arclength converts to the branch's arclength.
  std::vector<int> planar_curves;
  double max_residual = 0;  // |R|∞ over every patch at dense points of its range, and every node
  /// What max_residual is promised to stay below: the tolerance times the scale, or kPinnedResidualSlack
  /// times that where branches were traced on pinned systems (a note then says so).
  double residual_bound = 0;
  int patches = 0;
  /// Reachable points of the plane sampled without the continuation (configurations that close the loop
  /// equations), and how many of them the region does not hold: 0 for a region that is complete as far
  /// as they tell. Only for a classified region.
  int witnesses = 0, witnesses_outside = 0;
  /// d area / d p for every parameter, in declaration order, when they were asked for
  /// (area_sensitivities, area_sensitivity.hpp); empty otherwise.
  std::vector<double> sensitivities;
  double seconds_graph = 0, seconds_classification = 0, seconds_sensitivities = 0;
  std::vector<std::string> notes;
  /// Empty when the computation went through; otherwise what stopped it and what to do. Whatever was
  /// computed before is kept in the other fields.
  std::string failure;

  /// The point of the figure's plane for U: (u_1, u_2), or the slice's coordinates.
  Eigen::Vector2d plane_point(const Eigen::VectorXd& U) const;
  /// The outputs u at a point of the figure's plane: the inverse of plane_point on the plane.
  Eigen::VectorXd output_point(const Eigen::Vector2d& st) const;
};

/// The range of every output over joint-space samples (the same deterministic samples as compute_boundary):
/// where slices of a spatial workspace are worth taking. An estimate from inside: the true extent is at
/// least this. Throws MechanismError when no sample can be assembled.
struct OutputRange {
  Eigen::VectorXd lower, upper;
};
OutputRange sampled_output_range(const MechanismModel& mechanism, const std::vector<double>& parameters,
                                 int samples = 2000, std::uint64_t seed = 1);

/// Branch `branch` of the graph seen in the figure's plane (WorkspaceBoundary::plane_point): the curve that
/// the classification used.
BranchPlanarCurve figure_curve(const WorkspaceBoundary& boundary, int branch, int first_input = 2,
                               int inputs = 0);
/// `points` (>= 2) plane points of a piece of boundary.planar, evenly spaced in its parameter, both ends
/// included.
std::vector<Eigen::Vector2d> piece_polyline(const WorkspaceBoundary& boundary, const PlanarPiece& piece,
                                            int points);

/// Throws MechanismError for a request the mechanism cannot take (unknown parameter, bad start point);
/// failures of the continuation are reported in WorkspaceBoundary::failure with the partial result.
WorkspaceBoundary compute_boundary(const MechanismModel& mechanism, const BoundaryRequest& request);

}  // namespace frontier
