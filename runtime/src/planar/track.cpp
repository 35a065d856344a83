// The polyline of each curve and its folds: steps 1 and 2 of planar_workspace.hpp.
#include "planar/track.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "numerics/golden_section.hpp"

namespace frontier::planar {

double refine_closest(const Track& track, const Vec& x, double t, double lo, double hi) {
  double distance = (track.at(t) - x).norm();
  for (int it = 0; it < kNewtonIterations && distance > 0; ++it) {
    const Vec d = track.d(t);
    const double dd = d.squaredNorm();
    if (!(dd > 0)) break;
    // Near a fold the full step can overshoot (the distance is quartic there in the parameter): halve it.
    const double step = (track.at(t) - x).dot(d) / dd;
    double t_new = t, distance_new = distance;
    for (double factor = 1.0; factor > 1e-3; factor *= 0.5) {
      t_new = std::clamp(t - factor * step, lo, hi);
      distance_new = (track.at(t_new) - x).norm();
      if (distance_new < distance) break;
    }
    if (!(distance_new < distance)) break;
    const bool small_step = std::fabs(t_new - t) <= 1e-13 * track.L;
    t = t_new;
    distance = distance_new;
    if (small_step) break;
  }
  return t;
}

void refine_polyline(Track& track, double flat, int max_depth) {
  std::vector<double> s{track.s.front()};
  std::vector<Vec> p{track.p.front()};
  std::vector<double> dev;
  struct Pending {
    double s0, s1;
    Vec p0, p1;
    int depth;
  };
  for (std::size_t i = 0; i + 1 < track.s.size(); ++i) {
    std::vector<Pending> stack{{track.s[i], track.s[i + 1], track.p[i], track.p[i + 1], 0}};
    while (!stack.empty()) {
      const Pending seg = stack.back();
      stack.pop_back();
      const double sm = 0.5 * (seg.s0 + seg.s1);
      const Vec pm = track.curve->point(sm);
      if (!pm.allFinite()) {
        throw std::invalid_argument("analyse_planar_workspace: " + track.name() +
                                    " is not finite at s = " + number(sm));
      }
      const double deviation = segment_distance(pm, seg.p0, seg.p1).first;
      if (deviation > flat && seg.depth < max_depth) {
        // The right half goes on the stack first so that the left half is emitted first.
        stack.push_back({sm, seg.s1, pm, seg.p1, seg.depth + 1});
        stack.push_back({seg.s0, sm, seg.p0, pm, seg.depth + 1});
      } else {
        s.push_back(seg.s1);
        p.push_back(seg.p1);
        dev.push_back(deviation);
      }
    }
  }
  track.s = std::move(s);
  track.p = std::move(p);
  track.dev = std::move(dev);
}

// Step 2: folds, where the curve turns back in the plane: its plane velocity reverses (d_i . d_i+1 < 0
// between samples, or vanishes at a sample between two that point opposite ways). Each is located by
// golden-section search for the minimum of the plane speed, which is V-shaped at a fold (it vanishes
// linearly), so the search converges to the fold's parameter to rounding; a sharp but regular turn has a
// speed minimum well above `fold_speed` times the curve's largest speed and is not a fold.
void find_folds(Track& track, double fold_speed) {
  const std::size_t n = track.s.size();
  std::vector<Vec> d(n);
  track.max_speed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = track.curve->derivative(track.s[i]);
    track.max_speed = std::max(track.max_speed, d[i].norm());
  }
  const double threshold = fold_speed * track.max_speed;
  std::vector<std::pair<double, double>> brackets;
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (d[i].dot(d[i + 1]) < 0) brackets.emplace_back(track.s[i], track.s[i + 1]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (d[i].norm() > threshold) continue;
    if (i > 0 && d[i - 1].dot(d[i + 1]) < 0) brackets.emplace_back(track.s[i - 1], track.s[i + 1]);
    if (i == 0 && track.closed && d[n - 2].dot(d[1]) < 0)
      brackets.emplace_back(track.s[n - 2] - track.L, track.s[1]);
  }
  auto f = [&](double t) { return track.curve->derivative(track.wrap(t)).norm(); };
  numerics::GoldenSection search;
  search.max_iterations = 200;
  search.width = 1e-15;
  search.reference = track.L;
  search.relative = false;
  search.ties_left = true;
  for (auto [a, b] : brackets) {
    const double t = track.wrap(numerics::golden_section_minimum(f, a, b, search));
    if (f(t) > threshold) continue;
    if (!track.closed && (t <= kSameParameter * track.L || t >= (1 - kSameParameter) * track.L)) continue;
    bool seen = false;
    for (double g : track.folds) seen = seen || track.parameter_distance(g, t) <= kSameParameter * track.L;
    if (!seen) track.folds.push_back(t);
  }
  std::sort(track.folds.begin(), track.folds.end());
  // Folds become polyline vertices: a chord across a fold cuts off the turning point (its midpoint can lie on
  // the chord, so the flatness test does not see it), and the two ways of the arc must be separate segments
  // for the point projections of step 4.
  for (double t : track.folds) {
    const auto it = std::upper_bound(track.s.begin(), track.s.end(), t);
    if (it == track.s.begin() || it == track.s.end()) continue;
    const std::size_t i = static_cast<std::size_t>(it - track.s.begin());  // t in (s[i - 1], s[i])
    if (t - track.s[i - 1] <= kSameParameter * track.L || track.s[i] - t <= kSameParameter * track.L)
      continue;
    const Vec p = track.curve->point(t);
    auto deviation = [&](double a, const Vec& pa, double b, const Vec& pb) {
      return segment_distance(track.curve->point(0.5 * (a + b)), pa, pb).first;
    };
    const double left = deviation(track.s[i - 1], track.p[i - 1], t, p);
    const double right = deviation(t, p, track.s[i], track.p[i]);
    track.dev[i - 1] = left;
    track.dev.insert(track.dev.begin() + static_cast<std::ptrdiff_t>(i), right);
    track.s.insert(it, t);
    track.p.insert(track.p.begin() + static_cast<std::ptrdiff_t>(i), p);
  }
  for (double t : track.folds) track.fold_points.push_back(track.curve->point(t));
}

}  // namespace frontier::planar
