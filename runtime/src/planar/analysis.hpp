// The state of one planar analysis, and its stages in the order analyse_planar_workspace() runs them. Each
// stage reads what the ones before it left in the state and adds its own part; the steps they implement, and
// the special cases each handles, are described in frontier/planar_workspace.hpp under the same numbers.
#pragma once

#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "frontier/planar_workspace.hpp"
#include "planar/plane.hpp"
#include "planar/segment_grid.hpp"
#include "planar/track.hpp"

namespace frontier::planar {

// A piece of a curve between two cuts, with its polyline.
struct PieceData {
  int track = -1;
  double t0 = 0, t1 = 0;       // unwrapped: t0 < t1, t1 may exceed the length of a closed curve
  std::vector<double> params;  // ascending from t0 to t1, the curve's samples in between
  std::vector<Vec> points;
  PlaneBox box;
};

// Where two curves (or two passes of one) touch without crossing: noted, not cut.
struct Contact {
  int a, b;
  Vec point;
};

struct PlanarAnalysis {
  PlanarAnalysis(const PlanarWorkspaceOptions& given_options, const PlanarReachability& given_reachable)
      : options(given_options), reachable(given_reachable) {}

  const PlanarWorkspaceOptions& options;
  const PlanarReachability& reachable;
  PlanarWorkspace out;

  // Steps 1 and 2.
  std::vector<Track> tracks;
  PlaneBox all;      // of every sample of every curve
  double scale = 0;  // out.scale: the larger side of `all`
  double join = 0;   // options.join_tolerance in the plane
  Vec centre = Vec::Zero();
  // Step 3 onwards: the polyline segments of the curves that are not points, and their grid.
  std::vector<Segment> segments;
  std::unique_ptr<SegmentGrid> grid;
  std::vector<Contact> contacts;
  // Step 5 onwards: the pieces (parallel to out.pieces).
  std::vector<PieceData> pieces;
  std::vector<bool> flipped;                                   // a duplicate that runs against its original
  std::map<std::pair<int, int>, std::vector<int>> duplicated;  // curve pair -> duplicate pieces

  double overlap() const { return options.overlap_tolerance * scale; }
};

// Step 1: each curve's uniform samples, and the scale of them all. False when every curve is one point
// (noted): there is no region.
bool sample_curves(PlanarAnalysis& state, const std::vector<PlanarCurve>& curves);
// Steps 1 and 2: the curves that are points are set aside, the others' polylines refined and their folds
// found.
void refine_curves(PlanarAnalysis& state);
// Step 3: crossings (cuts) and tangential contacts between every pair of nearby segments.
void find_crossings(PlanarAnalysis& state);
// Step 4: open ends on other curves, then every vertex on every curve through it.
void cut_at_ends_and_vertices(PlanarAnalysis& state);
// Step 5: the pieces between consecutive cuts.
void cut_into_pieces(PlanarAnalysis& state);
// Step 5, continued: pieces that repeat earlier ones, partial overlaps, and the notes on contacts.
void recognise_duplicates(PlanarAnalysis& state);
// Step 6: outer or interior, by reachability beside each piece.
void classify_pieces(PlanarAnalysis& state);
// Step 7: the outer pieces chained into loops, and the area.
void chain_loops(PlanarAnalysis& state);

}  // namespace frontier::planar
