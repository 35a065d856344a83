// Independent area oracles for Frontier's tests: exact or near-exact workspace areas computed without any
// continuation and without Frontier's code, so that the areas Frontier integrates can be checked against
// something that cannot share its bugs.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace frontier::testing {

// The closed annulus {p : inner <= |p - centre| <= outer}; inner == 0 gives a closed disc.
struct Annulus {
  Eigen::Vector2d centre;
  double inner;
  double outer;
};

// Area of the set of points lying in every annulus (the workspace of a 3-RPR-like platform point).
//
// Method: Green's theorem on the exact boundary. The boundary of the intersection lies on the circles
// bounding the annuli; each circle is cut at its intersections with every other circle, and an arc between
// consecutive cuts is part of the boundary exactly when its midpoint lies in all the other annuli. The
// boundary integral (x dy - y dx) / 2 over a circular arc is in closed form, so the area is a finite sum
// (outer arcs counter-clockwise, inner arcs clockwise). Identical circles are merged first, and an inner
// circle identical to an outer one makes the set a curve of area 0.
//
// Cut angles come from a rounding-stable (Kahan) triangle height, so near-tangent crossings stay accurate.
//
// Accuracy: exact up to rounding. The error is absolute, about 1e-16 * (largest radius)^2 per boundary arc
// (angles are rounded in [0, 2 pi)), so relative to a set of ordinary size it is ~1e-15. Measured: a
// lens to 2.5e-15 relative of its closed form; the 3-RPR example to 3.5e-16 relative of an independent
// tanh-sinh slice integration; rigid motions change the area by ~2e-16 relative; a lens of area 1.5e-9
// between near-tangent circles is off by 2e-16 absolute. Returns 0 for an empty list or an empty annulus
// (inner > outer).
double annuli_intersection_area(const std::vector<Annulus>& annuli);

// Perimeter (total boundary length, holes included) of the same set, from the same boundary arcs.
// Same accuracy as annuli_intersection_area.
double annuli_intersection_perimeter(const std::vector<Annulus>& annuli);

// Area of the workspace of a planar serial RRR arm: end effector
//   l1 e^{i t1} + l2 e^{i t2} + l3 e^{i t3},  t1 = q1, t2 = q1 + q2, t3 = q1 + q2 + q3,
// with each joint q_k in [lower_k, upper_k] (ranges wider than 2*pi are the full circle).
//
// Method: the arm is e^{i q1} * w' with w' in W' = {l1 + l2 e^{i q2} + l3 e^{i (q2 + q3)}}, so in polar
// coordinates the workspace at radius r is the angle set A(r) of W' at radius r, swept by [lower_1,
// upper_1]; area = integral of r * |A(r) (+) [lower_1, upper_1]| dr.
//  * W' (a 2R workspace shifted by l1) is bounded by arcs of a few known circles: q3 at a limit or at a
//    singularity (0, pi) gives circles about (l1, 0); q2 at a limit gives circles of radius l3 about
//    l1 + l2 e^{i q2}. The circle |z| = r is cut where it meets these circles (closed form), and each arc
//    between cuts is tested by a closed-form membership test of its midpoint in W' (law of cosines for q3,
//    then the angle range of q2). This gives A(r) exactly as a union of intervals. The cut angles use a
//    rounding-stable triangle height: the naive acos form loses half the digits for a small circle far
//    from the origin, which for l3 -> 0 dropped whole thin intervals and gave a wrong O(l3) term.
//  * The swept measure is sum(interval lengths) + sum(min(gap, upper_1 - lower_1)) over the gaps of A(r).
//  * The integrand is smooth in r except at radii where |z| = r is tangent to a candidate circle or
//    passes through an intersection of two candidate circles (both in closed form), and at radii where a
//    gap of A(r) equals upper_1 - lower_1 (located by sign changes on a sample grid, then bisection).
//    Between these radii it is integrated with r = a + (b - a) sin^2(u), which removes the square-root
//    behaviour at tangencies, and adaptive 16-point Gauss-Legendre to about 1e-15 of the area scale.
//
// Domain: all lengths > 0 and lower <= upper. Accuracy: ~1e-14 relative. Measured: the unlimited-q1 case
// matches pi (rmax^2 - rmin^2) to 5e-16; Richardson extrapolation of l3 = 1e-7, 2e-7 matches the 2R
// closed form (rr_workspace_area) to 7e-15; the bundled arm l = (4, 2, 1), joints in [-pi/3, pi/3] gives
// 31.4975103501192, Frontier's 31.497510351 to 2.8e-11 (the digits Frontier's value was given with); an
// independent polar grid (sampled angle sets, midpoint rule at two refinements) agrees to 1e-7 relative,
// within its error bar of < 1e-6. A kink missed by the sampling (two gap crossings closer than the sample
// spacing) only slows the adaptive quadrature; the result still meets its tolerance.
double rrr_workspace_area(const Eigen::Vector3d& lengths, const Eigen::Vector3d& lower,
                          const Eigen::Vector3d& upper);

// Area of the workspace of a planar serial 2R arm l1 e^{i q1} + l2 e^{i (q1 + q2)}, q_k in
// [lower_k, upper_k], for lengths l1, l2 > 0 (any limits; ranges wider than 2*pi are the full circle).
//
// Method: closed form. With r^2 = l1^2 + l2^2 + 2 l1 l2 cos t (t in [0, pi]), r dr = -l1 l2 sin t dt and
// the workspace at radius r is one or two arcs of angular width w1 = upper_1 - lower_1 (for q2 = +t and/or
// q2 = -t in range), whose starts differ by 2 phi(t), phi(t) = arg(l1 + l2 e^{it}). So
//   area = l1 l2 * integral over [0, pi] of sin t * m(t) dt,
// where m(t) is w1, or min(w1, 2 phi) + min(w1, 2 pi - 2 phi) when both arcs exist. Splitting [0, pi]
// where m(t) changes form (t at |limits| of q2, and phi(t) = w1 / 2 or pi - w1 / 2, solved in closed form)
// leaves integrals of sin t and sin t * phi(t), which have closed-form antiderivatives.
// Without overlaps this is the familiar (upper_1 - lower_1) l1 l2 (cos lower_2 - cos upper_2).
//
// Accuracy: exact up to rounding (about 1e-15 relative). Measured: the one-to-one case and full joints
// match their closed forms to 1e-14; three overlapping cases (l1 > l2, l1 < l2, l1 == l2) agree with
// 2e6-sample Monte Carlo within 0.6 standard errors (~2e-3 relative).
double rr_workspace_area(double l1, double l2, const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);

}  // namespace frontier::testing
