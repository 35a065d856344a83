// The faces of the arrangement into which the pieces cut the plane, for step 6 of the planar analysis.
//
// Each piece that is an edge (no duplicate, and not too short: is_edge) gives two half-edges: the piece run
// forwards, with its left side on its left, and run backwards, with its right side there. At a vertex (piece
// ends closer than the vertex resolution, grouped transitively) the ends are ordered by the direction in
// which their pieces leave it; a half-edge arriving along one end goes on along the next end clockwise, which
// keeps the same face on its left. Every half-edge thus lies on one cycle, and all half-edges of a cycle have
// one face on their left: reachability is a property of the face, so a few tests per cycle classify every
// piece side on it. A face whose boundary has several components (a curve inside it that meets no other) has
// one cycle per component.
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
  // one; -1 for a piece that is no edge, which is on no cycle.
  std::vector<int> left, right;
};

// Ends closer than this times the side offset are one vertex, and a piece no longer than that is no edge of
// the arrangement. Where curves cross at a shallow angle next to a bifurcation point the cuts that should
// meet at one point land a few join tolerances apart, with pieces of that length between them; the order in
// which pieces leave such a cluster says nothing reliable about the faces between its points, and a face
// would leak through it. The side tests cannot resolve faces that small anyway: their offset is the side
// offset, a hundred times more.
constexpr double kVertexResolution = 0.01;

// kVertexResolution in the plane (at least the join tolerance).
double vertex_resolution(const PlanarAnalysis& state);

// Whether piece k is an edge of the arrangement: no duplicate, and longer than the vertex resolution.
bool is_edge(const PlanarAnalysis& state, int k);

// The cycles of the half-edges of every piece that is an edge.
FaceCycles trace_faces(const PlanarAnalysis& state);

// Unit direction in which a piece leaves its end (`at_start`: the end at t0, else the end at t1): the secant
// to the point of the piece at plane distance rho from that end. All pieces at a vertex are compared at
// distances far below the scale on which curves cross again, so pieces with the same tangent there (a
// tangential contact, a cusp) are still told apart by how they bend.
Vec leaving_direction(const Track& track, const PieceData& piece, bool at_start, double rho);

// The distance from a piece's end at which its leaving direction is taken.
double leaving_distance(const PlanarAnalysis& state, const PieceData& piece);

}  // namespace frontier::planar
