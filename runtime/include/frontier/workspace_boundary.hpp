// The workspace boundary of a mechanism, end to end: the complete branch graph of its boundary system, and
// for a planar workspace the pieces of every curve classified as outer boundary or interior barrier, the
// reachable region and its area.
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

struct BoundaryRequest {
  std::map<std::string, double> parameters;  // overrides of the declared defaults
  int order = 0;                             // 0: the mechanism's own
  double tolerance = 0;                      // 0: the mechanism's own
  int sample_seeds = 24;                     // joint-space samples projected onto the boundary system
  std::uint64_t seed = 1;                    // of those samples
  int max_branches = 400;
  bool classify = true;                              // outer/interior pieces and the region (planar only)
  std::function<void(const std::string&)> progress;  // one line at a time, for a person watching
};

struct WorkspaceBoundary {
  std::vector<double> parameters;
  AnmOptions anm;  // the settings used, with the scale
  double scale = 1;
  Eigen::VectorXd start;
  BranchGraph graph;
  std::optional<PlanarWorkspace> planar;  // for a mechanism with two outputs
  /// The branch of each curve of `planar` (PlanarPiece::curve). The curves are planar_curve(branch): their
  /// parameter, and the pieces' s_begin and s_end, are the patches' own parameter laid end to end;
  /// planar_curve(branch).arclength converts to the branch's arclength.
  std::vector<int> planar_curves;
  double max_residual = 0;  // |R|∞ over samples of every branch, at most 0.01 apart
  int patches = 0;
  double seconds_graph = 0, seconds_classification = 0;
  std::vector<std::string> notes;
  /// Empty when the computation went through; otherwise what stopped it and what to do. Whatever was
  /// computed before is kept in the other fields.
  std::string failure;
};

/// Throws MechanismError for a request the mechanism cannot take (unknown parameter, bad start point);
/// failures of the continuation are reported in WorkspaceBoundary::failure with the partial result.
WorkspaceBoundary compute_boundary(const MechanismModel& mechanism, const BoundaryRequest& request);

}  // namespace frontier
