// Where to cut a spatial workspace into slices so that a stack of them represents its surface well: the
// extent, a coarse set, the changes in the loop count, and refinement where the surface's profile curves.
// Pure bookkeeping over a function that traces one slice; nothing here knows about continuation.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace frontier {

struct SliceSummary {
  int loops = 0;
  double area = 0;
  double perimeter = 0;
  bool ok = false;         // the slice was computed; a slice that failed is left out of the levels
  double size = 0;         // the larger side of the box of its traced curves (0: no curves)
  bool too_small = false;  // smaller than the surface's resolution: taken as empty (compute_surface)
};

struct LevelOptions {
  double extent_tolerance = 1e-9;    // x (hi - lo): bisection of the lowest and highest non-empty level
  double topology_tolerance = 1e-4;  // x extent: bisection of a change in the loop count
  double min_spacing = 1e-3;         // x extent: an interval this short is not split for curvature
};

struct LevelPlacement {
  std::vector<double> levels;           // sorted
  std::vector<SliceSummary> summaries;  // at each level
  double lo = 0, hi = 0;                // the extent used: the non-empty range within [lo, hi] of the call
  std::vector<std::array<double, 2>> topology_changes;  // brackets [a, b], both levels, with b - a within
                                                        // the topology tolerance (or as found, if wider)
  /// Levels the placement picked inside an interval (coarse levels, splits for curvature) whose slices did
  /// not complete, each replaced by a nearby level whose slice did (noted), and the points it tried near
  /// them whose slices did not complete either: computed, but no level (a level that no point near it
  /// could replace stays, and is not listed).
  std::vector<double> moved;
  std::vector<std::string> notes;
};

/// Levels where a slice stack represents the surface well, `count` of them when possible.
///  1. Extent: a slice is non-empty when it has at least one loop (complete or not). [lo, hi] is a first
///     guess: an end that is non-empty moves out by a quarter of the range at a time (at most 12 times,
///     noted if that is not enough). Then the lowest and highest non-empty levels are found by bisection
///     between the empty end and the first (last) non-empty level of an even probe of `count` levels (a
///     shape thinner than that probe's step is not found).
///  2. An even coarse set of max(3, (count + 1) / 2) levels over the extent.
///  3. Topology: every pair of consecutive levels with different loop counts is bisected until the bracket
///     is below the topology tolerance; both ends of the bracket become levels (two changes within one
///     coarse interval that cancel out are not seen).
///  4. Curvature: while fewer than `count`, the interval with the largest sum of its two levels' deviations
///  is
///     halved. The surface's profile is seen through two equivalent radii, rho_P = P / 2 pi and
///     rho_A = sqrt(A / pi), against z; a level's deviation is its distance from the chord between its two
///     neighbours in that (z, rho) plane (the larger of the two), i.e. the sagitta that the loft's straight
///     strips cut off, ~ profile curvature x chord^2 / 8; the end levels take their neighbour's. Equal
///     sagittas put levels evenly along the meridian: near a sphere's poles, where rho varies like the square
///     root of the depth, much closer in z than at its equator. A new level that changes the loop count is
///     bisected as in 3 when there is room for two more.
/// A level picked inside an interval (2, and 4) is any point of it near the one named: where its slice does
/// not complete (a level through a degenerate configuration, such as a plane of symmetry of the shape), the
/// points a quarter and a half of the way to its neighbours are tried, nearest first, and the first whose
/// slice completes is taken instead (`moved`, noted). Where none does, and at the ends and in the
/// bisections, slices that are not ok are kept when they have loops (noted), else left out (then fewer than
/// `count` may come back). `prefetch`, when given, hears of the levels of the probe in 1 and of the coarse
/// set in 2 before they are asked for, so that a caller may compute them together.
LevelPlacement place_levels_report(const std::function<SliceSummary(double level)>& slice_at, double lo,
                                   double hi, int count, const LevelOptions& options = {},
                                   const std::function<void(const std::vector<double>&)>& prefetch = nullptr);
std::vector<double> place_levels(const std::function<SliceSummary(double level)>& slice_at, double lo,
                                 double hi, int count, const LevelOptions& options = {});

/// "z = 0.25": a level as notes name it.
std::string at_level(double z);

}  // namespace frontier
