// The Orthoglide's slices, checked against its geometry rather than against the continuation: its workspace
// is the intersection of three capsules of radius l = 1 around the segments [0, 2 e_i], every boundary
// point lies on the surface its active condition names (a cylinder where a leg is orthogonal to its axis,
// a sphere around a joint at a limit), and a slice's reachable region has an area that a one-dimensional
// integral of the capsules' chords gives independently.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "frontier/workspace_boundary.hpp"
#include "frontier/workspace_surface.hpp"

namespace {

using frontier::WorkspaceBoundary;

const frontier::MechanismModel& orthoglide() { return frontier::find_mechanism("orthoglide"); }

// The slice z of the boundary system (or of the parallel-singularity system), computed once per process.
const WorkspaceBoundary& slice(double z, frontier::Singularity kind = frontier::Singularity::kSerial) {
  static std::map<std::pair<double, frontier::Singularity>, WorkspaceBoundary> cache;
  auto it = cache.find({z, kind});
  if (it == cache.end()) {
    frontier::BoundaryRequest request;
    request.slice = frontier::z_slice(z);
    request.kind = kind;
    it = cache.emplace(std::make_pair(z, kind), frontier::compute_boundary(orthoglide(), request)).first;
  }
  return it->second;
}

// Distance from P to the segment [0, 2 e_i].
double to_segment(const Eigen::Vector3d& P, int i) {
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  q[i] = std::clamp(P[i], 0.0, 2.0);
  return (P - q).norm();
}

// > 0 outside the workspace, < 0 inside, 0 on its boundary; a distance near the boundary.
double outside(const Eigen::Vector3d& P) {
  double f = -1e9;
  for (int i = 0; i < 3; ++i) f = std::max(f, to_segment(P, i) - 1);
  return f;
}

// The chord {x : (x, y, z) in the workspace} as an interval (empty when lo > hi).
std::pair<double, double> chord(double y, double z) {
  double lo = -1e9, hi = 1e9;
  // Capsule x: y^2 + z^2 <= 1, then x in [-s, 2 + s].
  const double rx = 1 - y * y - z * z;
  if (rx < 0) return {1, 0};
  lo = std::max(lo, -std::sqrt(rx));
  hi = std::min(hi, 2 + std::sqrt(rx));
  // Capsules y and z: x^2 <= 1 - (distance of (y, z) to the segment's axis point)^2.
  for (double t : {y, z}) {
    const double other = t == y ? z : y;
    const double along = t < 0 ? t : t > 2 ? t - 2 : 0;
    const double r = 1 - along * along - other * other;
    if (r < 0) return {1, 0};
    lo = std::max(lo, -std::sqrt(r));
    hi = std::min(hi, std::sqrt(r));
  }
  return {lo, hi};
}

double analytic_slice_area(double z) {
  // Midpoint rule over y in [-1, 1]; the chord length has square-root ends, so the error is O(h^1.5).
  constexpr int kSteps = 400000;
  const double h = 2.0 / kSteps;
  double area = 0;
  for (int k = 0; k < kSteps; ++k) {
    const auto [lo, hi] = chord(-1 + (k + 0.5) * h, z);
    if (hi > lo) area += (hi - lo) * h;
  }
  return area;
}

// How far a traced area may be from the exact one: the curves solve their systems to ε (to 10 ε on pinned
// systems, where a singular set is traced: the engine's kPinnedSlack), which moves them across by about as
// much where those systems' gradients across the curves are of order 1, as on these slices; the area then
// moves by at most the loops' perimeter times 10 ε. The errors seen are 1e-11 to 5e-9.
double area_tolerance(const WorkspaceBoundary& b) {
  double perimeter = 0;
  for (const frontier::RegionLoop& loop : b.planar->loops) {
    for (std::size_t k = 0; k < loop.outline.size(); ++k)
      perimeter += (loop.outline[(k + 1) % loop.outline.size()] - loop.outline[k]).norm();
  }
  return 10 * b.anm.tolerance * b.scale * perimeter;
}

// The traced curves of a slice as polylines in its (x, y) plane, from samples 0.01 apart.
class TracedCurves {
 public:
  explicit TracedCurves(const WorkspaceBoundary& b) {
    for (const frontier::Branch& branch : b.graph.branches) {
      for (const Eigen::VectorXd& U : branch.samples(0.01 * b.scale)) points_.emplace_back(U[0], U[1]);
      ends_.push_back(points_.size());
    }
  }
  // Distance from q to the nearest polyline.
  double distance(const Eigen::Vector2d& q) const {
    double best = std::numeric_limits<double>::infinity();
    std::size_t start = 0;
    for (std::size_t end : ends_) {
      for (std::size_t k = start; k + 1 < end; ++k) {
        const Eigen::Vector2d a = points_[k], d = points_[k + 1] - a;
        const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * d - q).norm());
      }
      start = end;
    }
    return best;
  }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::size_t> ends_;
};

class OrthoglideSlice : public ::testing::TestWithParam<double> {};

TEST_P(OrthoglideSlice, IsComplete) {
  const WorkspaceBoundary& b = slice(GetParam());
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  EXPECT_LE(b.max_residual, b.residual_bound);
}

// Checks that every sample of b's branches lies, to 1e-9, on the surface that its active condition names
// (each leg i with ξ_i away from 0): the cylinder of radius 1 around axis i where the leg is orthogonal to
// it, the sphere of radius 1 around its joint at ρ_i = 0 or 2 where it is at a limit. Returns how many
// (sample, leg) pairs were checked.
int check_active_conditions(const WorkspaceBoundary& b) {
  int checked = 0;
  for (const frontier::Branch& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.01 * b.scale)) {
      const Eigen::Vector3d P = U.head<3>();
      for (int i = 0; i < 3; ++i) {
        if (std::fabs(U[6 + i]) < 0.1) continue;  // leg i is not singular here
        const double rho = 1 + std::sin(U[3 + i]);
        const bool at_limit = std::fabs(std::cos(U[3 + i])) < 1e-6;
        const bool orthogonal = std::fabs(P[i] - rho) < 1e-6;
        EXPECT_TRUE(at_limit || orthogonal) << "leg " << i << " at U = " << U.transpose();
        if (orthogonal) {
          // The cylinder of radius 1 around axis i.
          EXPECT_NEAR(P.squaredNorm() - P[i] * P[i], 1.0, 1e-9);
        } else if (at_limit) {
          // The sphere of radius 1 around the joint at 0 or 2.
          Eigen::Vector3d joint = Eigen::Vector3d::Zero();
          joint[i] = std::round(rho);
          EXPECT_NEAR((P - joint).norm(), 1.0, 1e-9);
        }
        ++checked;
      }
    }
  }
  return checked;
}

TEST_P(OrthoglideSlice, EverySampleLiesOnTheSurfaceItsActiveConditionNames) {
  EXPECT_GT(check_active_conditions(slice(GetParam())), 100);
}

TEST_P(OrthoglideSlice, OuterBoundaryIsTheBoundaryOfTheCapsuleIntersection) {
  const double z = GetParam();
  const WorkspaceBoundary& b = slice(z);
  ASSERT_TRUE(b.planar);
  ASSERT_EQ(b.planar->loops.size(), 1u);  // an intersection of convex sets: one convex region
  for (const Eigen::Vector2d& q : b.planar->loops.front().outline)
    EXPECT_NEAR(outside(Eigen::Vector3d(q.x(), q.y(), z)), 0.0, 1e-9);
  // Chord integration error, O(h^1.5) with h = 5e-6, below 1e-7; the traced area is exact to rounding.
  EXPECT_NEAR(b.planar->area, analytic_slice_area(z), 1e-6);
}

// Every singular curve of the slice inside the workspace is traced, interior barriers included: the
// cylinders (leg i orthogonal to its axis, ρ_i = P_i in [0, 2]) and the spheres around the joints at a
// limit, in closed form, sampled strictly inside the workspace, each point within a chord's error of the
// traced curves (samples 0.01 apart in (u, v, ξ): sagitta below 2e-5 on the unit circle; near the poles,
// where the rim's radius is 0.025, v moves fast along it and the samples are far denser in the plane).
TEST_P(OrthoglideSlice, EveryAnalyticSingularCurveInsideTheWorkspaceIsTraced) {
  const double z = GetParam();
  const WorkspaceBoundary& b = slice(z);
  const TracedCurves traced(b);
  auto distance = [&](const Eigen::Vector2d& q) { return traced.distance(q); };
  // The curves as points (x, y) of the slice, by a parameter in [0, 1].
  std::vector<std::function<Eigen::Vector2d(double)>> curves;
  const double c = std::sqrt(1 - z * z);  // the cylinders of the x and y legs meet the slice on lines
  for (double sign : {-1.0, 1.0}) {
    curves.push_back([=](double t) { return Eigen::Vector2d(2 * t, sign * c); });  // leg x, ρ_x = x
    curves.push_back([=](double t) { return Eigen::Vector2d(sign * c, 2 * t); });  // leg y, ρ_y = y
  }
  auto circle = [&](Eigen::Vector2d centre, double r2) {
    if (r2 > 0)
      curves.push_back([=](double t) {
        return Eigen::Vector2d(centre + std::sqrt(r2) *
                                            Eigen::Vector2d(std::cos(2 * M_PI * t), std::sin(2 * M_PI * t)));
      });
  };
  if (z <= 2) circle({0, 0}, 1);          // leg z orthogonal, ρ_z = z
  circle({0, 0}, 1 - z * z);              // |P| = 1: any leg at ρ_i = 0
  circle({2, 0}, 1 - z * z);              // |P - 2 e_x| = 1
  circle({0, 2}, 1 - z * z);              // |P - 2 e_y| = 1
  circle({0, 0}, 1 - (z - 2) * (z - 2));  // |P - 2 e_z| = 1
  // Near the poles the workspace is thin over the slice: the depth below its boundary scales as 1 - z^2.
  const double inside = 1e-3 * std::min(1.0, 100 * (1 - z * z));
  int checked = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    for (int k = 1; k < 2000; ++k) {
      const Eigen::Vector2d q = curves[i](k / 2000.0);
      if (outside(Eigen::Vector3d(q.x(), q.y(), z)) > -inside) continue;  // strictly inside
      EXPECT_LE(distance(q), 1e-4) << "curve " << i << " at (" << q.transpose() << "), z = " << z;
      ++checked;
    }
  }
  // For z <= 0 the slice is the disc |P| <= 1 (leg z's sphere around its joint at ρ_z = 0 bounds it, and
  // the other capsules hold it): every such curve lies on its boundary or outside, and there is nothing
  // inside to check. Above, the curves cross the slice's interior.
  if (z > 1e-3) {
    EXPECT_GT(checked, 100);
  }
}

// The paper's levels 0, 0.4, 0.6, 0.8, 0.9, 0.99, with 0.2 and one level near the bottom of the workspace.
// Every slice meets curves where two legs sit at their limits on the sphere |P| = 1 and ξ is free between
// them (a surface of solutions, traced on pinned systems); at 0.4 (the paper's level) such a curve also
// meets a leg orthogonal to its axis at its limit, a node where the bifurcation equations vanish on a whole
// plane. Near z = -1 all three legs sit at ρ_i = 0 along a quarter of the boundary (ξ free on a sphere). At
// z = 0 leg z is at its limit and orthogonal to its axis at once all along the boundary: a curve of singular
// points, traced with v_z held at the limit. Within 3e-4 of the poles the slice's rim is a circle of radius
// 0.02 to 0.025, forty times smaller than the workspace, whose chord seen from its corner nodes turns by
// 0.15 rad between the first two probe radii. At -2.3e-7 (a level of the surface's placement) the sphere's
// curve through (1, 0, 0) passes within 2e-7 of that curve of singular points, and Gauss-Newton carried a
// seed there out of the box (v = ±3π/2), onto a point of co-rank 4 where its branch failed at once. At
// -0.02 a branch from a seed ran round the sphere's circle where all three legs sit at ρ_i = 0, twice and
// more, without closing: the seed had v within 1e-5 of the limits (R is flat there), the circle has them
// at the limits exactly, and only its physical identity comes back to the seed's.
INSTANTIATE_TEST_SUITE_P(Levels, OrthoglideSlice,
                         ::testing::Values(-0.9998, -0.999, -0.02, -2.3309610941435466e-07, 0.0, 0.2, 0.4,
                                           0.6, 0.8, 0.9, 0.99, 0.9997));

// Near the poles the slice's region is known in closed form. For z > 0 the legs x and y bound it by the
// square |x|, |y| <= r (their cylinders), r^2 = 1 - z^2, and where x < 0 or y < 0 by the disc of radius r
// (the sphere around their joints at ρ = 0): a quarter of the square and three quarters of the disc. For
// z < 0 leg z's sphere around its joint at ρ_z = 0 leaves the disc alone. At -0.999713 the rim, where all
// three legs sit at ρ_i = 0, is traced from a node on a pinned system; held at the values of a point one
// step off the node, 1.8e-7 from the node's in v_y (R is flat there), it went round a thousand patches
// without ever closing on the node.
TEST(OrthoglideSliceNearThePoles, HasTheClosedFormArea) {
  for (double z : {0.9997, -0.9998, -0.99971292829205716}) {
    const WorkspaceBoundary& b = slice(z);
    ASSERT_TRUE(b.failure.empty()) << "z = " << z << ": " << b.failure;
    ASSERT_TRUE(b.planar.has_value());
    const double r2 = 1 - z * z;
    const double area = z > 0 ? r2 * (1 + 3 * M_PI / 4) : M_PI * r2;
    EXPECT_NEAR(b.planar->area, area, area_tolerance(b)) << "z = " << z;
  }
}

// At z = 0.241378 (a level of the surface's placement) a crossing found beside a node of co-rank 5, where
// the extended system of the crossing is nearly singular too, was refined onto a least-squares point with
// |R| = 8e-7, and the branch that left it started that far off the curve. The outline is not checked to
// 1e-9 here: near (r, 0) the sphere |P| = 1, interior for y > 0, touches the cylinder x = r that bounds the
// slice, and an arc of it 5e-4 long, within y^2 / 2r <= 1.2e-7 of the boundary, is taken into the loop.
TEST(OrthoglideSliceBesideANodeOfCoRankFive, IsCompleteOnTheCurveAndHasTheAnalyticArea) {
  const double z = 0.24137830748961209;
  const WorkspaceBoundary& b = slice(z);
  EXPECT_EQ(b.failure, "");
  EXPECT_LE(b.max_residual, b.residual_bound);
  ASSERT_TRUE(b.planar);
  EXPECT_NEAR(b.planar->area, analytic_slice_area(z), 1e-6);
}

// At z = -0.99 several branches trace the same circle |P| = 1 (a regular curve, curves on surfaces of
// solutions, curves on the sphere where all three legs sit at rho = 0) and their pieces overlap; the region
// analysis once chained them into a loop that ran out and back and enclosed nothing, and the slice was
// called complete with area 0. A slice either has the analytic area or says that it is incomplete.
TEST(OrthoglideSliceNearTheBottom, HasTheAnalyticAreaOrSaysItIsIncomplete) {
  for (double z : {-0.995, -0.99, -0.98}) {
    const WorkspaceBoundary& b = slice(z);
    ASSERT_TRUE(b.planar.has_value()) << "z = " << z;
    if (b.failure.empty()) {
      EXPECT_NEAR(b.planar->area, analytic_slice_area(z), 1e-6) << "z = " << z;
    } else {
      EXPECT_TRUE(b.planar->loops.empty() || std::fabs(b.planar->area - analytic_slice_area(z)) <= 1e-5)
          << "z = " << z << ": " << b.failure;
    }
  }
}

// The area of the workspace on the plane through the z axis at φ, from its chords: for each z the points
// (r cos φ, r sin φ, z) inside every capsule are an interval of r (the capsules are convex), found by
// golden-section search for the deepest point and bisection for the ends; midpoint rule over z in [-1, 1],
// whose error for chords with square-root ends is O(h^1.5), below 1e-7 with h = 2e-5.
double phi_slice_area(double phi) {
  const Eigen::Vector3d e(std::cos(phi), std::sin(phi), 0);
  constexpr int kSteps = 100000;
  const double h = 2.0 / kSteps;
  double area = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double z = -1 + (k + 0.5) * h;
    auto f = [&](double r) { return outside(r * e + Eigen::Vector3d(0, 0, z)); };
    double a = -3, b = 3;
    for (int it = 0; it < 80; ++it) {
      const double m1 = a + 0.382 * (b - a), m2 = a + 0.618 * (b - a);
      if (f(m1) < f(m2)) {
        b = m2;
      } else {
        a = m1;
      }
    }
    const double deepest = 0.5 * (a + b);
    if (f(deepest) > 0) continue;
    auto end = [&](double outer) {
      double in = deepest, out = outer;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (in + out);
        if (f(mid) <= 0) {
          in = mid;
        } else {
          out = mid;
        }
      }
      return 0.5 * (in + out);
    };
    area += (end(3) - end(-3)) * h;
  }
  return area;
}

// Slices through the z axis (cylindrical coordinates, the plane spanned by (cos φ, sin φ, 0) and e_z, with
// r of either sign). On φ = 0 the plane y = 0 cuts the unit disk, whose rim is a curve of singular points
// (leg y at its limit and orthogonal to its axis at once). On φ = 45° legs x and y are orthogonal to their
// axes together on one curve, r^2 / 2 + z^2 = 1, and each of their joints sits at a double root that moves
// along it (traced with the derivative of its equation added). The chords in r at each z give the area in
// closed form there: the disk |P| <= 1 where r < 0 or z < 0, and where r, z >= 0 the band r <= 1 cut by
// that curve: 3π/4 + √2 (π/8 + 1/4). At 30° the chords are integrated numerically (phi_slice_area).
TEST(OrthoglidePhiSlice, IsCompleteOnItsActiveSurfacesAndHasTheAreaOfItsChords) {
  struct Expected {
    double area;
    double error;  // of the area itself: 0 for a closed form, ten times the integration's bound otherwise
  };
  const std::map<double, Expected> areas = {{0.0, {M_PI, 0.0}},
                                            {30.0, {phi_slice_area(M_PI / 6), 1e-6}},
                                            {45.0, {3 * M_PI / 4 + std::sqrt(2.0) * (M_PI / 8 + 0.25), 0.0}}};
  for (const auto& [phi, expected] : areas) {
    if (expected.error == 0.0) {  // the integration itself, where the closed form is known
      EXPECT_NEAR(phi_slice_area(phi * M_PI / 180), expected.area, 1e-6) << "phi = " << phi;
    }
    frontier::BoundaryRequest request;
    request.slice = frontier::phi_slice(phi * M_PI / 180);
    const WorkspaceBoundary b = frontier::compute_boundary(orthoglide(), request);
    EXPECT_TRUE(b.failure.empty()) << "phi = " << phi << ": " << b.failure;
    EXPECT_LE(b.max_residual, b.residual_bound) << "phi = " << phi;
    EXPECT_GT(check_active_conditions(b), 100) << "phi = " << phi;
    ASSERT_TRUE(b.planar.has_value());
    EXPECT_NEAR(b.planar->area, expected.area, area_tolerance(b) + expected.error) << "phi = " << phi;
  }
}

// Every plane through the z axis passes through the poles (0, 0, ±1), where all three legs are singular at
// once: leg z at a limit, legs x and y at their limits and orthogonal to their axes. R is quartic in their
// joints there, so a point that solves R to the tolerance can sit 4e-3 off the pole in v, with J merely ill
// conditioned: a node found there is refined onto the pole, where ξ is free on a sphere (co-rank 5). At
// 85° and 160° the graph ended early beside such a node before it was. The ends of the curves meet there
// at a tangency of the sphere |P| = 1 and the two cylinders, and the branches on the sphere are pinned
// (10 times the tolerance is allowed on them, as on the parallel slices below).
TEST(OrthoglidePhiSliceThroughAPole, IsCompleteOnItsActiveSurfacesAndHasTheAreaOfItsChords) {
  for (const double phi : {85.0, 160.0}) {
    frontier::BoundaryRequest request;
    request.slice = frontier::phi_slice(phi * M_PI / 180);
    const WorkspaceBoundary b = frontier::compute_boundary(orthoglide(), request);
    EXPECT_TRUE(b.failure.empty()) << "phi = " << phi << ": " << b.failure;
    EXPECT_LE(b.max_residual, b.residual_bound) << "phi = " << phi;
    EXPECT_GT(check_active_conditions(b), 100) << "phi = " << phi;
    ASSERT_TRUE(b.planar.has_value());
    EXPECT_NEAR(b.planar->area, phi_slice_area(phi * M_PI / 180), area_tolerance(b) + 1e-6)
        << "phi = " << phi;
  }
}

// A node found beside a point where every leg is at a limit is refined onto that point, however far the
// co-rank read at the estimate falls short of its own (5: ξ free on a sphere). On the plane φ = 0 a node
// beside (1, 0, 0), v = (π/2, -π/2, -π/2), was read as co-rank 3 and sat 2.9e-3 off it in v_z, and one of
// its tangents could not be left.
TEST(OrthoglidePhiSliceThroughAPole, NodesBesideAPointWhereEveryLegIsAtALimitAreOnIt) {
  frontier::BoundaryRequest request;
  request.slice = frontier::phi_slice(0.0);
  const WorkspaceBoundary b = frontier::compute_boundary(orthoglide(), request);
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  int beside = 0;
  for (const frontier::GraphNode& node : b.graph.nodes) {
    double off = 0;  // the largest distance of a joint from its nearer limit, in v
    for (int i = 0; i < 3; ++i) off = std::max(off, M_PI / 2 - std::fabs(node.U[3 + i]));
    if (std::fabs(off) > 1e-2) continue;
    ++beside;
    // Refined by Gauss-Newton on the extended system, which is regular there: to 1e-8 in v.
    EXPECT_LE(std::fabs(off), 1e-7) << "node at " << node.U.head<6>().transpose();
    EXPECT_EQ(node.corank, 5) << "node at " << node.U.head<6>().transpose();
  }
  EXPECT_GE(beside, 3);
  for (const std::string& note : b.graph.notes)
    EXPECT_EQ(note.find("could not leave"), std::string::npos) << note;
}

// The parallel singularities: R_u^T ξ = 0, where the rows of R_u are 2 (P - ρ_i e_i), the unit vectors of
// the legs. They are singular where the three legs are coplanar: det[L_1; L_2; L_3] = 0, L_i = P - ρ_i e_i.
const WorkspaceBoundary& parallel_slice(double z) { return slice(z, frontier::Singularity::kParallel); }

double legs_determinant(const Eigen::Vector3d& P, const Eigen::Vector3d& rho) {
  Eigen::Matrix3d L;
  for (int i = 0; i < 3; ++i) L.row(i) = (P - rho[i] * Eigen::Vector3d::Unit(i)).transpose();
  return L.determinant();
}

class OrthoglideParallelSlice : public ::testing::TestWithParam<double> {};

void expect_complete_with_coplanar_legs(double z) {
  const WorkspaceBoundary& b = parallel_slice(z);
  EXPECT_TRUE(b.failure.empty()) << b.failure;
  // Where two or three legs sit at ρ_i = 0 on |P| = 1, ξ is free on a circle or a sphere, and those curves
  // are traced on pinned systems, whose branches hold R to 10 times the tolerance (branch_graph.cpp): at
  // z = 0.5 one reaches 1.3 times it.
  EXPECT_LE(b.max_residual, b.residual_bound);
  int checked = 0;
  for (const frontier::Branch& branch : b.graph.branches) {
    for (const Eigen::VectorXd& U : branch.samples(0.01 * b.scale)) {
      const Eigen::Vector3d P = U.head<3>();
      Eigen::Vector3d rho;
      for (int i = 0; i < 3; ++i) rho[i] = 1 + std::sin(U[3 + i]);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR((P - rho[i] * Eigen::Vector3d::Unit(i)).norm(), 1.0, 1e-9);
      // |L_i| = 1: the determinant is at most 1, and its gradient too; the residual bound carries over.
      EXPECT_NEAR(legs_determinant(P, rho), 0.0, 1e-9) << "U = " << U.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST_P(OrthoglideParallelSlice, IsCompleteAndEverySampleHasItsLegsCoplanar) {
  expect_complete_with_coplanar_legs(GetParam());
}

// At z = -0.998061 (a level of the parallel surface's placement) a branch from a seed with leg x off its
// limit (ρ_x = 2x) runs on round the sphere |P| = 1, where leg x sits at ρ_x = 0 for x < 0; its pinned
// system held other coordinates and failed beyond, and the branch goes on on the system pinned there. The
// level is not among those of the grid test below: its only singular curve is on that sphere, where the
// legs coincide at their limits, and the grid keeps off the limits (ρ_i within 1e-3 of 0 or 2).
TEST(OrthoglideParallelSliceNearTheBottom, IsCompleteAndEverySampleHasItsLegsCoplanar) {
  expect_complete_with_coplanar_legs(-0.99806133590153545);
}

// Just above z = 0 the two roots ρ_z = 0 and ρ_z = 2z of leg z meet within the flatness of R round the
// circle r = 1: nodes there read co-rank 3 beside points of co-rank 4 some 1.4e-3 away, and a refinement
// that took them there made the graph at z = 1e-6 run on to its node limit.
TEST(OrthoglideParallelSliceBesideTheEquator, IsCompleteAndEverySampleHasItsLegsCoplanar) {
  for (const double z : {1e-6, 1e-4}) {
    SCOPED_TRACE(z);
    expect_complete_with_coplanar_legs(z);
  }
}

// Independent of the continuation: on a grid of the slice, each of the eight choices of the legs' signs
// (ρ_i = P_i ∓ sqrt(1 - |P|² + P_i²), kept where every ρ_i lies in [0, 2]) gives the determinant as a
// function of (x, y); wherever it changes sign between neighbours on a grid line, bisection finds a point of
// the singularity surface, which must lie on the traced curves (within a chord's error of the samples).
TEST_P(OrthoglideParallelSlice, EveryCoplanarConfigurationOfAGridIsTraced) {
  const double z = GetParam();
  const TracedCurves traced(parallel_slice(z));
  auto determinant = [z](double x, double y, int signs) -> std::optional<double> {
    const Eigen::Vector3d P(x, y, z);
    Eigen::Vector3d rho;
    for (int i = 0; i < 3; ++i) {
      const double q = 1 - P.squaredNorm() + P[i] * P[i];
      if (q < 0) return std::nullopt;
      rho[i] = P[i] + ((signs >> i & 1) ? 1.0 : -1.0) * std::sqrt(q);
      // A margin off the joint limits, where the surface ends on the boundary of the joint space.
      if (rho[i] < 1e-3 || rho[i] > 2 - 1e-3) return std::nullopt;
    }
    return legs_determinant(P, rho);
  };
  constexpr int kGrid = 200;
  int checked = 0;
  for (int signs = 0; signs < 8; ++signs) {
    for (int axis = 0; axis < 2; ++axis) {
      for (int i = 0; i <= kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
          // Grid line `i` across, step `j` along: along x when axis is 0, along y when it is 1.
          auto at = [&](double t) {
            const double across = -1 + 2.0 * i / kGrid;
            return axis == 0 ? Eigen::Vector2d(t, across) : Eigen::Vector2d(across, t);
          };
          double lo = -1 + 2.0 * j / kGrid, hi = -1 + 2.0 * (j + 1) / kGrid;
          const auto f_lo = determinant(at(lo).x(), at(lo).y(), signs);
          const auto f_hi = determinant(at(hi).x(), at(hi).y(), signs);
          if (!f_lo || !f_hi || (*f_lo > 0) == (*f_hi > 0)) continue;
          bool valid = true;
          for (int k = 0; k < 60 && valid; ++k) {
            const double mid = 0.5 * (lo + hi);
            const auto f = determinant(at(mid).x(), at(mid).y(), signs);
            valid = f.has_value();
            if (valid) ((*f > 0) == (*f_lo > 0) ? lo : hi) = mid;
          }
          if (!valid) continue;
          const Eigen::Vector2d q = at(0.5 * (lo + hi));
          EXPECT_LE(traced.distance(q), 1e-4)
              << "signs " << signs << " at (" << q.transpose() << "), z = " << z;
          ++checked;
        }
      }
    }
  }
  // The grid meets the curves some 60 times at z = 0.95, where the component with the legs turned outwards
  // is small, and hundreds of times below.
  EXPECT_GT(checked, 40);
}

// At 0.95 a branch on the unit sphere (all three legs at ρ_i = 0, ξ on a circle) ends on a point where leg
// y is also orthogonal to its axis, which its pinned system cannot step over: that point is a node.
INSTANTIATE_TEST_SUITE_P(Levels, OrthoglideParallelSlice, ::testing::Values(0.2, 0.5, 0.8, 0.95));

// At z = -0.548, -0.54725 and 0 every coplanar configuration has legs at their limits (the grid above finds
// none off them; at z = 0 legs x and y lie in the plane, and the legs are coplanar only where leg z is too,
// on r = 1): the slice is the circle |P| = 1 in its configurations with two or three joints at ρ = 0.
// - At -0.548 and -0.54725 a branch round it with legs x and z there drifted off R = 0 on its pinned system,
//   failed further round, and was cut back to the drift, which left the failure standing; its end, a step
//   from a degenerate point, is now a node there (as at z = 0, below), and the circle goes on from it.
// - At z = 0 branches run into (0, 1, 0) and (1, 0, 0), where two legs are at their limits and orthogonal
//   to their axes at once (R quartic in their joints) and stop 2e-3 short of them in v; the node there,
//   refined onto the point, takes them up.
TEST(OrthoglideParallelSliceOnTheSphereAlone, IsCompleteAndEverySampleHasItsLegsCoplanar) {
  for (const double z : {-0.548, -0.54725, 0.0}) {
    SCOPED_TRACE(z);
    expect_complete_with_coplanar_legs(z);
  }
}

// The parallel-singularity surface lofted from 8 levels: open sheets between the slices' traced curves.
// Every vertex lies on its level and, within the chord of the samples the loft resampled (0.01 apart:
// sagitta below 2e-5), on that slice's curves, whose samples the slice tests above check against the
// coplanarity of the legs; and the sheets span the set's extent, the unit sphere where two legs at ρ_i = 0
// coincide, from z = -1 to 1.
TEST(OrthoglideParallelSurface, EveryVertexOfItsSheetsLiesOnItsSlicesCurves) {
  frontier::BoundaryRequest request;
  request.kind = frontier::Singularity::kParallel;
  const frontier::WorkspaceSurface s = frontier::compute_surface(orthoglide(), request, 8, nullptr, {1e-3});
  EXPECT_TRUE(s.outer.vertices.empty());
  EXPECT_GT(s.check.triangles, 500);
  EXPECT_EQ(s.check.bad_indices, 0);
  EXPECT_EQ(s.check.duplicate_vertices, 0);
  EXPECT_EQ(s.check.inconsistent_edges, 0);
  EXPECT_NEAR(s.placement.lo, -1.0, 1e-2);
  EXPECT_NEAR(s.placement.hi, 1.0, 1e-2);
  std::map<double, TracedCurves> curves;
  for (double level : s.placement.levels) curves.emplace(level, TracedCurves(s.slices.at(level)));
  for (const Eigen::Vector3d& P : s.interior.vertices) {
    const auto it = curves.find(P.z());
    ASSERT_NE(it, curves.end()) << "vertex " << P.transpose() << " is on no level";
    ASSERT_LE(it->second.distance(P.head<2>()), 1e-4) << "vertex " << P.transpose();
  }
}

// What the volume must hold to: issue 18's requirement, relative. The slice areas are traced to about
// 1e-9 each (area_tolerance above, for the slices' perimeters of a few units), and so is their integral
// over an extent of 2, beyond what the quadrature's estimate knows of.
constexpr double kVolumeTolerance = 1e-6;
constexpr double kAreaError = 2e-9;

// The boundary surface from 12 levels. The extent is bisected to 1e-4 of its length (the CLI's 1e-6 costs
// some twenty slices more and changes nothing below).
const frontier::WorkspaceSurface& surface() {
  static const frontier::WorkspaceSurface s =
      frontier::compute_surface(orthoglide(), frontier::BoundaryRequest{}, 12, nullptr, {1e-4});
  return s;
}

// One test, not four: CTest runs each test in a process of its own, and the surface (some 50 slices) would
// be computed once per property; under the sanitizers that is minutes each.
TEST(OrthoglideSurface, SpansTheWorkspaceHasTheExactSlicesIsAClosedManifoldAndHasTheExactVolume) {
  {
    SCOPED_TRACE("the extent");
    // The capsule intersection reaches z = -1 at (0, 0, -1), on the sphere around the origin, and z = 1
    // along the cylinders' common top. Random joint samples reach only about z = -0.4: the extent must
    // come from widening that guess.
    // The ends are where the slices become too small to trace (a tenth of the scale across, below): there
    // 1 - |z| is about 1.1e-3.
    const frontier::LevelPlacement& p = surface().placement;
    EXPECT_NEAR(p.lo, -1.0, 2e-3);
    EXPECT_NEAR(p.hi, 1.0, 2e-3);
  }
  {
    SCOPED_TRACE("every slice completes, and has the area of the capsule intersection");
    // The placement's probes included: near the poles, where the slices shrink to a point, those too small
    // to trace are taken as beyond the extent, not as failures.
    for (const std::string& f : surface().failures) ADD_FAILURE() << f;
    for (double z : surface().placement.levels) {
      const WorkspaceBoundary& b = surface().slices.at(z);
      EXPECT_EQ(b.failure, "") << "z = " << z;
      ASSERT_TRUE(b.planar);
      // 1e-5, not the 1e-6 of the slices above: at z = 0.5996 the traced area is off by 1.3e-6 (a piece
      // traced twice and partly overlapping, which the region counts once only approximately; issue 5).
      EXPECT_NEAR(b.planar->area, analytic_slice_area(z), 1e-5) << "z = " << z;
    }
  }
  {
    SCOPED_TRACE("each end is capped where the slices become too small to trace, and says so");
    // Both poles are points (z = -1 on the sphere around the origin, z = 1 where the cylinders meet), so
    // the slices there shrink below any size: the bisection of each end meets some.
    int caps = 0;
    for (const std::string& note : surface().notes) caps += note.rfind("the surface is capped at", 0) == 0;
    EXPECT_EQ(caps, 2);
    // Each end slice is the smallest one traced: its curves span ten probes of the branch switching (a
    // tenth of the scale) or a little more, as the cap's rule has it, and they span its region, the disc
    // below and the square with its arcs above, both 2 sqrt(1 - z^2) across.
    const frontier::LevelPlacement& p = surface().placement;
    for (const std::size_t i : {std::size_t{0}, p.levels.size() - 1}) {
      const double z = p.levels[i], size = p.summaries[i].size;
      const double smallest = 0.1 * surface().slices.at(z).scale;
      EXPECT_GE(size, smallest) << "z = " << z;
      EXPECT_LE(size, 2 * smallest) << "z = " << z;
      EXPECT_NEAR(size, 2 * std::sqrt(1 - z * z), 1e-2 * size) << "z = " << z;
    }
  }
  {
    SCOPED_TRACE("the mesh is a closed manifold without duplicate vertices");
    const frontier::MeshCheck& c = surface().check;
    EXPECT_TRUE(c.closed_manifold());
    EXPECT_EQ(c.duplicate_vertices, 0);
    EXPECT_EQ(c.inconsistent_edges, 0);
    EXPECT_EQ(c.degenerate_triangles, 0);
    EXPECT_GT(surface().mesh_volume, 0.0);  // outward orientation
    EXPECT_GT(surface().mesh_tolerance, 0.0);
    EXPECT_LE(surface().mesh_error, surface().mesh_tolerance);
  }
  {
    SCOPED_TRACE("the volume is the capsule intersection's, to its error estimate");
    // Below z = 0 the slices are the discs x^2 + y^2 <= 1 - z^2 (the sphere around the origin): 2 pi / 3.
    // Above, with s = sqrt(1 - z^2), three quarters of the disc of radius s (the capsules' spheres around
    // the origin, for x < 0 or y < 0) and the square [0, s]^2 within the unit disc (the cylinders): pi / 2
    // and, integrated over z, 2 - sqrt 2. The slice areas change their form at z = 0 and at z = 1 / sqrt 2,
    // where the square's corner leaves the cylinder x^2 + y^2 = 1: the breakpoints.
    const double exact = 7 * M_PI / 6 + 2 - std::sqrt(2.0);
    EXPECT_NEAR(surface().volume, exact, kVolumeTolerance * exact);
    // The estimate covers the error, but for the areas' own, about 1e-9 each (area_tolerance, above).
    EXPECT_LE(std::abs(surface().volume - exact), surface().volume_error + kAreaError);
    EXPECT_LT(surface().volume_error, kVolumeTolerance * exact);
    ASSERT_EQ(surface().breakpoints.size(), 2u);
    // The corner where the cylinders x^2 + y^2 = 1 meet the planes |x| = s leaves them at an angle of about
    // z, seen once it exceeds the corner angle 1e-3: that far above 0 at most.
    EXPECT_GE(surface().breakpoints[0][1], 0.0);
    EXPECT_LE(surface().breakpoints[0][0], 2e-3);
    EXPECT_LE(surface().breakpoints[1][0], 1 / std::sqrt(2.0));
    EXPECT_GE(surface().breakpoints[1][1], 1 / std::sqrt(2.0) - 2e-3);
    // The mesh: rings within the default mesh tolerance of the loops (1e-3 of the scale: chords that lose
    // about 1e-3 of a circle's area) and ruled strips between levels, which cut
    // off the profile's sagitta, second order in the spacing: 2.5 % below the volume at 12 levels, 0.8 %
    // at 24 (docs/BENCHMARKS.md has 50). Never above it: the chords lose area, and between two similar
    // loops the strips enclose a frustum, h (A0 + A1 + sqrt(A0 A1)) / 3 <= the trapezoid's h (A0 + A1) / 2.
    EXPECT_LT(surface().mesh_volume, surface().volume);
    EXPECT_NEAR(surface().mesh_volume, surface().volume, 0.04 * surface().volume);
  }
}

}  // namespace
