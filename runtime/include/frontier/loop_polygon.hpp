// A loop of a planar region as a polygon with its vertices on the traced curves, placed by curvature: the
// rings that the surface lofts (workspace_surface.hpp), with the largest distance between each edge and the
// arc of curve it stands for, so that the mesh says how far it is from what was traced.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "frontier/workspace_boundary.hpp"

namespace frontier {

struct LoopPolygon {
  std::vector<Eigen::Vector2d> points;  // in boundary.plane_point's coordinates, not repeated at the end
  // The largest distance from a point of the loop's pieces to the polygon edge between the two vertices
  // that bracket it: at least the distance from the traced curves to the polygon.
  double error = 0;
  // Edges left above the tolerance (kept, and in `error`): at the deepest bisection, or across a gap where
  // two pieces of the loop do not meet.
  int unresolved = 0;
};

/// The polygon of `loop` (of boundary.planar) whose every edge lies within `tolerance` (> 0) of its arc.
/// Each piece's parameter range is bisected until the farthest point of each part's arc from its chord (the
/// best of kArcChecks evenly spaced points, refined by golden-section search around it) is at most
/// `tolerance`, kMaxBisections deep at most. The chord of an arc of curvature kappa and length h is about
/// kappa h^2 / 8 from it, so the vertices crowd where the loop bends and the count grows as tolerance^-1/2.
/// Every piece end is a vertex: corners are kept.
LoopPolygon loop_polygon(const WorkspaceBoundary& boundary, const RegionLoop& loop, double tolerance);

/// The polygons of `loops` (of one region: they do not cross), each within `tolerance` of its loop and
/// within a quarter of its distance from the other polygons, so that no two cross or change their nesting
/// where loops run closer than the tolerance (an annulus at its thinnest). A polygon too close to another
/// is placed again to that quarter, but not below kFinestSeparation times the tolerance (loops that touch
/// cannot be kept apart), kSeparationRounds times at most.
std::vector<LoopPolygon> region_polygons(const WorkspaceBoundary& boundary,
                                         const std::vector<const RegionLoop*>& loops, double tolerance);

}  // namespace frontier
