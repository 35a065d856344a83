// The computations behind the commands (jobs.hpp), shared by the command line and the Python module.
#include "jobs/jobs.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "frontier/area_sensitivity.hpp"
#include "frontier/parallel_for.hpp"
#include "frontier/seconds_since.hpp"
#include "output/surface_json.hpp"
#include "version.hpp"

namespace frontier::jobs {

BoundaryRequest request_for(const Options& options) {
  BoundaryRequest request;
  request.parameters = options.parameters;
  request.order = options.order;
  request.tolerance = options.tolerance;
  request.sample_seeds = options.seeds;
  request.progress = options.progress;
  return request;
}

int threads(const Options& options) { return options.jobs > 0 ? options.jobs : available_cores(); }

void require_planar(const MechanismModel& mechanism) {
  if (mechanism.dimension(Singularity::kSerial) == 1) return;
  throw UsageError(fmt::format(
      "'{}' has {} outputs: its boundary is a surface; use frontier slices {} (or frontier surface {})",
      mechanism.name(), mechanism.sizes().outputs, mechanism.name(), mechanism.name()));
}

void require_spatial(const MechanismModel& mechanism, const std::string& need) {
  if (mechanism.sizes().outputs == 3) return;
  throw UsageError(fmt::format("{}; '{}' has {} (use frontier boundary {})", need, mechanism.name(),
                               mechanism.sizes().outputs, mechanism.name()));
}

void require_traceable(const MechanismModel& mechanism, Singularity kind, bool sliced) {
  mechanism.require(kind);
  const bool surfaces = mechanism.dimension(kind) == 2;
  if (surfaces == sliced) return;
  throw UsageError(fmt::format("the {} singularities of '{}' are {}", to_string(kind), mechanism.name(),
                               surfaces
                                   ? "surfaces: give slice levels (--z or --phi, or --count)"
                                   : "curves: slice levels (--z, --phi, --count) apply only to surfaces"));
}

void require_design(const MechanismModel& mechanism) {
  const bool planar = mechanism.dimension(Singularity::kSerial) == 1;
  const bool spatial = mechanism.sizes().outputs == 3 && mechanism.dimension(Singularity::kSerial) == 2;
  if (planar || spatial) return;
  throw UsageError(
      fmt::format("'{}' has {} outputs and {} joints: design studies take planar workspaces (areas) "
                  "and spatial ones (volumes)",
                  mechanism.name(), mechanism.sizes().outputs, mechanism.sizes().inputs));
}

void add_sensitivities(const MechanismModel& mechanism, const Options& options, WorkspaceBoundary& b) {
  if (!options.sensitivities || !b.planar) return;
  const auto t0 = std::chrono::steady_clock::now();
  b.sensitivities = area_sensitivities(mechanism, b);
  b.seconds_sensitivities = seconds_since(t0);
}

WorkspaceBoundary boundary(const MechanismModel& mechanism, const Options& options) {
  require_planar(mechanism);
  WorkspaceBoundary b = compute_boundary(mechanism, request_for(options));
  add_sensitivities(mechanism, options, b);
  return b;
}

namespace {

// `count` evenly spaced levels strictly inside [lo, hi]: the middles of equal parts.
std::vector<double> even_levels(int count, double lo, double hi) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(lo + (hi - lo) * (i + 0.5) / count);
  return out;
}

}  // namespace

std::vector<SlicePlane> slice_planes(const MechanismModel& mechanism, const Options& options,
                                     const std::vector<double>& z, const std::vector<double>& phi_degrees,
                                     int count, bool default_z) {
  std::vector<double> levels = z;
  if (levels.empty() && phi_degrees.empty() && (count > 0 || default_z)) {
    const OutputRange range = sampled_output_range(mechanism, mechanism.parameters(options.parameters));
    levels = even_levels(count > 0 ? count : 6, range.lower[2], range.upper[2]);
  }
  std::vector<SlicePlane> planes;
  for (double level : levels) planes.push_back(z_slice(level, mechanism.spec().outputs));
  for (double deg : phi_degrees) planes.push_back(phi_slice(deg * M_PI / 180, mechanism.spec().outputs));
  return planes;
}

std::vector<Slice> slices(const MechanismModel& mechanism, const Options& options, Singularity kind,
                          const std::vector<std::optional<SlicePlane>>& planes) {
  std::vector<Slice> out(planes.size());
  parallel_for(planes.size(), threads(options), [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    BoundaryRequest request = request_for(options);
    request.kind = kind;
    request.slice = planes[i];
    request.progress = nullptr;
    out[i].boundary = compute_boundary(mechanism, request);
    if (kind == Singularity::kSerial) add_sensitivities(mechanism, options, out[i].boundary);
    out[i].seconds = seconds_since(t0);
  });
  return out;
}

nlohmann::json slices_json(const std::vector<nlohmann::json>& slice_docs) {
  return {{"frontier", cli::kVersion}, {"slices", slice_docs}};
}

Surface surface(const MechanismModel& mechanism, const Options& options, const SurfaceArgs& args,
                const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress) {
  require_spatial(mechanism, "a boundary surface needs three outputs");
  BoundaryRequest request = request_for(options);
  request.progress = nullptr;
  if (!(args.mesh_tolerance >= 0) || !std::isfinite(args.mesh_tolerance))
    throw UsageError("the mesh tolerance must be a distance >= 0 (0: the default), not " +
                     std::to_string(args.mesh_tolerance));
  const bool parallel = args.parallel;
  if (parallel) {
    require_traceable(mechanism, Singularity::kParallel, true);
    request.kind = Singularity::kParallel;
  }
  Surface s;
  s.parallel = parallel;
  SurfaceOptions surface_options;
  surface_options.jobs = threads(options);
  surface_options.mesh_tolerance = args.mesh_tolerance;
  s.surface = compute_surface(mechanism, request, args.levels, progress, surface_options);
  if (options.sensitivities && !parallel && !s.surface.quadrature.panels.empty())
    s.d_volume = volume_sensitivities(mechanism, s.surface);
  s.notes = s.surface.notes;
  s.notes.insert(s.notes.end(), s.d_volume.notes.begin(), s.d_volume.notes.end());
  return s;
}

nlohmann::json surface_json(const MechanismModel& mechanism, const Surface& s) {
  return output::surface_json(mechanism, s.surface, s.parallel, s.d_volume, s.notes);
}

}  // namespace frontier::jobs
