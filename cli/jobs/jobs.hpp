// What each command of `frontier` computes, without a terminal or files: the command line prints and writes
// these results, and the Python module returns them, so that both have the same defaults, the same checks
// and the same documents.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontier/mechanism_model.hpp"
#include "frontier/volume_sensitivity.hpp"
#include "frontier/workspace_boundary.hpp"
#include "frontier/workspace_surface.hpp"

namespace frontier::jobs {

/// Arguments that do not apply to the mechanism (a boundary asked of a spatial one, say): the command
/// line's exit code 2. The message says what to use instead.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The options every computing command shares; zero means the mechanism's own value.
struct Options {
  std::map<std::string, double> parameters;  // overrides of the declared defaults
  int order = 0;
  double tolerance = 0;
  int seeds = 24;              // joint-space samples projected onto the system as extra starts
  int jobs = 0;                // slices computed at once; 0: every core
  bool sensitivities = false;  // boundary and slices: d area / d p; surface: d volume / d p
  std::function<void(const std::string&)> progress;  // the boundary's progress lines; empty: none
};

/// The request of a boundary computation made from `options`.
BoundaryRequest request_for(const Options& options);
/// The number of threads `options.jobs` stands for.
int threads(const Options& options);

/// Throws UsageError unless `mechanism` has a planar workspace (its boundary is curves).
void require_planar(const MechanismModel& mechanism);
/// Throws UsageError unless `mechanism` has three outputs; the message begins with `need`, what the job
/// needs ("slices cut a workspace with three outputs").
void require_spatial(const MechanismModel& mechanism, const std::string& need);
/// Throws UsageError (or MechanismError, for a system not built) unless the `kind` singularities of
/// `mechanism` can be traced with slices (`sliced`) or without.
void require_traceable(const MechanismModel& mechanism, Singularity kind, bool sliced);

/// Throws UsageError unless `mechanism` has what a design study measures: an area (a planar workspace) or a
/// volume (a spatial one).
void require_design(const MechanismModel& mechanism);

/// frontier boundary: the boundary of a planar workspace, with d area / d p when asked.
WorkspaceBoundary boundary(const MechanismModel& mechanism, const Options& options);

/// d area / d p into `b`, where it has a region and `options` asks for them.
void add_sensitivities(const MechanismModel& mechanism, const Options& options, WorkspaceBoundary& b);

/// The slice planes asked for: z levels `z`, planes through the z axis at `phi_degrees`, or `count` evenly
/// spaced z levels over the sampled extent (6 when nothing is given and `default_z`).
std::vector<SlicePlane> slice_planes(const MechanismModel& mechanism, const Options& options,
                                     const std::vector<double>& z, const std::vector<double>& phi_degrees,
                                     int count, bool default_z);

/// One slice's boundary and the time it took.
struct Slice {
  WorkspaceBoundary boundary;
  double seconds = 0;
};
/// `kind` traced on every plane (an empty plane: the system itself), the planes on every core: each slice
/// is independent and deterministic, so the results are the same whatever the number of threads. Serial
/// slices get d area / d p when asked.
std::vector<Slice> slices(const MechanismModel& mechanism, const Options& options, Singularity kind,
                          const std::vector<std::optional<SlicePlane>>& planes);

/// slices.json: the documents of the slices, in order.
nlohmann::json slices_json(const std::vector<nlohmann::json>& slice_docs);

/// What `frontier surface` asks beyond the shared options.
struct SurfaceArgs {
  int levels = 50;            // z slices placed where the surface needs them
  bool parallel = false;      // the parallel singularities' sheets instead of the boundary
  double mesh_tolerance = 0;  // the outer mesh's largest distance from the traced loops; 0: the default
};

/// frontier surface: the workspace boundary surface (or the parallel singularities' sheets) from
/// `args.levels` z slices, with d volume / d p when asked, and every note.
struct Surface {
  WorkspaceSurface surface;
  VolumeSensitivities d_volume;
  std::vector<std::string> notes;  // the surface's and the sensitivities'
  bool parallel = false;
};
Surface surface(const MechanismModel& mechanism, const Options& options, const SurfaceArgs& args,
                const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress = nullptr);

/// surface.json of `s`.
nlohmann::json surface_json(const MechanismModel& mechanism, const Surface& s);

}  // namespace frontier::jobs
