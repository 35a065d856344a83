// Tests of the area oracles themselves: closed forms, symmetries, and independent numerical estimates
// (Monte Carlo with its standard error, slice integration, polar grids with refinement error bars) that
// share no code with the oracles, so that the oracles can in turn be trusted to check Frontier.
#include "area_oracles.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace frontier::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Interval = std::pair<double, double>;

// ---------------------------------------------------------------------------------------------------------
// Independent estimators for intersections of annuli.

bool in_all_annuli(const std::vector<Annulus>& annuli, const Eigen::Vector2d& p) {
  return std::all_of(annuli.begin(), annuli.end(), [&](const Annulus& a) {
    const double d = (p - a.centre).norm();
    return a.inner <= d && d <= a.outer;
  });
}

// Plain Monte Carlo over a box, with the standard error of the estimate.
struct MonteCarloEstimate {
  double area;
  double standard_error;
};

MonteCarloEstimate monte_carlo_area(const std::function<bool(const Eigen::Vector2d&)>& inside,
                                    const Eigen::Vector2d& low, const Eigen::Vector2d& high, int samples) {
  std::mt19937_64 generator(20261222);
  std::uniform_real_distribution<double> ux(low.x(), high.x()), uy(low.y(), high.y());
  int hits = 0;
  for (int k = 0; k < samples; ++k) hits += inside(Eigen::Vector2d(ux(generator), uy(generator))) ? 1 : 0;
  const double box = (high - low).prod(), p = static_cast<double>(hits) / samples;
  return {box * p, box * std::sqrt(p * (1.0 - p) / samples)};
}

// The chord intervals {y : (x, y) in the annulus}: up to two intervals.
std::vector<Interval> annulus_slice(const Annulus& a, double x) {
  const double dx = x - a.centre.x();
  if (std::abs(dx) >= a.outer) return {};
  const double outer = std::sqrt(a.outer * a.outer - dx * dx);
  if (std::abs(dx) >= a.inner) return {{a.centre.y() - outer, a.centre.y() + outer}};
  const double inner = std::sqrt(a.inner * a.inner - dx * dx);
  return {{a.centre.y() - outer, a.centre.y() - inner}, {a.centre.y() + inner, a.centre.y() + outer}};
}

std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> result;
  for (const Interval& p : a) {
    for (const Interval& q : b) {
      const double lo = std::max(p.first, q.first), hi = std::min(p.second, q.second);
      if (lo < hi) result.emplace_back(lo, hi);
    }
  }
  return result;
}

// Length of the vertical slice of the intersection at x.
double slice_length(const std::vector<Annulus>& annuli, double x) {
  std::vector<Interval> set = {{-kInf, kInf}};
  for (const Annulus& a : annuli) set = intersect(set, annulus_slice(a, x));
  double length = 0.0;
  for (const Interval& piece : set) length += piece.second - piece.first;
  return length;
}

// Tanh-sinh (double exponential) quadrature on [a, b], halving the step until two levels agree; it copes
// with the square-root behaviour of chord lengths at the ends.
double tanh_sinh(const std::function<double(double)>& f, double a, double b) {
  auto level_sum = [&](double h) {
    double sum = 0.0;
    for (double t = -4.0; t <= 4.0 + 0.5 * h; t += h) {
      const double s = 0.5 * kPi * std::sinh(t);
      const double weight = 0.5 * (b - a) * 0.5 * kPi * std::cosh(t) / (std::cosh(s) * std::cosh(s));
      sum += weight * f(a + (b - a) / (1.0 + std::exp(-2.0 * s)));
    }
    return h * sum;
  };
  double h = 0.25, previous = level_sum(h);
  for (int level = 0; level < 12; ++level) {
    h *= 0.5;
    const double current = level_sum(h);
    if (std::abs(current - previous) <= 1e-15 * std::max(1.0, std::abs(current))) return current;
    previous = current;
  }
  return previous;
}

// Slice integration: the x where the slice length is not smooth are circle extremes and crossings.
double slice_integrated_area(const std::vector<Annulus>& annuli) {
  std::vector<std::pair<Eigen::Vector2d, double>> circles;
  for (const Annulus& a : annuli) {
    circles.emplace_back(a.centre, a.outer);
    if (a.inner > 0.0) circles.emplace_back(a.centre, a.inner);
  }
  std::vector<double> xs;
  for (std::size_t i = 0; i < circles.size(); ++i) {
    const auto& [c1, r1] = circles[i];
    xs.push_back(c1.x() - r1);
    xs.push_back(c1.x() + r1);
    for (std::size_t j = i + 1; j < circles.size(); ++j) {
      const auto& [c2, r2] = circles[j];
      const double d = (c2 - c1).norm();
      if (d == 0.0 || d > r1 + r2 || d < std::abs(r1 - r2)) continue;
      const double along = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
      const double across = std::sqrt(std::max(r1 * r1 - along * along, 0.0));
      const Eigen::Vector2d axis = (c2 - c1) / d, foot = c1 + along * axis;
      xs.push_back(foot.x() - across * axis.y());
      xs.push_back(foot.x() + across * axis.y());
    }
  }
  std::sort(xs.begin(), xs.end());
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
    if (xs[k + 1] > xs[k]) {
      area += tanh_sinh([&](double x) { return slice_length(annuli, x); }, xs[k], xs[k + 1]);
    }
  }
  return area;
}

// The 3-RPR platform of the brief: anchors and leg ranges.
std::vector<Annulus> three_rpr_annuli() {
  return {{{0.0, 0.0}, 1.5, 3.5}, {{4.0, 0.0}, 2.0, 4.0}, {{1.5, 3.5}, 1.8, 3.8}};
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 1 tests.

TEST(AnnuliIntersectionArea, SingleAnnulusAndDisc) {
  EXPECT_NEAR(annuli_intersection_area({{{0.3, -1.2}, 1.5, 3.5}}), kPi * (3.5 * 3.5 - 1.5 * 1.5), 1e-13);
  EXPECT_NEAR(annuli_intersection_area({{{0.3, -1.2}, 0.0, 2.0}}), 4.0 * kPi, 1e-13);
  EXPECT_NEAR(annuli_intersection_perimeter({{{0.3, -1.2}, 1.5, 3.5}}), 2.0 * kPi * 5.0, 1e-13);
}

TEST(AnnuliIntersectionArea, TwoDiscsGiveTheLensClosedForm) {
  const double r1 = 2.0, r2 = 1.3, d = 2.5;
  const double lens = r1 * r1 * std::acos((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1)) +
                      r2 * r2 * std::acos((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2)) -
                      0.5 * std::sqrt((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2));
  const double area = annuli_intersection_area({{{0.0, 0.0}, 0.0, r1}, {{d, 0.0}, 0.0, r2}});
  EXPECT_NEAR(area, lens, 1e-13 * lens);
}

TEST(AnnuliIntersectionArea, AnnulusInsideAnotherIsItself) {
  // B's ring lies in A's ring: B's outer circle inside A's outer one, A's hole inside B's hole.
  const Annulus a{{0.0, 0.0}, 1.0, 5.0}, b{{0.3, 0.2}, 1.5, 2.5};
  EXPECT_NEAR(annuli_intersection_area({a, b}), 4.0 * kPi, 1e-13);
  EXPECT_NEAR(annuli_intersection_area({b, a}), 4.0 * kPi, 1e-13);
}

TEST(AnnuliIntersectionArea, DisjointOrDegenerateSetsHaveNoArea) {
  EXPECT_EQ(annuli_intersection_area({{{0.0, 0.0}, 0.0, 1.0}, {{3.0, 0.0}, 0.5, 1.5}}), 0.0);
  // A disc inside the other annulus's hole.
  EXPECT_EQ(annuli_intersection_area({{{0.0, 0.0}, 2.0, 3.0}, {{0.2, 0.1}, 0.0, 1.0}}), 0.0);
  // An inner circle equal to an outer one leaves a circle; an empty annulus leaves nothing.
  EXPECT_EQ(annuli_intersection_area({{{0.0, 0.0}, 1.0, 2.0}, {{0.0, 0.0}, 2.0, 3.0}}), 0.0);
  EXPECT_EQ(annuli_intersection_area({{{0.0, 0.0}, 2.0, 1.0}}), 0.0);
  EXPECT_EQ(annuli_intersection_area({}), 0.0);
}

TEST(AnnuliIntersectionArea, RepeatedAnnuliCountOnce) {
  const Annulus a{{1.0, 2.0}, 1.0, 2.0};
  EXPECT_NEAR(annuli_intersection_area({a, a, a}), 3.0 * kPi, 1e-13);
}

TEST(AnnuliIntersectionArea, ThreeRprAgreesWithSliceIntegration) {
  const std::vector<Annulus> annuli = three_rpr_annuli();
  const double area = annuli_intersection_area(annuli);
  EXPECT_NEAR(area, slice_integrated_area(annuli), 1e-12 * area);
}

TEST(AnnuliIntersectionArea, ThreeRprAgreesWithMonteCarlo) {
  const std::vector<Annulus> annuli = three_rpr_annuli();
  const MonteCarloEstimate estimate = monte_carlo_area(
      [&](const Eigen::Vector2d& p) { return in_all_annuli(annuli, p); }, {0.0, -0.5}, {3.5, 3.5}, 4'000'000);
  // The box contains the whole set: the first disc gives x, y <= 3.5, the second x >= 0 and the third
  // y >= 3.5 - 3.8 = -0.3.
  EXPECT_NEAR(annuli_intersection_area(annuli), estimate.area, 5.0 * estimate.standard_error);
  EXPECT_LT(estimate.standard_error, 2e-3 * estimate.area);
}

TEST(AnnuliIntersectionArea, InvariantUnderRigidMotions) {
  const std::vector<Annulus> annuli = three_rpr_annuli();
  const double area = annuli_intersection_area(annuli);
  const double perimeter = annuli_intersection_perimeter(annuli);
  const Eigen::Rotation2Dd rotation(0.7);
  const Eigen::Vector2d shift(3.3, -1.9);
  std::vector<Annulus> moved;
  for (const Annulus& a : annuli) moved.push_back({rotation * a.centre + shift, a.inner, a.outer});
  EXPECT_NEAR(annuli_intersection_area(moved), area, 1e-12 * area);
  EXPECT_NEAR(annuli_intersection_perimeter(moved), perimeter, 1e-12 * perimeter);
  std::reverse(moved.begin(), moved.end());
  EXPECT_NEAR(annuli_intersection_area(moved), area, 1e-12 * area);
}

TEST(AnnuliIntersectionArea, NearTangentDiscsMatchTheLens) {
  // Circles that barely cross: the cut angles are ill-conditioned, the area must not be. The reference is
  // the sum of the two circular segments r^2 (2 t - sin 2 t) / 2, with the half-angles t from the chord's
  // half-length h, written in factors that are exact here (r1 + r2 - d is computed without rounding).
  const double r1 = 2.0, r2 = 1.0, d = 3.0 - 1e-6;
  const double along1 = (d * d + r1 * r1 - r2 * r2) / (2.0 * d), along2 = d - along1;
  const double h = std::sqrt((r1 + r2 - d) * (r2 + d - r1) * (r1 + along1) / (2.0 * d));
  auto segment = [](double r, double t) { return 0.5 * r * r * (2.0 * t - std::sin(2.0 * t)); };
  const double lens = segment(r1, std::atan2(h, along1)) + segment(r2, std::atan2(h, along2));
  // The oracle's error is absolute, rounding relative to the circles (here 2e-16), not relative to the lens.
  EXPECT_NEAR(annuli_intersection_area({{{0.0, 0.0}, 0.0, r1}, {{d, 0.0}, 0.0, r2}}), lens, 1e-15);
}

// ---------------------------------------------------------------------------------------------------------
// Independent estimators for the 2R and RRR arms.

constexpr double kThird = kPi / 3.0;

bool in_angle_range(double angle, double lower, double upper) {
  if (upper - lower >= 2.0 * kPi) return true;
  const double offset = angle - lower - 2.0 * kPi * std::floor((angle - lower) / (2.0 * kPi));
  return offset <= upper - lower;
}

// Closed-form membership in a 2R workspace by inverse kinematics (both elbow branches).
bool in_rr_workspace(double l1, double l2, const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                     const Eigen::Vector2d& z) {
  const double cos_q2 = (z.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (std::abs(cos_q2) > 1.0) return false;
  for (double q2 : {std::acos(cos_q2), -std::acos(cos_q2)}) {
    const double q1 = std::atan2(z.y(), z.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    if (in_angle_range(q2, lower.y(), upper.y()) && in_angle_range(q1, lower.x(), upper.x())) return true;
  }
  return false;
}

struct RrrDesign {
  Eigen::Vector3d lengths, lower, upper;
};

// Membership of z in W' = l1 + {l2 e^{i q2} + l3 e^{i (q2 + q3)}}, solving for the elbow angle q2 first
// (the oracle solves for q3 first), so that the two membership tests share no formula.
bool in_offset_subarm(const RrrDesign& design, const Eigen::Vector2d& z) {
  const Eigen::Vector3d& l = design.lengths;
  const Eigen::Vector2d u = z - Eigen::Vector2d(l[0], 0.0);
  const double rho = u.norm();
  if (rho == 0.0) return false;
  const double cos_offset = (rho * rho + l[1] * l[1] - l[2] * l[2]) / (2.0 * rho * l[1]);
  if (std::abs(cos_offset) > 1.0) return false;
  for (double sign : {1.0, -1.0}) {
    const double q2 = std::atan2(u.y(), u.x()) + sign * std::acos(cos_offset);
    const Eigen::Vector2d forearm = u - l[1] * Eigen::Vector2d(std::cos(q2), std::sin(q2));
    const double q3 = std::atan2(forearm.y(), forearm.x()) - q2;
    if (in_angle_range(q2, design.lower[1], design.upper[1]) &&
        in_angle_range(q3, design.lower[2], design.upper[2])) {
      return true;
    }
  }
  return false;
}

// Angles at radius r of points of W' on the joint-box edges and on the singular line q3 = 0 (each solved in
// closed form along its segment). Every component of A(r) contains one, so none is lost when it is too
// narrow for the angular sampling (near a corner minimum of |w'| it is narrower for a whole band of r).
std::vector<double> edge_seed_angles(const RrrDesign& design, double r) {
  const Eigen::Vector3d& l = design.lengths;
  std::vector<double> seeds;
  // q2 fixed: |P + l3 e^{i theta}| = r with P = l1 + l2 e^{i q2} and theta = q2 + q3.
  for (double q2 : {design.lower[1], design.upper[1]}) {
    const std::complex<double> p = l[0] + l[1] * std::polar(1.0, q2);
    const double c = (r * r - std::norm(p) - l[2] * l[2]) / (2.0 * l[2] * std::abs(p));
    if (std::abs(c) > 1.0) continue;
    for (double sign : {1.0, -1.0}) {
      const double theta = std::arg(p) + sign * std::acos(c);
      if (in_angle_range(theta - q2, design.lower[2], design.upper[2])) {
        seeds.push_back(std::arg(p + l[2] * std::polar(1.0, theta)));
      }
    }
  }
  // q3 fixed: |l1 + e^{i q2} F| = r with F = l2 + l3 e^{i q3}.
  std::vector<double> fixed_q3 = {design.lower[2], design.upper[2]};
  if (design.lower[2] < 0.0 && 0.0 < design.upper[2]) fixed_q3.push_back(0.0);
  for (double q3 : fixed_q3) {
    const std::complex<double> f = l[1] + l[2] * std::polar(1.0, q3);
    const double c = (r * r - l[0] * l[0] - std::norm(f)) / (2.0 * l[0] * std::abs(f));
    if (std::abs(c) > 1.0) continue;
    for (double sign : {1.0, -1.0}) {
      const double q2 = -std::arg(f) + sign * std::acos(c);
      if (in_angle_range(q2, design.lower[1], design.upper[1])) {
        seeds.push_back(std::arg(l[0] + std::polar(1.0, q2) * f));
      }
    }
  }
  return seeds;
}

// The intervals of angles at radius r inside W', by sampling the circle and bisecting each transition,
// plus the edge seeds as (possibly degenerate) intervals of their own.
std::vector<Interval> sampled_angle_set(const RrrDesign& design, double r) {
  // Narrow components of A(r) are caught by the edge seeds and gaps narrower than the q1 sweep are filled
  // by it, so a modest sampling suffices.
  constexpr int kSamples = 1024;
  auto inside = [&](double angle) {
    return in_offset_subarm(design, r * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  };
  const double step = 2.0 * kPi / kSamples;
  std::vector<std::pair<double, bool>> transitions;  // angle, entering
  bool previous = inside(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const bool current = inside(k * step);
    if (current == previous) continue;
    double lo = (k - 1) * step, hi = k * step;
    for (int iteration = 0; iteration < 60; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      (inside(mid) == previous ? lo : hi) = mid;
    }
    transitions.emplace_back(0.5 * (lo + hi), current);
    previous = current;
  }
  std::vector<Interval> intervals;
  for (double seed : edge_seed_angles(design, r)) intervals.emplace_back(seed, seed);
  if (transitions.empty()) {
    if (previous) intervals.emplace_back(0.0, 2.0 * kPi);
    return intervals;
  }
  // Rotate the list to start on an entry; each entry pairs with the next exit (wrapping round).
  if (!transitions.front().second)
    std::rotate(transitions.begin(), transitions.begin() + 1, transitions.end());
  for (std::size_t k = 0; k + 1 < transitions.size(); k += 2) {
    double exit = transitions[k + 1].first;
    if (exit < transitions[k].first) exit += 2.0 * kPi;
    intervals.emplace_back(transitions[k].first, exit);
  }
  return intervals;
}

// Measure on the circle of the union of the arcs [start + lower_1, end + upper_1], by folding the arcs
// into [0, 2 pi) and merging them on the line.
double swept_circle_measure(const std::vector<Interval>& set, double lower, double upper) {
  std::vector<Interval> pieces;
  for (const auto& [start, end] : set) {
    const double from = start + lower, to = end + upper;
    if (to - from >= 2.0 * kPi) return 2.0 * kPi;
    const double shift = 2.0 * kPi * std::floor(from / (2.0 * kPi));
    const double a = from - shift, b = to - shift;
    if (b <= 2.0 * kPi) {
      pieces.emplace_back(a, b);
    } else {
      pieces.emplace_back(a, 2.0 * kPi);
      pieces.emplace_back(0.0, b - 2.0 * kPi);
    }
  }
  std::sort(pieces.begin(), pieces.end());
  double measure = 0.0, reach = -kInf;
  for (const auto& [a, b] : pieces) {
    if (b <= reach) continue;
    measure += b - std::max(a, reach);
    reach = b;
  }
  return measure;
}

// |w'| over one straight segment of the joint box, at parameter s in [0, 1].
double subarm_radius(const RrrDesign& design, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     double s) {
  const Eigen::Vector2d q = from + s * (to - from);
  const Eigen::Vector3d& l = design.lengths;
  const std::complex<double> w = l[0] + l[1] * std::polar(1.0, q.x()) + l[2] * std::polar(1.0, q.x() + q.y());
  return std::abs(w);
}

// The minimiser of a unimodal f on [lo, hi] by golden-section search, to rounding.
double golden_section_minimum(const std::function<double(double)>& f, double lo, double hi) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 80; ++iteration) {
    const double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    if (f(x1) < f(x2)) {
      hi = x2;
    } else {
      lo = x1;
    }
  }
  return 0.5 * (lo + hi);
}

// The radii where the angle set A(r) can gain or lose a component, so that r |A(r) (+) I1| can jump:
// values of |w'| at the corners of the (q2, q3) box and at its local extrema along the box edges and the
// singular lines q3 = 0, pi (the only places where extrema of |w'| on the box can lie). Each segment is
// sampled densely and every local extremum refined by golden-section search. Sorted; front and back are
// the smallest and largest |w'|.
std::vector<double> critical_radii(const RrrDesign& design) {
  const double a2 = design.lower[1], b2 = design.upper[1], a3 = design.lower[2], b3 = design.upper[2];
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments = {
      {{a2, a3}, {b2, a3}}, {{a2, b3}, {b2, b3}}, {{a2, a3}, {a2, b3}}, {{b2, a3}, {b2, b3}}};
  for (double q3 : {0.0, kPi, -kPi}) {
    if (a3 < q3 && q3 < b3) segments.push_back({{a2, q3}, {b2, q3}});
  }
  std::vector<double> radii;
  constexpr int kSamples = 2000;
  for (const auto& segment : segments) {
    const Eigen::Vector2d from = segment.first, to = segment.second;  // named, as lambdas capture them
    radii.push_back(subarm_radius(design, from, to, 0.0));
    radii.push_back(subarm_radius(design, from, to, 1.0));
    for (int k = 1; k < kSamples; ++k) {
      const double left = subarm_radius(design, from, to, (k - 1.0) / kSamples);
      const double here = subarm_radius(design, from, to, 1.0 * k / kSamples);
      const double right = subarm_radius(design, from, to, (k + 1.0) / kSamples);
      if ((here - left) * (right - here) > 0.0) continue;
      const double sign = here <= left ? 1.0 : -1.0;  // +1 refines a minimum, -1 a maximum
      auto f = [&](double s) { return sign * subarm_radius(design, from, to, s); };
      radii.push_back(sign * f(golden_section_minimum(f, (k - 1.0) / kSamples, (k + 1.0) / kSamples)));
    }
  }
  std::sort(radii.begin(), radii.end());
  return radii;
}

// Polar grid estimate of the RRR area: between consecutive critical radii, the midpoint rule in u with
// r = a + (b - a) sin^2 u over the sampled swept angle measure, at n and 2n radii. The kinks and
// square-root points left inside the pieces make the rule converge like n^-p with p >= 1.5 (observed:
// about 2), so the error of the finer sum is at most |fine - coarse| / (2^p - 1) < 0.55 |fine - coarse|;
// the error bar is |fine - coarse| (a safety factor of about 2) plus a floor for rounding. (Richardson
// extrapolation was tried and is fooled by the n^-1.5 pieces.)
struct GridEstimate {
  double area;
  double error_bar;
};

double polar_midpoint(const RrrDesign& design, const Interval& radii, int n) {
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = 0.5 * kPi * (k + 0.5) / n;
    const double r = radii.first + (radii.second - radii.first) * std::sin(u) * std::sin(u);
    const double jacobian = (radii.second - radii.first) * std::sin(2.0 * u);
    sum +=
        r * jacobian * swept_circle_measure(sampled_angle_set(design, r), design.lower[0], design.upper[0]);
  }
  return sum * 0.5 * kPi / n;
}

GridEstimate polar_grid_area(const RrrDesign& design) {
  const std::vector<double> radii = critical_radii(design);
  const double span = radii.back() - radii.front();
  double estimate = 0.0, error_bar = 1e-9 * span * span;
  for (std::size_t k = 0; k + 1 < radii.size(); ++k) {
    if (radii[k + 1] - radii[k] < 1e-12) continue;
    const Interval piece = {radii[k], radii[k + 1]};
    const int n = 16 + static_cast<int>(8000.0 * (piece.second - piece.first) / span);
    const double coarse = polar_midpoint(design, piece, n), fine = polar_midpoint(design, piece, 2 * n);
    estimate += fine;
    error_bar += std::abs(fine - coarse);
  }
  return {estimate, error_bar};
}

RrrDesign symmetric_design(const Eigen::Vector3d& lengths) {
  return {lengths, Eigen::Vector3d::Constant(-kThird), Eigen::Vector3d::Constant(kThird)};
}

double oracle_area(const RrrDesign& design) {
  return rrr_workspace_area(design.lengths, design.lower, design.upper);
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 3 tests (the 2R arm), needed first because the RRR tests lean on it.

TEST(RrWorkspaceArea, InjectiveRangeGivesTheJacobianFormula) {
  // q2 in [0.2, 2.5] keeps the elbow on one side, so the joint map is one-to-one.
  const double expected = 1.0 * 3.0 * 2.0 * (std::cos(0.2) - std::cos(2.5));
  EXPECT_NEAR(rr_workspace_area(3.0, 2.0, {0.0, 0.2}, {1.0, 2.5}), expected, 1e-14 * expected);
  EXPECT_NEAR(rr_workspace_area(3.0, 2.0, {0.0, -2.5}, {1.0, -0.2}), expected, 1e-14 * expected);
}

TEST(RrWorkspaceArea, FullJointsGiveTheAnnulus) {
  EXPECT_NEAR(rr_workspace_area(3.0, 2.0, {-kPi, -kPi}, {kPi, kPi}), 4.0 * kPi * 6.0, 1e-13);
  EXPECT_NEAR(rr_workspace_area(2.0, 2.0, {-kPi, -kPi}, {kPi, kPi}), 4.0 * kPi * 4.0, 1e-13);
  EXPECT_NEAR(rr_workspace_area(1.0, 2.5, {-kPi, -kPi}, {kPi, kPi}), 4.0 * kPi * 2.5, 1e-13);
}

TEST(RrWorkspaceArea, OverlappingBranchesAgreeWithMonteCarlo) {
  // Both elbow branches reach the same points: the regime where the Jacobian formula double counts.
  struct Case {
    double l1, l2;
    Eigen::Vector2d lower, upper;
  };
  for (const Case& c : {Case{4.0, 2.0, {-kThird, -kThird}, {kThird, kThird}},
                        Case{2.0, 3.0, {-0.3, -2.8}, {0.2, 2.0}}, Case{2.0, 2.0, {-1.0, -3.0}, {2.5, 3.0}}}) {
    const double reach = c.l1 + c.l2;
    const MonteCarloEstimate estimate = monte_carlo_area(
        [&](const Eigen::Vector2d& z) { return in_rr_workspace(c.l1, c.l2, c.lower, c.upper, z); },
        {-reach, -reach}, {reach, reach}, 2'000'000);
    EXPECT_NEAR(rr_workspace_area(c.l1, c.l2, c.lower, c.upper), estimate.area, 5.0 * estimate.standard_error)
        << "l = (" << c.l1 << ", " << c.l2 << ")";
  }
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 2 tests.

TEST(RrrWorkspaceArea, BundledArmMatchesFrontier) {
  const double area = oracle_area(symmetric_design({4.0, 2.0, 1.0}));
  EXPECT_NEAR(area, 31.497510351, 1e-9 * 31.497510351);
}

TEST(RrrWorkspaceArea, VanishingLastLinkGivesTheRrArm) {
  // With l3 = e the area is A_2R + c e + O(e^2); Richardson's 2 A(e) - A(2 e) removes the linear term.
  for (const RrrDesign& design :
       {symmetric_design({4.0, 2.0, 0.0}), RrrDesign{{3.0, 2.0, 0.0}, {-0.5, -1.0, -2.0}, {1.2, 2.0, 0.5}}}) {
    const double rr = rr_workspace_area(design.lengths[0], design.lengths[1], design.lower.head<2>(),
                                        design.upper.head<2>());
    auto area_with = [&](double l3) {
      RrrDesign thin = design;
      thin.lengths[2] = l3;
      return oracle_area(thin);
    };
    EXPECT_NEAR(area_with(1e-9), rr, 1e-7 * rr);
    EXPECT_NEAR(2.0 * area_with(1e-7) - area_with(2e-7), rr, 1e-12 * rr);
  }
}

TEST(RrrWorkspaceArea, UnlimitedFirstJointGivesAnAnnulus) {
  // With q1 free the workspace is the annulus rmin <= r <= rmax of |w'| over the (q2, q3) box. For
  // l = (a, 2, 1) with limits +-pi/3, |w'| is largest when folded out (a + 3) and smallest with q2 = q3 =
  // +-pi/3: |a + 2 e^{i pi/3} + e^{2 i pi/3}|^2 = (a + 1/2)^2 + 27/4.
  for (double a : {4.0, 3.0}) {
    RrrDesign design = symmetric_design({a, 2.0, 1.0});
    design.lower[0] = -kPi;
    design.upper[0] = kPi;
    const double expected = kPi * ((a + 3.0) * (a + 3.0) - (a + 0.5) * (a + 0.5) - 6.75);
    EXPECT_NEAR(oracle_area(design), expected, 1e-12 * expected) << "l1 = " << a;
    const std::vector<double> radii = critical_radii(design);
    EXPECT_NEAR(radii.front() * radii.front(), (a + 0.5) * (a + 0.5) + 6.75, 1e-9);
    EXPECT_NEAR(radii.back(), a + 3.0, 1e-9);
  }
}

TEST(RrrWorkspaceArea, FreeJointsGiveTheFullAnnulus) {
  // All joints free: the annulus from max(0, 2 max(l) - sum(l)) to sum(l).
  const Eigen::Vector3d lower = Eigen::Vector3d::Constant(-kPi), upper = Eigen::Vector3d::Constant(kPi);
  EXPECT_NEAR(rrr_workspace_area({4.0, 2.0, 1.0}, lower, upper), 48.0 * kPi, 1e-12 * 48.0 * kPi);
  EXPECT_NEAR(rrr_workspace_area({1.0, 2.0, 1.5}, lower, upper), 20.25 * kPi, 1e-12 * 20.25 * kPi);
}

TEST(RrrWorkspaceArea, AgreesWithPolarGrid) {
  for (const RrrDesign& design :
       {symmetric_design({4.5, 2.2, 1.2}), RrrDesign{{3.0, 2.0, 1.0}, {-0.5, -1.0, -2.0}, {1.2, 2.0, 0.5}},
        RrrDesign{{3.0, 2.0, 1.0}, {0.0, -kThird, -kThird}, {0.3, kThird, kThird}}}) {
    const GridEstimate estimate = polar_grid_area(design);
    std::printf("grid %.12g +- %.2g, oracle %.12g\n", estimate.area, estimate.error_bar, oracle_area(design));
    EXPECT_NEAR(oracle_area(design), estimate.area, estimate.error_bar)
        << "l = " << design.lengths.transpose() << ", lower = " << design.lower.transpose();
    EXPECT_LT(estimate.error_bar, 1e-6 * estimate.area);
  }
}

TEST(RrrWorkspaceArea, PrintsTheDesignAreas) {
  for (const Eigen::Vector3d& lengths :
       {Eigen::Vector3d(4.0, 2.0, 1.0), Eigen::Vector3d(3.0, 2.0, 1.0), Eigen::Vector3d(4.5, 2.2, 1.2),
        Eigen::Vector3d(5.0, 2.5, 1.5), Eigen::Vector3d(5.0, 2.0, 1.0)}) {
    const double area = oracle_area(symmetric_design(lengths));
    std::printf("RRR l = (%g, %g, %g), joints in [-pi/3, pi/3]: area %.12g\n", lengths[0], lengths[1],
                lengths[2], area);
    EXPECT_GT(area, 0.0);
  }
}

}  // namespace
}  // namespace frontier::testing
