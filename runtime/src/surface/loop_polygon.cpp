// A region loop as a polygon on its traced curves, vertices placed by bisection where the chords leave the
// arcs (loop_polygon.hpp).
#include "frontier/loop_polygon.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "numerics/golden_section.hpp"
#include "planar/plane.hpp"

namespace frontier {

namespace {

constexpr int kArcChecks = 7;
constexpr int kMaxBisections = 24;
// Vertices closer than this (times the scale) are one: check_mesh would count them as duplicates.
constexpr double kSameVertex = 1e-9;
constexpr int kSeparationRounds = 3;
// Loops that touch (at a point, or closer than the tolerance along a stretch) are placed this much finer at
// most: 4 times the points.
constexpr double kFinestSeparation = 1.0 / 16;

using Vec = Eigen::Vector2d;

double segment_distance(const Vec& q, const Vec& a, const Vec& b) {
  return planar::segment_distance(q, a, b).first;
}

// One piece of the loop as the loft walks it: its curve, and its parameter from `from` by `span` (negative
// for a piece the loop traverses backwards), taken modulo the length of a closed curve.
struct PieceWalk {
  const PlanarCurve* curve = nullptr;
  double from = 0, span = 0;
  Vec at(double fraction) const {
    double t = from + fraction * span;
    if (curve->closed) t = std::fmod(std::fmod(t, curve->length) + curve->length, curve->length);
    return curve->point(std::clamp(t, 0.0, curve->length));
  }
};

// The largest distance from the arc of `walk` over fractions [f0, f1] to the segment [a, b].
double arc_distance(const PieceWalk& walk, double f0, double f1, const Vec& a, const Vec& b) {
  const auto distance = [&](double f) { return segment_distance(walk.at(f), a, b); };
  const double step = (f1 - f0) / (kArcChecks + 1);
  int best = 1;
  double farthest = 0;
  for (int k = 1; k <= kArcChecks; ++k) {
    const double d = distance(f0 + k * step);
    if (d > farthest) farthest = d, best = k;
  }
  numerics::GoldenSection search;
  search.max_iterations = 40;
  search.width = 1e-12;
  const double f = numerics::golden_section_minimum([&](double x) { return -distance(x); },
                                                    f0 + (best - 1) * step, f0 + (best + 1) * step, search);
  return std::max(farthest, distance(f));
}

// The largest distance from the arc of `walk` over fractions [f0, f1] to its chord.
double chord_distance(const PieceWalk& walk, double f0, double f1) {
  return arc_distance(walk, f0, f1, walk.at(f0), walk.at(f1));
}

struct Placement {
  double tolerance = 0, same_vertex = 0;
  double last_from = 0;  // the fraction where the last edge placed starts
  bool merged = false;   // a vertex was dropped for one within same_vertex: edges may move that much
  LoopPolygon out;

  void add(const Vec& p) {
    if (!out.points.empty() && (p - out.points.back()).norm() <= same_vertex) {
      merged = true;
      return;
    }
    out.points.push_back(p);
  }

  // The vertices of [f0, f1) of `walk`, in order: f0's, then those that its bisection needs.
  void place(const PieceWalk& walk, double f0, double f1, int depth) {
    const double error = chord_distance(walk, f0, f1);
    if (error <= tolerance || depth == kMaxBisections) {
      if (error > tolerance) ++out.unresolved;
      out.error = std::max(out.error, error);
      last_from = f0;
      add(walk.at(f0));
      return;
    }
    const double middle = 0.5 * (f0 + f1);
    place(walk, f0, middle, depth + 1);
    place(walk, middle, f1, depth + 1);
  }
};

// The smallest distance between two polygons (closed), vertex to edge both ways; infinity for boxes
// farther apart than `beyond`.
double polygon_distance(const std::vector<Vec>& a, const std::vector<Vec>& b, double beyond) {
  Eigen::AlignedBox2d box_a, box_b;
  for (const Vec& p : a) box_a.extend(p);
  for (const Vec& p : b) box_b.extend(p);
  if (box_a.exteriorDistance(box_b) > beyond) return std::numeric_limits<double>::infinity();
  double nearest = std::numeric_limits<double>::infinity();
  const auto vertices_to_edges = [&nearest](const std::vector<Vec>& points, const std::vector<Vec>& edges) {
    const std::size_t n = edges.size();
    for (const Vec& q : points)
      for (std::size_t i = 0; i < n; ++i)
        nearest = std::min(nearest, segment_distance(q, edges[i], edges[(i + 1) % n]));
  };
  vertices_to_edges(a, b);
  vertices_to_edges(b, a);
  return nearest;
}

}  // namespace

LoopPolygon loop_polygon(const WorkspaceBoundary& boundary, const RegionLoop& loop, double tolerance) {
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw std::invalid_argument("loop_polygon: the tolerance must be positive and finite");
  if (!boundary.planar) throw std::invalid_argument("loop_polygon: the boundary has no planar analysis");
  std::map<int, BranchPlanarCurve> curves;  // of the loop's pieces, projected once
  std::vector<PieceWalk> walks;
  for (std::size_t k = 0; k < loop.pieces.size(); ++k) {
    const PlanarPiece& piece = boundary.planar->pieces.at(static_cast<std::size_t>(loop.pieces[k]));
    auto it = curves.find(piece.curve);
    if (it == curves.end()) {
      const int branch = boundary.planar_curves.at(static_cast<std::size_t>(piece.curve));
      it = curves.emplace(piece.curve, figure_curve(boundary, branch)).first;
    }
    PieceWalk walk;
    walk.curve = &it->second.curve;
    double span = piece.s_end - piece.s_begin;  // s_begin >= s_end: through the start of a closed curve
    if (span <= 0) span += walk.curve->length;
    walk.from = loop.reversed[k] ? piece.s_begin + span : piece.s_begin;
    walk.span = loop.reversed[k] ? -span : span;
    walks.push_back(walk);
  }
  Placement placement;
  placement.tolerance = tolerance;
  placement.same_vertex = kSameVertex * boundary.scale;
  for (std::size_t k = 0; k < walks.size(); ++k) {
    placement.place(walks[k], 0, 1, 0);
    // The last edge of this piece ends at the next piece's start, which meets this piece's end only to the
    // tolerance of the loop's joins: that edge is measured against its arc as it is.
    const Vec next = walks[(k + 1) % walks.size()].at(0);
    const double last =
        arc_distance(walks[k], placement.last_from, 1, walks[k].at(placement.last_from), next);
    placement.out.error = std::max(placement.out.error, last);
    if (last > tolerance) ++placement.out.unresolved;
  }
  LoopPolygon& out = placement.out;
  if (out.points.size() > 1 && (out.points.back() - out.points.front()).norm() <= placement.same_vertex) {
    out.points.pop_back();
    placement.merged = true;
  }
  if (placement.merged) out.error += placement.same_vertex;
  return std::move(out);
}

std::vector<LoopPolygon> region_polygons(const WorkspaceBoundary& boundary,
                                         const std::vector<const RegionLoop*>& loops, double tolerance) {
  std::vector<LoopPolygon> polygons;
  std::vector<double> placed_to(loops.size(), tolerance);
  for (const RegionLoop* loop : loops) polygons.push_back(loop_polygon(boundary, *loop, tolerance));
  for (int round = 0; round < kSeparationRounds; ++round) {
    bool again = false;
    for (std::size_t i = 0; i < loops.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < loops.size(); ++j)
        if (j != i)
          nearest =
              std::min(nearest, polygon_distance(polygons[i].points, polygons[j].points, 4 * tolerance));
      const double wanted = std::clamp(0.25 * nearest, kFinestSeparation * tolerance, tolerance);
      if (polygons[i].error <= wanted || !(wanted > 0) || wanted >= placed_to[i]) continue;
      placed_to[i] = wanted;
      polygons[i] = loop_polygon(boundary, *loops[i], wanted);
      again = true;
    }
    if (!again) break;
  }
  return polygons;
}

}  // namespace frontier
