// The boundary surface of a spatial workspace from its z-slices (workspace_surface.hpp).
#include "frontier/workspace_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "frontier/loop_polygon.hpp"
#include "frontier/parallel_for.hpp"
#include "frontier/seconds_since.hpp"
#include "frontier/slice_volume.hpp"

namespace frontier {

namespace {

// A loop of a slice's region whose area is below this (times the scale squared) is a sliver left by the
// region's assembly where pieces overlap, not a part of the workspace: it would be counted as a change of
// topology and capped off in the loft.
constexpr double kSliverArea = 1e-6;

bool is_sliver(const WorkspaceBoundary& slice, const RegionLoop& loop) {
  return std::abs(loop.signed_area) < kSliverArea * slice.scale * slice.scale;
}

// Samples of a singularity slice's curves this far apart (times the scale); a sample this close to a curve
// already taken (times the scale) retraces it.
constexpr double kSheetSpacing = 0.01;
constexpr double kRetrace = 1e-4;

// The smallest slice the surface is built from, in probes of the branch graph's perturbation fallback
// (GraphOptions::perturbation_radius times the scale). The graph resolves its curves down to that probe
// and to the joint box's margin beyond a limit (0.05 rad, about 1e-3 in position where a leg sits at it): in
// a slice only a few probes across, a probe around a degenerate point reaches the slice's other curves and
// its tangents are wrong, and the traces that run past a limit and back overlap a large part of the slice.
// Where the slices shrink to a point (a pole of the shape), those smaller than ten probes are taken as
// beyond the traced extent: the surface is capped at the last level above that size, and what the cap
// leaves out is at most about that slice's area times the distance to the first empty level (noted).
constexpr double kSmallestSliceInProbes = 10;

// The extent of a slice's traced curves in its plane: the larger side of their bounding box, whether or
// not the slice completed.
double slice_size(const WorkspaceBoundary& slice) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Branch& branch : slice.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(kSheetSpacing * slice.scale)) {
      const Eigen::Vector2d q = slice.plane_point(U);
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  return (hi.array() >= lo.array()).all() ? (hi - lo).maxCoeff() : 0.0;
}

// Distance from q to the polyline `line`.
double to_polyline(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Eigen::Vector3d a = line[k], d = line[k + 1] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - q).norm());
  }
  return best;
}

// A slice's shape, as the volume integration sees it: its loop count, and the corners along its loops,
// where two arcs meet with tangents more than kCornerAngle apart. While the same arcs make the boundary, they
// and their corners move smoothly with z; where an arc appears or vanishes (another condition becomes
// active), the count changes and A(z) has a kink in some derivative. Arcs shorter than kShortArc (times the
// scale) are left out, and their neighbours compared across them: the traces that run past a joint limit
// and back leave spikes of about 1e-3 on the loops (the joint box's margin). The joint configurations along
// an arc say nothing reliable here: where several legs sit at limits, one arc is traced by several
// assemblies, each with other joints at limits and another xi. An arc born tangent to its neighbour (at an
// angle that grows like the distance from the level where it is born) is seen once its corner exceeds the
// angle, a little beyond the breakpoint: an error of about the jump in A'' times that distance cubed, 1e-7
// for 5e-3.
constexpr double kCornerAngle = 5e-3;
constexpr double kShortArc = 5e-3;
constexpr double kShapeSize = 0.3;  // x scale: three times the smallest slice traced
// A change of the slices' shape is bisected to this, times the extent: the gap between two panels.
constexpr double kBreakTolerance = 1e-4;
// A kink the areas show is bisected further (a slice a step): where A' jumps, the derivatives of A in the
// design jump too, and the trapezoid over the gap is off by up to half the jump times its width.
constexpr double kKinkTolerance = 1e-6;
// The volume's target error, relative, and how many panels may be split to meet it (30 slices or fewer each,
// and some 10 more to bracket a kink).
constexpr double kVolumeTolerance = 2.5e-7;
constexpr int kVolumeSplits = 8;

using SliceShape = std::pair<int, int>;

// The tangents at the start and the end of a piece, in the direction its loop runs.
std::pair<Eigen::Vector2d, Eigen::Vector2d> loop_tangents(const WorkspaceBoundary& slice,
                                                          const PlanarPiece& piece, bool reversed) {
  const BranchPlanarCurve c = figure_curve(slice, slice.planar_curves[static_cast<std::size_t>(piece.curve)]);
  const Eigen::Vector2d begin = c.curve.derivative(piece.s_begin).normalized();
  const Eigen::Vector2d end = c.curve.derivative(piece.s_end).normalized();
  if (reversed) return {-end, -begin};
  return {begin, end};
}

SliceShape slice_shape(const WorkspaceBoundary& slice) {
  SliceShape shape{0, 0};
  if (!slice.planar) return shape;
  for (const RegionLoop& loop : slice.planar->loops) {
    if (is_sliver(slice, loop)) continue;
    ++shape.first;
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> arcs;  // of the pieces long enough
    for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
      const PlanarPiece& piece = slice.planar->pieces[static_cast<std::size_t>(loop.pieces[k])];
      const std::vector<Eigen::Vector2d> line = piece_polyline(slice, piece, 16);
      double length = 0;
      for (std::size_t i = 0; i + 1 < line.size(); ++i) length += (line[i + 1] - line[i]).norm();
      if (length >= kShortArc * slice.scale) arcs.push_back(loop_tangents(slice, piece, loop.reversed[k]));
    }
    for (std::size_t k = 0; k < arcs.size(); ++k) {
      const Eigen::Vector2d out = arcs[k].second, in = arcs[(k + 1) % arcs.size()].first;
      if (std::abs(std::atan2(out.x() * in.y() - out.y() * in.x(), out.dot(in))) > kCornerAngle)
        ++shape.second;
    }
  }
  return shape;
}

using Computed = std::function<const SliceSummary&(double level)>;

// The brackets [z0, z1] (both completed slices) of every change in the slices' shape over [lo, hi], between
// the placement's levels, each bisected to `tolerance`.
std::vector<std::array<double, 2>> shape_breakpoints(const WorkspaceSurface& surface,
                                                     const Computed& computed, double lo, double hi,
                                                     double tolerance) {
  auto usable = [&](double z) {
    const SliceSummary& s = computed(z);
    return s.ok && !s.too_small && s.loops > 0;
  };
  // The placement's levels only (the probes of its extent's bisections crowd near the ends), and of those
  // the slices kShapeSize or more across: in a smaller one, near a pole, the spikes and probes are no
  // longer small beside its arcs, and a kink there moves the volume little.
  std::vector<double> known;
  for (const double z : surface.placement.levels) {
    const bool large = computed(z).size >= kShapeSize * surface.slices.at(z).scale;
    if (z >= lo && z <= hi && usable(z) && large) known.push_back(z);
  }
  std::vector<std::array<double, 2>> brackets;
  std::map<double, SliceShape> shapes;
  auto shape = [&](double z) {
    auto it = shapes.find(z);
    if (it == shapes.end()) it = shapes.emplace(z, slice_shape(surface.slices.at(z))).first;
    return it->second;
  };
  // A slice whose shape differs from its two neighbours' while they agree is an outlier, not two
  // breakpoints: a spike long enough to count, an odd corner. Real changes persist over more than one
  // level. (An end level has one neighbour: it is kept, so that the placement's last level above a
  // breakpoint still shows it.)
  std::vector<double> kept;
  const std::size_t n = known.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && k + 1 < n && shape(known[k - 1]) == shape(known[k + 1]) &&
        shape(known[k]) != shape(known[k - 1]))
      continue;
    kept.push_back(known[k]);
  }
  for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
    double z0 = kept[k], z1 = kept[k + 1];
    if (shape(z0) == shape(z1)) continue;
    while (z1 - z0 > tolerance) {
      const double m = 0.5 * (z0 + z1);
      if (!(m > z0 && m < z1) || !usable(m)) break;  // a slice that did not complete decides nothing
      (shape(m) == shape(z0) ? z0 : z1) = m;
    }
    brackets.push_back({z0, z1});
  }
  return brackets;
}

// Where the solid's rim lies beyond an end that is not capped. The extent's last slice with curves is up to
// its bisection's tolerance short of the rim, and A there is still about the square root of that times its
// size: the volume hardly notices, but the integral of dA/dp, which grows like the inverse square root of
// the distance to the rim, misses the square root of the gap. A vanishes like the square root of the
// distance at a rim (and linearly at a corner), so the root of A^2 on the secant through the end's slice and
// the nearest completed slice inside is the rim (at a corner, a point between the end and the corner),
// kept short of the nearest empty slice beyond.
double rim_beyond(const WorkspaceSurface& surface, const Computed& computed, double end, double direction,
                  double empty) {
  const double a_end = computed(end).area;
  double inner = end;
  for (const auto& entry : surface.slices) {
    const double d = (end - entry.first) * direction;
    const SliceSummary& s = computed(entry.first);
    if (d > 0 && s.ok && !s.too_small && (inner == end || d < (end - inner) * direction)) inner = entry.first;
  }
  const double a_inner = computed(inner).area;
  if (inner == end || !(a_inner > a_end) || !(a_end > 0)) return end;
  const double reach = std::abs(end - inner) * a_end * a_end / (a_inner * a_inner - a_end * a_end);
  return end + direction * std::min(reach, std::abs(empty - end));
}

// The volume of the surface's solid by integrating its slice areas (compute_surface's last step).
void measure_volume(WorkspaceSurface& surface, const Computed& computed, const Prefetch& prefetch) {
  const std::vector<double>& levels = surface.placement.levels;
  if (levels.size() < 2) return;
  const std::size_t before = surface.slices.size();
  const auto t0 = std::chrono::steady_clock::now();
  const double lo = levels.front(), hi = levels.back();
  surface.breakpoints = shape_breakpoints(surface, computed, lo, hi, kBreakTolerance * (hi - lo));
  // An end is capped when slices too small to trace lie beyond it: the solid goes on to a pole there.
  // `empty`: the nearest slice beyond without curves, `traced`: the farthest with curves.
  struct Beyond {
    bool capped = false;
    double traced, empty;
  };
  auto beyond = [&](double end, double direction) {
    Beyond b{false, end, end + direction * (hi - lo)};
    for (const auto& entry : surface.slices) {
      const double d = (entry.first - end) * direction;
      const SliceSummary& s = computed(entry.first);
      if (!(d > 0)) continue;
      if (s.too_small) b.capped = true;
      if (s.size > 0 && d > (b.traced - end) * direction) b.traced = entry.first;
      if (s.size == 0 && d < (b.empty - end) * direction) b.empty = entry.first;
    }
    return b;
  };
  const Beyond below = beyond(lo, -1), above = beyond(hi, +1);
  std::vector<VolumePanel> panels;
  double a = below.capped ? lo : rim_beyond(surface, computed, lo, -1, below.empty);
  PanelEnd at_a = below.capped ? PanelEnd::kExtrapolate : PanelEnd::kRoot;
  for (const auto& bracket : surface.breakpoints) {
    panels.push_back({a, bracket[0], at_a, PanelEnd::kSmooth});
    a = bracket[1], at_a = PanelEnd::kSmooth;
  }
  const double top = above.capped ? hi : rim_beyond(surface, computed, hi, +1, above.empty);
  panels.push_back({a, top, at_a, above.capped ? PanelEnd::kExtrapolate : PanelEnd::kRoot});
  std::set<double> reported;  // nodes whose slice failed, each listed once
  auto area = [&](double z) {
    const SliceSummary& s = computed(z);
    const WorkspaceBoundary& b = surface.slices.at(z);
    if ((!s.ok || s.too_small) && reported.insert(z).second) {
      surface.failures.push_back(
          fmt::format("z = {:.9g}: a node of the volume's quadrature {}: its area as "
                      "traced is used",
                      z, s.too_small ? "is below the surface's resolution" : "failed"));
    }
    const double traced = s.too_small ? (b.planar ? b.planar->area : 0.0) : s.area;
    return std::isfinite(traced) ? traced : 0.0;
  };
  // Adaptive splits where the estimate says more than a quarter of issue 18's 1e-6 (relative) is at stake:
  // at a kink the panel's nodes show, bracketed as the shape's breakpoints are, else in the middle.
  const double target =
      kVolumeTolerance * std::abs(integrate_slice_areas(area, panels, 0, 0, 0, prefetch).volume);
  const SliceVolume v =
      integrate_slice_areas(area, panels, target, kVolumeSplits, kKinkTolerance * (hi - lo), prefetch);
  surface.volume = v.volume;
  surface.volume_error = v.error;
  surface.quadrature = v;
  // Each extrapolated pole must lie where the slices beyond the end say the solid ends.
  auto check_pole = [&](double pole, double end, const Beyond& b, double direction) {
    const bool inside = (pole - b.traced) * direction >= 0 && (b.empty - pole) * direction >= 0;
    if (inside) return;
    const double bound = std::abs(computed(end).area * (b.empty - end));
    surface.volume_error += bound;
    surface.notes.push_back(fmt::format(
        "the volume's cap beyond z = {:.9g}: the slice areas continued vanish at z = {:.9g}, not between "
        "z = {:.9g} (curves) and z = {:.9g} (empty): the error estimate takes {:.2g} more",
        end, pole, b.traced, b.empty, bound));
  };
  if (below.capped) check_pole(v.panels.front().pole_a, lo, below, -1);
  if (above.capped) check_pole(v.panels.back().pole_b, hi, above, +1);
  surface.volume_slices = static_cast<int>(surface.slices.size() - before);
  surface.seconds_volume = seconds_since(t0);
}

}  // namespace

SliceContours singularity_contours(const WorkspaceBoundary& slice) {
  SliceContours c;
  if (!slice.slice) throw std::invalid_argument("singularity_contours: the result is not a slice");
  c.level = slice.slice->level;
  const double near = kRetrace * slice.scale;
  auto retraces = [&](const Eigen::Vector3d& q) {
    for (const auto& piece : c.open_pieces) {
      if (to_polyline(q, piece) <= near) return true;
    }
    return false;
  };
  for (const Branch& branch : slice.graph.branches) {
    if (branch.patches.empty()) continue;
    std::vector<Eigen::Vector3d> run;
    auto close_run = [&] {
      if (run.size() >= 2) c.open_pieces.push_back(run);
      run.clear();
    };
    for (const Eigen::VectorXd& U : branch.samples(kSheetSpacing * slice.scale)) {
      const Eigen::Vector3d q = U.head<3>();
      if (retraces(q)) {
        close_run();
      } else if (run.empty() || (q - run.back()).norm() > 0) {
        run.push_back(q);
      }
    }
    close_run();
  }
  return c;
}

SliceContours slice_contours(const WorkspaceBoundary& slice, double mesh_tolerance) {
  SliceContours c;
  if (!slice.slice) throw std::invalid_argument("slice_contours: the boundary is not a slice");
  c.level = slice.slice->level;
  c.placed = true;
  if (!slice.planar) return c;
  std::vector<const RegionLoop*> loops;
  for (const RegionLoop& loop : slice.planar->loops)
    if (!is_sliver(slice, loop)) loops.push_back(&loop);
  for (const LoopPolygon& polygon : region_polygons(slice, loops, mesh_tolerance)) {
    c.loop_error = std::max(c.loop_error, polygon.error);
    c.loops.emplace_back();
    for (const Eigen::Vector2d& q : polygon.points) c.loops.back().push_back(slice.slice->point(q));
  }
  for (const PlanarPiece& piece : slice.planar->pieces) {
    if (piece.kind != PieceKind::kInterior || piece.duplicate_of >= 0) continue;
    c.open_pieces.emplace_back();
    for (const Eigen::Vector2d& q : piece_polyline(slice, piece, 64))
      c.open_pieces.back().push_back(slice.slice->point(q));
  }
  return c;
}

namespace {

// The state of one surface job: every slice traced so far, with its summary for the placement, and the
// surface being built. Slices are traced by trace() on any thread and taken in by record() one at a time.
struct SurfaceJob {
  SurfaceJob(const MechanismModel& model, const BoundaryRequest& given,
             const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& report, int threads)
      : mechanism(model),
        request(given),
        progress(report),
        jobs(threads),
        boundary(given.kind == Singularity::kSerial) {}

  const MechanismModel& mechanism;
  const BoundaryRequest& request;
  const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress;
  const int jobs;
  const bool boundary;  // the workspace's boundary surface, not a singularity surface
  WorkspaceSurface surface;
  std::map<double, SliceContours> sheets;    // of each singularity slice, taken once for summary and loft
  std::map<double, SliceSummary> summaries;  // of every slice computed
  std::map<double, std::string> failures;    // of every slice computed that did not complete
  double smallest = 0;                       // kSmallestSliceInProbes, in the slices' length
};

// The slice at `level`; `alone`: the only one being traced, which may report its progress.
WorkspaceBoundary trace(const SurfaceJob& job, double level, bool alone) {
  BoundaryRequest r = job.request;
  r.slice = z_slice(level, job.mechanism.spec().outputs);
  if (!alone) r.progress = nullptr;  // a person's lines from several threads at once would interleave
  return compute_boundary(job.mechanism, r);
}

// The summary of a slice of the boundary: its loops (slivers left out, noted), their perimeter and area.
void summarise_loops(SurfaceJob& job, const WorkspaceBoundary& b, SliceSummary& summary) {
  for (const RegionLoop& loop : b.planar->loops) {
    if (is_sliver(b, loop)) {
      job.surface.notes.push_back(fmt::format("{}: a loop of area {:.2e} is taken for a sliver and left out",
                                              b.slice->label(), loop.signed_area));
      continue;
    }
    ++summary.loops;
    for (std::size_t i = 0; i < loop.outline.size(); ++i)
      summary.perimeter += (loop.outline[(i + 1) % loop.outline.size()] - loop.outline[i]).norm();
  }
  summary.area = b.planar->area;
}

// A singularity surface has no loops: a slice that has curves counts as one, their length as its perimeter
// (for the placement's extent and curvature).
void summarise_sheets(SurfaceJob& job, double level, const WorkspaceBoundary& b, SliceSummary& summary) {
  for (const auto& piece : (job.sheets[level] = singularity_contours(b)).open_pieces) {
    summary.loops = 1;
    for (std::size_t i = 0; i + 1 < piece.size(); ++i) summary.perimeter += (piece[i + 1] - piece[i]).norm();
  }
}

// A traced slice taken into the surface, and its summary for the placement.
SliceSummary record(SurfaceJob& job, double level, WorkspaceBoundary&& traced) {
  WorkspaceBoundary& b = job.surface.slices[level] = std::move(traced);
  SliceSummary& summary = job.summaries[level];
  summary.size = slice_size(b);
  job.smallest = kSmallestSliceInProbes * GraphOptions{}.perturbation_radius * b.scale;
  if (summary.size > 0 && summary.size < job.smallest) {
    summary.ok = true;  // empty for the placement: beyond the traced extent
    summary.too_small = true;
  } else {
    summary.ok = b.failure.empty();
    if (!summary.ok) job.failures[level] = b.slice->label() + ": " + b.failure;
    if (!job.boundary) {
      summarise_sheets(job, level, b, summary);
    } else if (b.planar) {
      summarise_loops(job, b, summary);
    }
  }
  if (job.progress) job.progress(b, summary);
  return summary;
}

// The summary at a level, the slice traced there if it is new.
const SliceSummary& summary_at(SurfaceJob& job, double level) {
  if (!job.summaries.count(level)) record(job, level, trace(job, level, true));
  return job.summaries.at(level);
}

// The levels not computed yet among `levels`, traced on `jobs` threads and recorded in their order: the same
// slices, summaries, notes and progress as one at a time, one thread included.
void prefetch(SurfaceJob& job, const std::vector<double>& levels) {
  std::vector<double> todo;
  for (const double z : levels)
    if (!job.summaries.count(z) && std::find(todo.begin(), todo.end(), z) == todo.end()) todo.push_back(z);
  std::vector<WorkspaceBoundary> traced(todo.size());
  parallel_for(todo.size(), job.jobs, [&](std::size_t i) { traced[i] = trace(job, todo[i], false); });
  for (std::size_t i = 0; i < todo.size(); ++i) record(job, todo[i], std::move(traced[i]));
}

// The levels, from the sampled extent widened by the placement until the end slices are empty.
void place(SurfaceJob& job, int count, double extent_tolerance) {
  const OutputRange range =
      sampled_output_range(job.mechanism, job.mechanism.parameters(job.request.parameters));
  const double margin = 0.05 * (range.upper[2] - range.lower[2]);
  LevelOptions options;
  options.extent_tolerance = extent_tolerance;
  job.surface.placement =
      place_levels_report([&job](double level) { return summary_at(job, level); }, range.lower[2] - margin,
                          range.upper[2] + margin, count, options,
                          [&job](const std::vector<double>& levels) { prefetch(job, levels); });
}

// Every slice that did not complete is a failure of the surface (an end, a bisection or a level may be wrong
// by it), but for a level the placement moved off, or a point it tried instead: that slice is in no level
// and decided nothing.
void collect_failures(SurfaceJob& job) {
  const std::vector<double>& levels = job.surface.placement.levels;
  for (const double z : job.surface.placement.moved) {
    if (!std::binary_search(levels.begin(), levels.end(), z)) job.failures.erase(z);
  }
  for (const auto& [level, failure] : job.failures) job.surface.failures.push_back(failure);
}

// A slice too small to trace inside the extent (where the placement split an interval or bracketed a change
// of the loop count next to an end) is no level either.
void drop_too_small(SurfaceJob& job) {
  LevelPlacement& placement = job.surface.placement;
  for (std::size_t i = placement.levels.size(); i-- > 0;) {
    if (!placement.summaries[i].too_small) continue;
    placement.notes.push_back(
        fmt::format("slice at z = {:.9g} is {:.4g} across, below the resolution {:.4g}: "
                    "left out",
                    placement.levels[i], placement.summaries[i].size, job.smallest));
    placement.levels.erase(placement.levels.begin() + static_cast<std::ptrdiff_t>(i));
    placement.summaries.erase(placement.summaries.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// The end level i capped where the slices become too small (`up`: the upper end): what the cap leaves out.
void note_cap(SurfaceJob& job, std::size_t i, bool up) {
  const LevelPlacement& placement = job.surface.placement;
  const double end = placement.levels[i];
  auto beyond = [up](double level, double than) { return up ? level > than : level < than; };
  // Beyond the end: the farthest slice too small to trace, and the nearest empty one (computed, no curves).
  double small = end;
  std::optional<double> empty;
  for (const auto& [level, summary] : job.summaries) {
    if (!beyond(level, end)) continue;
    if (summary.too_small) {
      if (beyond(level, small)) small = level;
    } else if (summary.size == 0 && (!empty || beyond(*empty, level))) {
      empty = level;
    }
  }
  if (small == end) return;
  std::string note = fmt::format(
      "the surface is capped at z = {:.9g}, where its slice is {:.4g} across: slices beyond it (to z = "
      "{:.9g} at least) are smaller than {:.4g}, {:g} probes of the branch switching, and are left out",
      end, placement.summaries[i].size, small, job.smallest, kSmallestSliceInProbes);
  if (empty) {
    note += fmt::format("; z = {:.9g} is empty", *empty);
    if (job.boundary) {
      note += fmt::format(
          " (the cap leaves out at most about the end slice's area times that distance, {:.2g}, if the "
          "slices shrink towards the end)",
          std::abs(placement.summaries[i].area * (*empty - end)));
    }
  }
  job.surface.notes.push_back(note);
}

// The slices of the levels lofted: the closed outer mesh and its volume for the boundary, open sheets for
// the interior barriers (or the singularity surface).
void loft(SurfaceJob& job, double mesh_tolerance) {
  WorkspaceSurface& surface = job.surface;
  if (job.boundary) {
    surface.mesh_tolerance = mesh_tolerance;
    if (!(mesh_tolerance > 0)) {
      double scale = 0;
      for (double level : surface.placement.levels) scale = std::max(scale, surface.slices.at(level).scale);
      surface.mesh_tolerance = kMeshTolerance * scale;
    }
  }
  std::vector<SliceContours> stack;
  for (double level : surface.placement.levels) {
    const WorkspaceBoundary& b = surface.slices.at(level);
    stack.push_back(job.boundary ? slice_contours(b, surface.mesh_tolerance) : job.sheets.at(level));
    surface.mesh_error = std::max(surface.mesh_error, stack.back().loop_error);
  }
  if (surface.mesh_error > surface.mesh_tolerance) {
    surface.notes.push_back(fmt::format(
        "the outer mesh is up to {:.3g} from the traced loops, more than the tolerance {:.3g}: some loops' "
        "pieces do not meet that closely, or bend too sharply for the bisection",
        surface.mesh_error, surface.mesh_tolerance));
  }
  if (job.boundary) {
    surface.outer = loft_outer(stack);
    surface.check = check_mesh(surface.outer);
    surface.mesh_volume = enclosed_volume(surface.outer);
  }
  surface.interior = loft_open(stack);
  if (!job.boundary) surface.check = check_mesh(surface.interior);
}

}  // namespace

WorkspaceSurface compute_surface(
    const MechanismModel& mechanism, const BoundaryRequest& request, int count,
    const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress,
    const SurfaceOptions& options) {
  if (mechanism.sizes().outputs != 3) {
    throw MechanismError("a boundary surface needs three outputs; '" + mechanism.name() + "' has " +
                         std::to_string(mechanism.sizes().outputs));
  }
  if (!(options.mesh_tolerance >= 0) || !std::isfinite(options.mesh_tolerance))
    throw std::invalid_argument("compute_surface: the mesh tolerance must be >= 0 and finite");
  const auto t0 = std::chrono::steady_clock::now();
  SurfaceJob job(mechanism, request, progress, options.jobs);
  place(job, count, options.extent_tolerance);
  collect_failures(job);
  drop_too_small(job);
  if (job.surface.placement.levels.size() >= 2) {
    note_cap(job, 0, false);
    note_cap(job, job.surface.placement.levels.size() - 1, true);
  }
  loft(job, options.mesh_tolerance);
  WorkspaceSurface& surface = job.surface;
  if (job.boundary) {
    measure_volume(
        surface, [&job](double level) -> const SliceSummary& { return summary_at(job, level); },
        [&job](const std::vector<double>& levels) { prefetch(job, levels); });
  }
  surface.notes.insert(surface.notes.end(), surface.placement.notes.begin(), surface.placement.notes.end());
  surface.notes.insert(surface.notes.end(), surface.outer.notes.begin(), surface.outer.notes.end());
  surface.notes.insert(surface.notes.end(), surface.interior.notes.begin(), surface.interior.notes.end());
  surface.seconds = seconds_since(t0);
  return std::move(surface);
}

}  // namespace frontier
