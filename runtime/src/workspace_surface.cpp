// The boundary surface of a spatial workspace from its z-slices (workspace_surface.hpp).
#include "frontier/workspace_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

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

SliceContours slice_contours(const WorkspaceBoundary& slice) {
  SliceContours c;
  if (!slice.slice) throw std::invalid_argument("slice_contours: the boundary is not a slice");
  c.level = slice.slice->level;
  if (!slice.planar) return c;
  for (const RegionLoop& loop : slice.planar->loops) {
    if (is_sliver(slice, loop)) continue;
    c.loops.emplace_back();
    for (const Eigen::Vector2d& q : loop.outline) c.loops.back().push_back(slice.slice->point(q));
  }
  for (const PlanarPiece& piece : slice.planar->pieces) {
    if (piece.kind != PieceKind::kInterior || piece.duplicate_of >= 0) continue;
    c.open_pieces.emplace_back();
    for (const Eigen::Vector2d& q : piece_polyline(slice, piece, 64))
      c.open_pieces.back().push_back(slice.slice->point(q));
  }
  return c;
}

WorkspaceSurface compute_surface(
    const MechanismModel& mechanism, const BoundaryRequest& request, int count,
    const std::function<void(const WorkspaceBoundary&, const SliceSummary&)>& progress,
    double extent_tolerance) {
  if (mechanism.sizes().outputs != 3) {
    throw MechanismError("a boundary surface needs three outputs; '" + mechanism.name() + "' has " +
                         std::to_string(mechanism.sizes().outputs));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const bool boundary = request.kind == Singularity::kSerial;
  WorkspaceSurface surface;
  std::map<double, SliceContours> sheets;    // of each singularity slice, taken once for summary and loft
  std::map<double, SliceSummary> summaries;  // of every slice computed
  std::map<double, std::string> failures;    // of every slice computed that did not complete
  double smallest = 0;                       // kSmallestSliceInProbes, in the slices' length
  auto slice_at = [&](double level) {
    BoundaryRequest r = request;
    r.slice = z_slice(level, mechanism.spec().outputs);
    WorkspaceBoundary& b = surface.slices[level] = compute_boundary(mechanism, r);
    SliceSummary& summary = summaries[level];
    summary.size = slice_size(b);
    smallest = kSmallestSliceInProbes * GraphOptions{}.perturbation_radius * b.scale;
    if (summary.size > 0 && summary.size < smallest) {
      summary.ok = true;  // empty for the placement: beyond the traced extent
      summary.too_small = true;
      if (progress) progress(b, summary);
      return summary;
    }
    summary.ok = b.failure.empty();
    if (!summary.ok) failures[level] = r.slice->label() + ": " + b.failure;
    if (!boundary) {
      // A singularity surface has no loops: a slice that has curves counts as one, their length as its
      // perimeter (for the placement's extent and curvature).
      for (const auto& piece : (sheets[level] = singularity_contours(b)).open_pieces) {
        summary.loops = 1;
        for (std::size_t i = 0; i + 1 < piece.size(); ++i)
          summary.perimeter += (piece[i + 1] - piece[i]).norm();
      }
    } else if (b.planar) {
      for (const RegionLoop& loop : b.planar->loops) {
        if (is_sliver(b, loop)) {
          surface.notes.push_back(fmt::format("{}: a loop of area {:.2e} is taken for a sliver and left out",
                                              r.slice->label(), loop.signed_area));
          continue;
        }
        ++summary.loops;
        for (std::size_t i = 0; i < loop.outline.size(); ++i)
          summary.perimeter += (loop.outline[(i + 1) % loop.outline.size()] - loop.outline[i]).norm();
      }
      summary.area = b.planar->area;
    }
    if (progress) progress(b, summary);
    return summary;
  };
  const OutputRange range = sampled_output_range(mechanism, mechanism.parameters(request.parameters));
  // The sampled extent is from inside; the placement widens it until the end slices are empty.
  const double margin = 0.05 * (range.upper[2] - range.lower[2]);
  LevelOptions options;
  options.extent_tolerance = extent_tolerance;
  surface.placement =
      place_levels_report(slice_at, range.lower[2] - margin, range.upper[2] + margin, count, options);
  // Every slice that did not complete is a failure of the surface (an end, a bisection or a level may be
  // wrong by it), but for a level the placement moved off, or a point it tried instead: that slice is in no
  // level and decided nothing.
  for (const double z : surface.placement.moved) {
    const std::vector<double>& levels = surface.placement.levels;
    if (!std::binary_search(levels.begin(), levels.end(), z)) failures.erase(z);
  }
  for (const auto& [level, failure] : failures) surface.failures.push_back(failure);
  // A slice too small to trace inside the extent (where the placement split an interval or bracketed a
  // change of the loop count next to an end) is no level either.
  LevelPlacement& placement = surface.placement;
  for (std::size_t i = placement.levels.size(); i-- > 0;) {
    if (!placement.summaries[i].too_small) continue;
    placement.notes.push_back(
        fmt::format("slice at z = {:.9g} is {:.4g} across, below the resolution {:.4g}: "
                    "left out",
                    placement.levels[i], placement.summaries[i].size, smallest));
    placement.levels.erase(placement.levels.begin() + static_cast<std::ptrdiff_t>(i));
    placement.summaries.erase(placement.summaries.begin() + static_cast<std::ptrdiff_t>(i));
  }
  // Each end capped where the slices become too small: what the cap leaves out.
  auto note_cap = [&](std::size_t i, bool up) {
    const double end = placement.levels[i];
    auto beyond = [up](double level, double than) { return up ? level > than : level < than; };
    // Beyond the end: the farthest slice too small to trace, and the nearest empty one (computed, no curves).
    double small = end;
    std::optional<double> empty;
    for (const auto& [level, summary] : summaries) {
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
        end, placement.summaries[i].size, small, smallest, kSmallestSliceInProbes);
    if (empty) {
      note += fmt::format("; z = {:.9g} is empty", *empty);
      if (boundary) {
        note += fmt::format(
            " (the cap leaves out at most about the end slice's area times that distance, {:.2g}, if the "
            "slices shrink towards the end)",
            std::abs(placement.summaries[i].area * (*empty - end)));
      }
    }
    surface.notes.push_back(note);
  };
  if (placement.levels.size() >= 2) {
    note_cap(0, false);
    note_cap(placement.levels.size() - 1, true);
  }
  std::vector<SliceContours> stack;
  for (double level : surface.placement.levels) {
    const WorkspaceBoundary& b = surface.slices.at(level);
    stack.push_back(boundary ? slice_contours(b) : sheets.at(level));
  }
  if (boundary) {
    surface.outer = loft_outer(stack);
    surface.check = check_mesh(surface.outer);
    surface.volume = enclosed_volume(surface.outer);
    surface.slice_volume = slice_volume(stack);
  }
  surface.interior = loft_open(stack);
  if (!boundary) surface.check = check_mesh(surface.interior);
  surface.notes.insert(surface.notes.end(), surface.placement.notes.begin(), surface.placement.notes.end());
  surface.notes.insert(surface.notes.end(), surface.outer.notes.begin(), surface.outer.notes.end());
  surface.notes.insert(surface.notes.end(), surface.interior.notes.begin(), surface.interior.notes.end());
  surface.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return surface;
}

}  // namespace frontier
