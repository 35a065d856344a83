// A curve as the planar analysis sees it: its polyline, the arithmetic of its parameter, its folds and the
// cuts found for it; and the two steps that make the polyline (planar_workspace.hpp, steps 1 and 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "frontier/planar_workspace.hpp"
#include "planar/plane.hpp"

namespace frontier::planar {

struct Track {
  const PlanarCurve* curve = nullptr;
  int index = 0;
  double L = 0;
  bool closed = false;
  std::vector<double> s;    // polyline parameters, s.front() = 0, s.back() = L
  std::vector<Vec> p;       // points at s
  std::vector<double> dev;  // per segment: distance of the curve's midpoint from the chord
  PlaneBox box;
  bool degenerate = false;
  double max_speed = 0;
  std::vector<double> folds;
  std::vector<Vec> fold_points;  // at(folds)
  std::vector<double> cuts;

  // A parameter into the curve's range: modulo the length for a closed curve, clamped for an open one.
  double wrap(double t) const {
    if (!closed) return std::clamp(t, 0.0, L);
    double r = std::fmod(t, L);
    if (r < 0) r += L;
    return r >= L ? 0.0 : r;
  }
  Vec at(double t) const { return curve->point(wrap(t)); }
  Vec d(double t) const { return curve->derivative(wrap(t)); }
  double parameter_distance(double a, double b) const {
    double x = std::fabs(a - b);
    if (closed) {
      x = std::fmod(x, L);
      x = std::min(x, L - x);
    }
    return x;
  }
  bool is_open_end(const Vec& x, double tolerance) const {
    return !closed && (std::min((x - p.front()).norm(), (x - p.back()).norm()) <= tolerance);
  }
  // Whether a fold of the curve lies within `tolerance` of x.
  bool near_fold(const Vec& x, double tolerance) const {
    for (const Vec& f : fold_points)
      if ((f - x).norm() <= tolerance) return true;
    return false;
  }
  std::string name() const {
    return "curve #" + std::to_string(index) + " (id " + std::to_string(curve->id) + ")";
  }
};

// Gauss-Newton for the closest point of a curve to x, t in [lo, hi] (unwrapped). The rate is the distance
// times the curvature: fast for the nearby points it is used on. It stops when the distance no longer
// decreases, which is where the rounding of the curve's evaluation (for a branch, of its arclength inversion)
// takes over.
double refine_closest(const Track& track, const Vec& x, double t, double lo, double hi);

// Step 1: the polyline. Uniform samples, then bisection where the curve's midpoint is farther than `flat`
// from the chord, which also records that distance for the candidate boxes of step 3.
void refine_polyline(Track& track, double flat, int max_depth);

// Step 2: folds, where the curve turns back in the plane, located to rounding and made polyline vertices.
void find_folds(Track& track, double fold_speed);

}  // namespace frontier::planar
