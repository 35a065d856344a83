// Implementation of the independent area oracles declared in area_oracles.hpp: exact boundary sums for
// intersections of annuli, closed forms for the 2R arm and exact-integrand polar quadrature for the RRR arm.
#include "area_oracles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

namespace frontier::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// ---------------------------------------------------------------------------------------------------------
// Angles and circles shared by the oracles.

// The representative of `angle` in [0, 2 pi).
double wrap_positive(double angle) {
  double wrapped = std::fmod(angle, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  return wrapped >= kTwoPi ? 0.0 : wrapped;
}

// Whether `angle` (mod 2 pi) lies in [lower, upper]; a range of 2 pi or more is the whole circle.
bool angle_in_range(double angle, double lower, double upper) {
  if (upper - lower >= kTwoPi) return true;
  return wrap_positive(angle - lower) <= upper - lower;
}

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

// Whether two circles coincide up to rounding relative to their size.
bool same_circle(const Circle& a, const Circle& b) {
  const double scale = std::max({1.0, a.radius, b.radius, a.centre.norm(), b.centre.norm()});
  const double tol = 64.0 * std::numeric_limits<double>::epsilon() * scale;
  return (a.centre - b.centre).norm() <= tol && std::abs(a.radius - b.radius) <= tol;
}

// Height of a triangle with sides (base, s1, s2) over `base`, by Kahan's rounding-stable form of Heron's
// formula. The naive acos of the law of cosines loses half the digits when the triangle is thin (a small
// circle far from the other's centre), and thin triangles are exactly the near-tangent cuts that matter.
double triangle_height(double base, double s1, double s2) {
  std::array<double, 3> sides = {base, s1, s2};
  std::sort(sides.begin(), sides.end(), std::greater<double>());
  const double a = sides[0], b = sides[1], c = sides[2];
  const double product = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return 0.5 * std::sqrt(std::max(product, 0.0)) / base;
}

// Angles (as seen from a's centre) of the points where circles a and b cross; none for tangent, nested,
// disjoint or concentric circles, which have no crossing that could cut an arc of positive length.
std::vector<double> crossing_angles(const Circle& a, const Circle& b) {
  const Eigen::Vector2d delta = b.centre - a.centre;
  const double d = delta.norm();
  if (d == 0.0 || d >= a.radius + b.radius || d <= std::abs(a.radius - b.radius)) return {};
  // The crossing point, a's centre and b's centre form a triangle; along and across the centre line:
  const double along = (d * d + a.radius * a.radius - b.radius * b.radius) / (2.0 * d);
  const double half = std::atan2(triangle_height(d, a.radius, b.radius), along);
  const double base = std::atan2(delta.y(), delta.x());
  return {base - half, base + half};
}

// The points where circles a and b cross (see crossing_angles).
std::vector<Eigen::Vector2d> crossing_points(const Circle& a, const Circle& b) {
  std::vector<Eigen::Vector2d> points;
  for (double angle : crossing_angles(a, b)) {
    points.push_back(a.centre + a.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return points;
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 1: intersection of annuli by Green's theorem on its boundary arcs.

// A circle bounding the intersection; `hole` marks an inner circle, whose outside is the allowed side.
struct BoundaryCircle {
  Circle circle;
  bool hole;
};

// The boundary circles of the annuli with duplicates merged, or nothing if the intersection has area 0
// (an empty annulus, or an inner circle equal to an outer one, which leaves only that circle).
std::optional<std::vector<BoundaryCircle>> boundary_circles(const std::vector<Annulus>& annuli) {
  if (annuli.empty()) return std::nullopt;
  std::vector<BoundaryCircle> circles;
  for (const Annulus& annulus : annuli) {
    if (annulus.outer <= 0.0 || annulus.inner > annulus.outer) return std::nullopt;
    circles.push_back({{annulus.centre, annulus.outer}, false});
    if (annulus.inner > 0.0) circles.push_back({{annulus.centre, annulus.inner}, true});
  }
  std::vector<BoundaryCircle> unique;
  for (const BoundaryCircle& candidate : circles) {
    const auto twin = std::find_if(unique.begin(), unique.end(), [&](const BoundaryCircle& kept) {
      return same_circle(kept.circle, candidate.circle);
    });
    if (twin == unique.end()) {
      unique.push_back(candidate);
    } else if (twin->hole != candidate.hole) {
      return std::nullopt;
    }
  }
  return unique;
}

// Whether `point` satisfies every boundary circle's constraint except circle `skip` (the point's own).
bool inside_all_but(const std::vector<BoundaryCircle>& circles, std::size_t skip,
                    const Eigen::Vector2d& point) {
  for (std::size_t k = 0; k < circles.size(); ++k) {
    if (k == skip) continue;
    const double distance = (point - circles[k].circle.centre).norm();
    const bool inside =
        circles[k].hole ? distance >= circles[k].circle.radius : distance <= circles[k].circle.radius;
    if (!inside) return false;
  }
  return true;
}

// Contributions of one circle's boundary arcs: signed area (Green's theorem, about `origin`) and length.
struct ArcSums {
  double area = 0.0;
  double length = 0.0;
};

// Integral of (x dy - y dx) / 2 counter-clockwise along the arc [from, to] of `circle`, with coordinates
// relative to `origin` (any origin gives the same closed-boundary total; a local one limits cancellation).
double green_arc_integral(const Circle& circle, const Eigen::Vector2d& origin, double from, double to) {
  const Eigen::Vector2d c = circle.centre - origin;
  const double r = circle.radius;
  return 0.5 * (r * r * (to - from) + r * c.x() * (std::sin(to) - std::sin(from)) -
                r * c.y() * (std::cos(to) - std::cos(from)));
}

// The arcs [cuts[k], cuts[k+1]] of circle `index` (cut by every other circle), with the whole circle as
// one arc when nothing cuts it.
std::vector<std::pair<double, double>> circle_arcs(const std::vector<BoundaryCircle>& circles,
                                                   std::size_t index) {
  std::vector<double> cuts;
  for (std::size_t k = 0; k < circles.size(); ++k) {
    if (k == index) continue;
    for (double angle : crossing_angles(circles[index].circle, circles[k].circle)) {
      cuts.push_back(wrap_positive(angle));
    }
  }
  if (cuts.empty()) return {{0.0, kTwoPi}};
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> arcs;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) arcs.emplace_back(cuts[k], cuts[k + 1]);
  arcs.emplace_back(cuts.back(), cuts.front() + kTwoPi);
  return arcs;
}

// Whether the arc [from, to] of circle `index` bounds the intersection. An uncut circle can touch another
// circle at one point, so it is judged by a majority of three points, at most one of which is that point.
bool arc_on_boundary(const std::vector<BoundaryCircle>& circles, std::size_t index, double from, double to) {
  const Circle& circle = circles[index].circle;
  auto point_at = [&](double angle) {
    return Eigen::Vector2d(circle.centre + circle.radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  };
  if (to - from < kTwoPi) return inside_all_but(circles, index, point_at(0.5 * (from + to)));
  int votes = 0;
  for (double angle : {0.3, 0.3 + kTwoPi / 3.0, 0.3 + 2.0 * kTwoPi / 3.0}) {
    votes += inside_all_but(circles, index, point_at(angle)) ? 1 : 0;
  }
  return votes >= 2;
}

ArcSums boundary_sums(const std::vector<Annulus>& annuli) {
  ArcSums sums;
  const auto circles = boundary_circles(annuli);
  if (!circles) return sums;
  const Eigen::Vector2d origin = annuli.front().centre;
  for (std::size_t index = 0; index < circles->size(); ++index) {
    const BoundaryCircle& boundary = (*circles)[index];
    for (const auto& [from, to] : circle_arcs(*circles, index)) {
      if (!arc_on_boundary(*circles, index, from, to)) continue;
      // Holes are traversed clockwise, so their Green integral enters negated.
      const double integral = green_arc_integral(boundary.circle, origin, from, to);
      sums.area += boundary.hole ? -integral : integral;
      sums.length += boundary.circle.radius * (to - from);
    }
  }
  return sums;
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 3: closed form for the 2R arm.

// The 2R arm's geometry in the variable t = |q2| in [0, pi] (see rr_workspace_area in the header).
struct RrArm {
  double l1, l2;
  Eigen::Vector2d lower, upper;
  double sweep;  // width of the q1 range, capped at 2 pi
};

// phi(t) = arg(l1 + l2 e^{it}) for t in [0, pi], with its limit pi/2 at t = pi when l1 == l2.
double rr_phi(const RrArm& arm, double t) {
  if (arm.l1 == arm.l2) return 0.5 * t;
  return std::atan2(arm.l2 * std::sin(t), arm.l1 + arm.l2 * std::cos(t));
}

// An antiderivative of sin(t) phi(t) on [0, pi]: by parts, -cos(t) phi(t) + integral of cos(t) phi'(t),
// where cos(t) phi'(t) = cos(t) (l2^2 + l1 l2 cos t) / (A + B cos t) = cos(t)/2 + q + s / (A + B cos t).
double rr_sin_phi_antiderivative(const RrArm& arm, double t) {
  const double a = arm.l1 * arm.l1 + arm.l2 * arm.l2;
  const double q = (arm.l2 * arm.l2 - arm.l1 * arm.l1) / (4.0 * arm.l1 * arm.l2);
  const double s = -a * q;
  double value = -std::cos(t) * rr_phi(arm, t) + 0.5 * std::sin(t) + q * t;
  if (arm.l1 != arm.l2) {
    // Integral of dt / (A + B cos t) with A - B = (l1 - l2)^2 and A + B = (l1 + l2)^2, written with atan2
    // so that it stays finite at t = pi.
    const double diff = std::abs(arm.l1 - arm.l2), sum = arm.l1 + arm.l2;
    const double integral =
        2.0 / (diff * sum) * std::atan2(diff * std::sin(0.5 * t), sum * std::cos(0.5 * t));
    value += s * integral;
  }
  return value;
}

// The t in [0, pi] where m(t) may change form: 0, pi, the |limits| of q2 and the solutions of
// phi(t) = c for c = w1/2 and pi - w1/2 (sin(t - c) = (l1/l2) sin c; spurious roots only add cuts).
std::vector<double> rr_breakpoints(const RrArm& arm) {
  std::vector<double> cuts = {0.0, kPi};
  for (double limit : {arm.lower.y(), arm.upper.y()}) {
    const double wrapped = wrap_positive(limit);
    cuts.push_back(wrapped <= kPi ? wrapped : kTwoPi - wrapped);
  }
  for (double c : {0.5 * arm.sweep, kPi - 0.5 * arm.sweep}) {
    const double k = arm.l1 / arm.l2 * std::sin(c);
    if (std::abs(k) > 1.0) continue;
    for (double t : {c + std::asin(k), c + kPi - std::asin(k)}) {
      const double wrapped = wrap_positive(t);
      if (wrapped <= kPi) cuts.push_back(wrapped);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

// The integral of l1 l2 sin(t) m(t) over [t0, t1], where m(t) = alpha + beta phi(t) takes the form it has
// at the midpoint (the breakpoints guarantee one form per piece).
double rr_piece_area(const RrArm& arm, double t0, double t1) {
  const double mid = 0.5 * (t0 + t1);
  const bool plus = angle_in_range(mid, arm.lower.y(), arm.upper.y());
  const bool minus = angle_in_range(-mid, arm.lower.y(), arm.upper.y());
  if (!plus && !minus) return 0.0;
  double alpha = arm.sweep, beta = 0.0;
  if (plus && minus) {
    // Two arcs of width w1 whose starts are 2 phi apart: the gaps between them are 2 phi and 2 pi - 2 phi.
    const double gap = 2.0 * rr_phi(arm, mid);
    alpha = 0.0;
    if (gap < arm.sweep) {
      beta += 2.0;
    } else {
      alpha += arm.sweep;
    }
    if (kTwoPi - gap < arm.sweep) {
      alpha += kTwoPi;
      beta -= 2.0;
    } else {
      alpha += arm.sweep;
    }
  }
  const double sin_integral = std::cos(t0) - std::cos(t1);
  const double sin_phi_integral = rr_sin_phi_antiderivative(arm, t1) - rr_sin_phi_antiderivative(arm, t0);
  return arm.l1 * arm.l2 * (alpha * sin_integral + beta * sin_phi_integral);
}

// ---------------------------------------------------------------------------------------------------------
// Oracle 2: the RRR arm by polar integration of the exact angle sets of the offset 2R sub-arm W'.

// 16-point Gauss-Legendre rule on [-1, 1]: nodes by Newton's method on std::legendre.
struct GaussLegendre {
  static constexpr unsigned kOrder = 16;
  std::array<double, kOrder> nodes{}, weights{};
  GaussLegendre() {
    for (unsigned i = 0; i < kOrder; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (kOrder + 0.5));  // standard starting guess
      double derivative = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        const double p = std::legendre(kOrder, x), p_lower = std::legendre(kOrder - 1, x);
        derivative = kOrder * (x * p - p_lower) / (x * x - 1.0);
        const double step = p / derivative;
        x -= step;
        if (std::abs(step) < 1e-17) break;
      }
      const double p_lower = std::legendre(kOrder - 1, x), p = std::legendre(kOrder, x);
      derivative = kOrder * (x * p - p_lower) / (x * x - 1.0);
      nodes[i] = x;
      weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
  }
};

const GaussLegendre& gauss_legendre() {
  static const GaussLegendre rule;
  return rule;
}

// The RRR arm and everything the integration derives from it once.
struct RrrProblem {
  Eigen::Vector3d lengths, lower, upper;
  double sweep;                 // width of the q1 range, capped at 2 pi
  std::vector<Circle> circles;  // candidate circles containing the boundary of W'
};

// Radius of the sub-arm l2 + l3 e^{i q3}.
double forearm_radius(const Eigen::Vector3d& l, double q3) {
  return std::sqrt(l[1] * l[1] + l[2] * l[2] + 2.0 * l[1] * l[2] * std::cos(q3));
}

// Circles containing the boundary of W' = l1 + {e^{i q2} (l2 + l3 e^{i q3})}: the images of the edges of
// the joint box (q3 at a limit: circles about (l1, 0); q2 at a limit: circles of radius l3 about
// l1 + l2 e^{i q2}) and of the singular set q3 in {0, pi}. Extra circles only add harmless cuts.
std::vector<Circle> wprime_candidate_circles(const RrrProblem& problem) {
  const Eigen::Vector3d& l = problem.lengths;
  const Eigen::Vector2d shoulder(l[0], 0.0);
  std::vector<Circle> candidates;
  for (double radius : {forearm_radius(l, problem.lower[2]), forearm_radius(l, problem.upper[2]), l[1] + l[2],
                        std::abs(l[1] - l[2])}) {
    candidates.push_back({shoulder, radius});
  }
  if (problem.upper[1] - problem.lower[1] < kTwoPi) {
    for (double q2 : {problem.lower[1], problem.upper[1]}) {
      candidates.push_back({shoulder + l[1] * Eigen::Vector2d(std::cos(q2), std::sin(q2)), l[2]});
    }
  }
  std::vector<Circle> unique;
  for (const Circle& candidate : candidates) {
    if (candidate.radius <= 0.0) continue;
    const bool seen = std::any_of(unique.begin(), unique.end(),
                                  [&](const Circle& kept) { return same_circle(kept, candidate); });
    if (!seen) unique.push_back(candidate);
  }
  return unique;
}

// Closed-form membership of z in W': q3 from the law of cosines, then the q2 that the angle of z - l1
// requires must lie in its range.
bool in_wprime(const RrrProblem& problem, const Eigen::Vector2d& z) {
  const Eigen::Vector3d& l = problem.lengths;
  const Eigen::Vector2d u = z - Eigen::Vector2d(l[0], 0.0);
  const double cos_q3 = (u.squaredNorm() - l[1] * l[1] - l[2] * l[2]) / (2.0 * l[1] * l[2]);
  if (std::abs(cos_q3) > 1.0) return false;
  const double magnitude = std::acos(cos_q3);
  for (double q3 : {magnitude, -magnitude}) {
    if (!angle_in_range(q3, problem.lower[2], problem.upper[2])) continue;
    const double forearm_angle = std::atan2(l[2] * std::sin(q3), l[1] + l[2] * std::cos(q3));
    const double q2 = std::atan2(u.y(), u.x()) - forearm_angle;
    if (angle_in_range(q2, problem.lower[1], problem.upper[1])) return true;
  }
  return false;
}

// The angle set A(r) of W' at one radius, as the lengths of its intervals and of the gaps between them.
struct AngleSet {
  bool full = false;
  std::vector<double> lengths, gaps;
};

// Angles at which the circle |z| = r crosses the candidate circles, sorted in [0, 2 pi).
std::vector<double> radius_cuts(const RrrProblem& problem, double r) {
  std::vector<double> cuts;
  const Circle level{Eigen::Vector2d::Zero(), r};
  for (const Circle& circle : problem.circles) {
    for (double angle : crossing_angles(level, circle)) cuts.push_back(wrap_positive(angle));
  }
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

// A(r) from the cuts: each arc between cuts is in or out as a whole (its midpoint decides), and adjacent
// "in" arcs merge into one interval.
AngleSet angle_set(const RrrProblem& problem, double r) {
  AngleSet set;
  const std::vector<double> cuts = radius_cuts(problem, r);
  if (cuts.empty()) {
    set.full = in_wprime(problem, Eigen::Vector2d(r, 0.0));
    return set;
  }
  const std::size_t n = cuts.size();
  std::vector<bool> inside(n);
  std::vector<double> widths(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double from = cuts[k], to = k + 1 < n ? cuts[k + 1] : cuts[0] + kTwoPi;
    const double mid = 0.5 * (from + to);
    widths[k] = to - from;
    inside[k] = in_wprime(problem, r * Eigen::Vector2d(std::cos(mid), std::sin(mid)));
  }
  // Walk once round the circle starting at an "in" arc that follows an "out" arc, so every run of
  // intervals and gaps is seen whole.
  std::size_t start = n;
  for (std::size_t k = 0; k < n && start == n; ++k) {
    if (inside[k] && !inside[(k + n - 1) % n]) start = k;
  }
  if (start == n) {
    set.full = inside[0];
    return set;
  }
  bool previous_inside = false;
  for (std::size_t step = 0; step < n; ++step) {
    const std::size_t k = (start + step) % n;
    std::vector<double>& runs = inside[k] ? set.lengths : set.gaps;
    if (step == 0 || inside[k] != previous_inside) runs.push_back(0.0);
    runs.back() += widths[k];
    previous_inside = inside[k];
  }
  return set;
}

// |A(r) (+) [lower_1, upper_1]|: each interval grows by the sweep into the gap after it.
double swept_measure(const AngleSet& set, double sweep) {
  if (set.full) return kTwoPi;
  if (set.lengths.empty()) return 0.0;
  double measure = std::accumulate(set.lengths.begin(), set.lengths.end(), 0.0);
  for (double gap : set.gaps) measure += std::min(gap, sweep);
  return measure;
}

// The radii where the integrand r |A(r) (+) I1| can fail to be smooth for geometric reasons: tangencies
// of |z| = r with a candidate circle and crossings of two candidate circles.
std::vector<double> geometric_breakpoints(const RrrProblem& problem) {
  std::vector<double> radii = {0.0};
  for (std::size_t i = 0; i < problem.circles.size(); ++i) {
    const Circle& a = problem.circles[i];
    radii.push_back(a.centre.norm() + a.radius);
    radii.push_back(std::abs(a.centre.norm() - a.radius));
    for (std::size_t j = i + 1; j < problem.circles.size(); ++j) {
      for (const Eigen::Vector2d& point : crossing_points(a, problem.circles[j]))
        radii.push_back(point.norm());
    }
  }
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  return radii;
}

// The gaps of A(r), sorted, less the sweep: their sign changes are the kinks of the swept measure.
std::vector<double> gap_excess(const RrrProblem& problem, double r) {
  AngleSet set = angle_set(problem, r);
  if (set.full) return {};
  std::sort(set.gaps.begin(), set.gaps.end());
  for (double& gap : set.gaps) gap -= problem.sweep;
  return set.gaps;
}

// Bisection for the radius in [lo, hi] where sorted gap number `index` equals the sweep.
double bisect_kink(const RrrProblem& problem, std::size_t index, double lo, double hi, bool lo_positive) {
  for (int iteration = 0; iteration < 200 && hi - lo > 0.0; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    const std::vector<double> excess = gap_excess(problem, mid);
    if (excess.size() <= index) break;
    ((excess[index] > 0.0) == lo_positive ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The radius for parameter u in [0, pi/2] of a piece [r0, r1]: r = r0 + (r1 - r0) sin^2 u, which turns
// square-root behaviour at either end into smooth behaviour in u.
double piece_radius(double r0, double r1, double u) {
  const double s = std::sin(u);
  return r0 + (r1 - r0) * s * s;
}

// Kinks inside (r0, r1): sign changes of the sorted gap excesses on a sample grid, refined by bisection.
std::vector<double> kinks_in_piece(const RrrProblem& problem, double r0, double r1) {
  constexpr int kSamples = 48;
  std::vector<double> kinks;
  double previous_r = 0.0;
  std::vector<double> previous;
  for (int k = 0; k < kSamples; ++k) {
    const double r = piece_radius(r0, r1, 0.5 * kPi * (k + 0.5) / kSamples);
    const std::vector<double> excess = gap_excess(problem, r);
    if (k > 0 && excess.size() == previous.size()) {
      for (std::size_t i = 0; i < excess.size(); ++i) {
        if ((excess[i] > 0.0) != (previous[i] > 0.0)) {
          kinks.push_back(bisect_kink(problem, i, previous_r, r, previous[i] > 0.0));
        }
      }
    }
    previous = excess;
    previous_r = r;
  }
  std::sort(kinks.begin(), kinks.end());
  return kinks;
}

// The integrand in u of one smooth piece [r0, r1]: r |A(r) (+) I1| dr/du.
double piece_integrand(const RrrProblem& problem, double r0, double r1, double u) {
  const double r = piece_radius(r0, r1, u);
  return r * swept_measure(angle_set(problem, r), problem.sweep) * (r1 - r0) * std::sin(2.0 * u);
}

double gauss_legendre_piece(const RrrProblem& problem, double r0, double r1, double u0, double u1) {
  const GaussLegendre& rule = gauss_legendre();
  const double half = 0.5 * (u1 - u0), mid = 0.5 * (u0 + u1);
  double sum = 0.0;
  for (unsigned i = 0; i < GaussLegendre::kOrder; ++i) {
    sum += rule.weights[i] * piece_integrand(problem, r0, r1, mid + half * rule.nodes[i]);
  }
  return half * sum;
}

// Adaptive bisection in u until the halves agree with the whole to the absolute tolerance. The tolerance is
// not halved for the halves: |whole - halves| grossly overestimates the error of the halves for a 16-point
// rule, and halving would chase rounding noise. The depth limit bounds the work near a missed kink.
double adaptive_piece(const RrrProblem& problem, double r0, double r1, double u0, double u1, double whole,
                      double tolerance, int depth) {
  constexpr int kMaxDepth = 18;
  const double mid = 0.5 * (u0 + u1);
  const double left = gauss_legendre_piece(problem, r0, r1, u0, mid);
  const double right = gauss_legendre_piece(problem, r0, r1, mid, u1);
  if (std::abs(left + right - whole) <= tolerance || depth >= kMaxDepth) return left + right;
  return adaptive_piece(problem, r0, r1, u0, mid, left, tolerance, depth + 1) +
         adaptive_piece(problem, r0, r1, mid, u1, right, tolerance, depth + 1);
}

double integrate_piece(const RrrProblem& problem, double r0, double r1, double tolerance) {
  const double upper_u = 0.5 * kPi;
  const double whole = gauss_legendre_piece(problem, r0, r1, 0.0, upper_u);
  return adaptive_piece(problem, r0, r1, 0.0, upper_u, whole, tolerance, 0);
}

// ---------------------------------------------------------------------------------------------------------

}  // namespace

double annuli_intersection_area(const std::vector<Annulus>& annuli) { return boundary_sums(annuli).area; }

double annuli_intersection_perimeter(const std::vector<Annulus>& annuli) {
  return boundary_sums(annuli).length;
}

double rr_workspace_area(double l1, double l2, const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  const RrArm arm{l1, l2, lower, upper, std::min(upper.x() - lower.x(), kTwoPi)};
  if (arm.sweep <= 0.0 || upper.y() < lower.y()) return 0.0;
  const std::vector<double> cuts = rr_breakpoints(arm);
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) area += rr_piece_area(arm, cuts[k], cuts[k + 1]);
  return area;
}

double rrr_workspace_area(const Eigen::Vector3d& lengths, const Eigen::Vector3d& lower,
                          const Eigen::Vector3d& upper) {
  RrrProblem problem{lengths, lower, upper, std::min(upper[0] - lower[0], kTwoPi), {}};
  if (problem.sweep < 0.0 || (upper - lower).minCoeff() < 0.0) return 0.0;
  problem.circles = wprime_candidate_circles(problem);
  const std::vector<double> radii = geometric_breakpoints(problem);
  const double scale = radii.back() * radii.back();
  const double tolerance = 1e-15 * scale;
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < radii.size(); ++k) {
    std::vector<double> cuts = kinks_in_piece(problem, radii[k], radii[k + 1]);
    cuts.insert(cuts.begin(), radii[k]);
    cuts.push_back(radii[k + 1]);
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      area += integrate_piece(problem, cuts[j], cuts[j + 1], tolerance);
    }
  }
  return area;
}

}  // namespace frontier::testing
