// The faces of the arrangement into which the pieces cut the plane, for step 6 of the planar analysis.
//
// Each piece that is no duplicate gives two half-edges: the piece run forwards, with its left side on its
// left, and run backwards, with its right side there. At a vertex (piece ends closer than the join tolerance,
// grouped transitively) the ends are ordered by the direction in which their pieces leave it; a half-edge
// arriving along one end goes on along the next end clockwise, which keeps the same face on its left. Every
// half-edge thus lies on one cycle, and all half-edges of a cycle have one face on their left: reachability
// is a property of the face, so one test per cycle classifies every piece side on it. A face whose boundary
// has several components (a curve inside it that meets no other) has one cycle per component.
#pragma once

#include <vector>

#include "planar/analysis.hpp"

namespace frontier::planar {

// Piece `piece` run from t0 to t1 (`forward`, its left side on the left) or from t1 to t0 (its right side).
struct HalfEdge {
  int piece = -1;
  bool forward = true;
};

struct FaceCycles {
  std::vector<std::vector<HalfEdge>> cycles;
  // The cycle of each piece's sides: left[k] holds the forward half-edge of piece k, right[k] the backward
  // one; -1 for a duplicate, which is on no cycle.
  std::vector<int> left, right;
};

// The cycles of the half-edges of every piece that is no duplicate.
FaceCycles trace_faces(const PlanarAnalysis& state);

// Unit direction in which a piece leaves its end (`at_start`: the end at t0, else the end at t1): the secant
// to the point of the piece at plane distance rho from that end. All pieces at a vertex are compared at
// distances far below the scale on which curves cross again, so pieces with the same tangent there (a
// tangential contact, a cusp) are still told apart by how they bend.
Vec leaving_direction(const Track& track, const PieceData& piece, bool at_start, double rho);

// The distance from a piece's end at which its leaving direction is taken.
double leaving_distance(const PlanarAnalysis& state, const PieceData& piece);

}  // namespace frontier::planar
