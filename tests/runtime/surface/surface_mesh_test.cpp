// Tests of the slice-to-surface library (surface_mesh.hpp) on analytic shapes, not on Frontier's
// continuation: a sphere, a capsule, the intersection of three capsules (convex, with creases), a torus
// sliced across its axis (one loop, two, one: a split and a merge), an extruded annulus, a cup (a hole that
// starts inside the solid), an extruded star (non-convex caps), a 1-to-3 split (not joined, capped), curved
// interior sheets; the mesh checker on broken meshes, the PLY/OBJ/SVG writers read back, and the placement of
// levels (poles of the sphere, the torus's changes in the loop count).
//
// Where the slices are regular polygons aligned from one level to the next (the input circles start at
// angle 0 and have k x samples points, so the arclength resampling keeps every k-th point), every strip quad
// is a planar trapezoid and the lofted solid is exactly a stack of polygonal frusta: the mesh volume must
// then equal sum (h / 3) (A0 + A1 + sqrt(A0 A1)), A = (N / 2) rho^2 sin(2 pi / N), to rounding, and the
// difference from the analytic volume is the discretisation error, known in closed form:
//   V - V_mesh = (1 - f_N) V + f_N sum over slabs of the circular-frustum defect,
// f_N = sin(2 pi / N) / (2 pi / N) = 1 - O(N^-2), the defect of a spherical slab being (pi / 6)(h^3 + h
// (rho0 - rho1)^2) (O(h^2 log h) in total: near the poles rho varies like sqrt). Elsewhere the error is tied
// to the method through its rate: halving the level step and doubling the polygon resolution must divide it
// by about 4.
#include "frontier/surface_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using frontier::check_mesh;
using frontier::enclosed_volume;
using frontier::loft_open;
using frontier::loft_outer;
using frontier::LoftOptions;
using frontier::MeshCheck;
using frontier::slice_volume;
using frontier::SliceContours;
using frontier::SliceSummary;
using frontier::SurfaceMesh;
using Vec3 = Eigen::Vector3d;
using Loop = std::vector<Vec3>;

// Rounding in sums of a few thousand triangle volumes: relative.
constexpr double kRounding = 1e-12;

Loop circle(double cx, double cy, double rho, int n, double z, bool ccw = true) {
  Loop l;
  if (rho <= 0) return {Vec3(cx, cy, z)};
  for (int k = 0; k < n; ++k) {
    const double t = (ccw ? 1 : -1) * 2 * M_PI * k / n;
    l.emplace_back(cx + rho * std::cos(t), cy + rho * std::sin(t), z);
  }
  return l;
}

std::vector<double> even(double lo, double hi, int n) {
  std::vector<double> z;
  for (int k = 0; k < n; ++k) z.push_back(k == n - 1 ? hi : lo + (hi - lo) * k / (n - 1));
  return z;
}

// A solid of revolution about the z axis, sliced into circles of n points.
template <class Radius>
std::vector<SliceContours> revolution(const std::vector<double>& levels, Radius rho, int n) {
  std::vector<SliceContours> s;
  for (double z : levels) {
    SliceContours c;
    c.level = z;
    c.loops.push_back(circle(0, 0, rho(z), n, z));
    s.push_back(c);
  }
  return s;
}

double polygon_factor(int n) { return std::sin(2 * M_PI / n) / (2 * M_PI / n); }

// The volume of the stack of regular N-gon frusta over the levels.
template <class Radius>
double frustum_stack(const std::vector<double>& levels, Radius rho, int n) {
  double v = 0;
  for (size_t k = 0; k + 1 < levels.size(); ++k) {
    const double a0 = 0.5 * n * std::pow(rho(levels[k]), 2) * std::sin(2 * M_PI / n);
    const double a1 = 0.5 * n * std::pow(rho(levels[k + 1]), 2) * std::sin(2 * M_PI / n);
    v += (levels[k + 1] - levels[k]) / 3 * (a0 + a1 + std::sqrt(a0 * a1));
  }
  return v;
}

void expect_closed_outward(const SurfaceMesh& m) {
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed_manifold()) << "duplicates " << c.duplicate_vertices << ", degenerate "
                                   << c.degenerate_triangles << ", boundary " << c.boundary_edges
                                   << ", non-manifold edges " << c.nonmanifold_edges << ", inconsistent "
                                   << c.inconsistent_edges << ", non-manifold vertices "
                                   << c.nonmanifold_vertices;
  EXPECT_GT(c.volume, 0) << "inward orientation";
}

bool has_note(const SurfaceMesh& m, const std::string& text) {
  for (const std::string& n : m.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

double sphere_rho(double z) { return std::sqrt(std::max(0.0, 1 - z * z)); }

TEST(SurfaceMesh, SphereIsAStackOfFrustaAndConvergesQuadratically) {
  double previous_error = 0;
  for (const int refinement : {1, 2}) {
    const int n = 32 * refinement;
    const std::vector<double> levels = even(-1, 1, 16 * refinement + 1);
    const auto slices = revolution(levels, sphere_rho, 4 * n);
    LoftOptions o;
    o.samples = n;
    const SurfaceMesh m = loft_outer(slices, o);
    expect_closed_outward(m);
    // Two apexes and the rings between them.
    EXPECT_EQ(m.vertices.size(), static_cast<size_t>((levels.size() - 2) * n + 2));
    const double v = enclosed_volume(m);
    const double stack = frustum_stack(levels, sphere_rho, n);
    EXPECT_NEAR(v, stack, kRounding * stack);
    const double exact = 4 * M_PI / 3;
    double defect = 0;  // the closed form of the discretisation error (file comment)
    for (size_t k = 0; k + 1 < levels.size(); ++k) {
      const double h = levels[k + 1] - levels[k];
      defect += M_PI / 6 * (h * h * h + h * std::pow(sphere_rho(levels[k]) - sphere_rho(levels[k + 1]), 2));
    }
    const double predicted = (1 - polygon_factor(n)) * exact + polygon_factor(n) * defect;
    EXPECT_NEAR(exact - v, predicted, kRounding * exact);
    // Simpson is exact on the area, quadratic in z; the slices are 4N-gons.
    EXPECT_NEAR(slice_volume(slices), polygon_factor(4 * n) * exact, kRounding * exact);
    std::printf("sphere N=%d, %zu levels: volume error %.3e (relative %.2e), mesh - slice integral %.3e\n", n,
                levels.size(), exact - v, (exact - v) / exact, v - slice_volume(slices));
    if (refinement == 2) {
      // O(h^2 log h + N^-2): a ratio a little below 4.
      EXPECT_GT(previous_error / (exact - v), 3.3);
      EXPECT_LT(previous_error / (exact - v), 4.5);
    }
    previous_error = exact - v;
  }
}

double capsule_rho(double z) {
  const double r = 0.5, half = 0.5;  // radius, half length of the cylinder
  const double d = std::max(0.0, std::abs(z) - half);
  return std::sqrt(std::max(0.0, r * r - d * d));
}

TEST(SurfaceMesh, CapsuleIsAStackOfFrusta) {
  const int n = 48;
  const std::vector<double> levels = even(-1, 1, 41);  // the cylinder's ends z = +-0.5 are levels
  const auto slices = revolution(levels, capsule_rho, 3 * n);
  LoftOptions o;
  o.samples = n;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  const double v = enclosed_volume(m);
  EXPECT_NEAR(v, frustum_stack(levels, capsule_rho, n), kRounding * v);
  const double exact = M_PI * 0.25 * 1 + 4 * M_PI / 3 * 0.125;
  double defect = 0;  // in the cylinder the frusta are exact prisms
  for (size_t k = 0; k + 1 < levels.size(); ++k) {
    const double h = levels[k + 1] - levels[k];
    if (std::abs(levels[k]) >= 0.5 - 1e-12 && std::abs(levels[k + 1]) >= 0.5 - 1e-12)
      defect += M_PI / 6 * (h * h * h + h * std::pow(capsule_rho(levels[k]) - capsule_rho(levels[k + 1]), 2));
  }
  EXPECT_NEAR(exact - v, (1 - polygon_factor(n)) * exact + polygon_factor(n) * defect, kRounding * exact);
  std::printf("capsule: volume error %.3e (relative %.2e)\n", exact - v, (exact - v) / exact);
}

// The intersection of three capsules of radius 1 around [0, 2 e_x], [0, 2 e_y], [0, 2 e_z]: for z < 0 the
// slice is the disk of radius s = sqrt(1 - z^2) (the z capsule's sphere, which implies the others); for z >=
// 0 the unit disk (the z capsule's cylinder) cut by the x and y capsules, stadiums of half width s. The slice
// is convex and contains the origin, so its outline is r(theta) = min of the exits, exact at every sample.
SliceContours three_capsule_slice(double z, int n) {
  SliceContours c;
  c.level = z;
  if (std::abs(z) >= 1) {
    c.loops.push_back({Vec3(0, 0, z)});
    return c;
  }
  const double s = std::sqrt(1 - z * z);
  Loop l;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n, ct = std::cos(t), st = std::sin(t);
    double r = z < 0 ? s : 1.0;
    if (z >= 0) {
      r = std::min(r, ct >= 0 ? (std::abs(st) > 0 ? s / std::abs(st) : r) : s);
      r = std::min(r, st >= 0 ? (std::abs(ct) > 0 ? s / std::abs(ct) : r) : s);
    }
    l.emplace_back(r * ct, r * st, z);
  }
  c.loops.push_back(l);
  return c;
}

TEST(SurfaceMesh, ThreeCapsulesConvergeFromInside) {
  const double exact = 7 * M_PI / 6 + 2 - std::sqrt(2.0);
  double previous = 0, previous_volume = 0;
  for (const int refinement : {1, 2, 4}) {
    const int n = 32 * refinement;
    std::vector<SliceContours> slices;
    for (double z : even(-1, 1, 16 * refinement + 1)) slices.push_back(three_capsule_slice(z, 20 * n));
    LoftOptions o;
    o.samples = n;
    const SurfaceMesh m = loft_outer(slices, o);
    expect_closed_outward(m);
    const double v = enclosed_volume(m), vs = slice_volume(slices);
    // Convex, with every vertex in it: the mesh is inside, its volume below.
    EXPECT_GT(exact - v, 0);
    std::printf(
        "three capsules N=%d, %zu levels: volume error %.3e (relative %.2e), slice integral error %.3e\n", n,
        slices.size(), exact - v, (exact - v) / exact, exact - vs);
    if (refinement > 1) {
      EXPECT_GT(previous / (exact - v), 3.0);  // O(h^2) with creases and N^-2: about 4
      EXPECT_LT(previous / (exact - v), 5.0);
      // If the error is c h^2, Richardson's extrapolation removes most of it.
      const double extrapolated = v + (v - previous_volume) / 3;
      EXPECT_LT(std::abs(exact - extrapolated), (exact - v) / 4);
    }
    previous_volume = v;
    // The two volumes differ by the two methods' errors, the mesh's being the larger (O(h^2) against the
    // slice polygons' O(N^-2) for Simpson), so their difference is bounded by twice the mesh's.
    EXPECT_LT(std::abs(v - vs), 2 * (exact - v));
    previous = exact - v;
  }
}

// A torus of radii R, r around the y axis, cut by z = c: for |c| < R - r two loops (the ring's two sides),
// for R - r < |c| < R + r one (over the top), a point at |c| = R + r. Points ((R + r cos p) cos t, r sin p,
// (R + r cos p) sin t): at height c, x = +-sqrt((R + r cos p)^2 - c^2), y = r sin p.
constexpr double kR = 2, kr = 0.75;

SliceContours torus_slice(double c, int n) {
  SliceContours s;
  s.level = c;
  const double ac = std::abs(c);
  if (ac > kR + kr) return s;
  if (ac >= kR + kr - 1e-14) {
    s.loops.push_back({Vec3(0, 0, c)});
    return s;
  }
  auto x_of = [c](double p) { return std::sqrt(std::max(0.0, std::pow(kR + kr * std::cos(p), 2) - c * c)); };
  if (ac < kR - kr) {
    Loop right, left;
    for (int k = 0; k < 2 * n; ++k) {
      const double p = M_PI * k / n;
      right.emplace_back(x_of(p), kr * std::sin(p), c);
      left.emplace_back(-x_of(p), -kr * std::sin(p), c);
    }
    s.loops.push_back(right);
    s.loops.push_back(left);
  } else {
    const double p0 = std::acos((ac - kR) / kr);
    Loop l;
    for (int k = 0; k <= n; ++k) {
      const double p = -p0 + 2 * p0 * k / n;
      l.emplace_back(x_of(p), kr * std::sin(p), c);
    }
    for (int k = 1; k < n; ++k) {
      const double p = p0 - 2 * p0 * k / n;
      l.emplace_back(-x_of(p), kr * std::sin(p), c);
    }
    s.loops.push_back(l);
  }
  return s;
}

int torus_loops(double c) {
  const double ac = std::abs(c);
  return ac > kR + kr ? 0 : ac < kR - kr ? 2 : 1;
}

TEST(SurfaceMesh, TorusAcrossItsAxisSplitsAndMerges) {
  const double exact = 2 * M_PI * M_PI * kR * kr * kr;
  double previous = 0, previous_volume = 0, previous_difference = 0;
  for (const int refinement : {1, 2, 4}) {
    // An even count of levels: +-(R - r), where the slice is a figure eight, is not one of them.
    const std::vector<double> levels = even(-(kR + kr), kR + kr, 22 * refinement);
    std::vector<SliceContours> slices;
    for (double z : levels) slices.push_back(torus_slice(z, 200 * refinement));
    LoftOptions o;
    o.samples = 32 * refinement;
    const SurfaceMesh m = loft_outer(slices, o);
    expect_closed_outward(m);
    EXPECT_TRUE(has_note(m, "joined a split"));
    EXPECT_TRUE(has_note(m, "joined a merge"));
    const double v = enclosed_volume(m), vs = slice_volume(slices);
    std::printf("torus N=%d, %zu levels: volume error %.3e (relative %.2e), slice integral error %.3e\n",
                o.samples, levels.size(), exact - v, (exact - v) / exact, exact - vs);
    if (refinement > 1) {
      EXPECT_GT(previous / std::abs(exact - v), 3.0);  // O(h^2 + N^-2): about 4
      const double extrapolated = v + (v - previous_volume) / 3;
      EXPECT_LT(std::abs(exact - extrapolated), std::abs(exact - v) / 4);
      // The mesh and the slice integral converge to each other at the same rate.
      EXPECT_GT(previous_difference / std::abs(v - vs), 3.0);
    }
    previous = std::abs(exact - v);
    previous_volume = v;
    previous_difference = std::abs(v - vs);
  }
}

TEST(SurfaceMesh, ExtrudedAnnulusHasAnnularCaps) {
  const int n = 64;
  std::vector<SliceContours> slices;
  for (double z : {0.0, 0.5, 1.0}) {
    SliceContours s;
    s.level = z;
    s.loops.push_back(circle(0, 0, 2, 2 * n, z));
    s.loops.push_back(circle(0, 0, 1, 2 * n, z, false));
    slices.push_back(s);
  }
  LoftOptions o;
  o.samples = n;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  const double a_n = 0.5 * n * std::sin(2 * M_PI / n);  // area of the unit N-gon
  EXPECT_NEAR(enclosed_volume(m), a_n * (4 - 1), kRounding);
  EXPECT_NEAR(slice_volume(slices), 0.5 * 2 * n * std::sin(M_PI / n) * 3, kRounding);
}

TEST(SurfaceMesh, CupHoleStartsInsideTheSolid) {
  const int n = 48;
  std::vector<SliceContours> slices;
  for (double z : {0.0, 0.5, 0.75, 1.0}) {
    SliceContours s;
    s.level = z;
    s.loops.push_back(circle(0, 0, 2, n, z));
    if (z >= 0.5) s.loops.push_back(circle(0.3, 0, 1, n, z, false));
    slices.push_back(s);
  }
  LoftOptions o;
  o.samples = n;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  const double a_n = 0.5 * n * std::sin(2 * M_PI / n);
  EXPECT_NEAR(enclosed_volume(m), a_n * (4 * 1.0 - 1 * 0.5), kRounding);
}

// A five-pointed star, its ten equal edges cut into 8 points each, so that resampling to 80 points keeps the
// corners. A fan from one vertex would put triangles outside it.
TEST(SurfaceMesh, NonConvexCapsAreEarClipped) {
  Loop corners;
  for (int k = 0; k < 10; ++k) {
    const double t = M_PI / 2 + M_PI * k / 5, r = k % 2 == 0 ? 1.0 : 0.4;
    corners.emplace_back(r * std::cos(t), r * std::sin(t), 0);
  }
  std::vector<SliceContours> slices;
  double star_area = 0;
  for (size_t k = 0; k < 10; ++k) {
    const Vec3 &a = corners[k], &b = corners[(k + 1) % 10];
    star_area += (a.x() * b.y() - a.y() * b.x()) / 2;
  }
  for (double z : {0.0, 1.0}) {
    SliceContours s;
    s.level = z;
    Loop l;
    for (size_t k = 0; k < 10; ++k)
      for (int j = 0; j < 8; ++j) l.push_back(corners[k] + (corners[(k + 1) % 10] - corners[k]) * j / 8.0);
    s.loops.push_back(l);
    slices.push_back(s);
  }
  LoftOptions o;
  o.samples = 80;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  EXPECT_NEAR(enclosed_volume(m), star_area, kRounding);
  // Cap triangles (all three corners on one level) lie in the star and add up to its area, no overlap.
  auto inside_star = [&corners](double x, double y) {
    bool in = false;
    for (size_t i = 0, j = 9; i < 10; j = i++) {
      const Vec3 &a = corners[i], &b = corners[j];
      if ((a.y() > y) != (b.y() > y) && x < a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) in = !in;
    }
    return in;
  };
  double top = 0;
  int caps = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[static_cast<size_t>(t[0])], &b = m.vertices[static_cast<size_t>(t[1])],
               &c = m.vertices[static_cast<size_t>(t[2])];
    if (a.z() != b.z() || b.z() != c.z()) continue;
    ++caps;
    const Vec3 g = (a + b + c) / 3;
    EXPECT_TRUE(inside_star(g.x(), g.y()));
    if (a.z() == 1.0) top += (b - a).cross(c - a).z() / 2;
  }
  EXPECT_EQ(caps, 2 * (80 - 2));
  EXPECT_NEAR(top, star_area, kRounding);
}

TEST(SurfaceMesh, OneToThreeIsCappedAndNoted) {
  std::vector<SliceContours> slices;
  for (double z : {0.0, 1.0, 2.0, 3.0}) {
    SliceContours s;
    s.level = z;
    if (z < 1.5)
      s.loops.push_back(circle(0, 0, 3, 96, z));
    else
      for (int k = 0; k < 3; ++k)
        s.loops.push_back(
            circle(1.5 * std::cos(2 * M_PI * k / 3), 1.5 * std::sin(2 * M_PI * k / 3), 0.6, 96, z));
    slices.push_back(s);
  }
  LoftOptions o;
  o.samples = 32;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  EXPECT_TRUE(has_note(m, "1 loops joined to 3"));
  const double big = 0.5 * 32 * 9 * std::sin(2 * M_PI / 32),
               small = 3 * 0.5 * 32 * 0.36 * std::sin(2 * M_PI / 32);
  EXPECT_NEAR(enclosed_volume(m), big + small, kRounding * (big + small));  // the slab [1, 2] missing
}

// A disk of radius 3 with two holes that merge into one going up (and, the levels mirrored, split going up):
// the pants between holes, oriented the other way round.
TEST(SurfaceMesh, HolesMergeAndSplit) {
  for (const bool mirrored : {false, true}) {
    std::vector<SliceContours> slices;
    for (const double z : {0.0, 1.0, 2.0, 3.0}) {
      SliceContours s;
      s.level = mirrored ? 3 - z : z;
      s.loops.push_back(circle(0, 0, 3, 120, s.level));
      if (z < 1.5) {
        s.loops.push_back(circle(-1, 0, 0.6, 120, s.level, false));
        s.loops.push_back(circle(1, 0, 0.6, 120, s.level, false));
      } else {
        s.loops.push_back(circle(0, 0, 1.8, 120, s.level, false));
      }
      slices.push_back(s);
    }
    if (mirrored) std::reverse(slices.begin(), slices.end());
    LoftOptions o;
    o.samples = 40;
    const SurfaceMesh m = loft_outer(slices, o);
    expect_closed_outward(m);
    EXPECT_TRUE(has_note(m, mirrored ? "joined a split of holes" : "joined a merge of holes"));
    // A slab of each kind; the joining slab's volume lies between theirs.
    const double an = 0.5 * 40 * std::sin(2 * M_PI / 40);
    const double two_holes = an * (9 - 2 * 0.36), one_hole = an * (9 - 3.24);
    const double v = enclosed_volume(m);
    EXPECT_GT(v, two_holes + 2 * one_hole);
    EXPECT_LT(v, 2 * two_holes + one_hole);
  }
}

TEST(SurfaceMesh, InteriorSheetsAreRibbons) {
  // A cylindrical sheet: the arc of radius 2 from 60 to 120 degrees, at six levels, with different point
  // counts and directions; a second sheet farther away; a piece on one level only.
  std::vector<SliceContours> slices;
  const int levels = 6;
  for (int k = 0; k < levels; ++k) {
    SliceContours s;
    s.level = 0.2 * k;
    Loop arc, line;
    const int points = 5 + 7 * k;
    for (int j = 0; j < points; ++j) {
      const double t = M_PI / 3 + M_PI / 3 * j / (points - 1);
      arc.emplace_back(2 * std::cos(t), 2 * std::sin(t) - 2, s.level);
      line.emplace_back(5 + 0.5 * j / (points - 1), 0, s.level);
    }
    if (k % 2 == 1) std::reverse(arc.begin(), arc.end());
    s.open_pieces.push_back(line);
    s.open_pieces.push_back(arc);
    if (k == 3) s.open_pieces.push_back({Vec3(-9, -9, s.level), Vec3(-8, -9, s.level)});
    slices.push_back(s);
  }
  LoftOptions o;
  o.samples = 40;
  const SurfaceMesh m = loft_open(slices, o);
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.duplicate_vertices, 0);
  EXPECT_EQ(c.degenerate_triangles, 0);
  EXPECT_EQ(c.nonmanifold_edges, 0);
  EXPECT_EQ(c.inconsistent_edges, 0);
  EXPECT_EQ(c.nonmanifold_vertices, 0);
  EXPECT_EQ(c.boundary_edges, 2 * (2 * (o.samples - 1) + 2 * (levels - 1)));
  EXPECT_EQ(c.triangles, 2 * (levels - 1) * 2 * (o.samples - 1));
  EXPECT_TRUE(has_note(m, "1 open pieces match no piece"));
  // The arc sheet's area: chords of the arc's 40 samples times the height; the flat sheet's 0.5 x 1.
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[static_cast<size_t>(t[0])], &b = m.vertices[static_cast<size_t>(t[1])],
               &d = m.vertices[static_cast<size_t>(t[2])];
    area += (b - a).cross(d - a).norm() / 2;
  }
  // Resampling a 5-point polyline cuts the arc's chords again: the arc sheet lies between the inscribed
  // polygons of 4 and of 39 chords.
  const double chord39 = 39 * 2 * 2 * std::sin(M_PI / 3 / 39 / 2);
  EXPECT_LE(area, 0.5 + chord39 * 1.0 + 1e-12);
  EXPECT_GE(area, 0.5 + 4 * 2 * 2 * std::sin(M_PI / 3 / 4 / 2) * 1.0);
}

SurfaceMesh tetrahedron() {
  SurfaceMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(SurfaceMesh, CheckerFindsEveryDefect) {
  SurfaceMesh m = tetrahedron();
  MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed_manifold());
  EXPECT_NEAR(c.volume, 1.0 / 6, 1e-15);

  SurfaceMesh flipped = m;
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  c = check_mesh(flipped);
  EXPECT_EQ(c.inconsistent_edges, 3);
  EXPECT_FALSE(c.closed_manifold());

  SurfaceMesh open = m;
  open.triangles.pop_back();
  EXPECT_EQ(check_mesh(open).boundary_edges, 3);

  SurfaceMesh dup = m;
  dup.vertices.push_back(Vec3(1, 0, 1e-12));
  dup.vertices.push_back(Vec3(1, 0, 0));
  dup.triangles.push_back({1, 4, 5});
  c = check_mesh(dup);
  EXPECT_EQ(c.duplicate_vertices, 2);
  EXPECT_EQ(c.degenerate_triangles, 1);

  // Two tetrahedra sharing one corner: every edge is fine, the corner is not.
  SurfaceMesh pinch = m;
  for (int k = 1; k < 4; ++k) pinch.vertices.push_back(-m.vertices[static_cast<size_t>(k)]);
  pinch.triangles.push_back({0, 4, 5});
  pinch.triangles.push_back({0, 6, 4});
  pinch.triangles.push_back({0, 5, 6});
  pinch.triangles.push_back({4, 6, 5});
  c = check_mesh(pinch);
  EXPECT_EQ(c.boundary_edges + c.nonmanifold_edges + c.inconsistent_edges, 0);
  EXPECT_EQ(c.nonmanifold_vertices, 1);

  SurfaceMesh three = m;  // a fin on an edge: three triangles there
  three.vertices.push_back(Vec3(0.5, -1, 0));
  three.triangles.push_back({0, 1, 4});
  EXPECT_EQ(check_mesh(three).nonmanifold_edges, 1);
}

TEST(SurfaceMesh, SliceVolumeIsExactForQuadraticAreasOnUnevenLevels) {
  // Squares of area q(z) = 1 + z + z^2, levels uneven, both an even and an odd number of intervals.
  auto q = [](double z) { return 1 + z + z * z; };
  for (const std::vector<double>& levels :
       {std::vector<double>{0, 0.1, 0.35, 0.4, 1.0}, std::vector<double>{0, 0.3, 0.32, 0.7, 0.9, 1.0}}) {
    std::vector<SliceContours> slices;
    for (double z : levels) {
      const double a = std::sqrt(q(z)) / 2;
      SliceContours s;
      s.level = z;
      s.loops.push_back({Vec3(-a, -a, z), Vec3(a, -a, z), Vec3(a, a, z), Vec3(-a, a, z)});
      slices.push_back(s);
    }
    EXPECT_NEAR(slice_volume(slices), 1 + 0.5 + 1.0 / 3, 1e-14);
  }
}

// The summary of the unit sphere's slice at z (a disc, or nothing beyond the poles), `ok` as given.
SliceSummary unit_sphere_slice(double z, bool ok) {
  SliceSummary s;
  s.ok = ok;
  const double rho = std::abs(z) < 1 ? std::sqrt(1 - z * z) : 0;
  s.loops = std::abs(z) < 1 ? 1 : 0;
  s.area = M_PI * rho * rho;
  s.perimeter = 2 * M_PI * rho;
  return s;
}

TEST(SurfaceMesh, LevelsGatherAtTheSpherePoles) {
  auto sphere = [](double z) { return unit_sphere_slice(z, true); };
  const int count = 25;
  const frontier::LevelPlacement p = frontier::place_levels_report(sphere, -1.3, 1.3, count);
  ASSERT_EQ(p.levels.size(), static_cast<size_t>(count));
  // The extent by bisection, to the tolerance, on the non-empty side.
  const double tol = frontier::LevelOptions{}.extent_tolerance * 2.6;
  EXPECT_GE(p.lo, -1);
  EXPECT_LE(p.lo, -1 + tol);
  EXPECT_LE(p.hi, 1);
  EXPECT_GE(p.hi, 1 - tol);
  int polar = 0;
  for (double z : p.levels) polar += std::abs(z) > 0.8 ? 1 : 0;
  int even_polar = 0;
  for (double z : even(-1, 1, count)) even_polar += std::abs(z) > 0.8 + 1e-12 ? 1 : 0;
  std::printf("sphere levels:");
  for (double z : p.levels) std::printf(" %.3f", z);
  std::printf("\n%d levels beyond |z| = 0.8 against %d evenly\n", polar, even_polar);
  EXPECT_GE(2 * polar, 3 * even_polar);
  // What the placement equalises is the sagitta of the meridian chords, r (1 - cos(dtheta / 2)): its largest
  // must be well below that of as many even levels (whose worst is at the poles).
  auto worst_step = [](const std::vector<double>& z) {
    double w = 0;
    for (size_t k = 0; k + 1 < z.size(); ++k) w = std::max(w, std::acos(z[k]) - std::acos(z[k + 1]));
    return w;
  };
  std::printf("largest meridian step: placed %.3f, even %.3f\n", worst_step(p.levels),
              worst_step(even(-1, 1, count)));
  EXPECT_LT(worst_step(p.levels), 0.6 * worst_step(even(-1, 1, count)));
  // The loft on these uneven levels is still a stack of frusta, and Simpson still exact.
  std::vector<double> levels = p.levels;
  const auto slices = revolution(levels, sphere_rho, 4 * 256);
  LoftOptions o;
  o.samples = 256;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  const double placed = enclosed_volume(m), evenly = frustum_stack(even(-1, 1, count), sphere_rho, 256);
  EXPECT_NEAR(placed, frustum_stack(levels, sphere_rho, 256), kRounding);
  EXPECT_NEAR(slice_volume(slices), polygon_factor(4 * 256) * 4 * M_PI / 3, 1e-11);
  const double exact = 4 * M_PI / 3;
  std::printf("sphere volume error on %d placed levels %.3e, on even levels %.3e\n", count, exact - placed,
              exact - evenly);
  EXPECT_LT(exact - placed, exact - evenly);
}

// A level the placement picks inside an interval is any point near it: on a sphere whose slices within 1e-3
// of one level do not complete (as through a degenerate configuration), a coarse level there (the equator,
// count 1, 5 or 9) or a split for curvature that lands there (z = 0.5 at count 5: coarse -1, 0, 1, then
// splits at -0.5 and 0.5) is moved off it, noted, and the count is still met; the slices there are
// computed but are in no level.
TEST(SurfaceMesh, LevelsInsideTheRangeAreMovedOffSlicesThatDoNotComplete) {
  constexpr double kDegenerate = 1e-3;
  auto sphere_failing_at = [](double centre) {
    return [centre](double z) { return unit_sphere_slice(z, std::abs(z - centre) >= kDegenerate); };
  };
  for (const auto& [centre, count] : std::vector<std::pair<double, int>>{{0, 1}, {0, 5}, {0, 9}, {0.5, 5}}) {
    const std::string what = "band at " + std::to_string(centre) + ", count " + std::to_string(count);
    const frontier::LevelPlacement p =
        frontier::place_levels_report(sphere_failing_at(centre), -1.3, 1.3, count);
    ASSERT_EQ(p.levels.size(), static_cast<size_t>(count)) << what;
    for (double z : p.levels) EXPECT_GE(std::abs(z - centre), kDegenerate) << what;
    for (const frontier::SliceSummary& s : p.summaries) EXPECT_TRUE(s.ok) << what;
    ASSERT_FALSE(p.moved.empty()) << what;
    int noted = 0;
    for (const std::string& note : p.notes) noted += note.find("is taken instead") != std::string::npos;
    EXPECT_GE(noted, 1) << what;
    for (double z : p.moved) EXPECT_LT(std::abs(z - centre), kDegenerate) << what;
  }
}

TEST(SurfaceMesh, ALevelWithNoCompleteSliceNearItIsKeptIncompleteAndNoted) {
  // Slices fail over a band wider than the points a level may move to (a quarter and a half of the way to
  // its neighbours): the middle level of three stays where it is, with the loops its slice found, and the
  // placement says so instead of leaving that part of the surface out.
  constexpr double kBand = 0.7;
  auto sphere = [](double z) { return unit_sphere_slice(z, std::abs(z) >= kBand); };
  const frontier::LevelPlacement p = frontier::place_levels_report(sphere, -1.3, 1.3, 3);
  ASSERT_EQ(p.levels.size(), 3u);
  EXPECT_NEAR(p.levels[1], 0.0, 1e-12);
  EXPECT_FALSE(p.summaries[1].ok);
  EXPECT_EQ(p.summaries[1].loops, 1);
  // The four points tried instead are computed but in no level; the level itself is kept, so not listed.
  EXPECT_EQ(p.moved.size(), 4u);
  for (double z : p.moved) EXPECT_NE(z, p.levels[1]);
  int kept = 0;
  for (const std::string& note : p.notes) kept += note.find("is incomplete: kept") != std::string::npos;
  EXPECT_EQ(kept, 1);
}

TEST(SurfaceMesh, LevelsFindTheTorusChangesInLoopCount) {
  auto torus = [](double z) {
    const SliceContours s = torus_slice(z, 60);
    SliceSummary out;
    out.ok = true;
    out.loops = torus_loops(z);
    out.area = frontier::slice_area(s);
    for (const auto& l : s.loops)
      for (size_t k = 0; k < l.size(); ++k) out.perimeter += (l[(k + 1) % l.size()] - l[k]).norm();
    return out;
  };
  const int count = 40;
  const frontier::LevelPlacement p = frontier::place_levels_report(torus, -3, 3, count);
  ASSERT_EQ(p.levels.size(), static_cast<size_t>(count));
  ASSERT_EQ(p.topology_changes.size(), 2u);
  const double tol = frontier::LevelOptions{}.topology_tolerance * (p.hi - p.lo);
  for (const auto& bracket : p.topology_changes) {
    const double change = bracket[0] < 0 ? -(kR - kr) : kR - kr;
    EXPECT_LE(bracket[0], change);
    EXPECT_GE(bracket[1], change);
    EXPECT_LE(bracket[1] - bracket[0], tol);
    EXPECT_NE(torus_loops(bracket[0]), torus_loops(bracket[1]));
  }
  // Lofted on these levels, through the two saddles a bracket's width apart.
  std::vector<SliceContours> slices;
  for (double z : p.levels) slices.push_back(torus_slice(z, 400));
  LoftOptions o;
  o.samples = 64;
  const SurfaceMesh m = loft_outer(slices, o);
  expect_closed_outward(m);
  const double exact = 2 * M_PI * M_PI * kR * kr * kr, v = enclosed_volume(m);
  std::printf("torus on placed levels: volume error %.3e (relative %.2e)\n", exact - v, (exact - v) / exact);
}

}  // namespace
