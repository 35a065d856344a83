// The planar workspace analysis on boundary curves whose region is known in closed form: annulus, union of
// two disks, disks with chords, touching disks, a figure eight, a barrier leaving the boundary tangentially,
// a dangling outer piece, a disk cut into sectors, a traced circle, and the RR arm's annular sector (its
// sides given as arcs, and as the fold-back closed curves that the continuation traces), with inverse
// kinematics as the reachability test.
#include "frontier/planar_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "frontier/inverse_kinematics.hpp"

namespace {

using frontier::analyse_planar_workspace;
using frontier::InverseKinematics;
using frontier::PieceKind;
using frontier::PlanarCurve;
using frontier::PlanarWorkspace;
using frontier::PlanarWorkspaceOptions;
using Vec = Eigen::Vector2d;

// Areas by adaptive Gauss-Legendre on the exact curves: rounding, accumulated over a few thousand
// subintervals.
constexpr double kArea = 1e-12;
// The RR area, through inverse-kinematics classification: the issue asks for 1e-6, the quadrature gives more.
constexpr double kRRArea = 1e-9;
// Crossing points, refined by Newton on the curves to the options' crossing tolerance (1e-12 of the scale).
constexpr double kCrossing = 1e-12;

PlanarCurve circle(const Vec& centre, double radius, int id, bool counter_clockwise = true,
                   double start = 0) {
  const double sign = counter_clockwise ? 1.0 : -1.0;
  PlanarCurve c;
  c.id = id;
  c.length = 2 * M_PI;
  c.closed = true;
  c.point = [=](double s) {
    const double a = start + sign * s;
    return Vec(centre + radius * Vec(std::cos(a), std::sin(a)));
  };
  c.derivative = [=](double s) {
    const double a = start + sign * s;
    return Vec(sign * radius * Vec(-std::sin(a), std::cos(a)));
  };
  return c;
}

PlanarCurve segment(const Vec& a, const Vec& b, int id) {
  PlanarCurve c;
  c.id = id;
  c.length = (b - a).norm();
  const Vec unit = (b - a) / c.length;
  c.point = [=](double s) { return Vec(a + s * unit); };
  c.derivative = [=](double) { return unit; };
  return c;
}

int count(const PlanarWorkspace& w, PieceKind kind) {
  int n = 0;
  for (const auto& p : w.pieces) n += p.kind == kind && p.duplicate_of < 0;
  return n;
}

bool has_note(const PlanarWorkspace& w, const std::string& text) {
  for (const std::string& n : w.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

std::string all_notes(const PlanarWorkspace& w) {
  std::string s;
  for (const std::string& n : w.notes) s += n + "\n";
  return s;
}

TEST(PlanarWorkspace, AnnulusIsAnOuterCircleAndAHole) {
  // Both circles counter-clockwise: the inner one must be turned round to keep the region on its left.
  const std::vector<PlanarCurve> curves{circle({0, 0}, 2, 10), circle({0, 0}, 1, 11)};
  const auto reachable = [](const Vec& p) { return p.norm() > 1 && p.norm() < 2; };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  EXPECT_TRUE(w.crossings.empty());
  ASSERT_EQ(w.pieces.size(), 2u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  EXPECT_TRUE(w.pieces[0].reachable_left && !w.pieces[0].reachable_right);
  EXPECT_TRUE(!w.pieces[1].reachable_left && w.pieces[1].reachable_right);
  ASSERT_EQ(w.loops.size(), 2u);
  EXPECT_NEAR(w.loops[0].signed_area, 4 * M_PI, kArea);
  EXPECT_NEAR(w.loops[1].signed_area, -M_PI, kArea);
  EXPECT_TRUE(w.loops[1].reversed[0]);
  EXPECT_NEAR(w.area, 3 * M_PI, kArea);
}

TEST(PlanarWorkspace, TwoOverlappingDisksGiveTheirUnionWithTheInnerArcsAsBarriers) {
  // Unit circles around (+-1/2, 0) cross at (0, +-sqrt(3)/2). The union's area is 2 pi minus the lens,
  // 2 acos(1/2) - sqrt(3)/2: 4 pi / 3 + sqrt(3) / 2.
  const std::vector<PlanarCurve> curves{circle({-0.5, 0}, 1, 0), circle({0.5, 0}, 1, 1, true, 1.0)};
  const auto reachable = [](const Vec& p) {
    return (p - Vec(-0.5, 0)).norm() < 1 || (p - Vec(0.5, 0)).norm() < 1;
  };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  ASSERT_EQ(w.crossings.size(), 2u);
  for (const auto& c : w.crossings) {
    EXPECT_NEAR(c.point.x(), 0.0, kCrossing);
    EXPECT_NEAR(std::fabs(c.point.y()), std::sqrt(3.0) / 2, kCrossing);
    EXPECT_NE(c.curve_a, c.curve_b);
  }
  ASSERT_EQ(w.pieces.size(), 4u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  EXPECT_EQ(count(w, PieceKind::kInterior), 2);
  for (const auto& p : w.pieces) {
    if (p.kind == PieceKind::kInterior) {
      EXPECT_TRUE(p.reachable_left && p.reachable_right);  // the arc inside the other disk
      EXPECT_EQ(p.loop, -1);
    }
    if (p.kind == PieceKind::kInterior && p.curve == 0) {
      // Circle 0 starts at (1/2, 0), inside the other disk: its barrier runs through its start, from the
      // crossing at 5 pi/3 round to the one at pi/3 (GraphEdge's convention, s_begin > s_end).
      EXPECT_NEAR(p.s_begin, 5 * M_PI / 3, kCrossing);
      EXPECT_NEAR(p.s_end, M_PI / 3, kCrossing);
    }
  }
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_EQ(w.loops[0].pieces.size(), 2u);
  EXPECT_NEAR(w.area, 4 * M_PI / 3 + std::sqrt(3.0) / 2, kArea);
}

TEST(PlanarWorkspace, AChordEndingOnTheCircleCutsItAndIsABarrier) {
  // The chord y = 0.3 from circle to circle: its ends are T-junctions that cut the circle in two outer arcs.
  const double x = std::sqrt(1 - 0.09);
  const std::vector<PlanarCurve> curves{circle({0, 0}, 1, 0), segment({-x, 0.3}, {x, 0.3}, 1)};
  const auto reachable = [](const Vec& p) { return p.norm() < 1; };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  EXPECT_EQ(w.crossings.size(), 2u);
  ASSERT_EQ(w.pieces.size(), 3u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  for (const auto& p : w.pieces) {
    if (p.curve == 1) {
      EXPECT_EQ(p.kind, PieceKind::kInterior);
      EXPECT_TRUE(p.reachable_left && p.reachable_right);
    }
  }
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, AChordThatPokesOutIsUnreachableOnBothSidesOutsideAndSaysSo) {
  // The line y = -0.4 from x = -1.5 to 1.5 crosses the unit circle twice: inside it is a barrier, outside it
  // bounds nothing (zero thickness), which the analysis reports and treats as interior.
  const std::vector<PlanarCurve> curves{circle({0, 0}, 1, 0), segment({-1.5, -0.4}, {1.5, -0.4}, 1)};
  const auto reachable = [](const Vec& p) { return p.norm() < 1; };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  ASSERT_EQ(w.crossings.size(), 2u);
  ASSERT_EQ(w.pieces.size(), 5u);  // two arcs, three parts of the line
  int unreachable_both = 0;
  for (const auto& p : w.pieces) unreachable_both += !p.reachable_left && !p.reachable_right;
  EXPECT_EQ(unreachable_both, 2);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  EXPECT_TRUE(has_note(w, "unreachable on both sides")) << all_notes(w);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, TouchingDisksAreNotCutAndEachIsItsOwnLoop) {
  // Unit circles around (+-1, 0) touch at the origin: a tangential contact, noted, not a crossing.
  const std::vector<PlanarCurve> curves{circle({-1, 0}, 1, 0), circle({1, 0}, 1, 1, false, M_PI)};
  const auto reachable = [](const Vec& p) {
    return (p - Vec(-1, 0)).norm() < 1 || (p - Vec(1, 0)).norm() < 1;
  };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  EXPECT_TRUE(w.crossings.empty());
  EXPECT_TRUE(has_note(w, "touch tangentially")) << all_notes(w);
  ASSERT_EQ(w.pieces.size(), 2u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  ASSERT_EQ(w.loops.size(), 2u);
  EXPECT_NEAR(w.area, 2 * M_PI, kArea);
}

TEST(PlanarWorkspace, AFigureEightCrossesItselfAndEachLobeIsALoop) {
  // Gerono's lemniscate x = cos t, y = sin t cos t crosses itself at the origin (t = pi/2, 3pi/2). Its right
  // lobe runs counter-clockwise, its left lobe clockwise; each encloses 1/2 * integral cos^3 = 2/3.
  PlanarCurve eight;
  eight.id = 7;
  eight.length = 2 * M_PI;
  eight.closed = true;
  eight.point = [](double t) { return Vec(std::cos(t), std::sin(t) * std::cos(t)); };
  eight.derivative = [](double t) { return Vec(-std::sin(t), std::cos(2 * t)); };
  // Inside: |y| < |x| sqrt(1 - x^2).
  const auto reachable = [](const Vec& p) {
    return std::fabs(p.x()) < 1 && std::fabs(p.y()) < std::fabs(p.x()) * std::sqrt(1 - p.x() * p.x());
  };
  const PlanarWorkspace w = analyse_planar_workspace({eight}, reachable);
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  ASSERT_EQ(w.crossings.size(), 1u);
  EXPECT_EQ(w.crossings[0].curve_a, 0);
  EXPECT_EQ(w.crossings[0].curve_b, 0);
  EXPECT_NEAR(w.crossings[0].s_a, M_PI / 2, kCrossing);
  EXPECT_NEAR(w.crossings[0].s_b, 3 * M_PI / 2, kCrossing);
  EXPECT_LE(w.crossings[0].point.norm(), kCrossing);
  ASSERT_EQ(w.pieces.size(), 2u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 2);
  // At the crossing the loops turn left onto their own lobe, so the lobes are separate loops.
  ASSERT_EQ(w.loops.size(), 2u);
  for (const auto& loop : w.loops) EXPECT_NEAR(loop.signed_area, 2.0 / 3, kArea);
  EXPECT_NEAR(w.area, 4.0 / 3, kArea);
}

TEST(PlanarWorkspace, ABarrierLeavingTheBoundaryTangentiallyIsTestedCloserThanItsGapToTheBoundary) {
  // An arc of the circle of radius 1/2 around (1/2, 0) leaves the unit circle tangentially at (1, 0) and runs
  // 30 degrees into the disk: at angle a along it the boundary is only 1 - cos(a/2) ~ a^2/8 away. With side
  // tests 0.02 off, the points 5 and 15 degrees along would reach past the boundary and call the barrier
  // outer; the offset must shrink with the distance to the nearest other curve.
  PlanarCurve barrier;
  barrier.id = 1;
  barrier.length = M_PI / 6;
  barrier.point = [](double a) { return Vec(0.5 + 0.5 * std::cos(a), 0.5 * std::sin(a)); };
  barrier.derivative = [](double a) { return Vec(-0.5 * std::sin(a), 0.5 * std::cos(a)); };
  PlanarWorkspaceOptions options;
  options.side_offset = 1e-2;  // x the scale 2: 0.02
  const PlanarWorkspace w = analyse_planar_workspace(
      {circle({0, 0}, 1, 0), barrier}, [](const Vec& p) { return p.norm() < 1; }, options);
  EXPECT_FALSE(has_note(w, "reachability changes")) << all_notes(w);
  ASSERT_EQ(w.pieces.size(), 2u);
  for (const auto& p : w.pieces) {
    if (p.curve == 1) {
      EXPECT_EQ(p.kind, PieceKind::kInterior);
      EXPECT_TRUE(p.reachable_left && p.reachable_right);
    }
  }
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, TwoBarriersThatOsculateWhereTheyMeetAreTwoCurvesNotAPartialOverlap) {
  // Inside the unit disk the segment y = 0 and the curve y = k t^8 (t = x + 1/2) leave (-1/2, 0) together:
  // their distance grows like t^8, so the test points of the first half of each lie within the overlap
  // tolerance of the other and those of the second half do not. That is two curves meeting with contact of
  // high order at a vertex they share, as singular curves of the RRR arm do, not an arc traced twice.
  constexpr double k = 5e-5;
  PlanarCurve bent;
  bent.id = 2;
  bent.length = 1;
  bent.point = [=](double t) { return Vec(t - 0.5, k * std::pow(t, 8)); };
  bent.derivative = [=](double t) { return Vec(1, 8 * k * std::pow(t, 7)); };
  const PlanarWorkspace w =
      analyse_planar_workspace({circle({0, 0}, 1, 0), segment({-0.5, 0}, {0.5, 0}, 1), bent},
                               [](const Vec& p) { return p.norm() < 1; });
  EXPECT_FALSE(has_note(w, "partly overlaps")) << all_notes(w);
  EXPECT_EQ(count(w, PieceKind::kInterior), 2);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, ADanglingOuterPieceIsLeftOutAndTheLoopStillCloses) {
  // A segment from (1, 0) to (1/2, 0) with an unreachable sliver just above it that no curve bounds (an
  // incomplete boundary, or a misclassified piece). The disk is one face with the segment's two sides on it,
  // and the sliver's test disagrees with the others: the face is mixed, and each side is classified by its
  // own test points. The segment is outer, and at (1, 0) it is the loop's first choice (the sharpest left
  // turn); the chain must back out of that dead end and close the circle.
  const auto reachable = [](const Vec& p) {
    const bool sliver = p.x() >= 0.5 && p.x() <= 1 && p.y() > 0 && p.y() < 1e-3;
    return p.norm() < 1 && !sliver;
  };
  const PlanarWorkspace w =
      analyse_planar_workspace({circle({0, 0}, 1, 0), segment({1, 0}, {0.5, 0}, 1)}, reachable);
  ASSERT_EQ(w.pieces.size(), 2u);
  EXPECT_TRUE(has_note(w, "disagree on reachability")) << all_notes(w);
  EXPECT_EQ(w.pieces[1].kind, PieceKind::kOuter);
  EXPECT_EQ(w.pieces[1].loop, -1);
  EXPECT_TRUE(has_note(w, "do not chain")) << all_notes(w);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_EQ(w.loops[0].pieces, std::vector<int>{0});
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, AnUnreachableFaceIsSearchedEverywhereOnlyAFewTimes) {
  // The unit disk cut by 8 diameters: 16 arcs and 16 radii, 17 faces (16 sectors and the outside). Each face
  // is tested beside its longest sides at `classification_points` points that search everywhere, and beside
  // each other side once, near that side's hint only when the face is unreachable. So the outside, with 16
  // sides, takes 3 searches everywhere (the costly tests of inverse kinematics: those that fail), not one or
  // more a piece. The arcs are outer and the radii interior.
  std::vector<PlanarCurve> curves{circle({0, 0}, 1, 0)};
  for (int k = 0; k < 8; ++k) {
    const double a = M_PI * (k + 0.5) / 8;
    curves.push_back(segment({-std::cos(a), -std::sin(a)}, {std::cos(a), std::sin(a)}, k + 1));
  }
  for (PlanarCurve& c : curves) c.inputs = [](double) { return Eigen::VectorXd::Zero(1).eval(); };
  int tests = 0, failed_everywhere = 0;
  const auto reachable = [&](const Vec& p, const Eigen::VectorXd* hint, frontier::ReachSearch search) {
    EXPECT_NE(hint, nullptr);
    ++tests;
    const bool inside = p.norm() < 1;
    failed_everywhere += !inside && search == frontier::ReachSearch::kEverywhere;
    return inside;
  };
  const PlanarWorkspaceOptions options;
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable, options);
  ASSERT_EQ(w.pieces.size(), 32u);
  for (const auto& piece : w.pieces)
    EXPECT_EQ(piece.kind, piece.curve == 0 ? PieceKind::kOuter : PieceKind::kInterior) << piece.curve;
  EXPECT_EQ(failed_everywhere, options.classification_points);
  EXPECT_EQ(tests, 2 * 32);  // every face has at least 3 sides: one test a side
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, APieceShorterThanTheVertexResolutionTakesItsCurvesSidesWithoutTestsOfItsOwn) {
  // Two barriers, a diameter and a chord to (0, 1), end on the unit circle 1e-6 apart: the arc between them
  // is shorter than the vertex resolution (1e-6 of the scale) and longer than the join tolerance, a piece
  // with no place among the faces. The circle's pieces before and after it are outer with the disk on their
  // left, so it is too, and it is not tested at points of its own, which would lie within 1e-7 of the circle.
  constexpr double kGap = 1e-6;
  const std::vector<PlanarCurve> curves{circle({0, 0}, 1, 0), segment({1, 0}, {-1, 0}, 1),
                                        segment({std::cos(kGap), std::sin(kGap)}, {0, 1}, 2)};
  int beside_the_arc = 0;
  const auto reachable = [&](const Vec& p) {
    beside_the_arc += (p - Vec(1, 0)).norm() < 1e-5;
    return p.norm() < 1;
  };
  const PlanarWorkspace w = analyse_planar_workspace(curves, reachable);
  int short_arcs = 0;
  for (const auto& piece : w.pieces) {
    if (piece.curve != 0 || (piece.end - piece.begin).norm() > 1e-5) continue;
    ++short_arcs;
    EXPECT_EQ(piece.kind, PieceKind::kOuter);
    EXPECT_TRUE(piece.reachable_left && !piece.reachable_right);
  }
  EXPECT_EQ(short_arcs, 1);
  EXPECT_EQ(beside_the_arc, 0);
  EXPECT_EQ(count(w, PieceKind::kOuter), 4);
  EXPECT_EQ(count(w, PieceKind::kInterior), 2);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_NEAR(w.area, M_PI, kArea);
}

TEST(PlanarWorkspace, ATracedBranchIsACurveOnItsPatches) {
  // The unit circle traced by continuation: the curve evaluates the patches directly, its breaks are the
  // patch junctions, and its parameter converts to the branch's arclength. The area is pi to the
  // continuation's accuracy: |x^2 + y^2 - 1| <= 1e-10 moves the radius by 5e-11, the area by 2 pi times that.
  constexpr double kTraced = 1e-9;
  const frontier::Residual r =
      frontier::Residual::from(2, [](const auto* U, auto* R) { R[0] = U[0] * U[0] + U[1] * U[1] - 1.0; });
  const frontier::Branch b =
      frontier::trace_branch(r, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), frontier::BranchOptions());
  ASSERT_EQ(b.end, frontier::BranchEnd::kClosed) << b.message;
  const frontier::BranchPlanarCurve c = frontier::planar_curve(b, 42);
  EXPECT_TRUE(c.curve.closed);
  EXPECT_EQ(c.curve.breaks.size(), b.patches.size() - 1);
  EXPECT_NEAR(c.arclength(c.curve.length), b.length(), kTraced);
  for (int k = 0; k <= 10; ++k) {
    const double t = c.curve.length * k / 10;
    EXPECT_LE((c.curve.point(t) - b.at(c.arclength(t)).head<2>()).norm(), kTraced) << "t = " << t;
  }
  const PlanarWorkspace w = analyse_planar_workspace({c.curve}, [](const Vec& p) { return p.norm() < 1; });
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_NEAR(w.area, M_PI, kTraced);
  EXPECT_THROW(frontier::planar_curve(b, 0, 1), std::invalid_argument);  // the plane would be U[1], U[2]
}

// The planar 2R arm of the issue: l = (1, 0.6), q1 in [a1, b1] = [-pi/2, pi/2], q2 in [a2, b2] = [pi/6,
// 5pi/6], q_i = c_i + r_i sin v_i. The map q -> p is one-to-one on the joint box (sin q2 > 0), so the
// workspace is the image of the box, bounded by the images of its four sides, with area (b1 - a1) l1 l2 (cos
// a2 - cos b2).
namespace rr {
constexpr double l1 = 1.0, l2 = 0.6;
constexpr double a1 = -M_PI / 2, b1 = M_PI / 2, a2 = M_PI / 6, b2 = 5 * M_PI / 6;
constexpr double c1 = 0.5 * (a1 + b1), r1 = 0.5 * (b1 - a1), c2 = 0.5 * (a2 + b2), r2 = 0.5 * (b2 - a2);
const double kArea = (b1 - a1) * l1 * l2 * (std::cos(a2) - std::cos(b2));

Vec point(double q1, double q2) {
  return {l1 * std::cos(q1) + l2 * std::cos(q1 + q2), l1 * std::sin(q1) + l2 * std::sin(q1 + q2)};
}
Vec d_q1(double q1, double q2) {
  return {-l1 * std::sin(q1) - l2 * std::sin(q1 + q2), l1 * std::cos(q1) + l2 * std::cos(q1 + q2)};
}
Vec d_q2(double q1, double q2) { return {-l2 * std::sin(q1 + q2), l2 * std::cos(q1 + q2)}; }

InverseKinematics solver() {
  return InverseKinematics(
      [](const double* u, const double* v, double* R) {
        const Vec p = point(c1 + r1 * std::sin(v[0]), c2 + r2 * std::sin(v[1]));
        R[0] = u[0] - p.x();
        R[1] = u[1] - p.y();
      },
      2, 2, 2);
}

// One side of the joint box: joint `fixed` at `value`, the other swept over its range (open arcs).
PlanarCurve side(int id, int fixed, double value) {
  PlanarCurve c;
  c.id = id;
  c.length = fixed == 0 ? b2 - a2 : b1 - a1;
  c.point = [=](double s) { return fixed == 0 ? point(value, a2 + s) : point(a1 + s, value); };
  c.derivative = [=](double s) { return fixed == 0 ? d_q2(value, a2 + s) : d_q1(a1 + s, value); };
  return c;
}

// The same side as the boundary continuation traces it: v_fixed at +-pi/2 (the joint at a limit) while the
// other input runs once round, so the joint sweeps its range forth and back and the closed curve folds back
// on itself at both ends of the arc. `inputs` gives v for hints.
PlanarCurve folded_side(int id, int fixed, double v_fixed) {
  PlanarCurve c;
  c.id = id;
  c.length = 2 * M_PI;
  c.closed = true;
  const double q_fixed = fixed == 0 ? c1 + r1 * std::sin(v_fixed) : c2 + r2 * std::sin(v_fixed);
  c.point = [=](double v) {
    return fixed == 0 ? point(q_fixed, c2 + r2 * std::sin(v)) : point(c1 + r1 * std::sin(v), q_fixed);
  };
  c.derivative = [=](double v) {
    return fixed == 0 ? Vec(d_q2(q_fixed, c2 + r2 * std::sin(v)) * r2 * std::cos(v))
                      : Vec(d_q1(c1 + r1 * std::sin(v), q_fixed) * r1 * std::cos(v));
  };
  c.inputs = [=](double v) {
    return fixed == 0 ? Eigen::VectorXd(Eigen::Vector2d(v_fixed, v))
                      : Eigen::VectorXd(Eigen::Vector2d(v, v_fixed));
  };
  return c;
}
}  // namespace rr

TEST(PlanarWorkspace, RRArmRegionFromItsFourSidesHasTheClosedFormArea) {
  // Two sides are given against the loop's direction, which the analysis must turn round.
  const std::vector<PlanarCurve> curves{rr::side(0, 0, rr::a1), rr::side(1, 0, rr::b1),
                                        rr::side(2, 1, rr::a2), rr::side(3, 1, rr::b2)};
  const InverseKinematics ik = rr::solver();
  const PlanarWorkspace w =
      analyse_planar_workspace(curves, [&ik](const Vec& p) { return ik.reachable(Eigen::VectorXd(p)); });
  EXPECT_TRUE(w.notes.empty()) << all_notes(w);
  EXPECT_TRUE(w.crossings.empty());  // the sides meet at the box's corners, end to end
  ASSERT_EQ(w.pieces.size(), 4u);
  EXPECT_EQ(count(w, PieceKind::kOuter), 4);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_EQ(w.loops[0].pieces.size(), 4u);
  EXPECT_NEAR(w.area, rr::kArea, kRRArea);
  EXPECT_NEAR(w.area, 3.264839, 1e-6);  // the figure
}

TEST(PlanarWorkspace, RRArmRegionFromFoldBackCurvesCountsEachArcOnce) {
  // What the continuation gives: each side traced forth and back as one closed curve, plus a corner where
  // both joints sit at limits and only the impeded direction xi turns (a curve that is one point in the
  // plane).
  std::vector<PlanarCurve> curves{rr::folded_side(0, 0, -M_PI / 2), rr::folded_side(1, 0, M_PI / 2),
                                  rr::folded_side(2, 1, -M_PI / 2), rr::folded_side(3, 1, M_PI / 2)};
  PlanarCurve corner;
  corner.id = 4;
  corner.length = 2 * M_PI;
  corner.closed = true;
  corner.point = [](double) { return rr::point(rr::b1, rr::b2); };
  corner.derivative = [](double) { return Vec(0, 0); };
  curves.push_back(corner);
  const InverseKinematics ik = rr::solver();
  int hinted = 0;
  const PlanarWorkspace w =
      analyse_planar_workspace(curves, [&](const Vec& p, const Eigen::VectorXd* hint, frontier::ReachSearch) {
        hinted += hint != nullptr;
        return ik.reachable(Eigen::VectorXd(p), hint);
      });
  EXPECT_GT(hinted, 0);
  EXPECT_TRUE(has_note(w, "stay at one point")) << all_notes(w);
  EXPECT_TRUE(has_note(w, "each arc is counted once")) << all_notes(w);
  ASSERT_EQ(w.pieces.size(), 8u);  // each closed curve cut at its two folds
  int duplicates = 0;
  for (const auto& p : w.pieces) {
    EXPECT_EQ(p.kind, PieceKind::kOuter);
    duplicates += p.duplicate_of >= 0;
    if (p.duplicate_of >= 0) {
      EXPECT_EQ(p.loop, -1);
    }
  }
  EXPECT_EQ(duplicates, 4);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_EQ(w.loops[0].pieces.size(), 4u);
  EXPECT_NEAR(w.area, rr::kArea, kRRArea);
}

TEST(PlanarWorkspace, RRArmRegionWithASideTracedOneAndAHalfTimesFromItsMiddle) {
  // As a branch that starts from a seed in the middle of the outer arc (q2 at its lower limit) and stops at a
  // node just past its third fold: v runs over [0, 5 pi/2 + 0.01], so q1 sweeps from 0 to b1, back to a1,
  // forth to b1 and 0.01^2 r1 / 2 back. Its passes must be cut where the others' ends and folds are, so that
  // each arc is recognised and counted once; the last fold lies in the curve's last polyline segment.
  PlanarCurve outer_arc;
  outer_arc.id = 2;
  outer_arc.length = 2.5 * M_PI + 0.01;
  outer_arc.point = [](double v) { return rr::point(rr::c1 + rr::r1 * std::sin(v), rr::a2); };
  outer_arc.derivative = [](double v) {
    return Vec(rr::d_q1(rr::c1 + rr::r1 * std::sin(v), rr::a2) * rr::r1 * std::cos(v));
  };
  const std::vector<PlanarCurve> curves{rr::side(0, 0, rr::a1), rr::side(1, 0, rr::b1), outer_arc,
                                        rr::side(3, 1, rr::b2)};
  const InverseKinematics ik = rr::solver();
  const PlanarWorkspace w =
      analyse_planar_workspace(curves, [&ik](const Vec& p) { return ik.reachable(Eigen::VectorXd(p)); });
  EXPECT_TRUE(has_note(w, "each arc is counted once")) << all_notes(w);
  EXPECT_FALSE(has_note(w, "do not chain")) << all_notes(w);
  for (const auto& p : w.pieces) EXPECT_EQ(p.kind, PieceKind::kOuter);
  ASSERT_EQ(w.loops.size(), 1u);
  EXPECT_NEAR(w.area, rr::kArea, kRRArea);
}

TEST(PlanarWorkspace, TheOutlineKeepsTheRegionOnItsLeft) {
  // The shoelace area of the drawing polygon is the loop's area up to the polygon's chord error: 256 chords
  // of a circle lose (2/3) (pi/256)^2 of its area, 1e-4.
  constexpr double kOutlineArea = 1e-3;
  const std::vector<PlanarCurve> curves{circle({0, 0}, 2, 0, false), circle({0, 0}, 1, 1)};
  const PlanarWorkspace w =
      analyse_planar_workspace(curves, [](const Vec& p) { return p.norm() > 1 && p.norm() < 2; });
  ASSERT_EQ(w.loops.size(), 2u);
  for (const auto& loop : w.loops) {
    double shoelace = 0;
    for (std::size_t i = 0; i < loop.outline.size(); ++i) {
      const Vec& a = loop.outline[i];
      const Vec& b = loop.outline[(i + 1) % loop.outline.size()];
      shoelace += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    EXPECT_NEAR(shoelace, loop.signed_area, kOutlineArea * std::fabs(loop.signed_area));
  }
}

TEST(PlanarWorkspace, RejectsBadInputWithAMessage) {
  const auto inside = [](const Vec& p) { return p.norm() < 1; };
  EXPECT_THROW(analyse_planar_workspace({}, inside), std::invalid_argument);
  PlanarCurve nan_curve = circle({0, 0}, 1, 3);
  nan_curve.point = [](double s) { return Vec(s > 1 ? std::nan("") : std::cos(s), std::sin(s)); };
  try {
    analyse_planar_workspace({nan_curve}, inside);
    ADD_FAILURE() << "a curve with NaN was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("curve #0 (id 3) is not finite"), std::string::npos) << e.what();
  }
  PlanarCurve no_length = circle({0, 0}, 1, 0);
  no_length.length = 0;
  EXPECT_THROW(analyse_planar_workspace({no_length}, inside), std::invalid_argument);
  PlanarCurve no_derivative = circle({0, 0}, 1, 0);
  no_derivative.derivative = nullptr;
  EXPECT_THROW(analyse_planar_workspace({no_derivative}, inside), std::invalid_argument);
  EXPECT_THROW(analyse_planar_workspace({circle({0, 0}, 1, 0)}, std::function<bool(const Vec&)>()),
               std::invalid_argument);
  PlanarWorkspaceOptions bad;
  bad.side_offset = -1;
  EXPECT_THROW(analyse_planar_workspace({circle({0, 0}, 1, 0)}, inside, bad), std::invalid_argument);
}

TEST(PlanarWorkspace, AWrongDerivativeIsReported) {
  // The unit tangent of a radius-2 circle given as its derivative: half the true one.
  PlanarCurve c = circle({0, 0}, 2, 5);
  c.derivative = [](double s) { return Vec(-std::sin(s), std::cos(s)); };
  const PlanarWorkspace w = analyse_planar_workspace({c}, [](const Vec& p) { return p.norm() < 2; });
  EXPECT_TRUE(has_note(w, "the derivative at s")) << all_notes(w);
}

}  // namespace
