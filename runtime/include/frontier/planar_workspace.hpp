// The reachable region of a planar workspace from its boundary curves: the curves cut where they meet, every
// piece classified as outer boundary or interior barrier by reachability just off its two sides, the outer
// pieces chained into closed loops (outer loops and holes) and the area by Green's theorem.
//
// The curves are continuous (for a traced branch, planar_curve() below), because the area is computed on them
// and not on a polyline: A = sum over loops of 1/2 * integral (x y' - y x') ds, by adaptive Gauss-Legendre
// quadrature split at the curve's breaks, accurate to rounding for smooth curves. Orientation: every loop
// keeps the reachable side on its left, so outer loops are counter-clockwise (positive area) and holes
// clockwise (negative area); the workspace area is the sum.
//
// The steps, and the special cases each one handles (the stages are in runtime/src/planar/, a file a step;
// the tests in planar_workspace_test.cpp):
//  1. Sampling (sampling.cpp, track.cpp): a polyline per curve, uniform in s and bisected where it deviates
//     from the curve by more than `flatness`. A curve whose image is (nearly) a single point, e.g. a branch
//     that stays at one output point while only other unknowns move, is skipped with a note.
//  2. Folds (track.cpp): where the curve's plane velocity reverses, it turns back on itself (a branch whose
//     joint reaches a limit while another sweeps traces the same arc twice); the fold is located to rounding
//     (the plane speed vanishes linearly there), made a polyline vertex, and the curve is cut there.
//  3. Crossings (crossings.cpp): candidate segment pairs from a uniform grid over the segments' boxes, each
//     refined by Newton on point_a(s_a) = point_b(s_b) to `crossing_tolerance`, for every pair of curves and
//     for a curve with itself. Where one curve passes from one side of the other to the other side (a
//     crossing, at any angle) both are cut. Tangential contacts, where a curve touches another and stays on
//     its side, and stretches where curves overlap are noted, not cut: classification does not change there.
//     Contacts at a fold are the fold itself.
//  4. Ends and vertices (crossings.cpp): an end of an open curve that lies on another curve cuts that curve
//     (a T-junction). Ends that meet ends (corners) are not crossings: the loops join them. Then every vertex
//     (end, fold, cut) cuts every curve that passes through it, which aligns the pieces of curves that
//     overlap along a stretch (a branch that traces its arc one and a half times from a seed in the middle of
//     it).
//  5. Pieces (pieces.cpp): each curve between consecutive cuts. A piece whose plane image coincides with an
//     earlier piece's (the same arc traced twice, by one branch or by two) is kept in the list with
//     `duplicate_of` and its classification, but enters no loop, so it is counted once. A piece that only
//     partly overlaps another is noted, unless the stretch they share lies at a vertex of both (a curve that
//     leaves another there with contact of high order: two curves, rightly both kept).
//  6. Classification (faces.cpp, classification.cpp): the pieces cut the plane into faces, and reachability
//     is a property of a face. Each piece run forwards and backwards gives two half-edges; at each vertex the
//     next half-edge is the next one clockwise, so the half-edges fall into cycles, each with one face on its
//     left. Ends closer than a hundredth of the side offset are one vertex, and a piece shorter than that is
//     no edge: it lies inside a vertex and takes the sides of the pieces before and after it along its curve
//     when they agree, else it is classified by its own test points. A face is tested at `classification_points` points
//     offset by `side_offset` to the left of its longest sides (the middles first); the offset shrinks to a
//     quarter of the distance to the nearest other curve and a tenth of the distance to the side's ends, so
//     that a test point never lands beyond a curve that leaves this one tangentially or meets it at an end.
//     The majority decides. Every other side is then tested once at its middle, searching near its hint only
//     when the face is unreachable (inverse kinematics that fails from every start is the costly test, and
//     runs a few times a face rather than a few times a piece). A face whose tests disagree (a gap in its
//     boundary joins two faces, or a test missed) is noted, and each side on it is classified by the majority
//     of its own test points. A piece reachable on exactly one side is outer; both: interior barrier;
//     neither: a piece of zero thickness, noted and treated as interior.
//  7. Loops (loops.cpp): outer pieces oriented with the reachable side on the left and chained end to end; at
//     a vertex with several ways on, the first outgoing piece clockwise from the reverse of the incoming
//     direction (the next edge of the face on the left), directions compared at the same small distance from
//     the vertex so that tangent pieces are told apart by their curvature. A dead end (a dangling,
//     misclassified piece) is left out and the chain tried again; a gap below the side offset is bridged by a
//     straight segment (noted); pieces that still do not chain are noted and left out of the area.
//
// Tolerances with a length are relative to the scale: the larger side of the bounding box of all curves.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "frontier/branch.hpp"

namespace frontier {

struct PlanarCurve {
  int id = -1;        // for reporting (e.g. the branch id); the analysis refers to curves by index
  double length = 0;  // parameter range [0, length]
  std::function<Eigen::Vector2d(double)> point;       // the curve in the output plane
  std::function<Eigen::Vector2d(double)> derivative;  // d point / d s; need not be unit (for a branch, s is
                                                      // the arclength in the full space, not in the plane)
  bool closed = false;                                // point(length) == point(0): the parameter is periodic
  /// Optional: the joint inputs v at s, handed to a reachability test that accepts a hint (inverse kinematics
  /// from a boundary sample's v converges in a few steps).
  std::function<Eigen::VectorXd(double)> inputs;
  /// Optional: parameters in (0, length) where the curve is only continuous, not smooth (for a branch, where
  /// one patch ends and the next begins). The area quadrature splits there instead of bisecting towards them.
  std::vector<double> breaks;
};

enum class PieceKind { kOuter, kInterior };
const char* to_string(PieceKind kind);

struct PlanarPiece {
  int curve = -1;  // index into the curves
  // Parameter range on the curve, with the convention of GraphEdge: s_begin > s_end means that the piece runs
  // through the start of a closed curve (from s_begin to the length, then from 0 to s_end); s_begin == s_end
  // happens only for a closed curve cut at a single point, and the piece is then the whole curve from there
  // round. Pieces are never empty.
  double s_begin = 0, s_end = 0;
  PieceKind kind = PieceKind::kInterior;
  bool reachable_left = false,
       reachable_right = false;  // just off the piece, left and right of its direction
  Eigen::Vector2d begin = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
  int duplicate_of = -1;  // the piece with the same plane image; this one is in no loop
  int loop = -1;          // the loop an outer piece belongs to, -1 if none
};

struct PlanarCrossing {
  int curve_a = -1, curve_b = -1;  // indices into the curves; equal for a self-crossing (then s_a < s_b)
  double s_a = 0, s_b = 0;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
};

struct RegionLoop {
  std::vector<int> pieces;               // indices into PlanarWorkspace::pieces, in order along the loop
  std::vector<bool> reversed;            // per piece: traversed from s_end to s_begin
  double signed_area = 0;                // > 0 for an outer loop, < 0 for a hole
  std::vector<Eigen::Vector2d> outline;  // a dense polygon for drawing, reachable side on the left, not
                                         // repeated at the end
};

struct PlanarWorkspace {
  std::vector<PlanarCrossing> crossings;
  std::vector<PlanarPiece> pieces;
  std::vector<RegionLoop> loops;
  double area = 0;                 // the sum of the loops' signed areas
  double scale = 0;                // the larger side of the curves' bounding box
  std::vector<std::string> notes;  // what a person should know: skipped curves, contacts, overlaps, doubts
};

struct PlanarWorkspaceOptions {
  double side_offset = 1e-4;      // x scale: how far off a piece reachability is tested
  int classification_points = 3;  // along each piece (the middle first), odd so that a majority exists
  int samples_per_curve = 256;    // uniform polyline segments per curve before refinement
  double flatness = 1e-3;         // x scale: a polyline segment farther than this from the curve is bisected
  int max_refinement = 12;        // bisections of one segment at most
  double crossing_tolerance = 1e-12;  // x scale: |point_a(s_a) - point_b(s_b)| at a crossing
  double join_tolerance = 1e-7;  // x scale: ends closer than this meet; an end this close to a curve cuts it
  double overlap_tolerance = 1e-7;  // x scale: pieces this close at every test point are the same piece
  double degenerate_extent = 1e-9;  // x scale: a curve whose image is smaller is a point
  double fold_speed = 1e-3;  // x the curve's largest plane speed: where the velocity reverses with a speed
                             // minimum below this, the curve folds back
  double quadrature_tolerance = 1e-13;  // x scale^2: per subinterval of the area integral
};

/// A traced branch seen in the output plane, ready for analyse_planar_workspace. The curve's parameter t is
/// the patches' own parameter laid end to end (t in [0, sum of a_max]), so that a point costs one polynomial
/// evaluation; Branch::at(s) first inverts the arclength, which is two orders of magnitude slower (27 us
/// against 0.1 us a point, measured on a 16-patch circle) and the analysis evaluates its curves tens of
/// thousands of times. The patch junctions are the curve's breaks. Pieces and crossings of the analysis are
/// then in t; `arclength` converts t to the branch's arclength s for reporting.
struct BranchPlanarCurve {
  PlanarCurve curve;
  std::function<double(double)> arclength;
};

/// The plane is (U[first_output], U[first_output + 1]); `inputs` > 0 gives the curve its joint inputs
/// U[first_input .. first_input + inputs) for hints. The branch must outlive the curve. Throws
/// std::invalid_argument for a branch without patches or indices outside U.
BranchPlanarCurve planar_curve(const Branch& branch, int id, int first_output = 0, int first_input = 2,
                               int inputs = 0);
/// The same with the plane point `plane * U + offset` (plane: 2 x n), for a plane that is not two of the
/// unknowns, such as a slice of a spatial workspace.
BranchPlanarCurve planar_curve(const Branch& branch, int id, const Eigen::MatrixXd& plane,
                               const Eigen::Vector2d& offset, int first_input = 2, int inputs = 0);

/// How far a reachability test searches: everywhere, or near its hint only (a cheap test that confirms a
/// point beside a boundary sample and may miss one far from it). Without a hint, a test searches everywhere.
enum class ReachSearch { kEverywhere, kNearHint };

/// Reachability of a point of the output plane; `hint` is the curve's inputs at the nearby boundary point
/// when the curve provides them, else null.
using PlanarReachability =
    std::function<bool(const Eigen::Vector2d& point, const Eigen::VectorXd* hint, ReachSearch search)>;

/// Throws std::invalid_argument for no curves, a curve without functions or with a non-positive or non-finite
/// length, breaks outside its range, a curve that is not finite at its samples, an empty reachability test,
/// or meaningless options.
PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const PlanarReachability& reachable,
                                         const PlanarWorkspaceOptions& options = {});
PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const std::function<bool(const Eigen::Vector2d&)>& reachable,
                                         const PlanarWorkspaceOptions& options = {});

}  // namespace frontier
