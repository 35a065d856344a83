// A spatial workspace's boundary surface from a stack of z = c slices: lofting the slices' outer loops into a
// closed triangle mesh and their interior-barrier pieces into separate ribbons, the enclosed volume two ways
// (divergence theorem on the mesh, quadrature of the slice areas), and a mesh checker. The placement of
// slice levels is level_placement.hpp's, the PLY/OBJ/SVG writers cli/output/mesh_files.hpp's. Pure
// geometry: nothing here knows about continuation; the slices come from the caller (frontier surface, or
// analytic shapes in the tests).
//
// Lofting (loft_outer), step by step:
//  1. Every loop is resampled once, to `LoftOptions::samples` points equally spaced in arclength, starting at
//     its first point, at z = level (the input z is ignored, so that caps are planar); the loops of a slice
//     whose points were placed on its curves already (SliceContours::placed, loop_polygon.hpp) are kept. A
//     loop with fewer than three points, or whose extent is below `apex_fraction` x the slices' scale, is one
//     vertex, its centroid (an apex); a small loop above that is capped flat like any other. The vertices of
//     a loop are shared by the strips below and above it, so the mesh has no duplicate vertices.
//  2. Loops of consecutive levels are matched when their regions overlap (a vertex of one inside the other,
//     or crossing edges), outer loops (counter-clockwise, positive shoelace area) with outer loops and holes
//     with holes; a single point counts as outer. The matches form connected components:
//     - one to one: a strip of triangles. The start alignment is the cyclic shift that minimises the sum of
//       squared distances between corresponding points relative to the loops' centroids (no twist); the strip
//       then advances along both loops by normalised arclength, and where the two loops are equally far
//       along (equal counts: every quad) the shorter diagonal is taken. A loop to an apex is a fan.
//     - one to two (a split going up, a merge going down): a "pair of pants". The two loops are joined by a
//       bridge between their closest vertices p, q; the bridge is the saddle of the surface. The single loop
//       is cut at its two vertices a_s, a_t that lie best in the directions perpendicular to the bridge on
//       either side; triangles (a_s, q, p) and (a_t, p, q) are the crotch, and the single loop's two arcs are
//       stitched (open strips, by normalised arclength) to the two loops, each from p (resp. q) all the way
//       round. The open-strip rule advances the single loop's side first on ties at the last step, which is
//       what guarantees that no vertex of the single loop connects to p (q) twice: the mesh stays manifold.
//     - anything else (one to three, two to two, an apex in a split): not joined. The loops are capped on
//       both sides of the gap and a note says where; the mesh stays closed but the slab is missing from it.
//  3. Caps: a loop with nothing matched above ends there and gets a flat face at its level, a loop with
//     nothing below starts there; holes ending/starting at the same level inside an outer loop that does the
//     same make one face with it (an annulus, for instance). Faces are triangulated by ear clipping, holes
//     joined to the outer loop by a bridge: the closest pair of vertices whose segment crosses no edge.
//     Orientation follows the loop for an ending face (outer: normal +z) and is reversed for a starting face.
//     An apex needs no cap. A loop matched neither above nor below would be a sheet of zero thickness: it is
//     left out, with a note.
//  Every triangle is oriented with its normal (right-hand rule) pointing out of the solid.
//
// Interior sheets (loft_open): open pieces of consecutive levels are matched one to one, greedily by the
// distance between them (the larger of the two mean distances from one's resampled points to the other
// polyline, in the plane), when that distance is below half the shorter piece's length plus the level step.
// Each matched pair becomes a ribbon (an open strip, direction chosen so that ends meet ends, orientation
// carried up the sheet). A piece takes at most one partner on each side, the closest: where a barrier
// branches, the farther branch gets no ribbon on that side. Pieces that match nothing on either side are
// left out and counted in the notes. The sheets are open surfaces: check_mesh reports their boundary edges.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "frontier/level_placement.hpp"

namespace frontier {

struct SliceContours {
  double level = 0;  // the slice is the plane z = level
  // Closed polylines of the outer boundary, the last point not repeated: counter-clockwise seen from +z for
  // an outer loop, clockwise for a hole (the region on the left).
  std::vector<std::vector<Eigen::Vector3d>> loops;
  std::vector<std::vector<Eigen::Vector3d>> open_pieces;  // polylines of interior barriers
  // The loops' points lie on the slice's traced curves, placed where they bend (loop_polygon.hpp): the loft
  // takes them as they are, and `loop_error` is their edges' largest distance from those curves.
  bool placed = false;
  double loop_error = 0;
};

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise seen from outside
  std::vector<std::string> notes;             // what was capped instead of joined, left out, and why
};

struct LoftOptions {
  int samples = 64;             // points per resampled loop (and per open piece)
  double apex_fraction = 1e-6;  // x scale: a loop smaller than this is a single point
};

SurfaceMesh loft_outer(const std::vector<SliceContours>& slices, const LoftOptions& options = {});
SurfaceMesh loft_open(const std::vector<SliceContours>& slices, const LoftOptions& options = {});

/// The volume enclosed by a closed, outward-oriented mesh: 1/6 sum over triangles of v0 . (v1 x v2), taken
/// about the vertices' centroid to keep rounding small.
double enclosed_volume(const SurfaceMesh& mesh);
/// The signed shoelace area of a slice's loops (holes negative); open pieces do not count.
double slice_area(const SliceContours& slice);
/// The integral of slice_area over the level, from the first level to the last, by the composite Simpson rule
/// for uneven spacing (the quadratic through each pair of intervals; with an odd number of intervals the last
/// one takes the quadratic through the last three levels): exact for areas quadratic in the level, as a
/// sphere's. Two levels: the trapezoid.
double slice_volume(const std::vector<SliceContours>& slices);

struct MeshCheck {
  int vertices = 0, triangles = 0;
  int bad_indices = 0;           // triangle corners outside the vertex array
  int duplicate_vertices = 0;    // vertices within the tolerance of an earlier one
  int degenerate_triangles = 0;  // a repeated corner, or area below tolerance^2
  int boundary_edges = 0;        // edges in exactly one triangle
  int nonmanifold_edges = 0;     // edges in more than two triangles
  int inconsistent_edges = 0;    // edges in two triangles that traverse them in the same direction
  int nonmanifold_vertices = 0;  // vertices whose triangles do not form a single fan around them
  double volume = 0;             // enclosed_volume: positive for an outward orientation of a closed mesh
  bool closed_manifold() const {
    return vertices > 0 && triangles > 0 && bad_indices == 0 && duplicate_vertices == 0 &&
           degenerate_triangles == 0 && boundary_edges == 0 && nonmanifold_edges == 0 &&
           inconsistent_edges == 0 && nonmanifold_vertices == 0;
  }
};

/// tolerance < 0: 1e-9 x the bounding box diagonal.
MeshCheck check_mesh(const SurfaceMesh& mesh, double tolerance = -1);

}  // namespace frontier
