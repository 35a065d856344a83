// The placement of slice levels (level_placement.hpp): a search over one LevelSearch state, in the four
// steps that place_levels_report's comment lists.
#include "frontier/level_placement.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <locale>
#include <map>
#include <set>
#include <sstream>

namespace frontier {

std::string at_level(double z) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(6);
  s << "z = " << z;
  return s.str();
}

namespace {

// The slices asked for so far (each traced once), the levels chosen, and the placement being built.
struct LevelSearch {
  LevelSearch(const std::function<SliceSummary(double level)>& slice, int wanted, const LevelOptions& given,
              const std::function<void(const std::vector<double>&)>& ahead)
      : slice_at(slice), count(wanted), options(given), prefetch(ahead) {}

  const SliceSummary& at(double z) {
    auto it = cache.find(z);
    if (it == cache.end()) it = cache.emplace(z, slice_at(z)).first;
    return it->second;
  }
  // A slice that is not complete still says whether the level meets the workspace: the extent is found from
  // the loops, and such slices are left out of the levels afterwards.
  bool nonempty(double z) { return at(z).loops > 0; }
  // A slice that did not complete but has loops is kept, wherever it was picked, and noted with the levels at
  // the end: its loops are what was found, and leaving it out would leave its part of the surface out
  // without a word (the caller reports the slice's failure). A failed slice without loops is left out.
  static bool usable(const SliceSummary& s) { return s.ok || s.loops > 0; }
  void note(std::string text) { result.notes.push_back(std::move(text)); }

  const std::function<SliceSummary(double level)>& slice_at;
  const int count;
  const LevelOptions& options;
  const std::function<void(const std::vector<double>&)>& prefetch;
  std::map<double, SliceSummary> cache;
  LevelPlacement result;
  double extent = 0;  // result.hi - result.lo, once found
  std::set<double> chosen;
  std::set<double> bracketed;     // left ends of topology brackets: never split for curvature
  std::set<double> unsplittable;  // left ends of intervals whose midpoint failed
};

constexpr int kWidenings = 12;

// Step 1, first part: [lo, hi] is a guess (for a mechanism, the outputs of random joint samples, which
// rarely reach the extremes): while an end meets the shape, it moves out by growing steps.
void widen(LevelSearch& search, double& lo, double& hi) {
  for (int k = 0; k < kWidenings && search.nonempty(lo); ++k) lo -= 0.25 * (hi - lo);
  for (int k = 0; k < kWidenings && search.nonempty(hi); ++k) hi += 0.25 * (hi - lo);
  if (search.nonempty(lo) || search.nonempty(hi)) {
    search.note("the shape still meets the end levels after widening the range " +
                std::to_string(kWidenings) + " times: it may be unbounded");
  }
  search.result.lo = lo;
  search.result.hi = hi;
}

// Bisection of [e, f] (e's slice empty, f's not, in either order) to the tolerance: the non-empty end.
double bisect_end(LevelSearch& search, double empty, double full, double tol) {
  while (std::fabs(full - empty) > tol) {
    const double m = (empty + full) / 2;
    if (!(m > std::min(empty, full) && m < std::max(empty, full))) break;
    (search.nonempty(m) ? full : empty) = m;
  }
  return full;
}

// Step 1, second part: the lowest and highest non-empty levels, by bisection between an empty end and the
// first (last) non-empty level of an even probe. False when the probe finds no non-empty slice.
bool find_extent(LevelSearch& search, double lo, double hi) {
  double a = lo, b = hi;
  if (!search.nonempty(lo) || !search.nonempty(hi)) {
    const int probes = std::max(search.count, 3);
    std::vector<double> z(static_cast<size_t>(probes));
    for (int k = 0; k < probes; ++k) z[static_cast<size_t>(k)] = lo + (hi - lo) * k / (probes - 1);
    if (search.prefetch) search.prefetch(z);
    int first = -1, last = -1;
    for (int k = 0; k < probes; ++k)
      if (search.nonempty(z[static_cast<size_t>(k)])) {
        if (first < 0) first = k;
        last = k;
      }
    if (first < 0) {
      search.note("no non-empty slice in the probe of " + std::to_string(probes) + " levels");
      return false;
    }
    const double tol = search.options.extent_tolerance * (hi - lo);
    if (first > 0)
      a = bisect_end(search, z[static_cast<size_t>(first - 1)], z[static_cast<size_t>(first)], tol);
    if (last < probes - 1)
      b = bisect_end(search, z[static_cast<size_t>(last + 1)], z[static_cast<size_t>(last)], tol);
  }
  search.result.lo = a;
  search.result.hi = b;
  search.extent = b - a;
  return true;
}

// A level inside an interval, `room` from its neighbours on either side: z itself, or where z's slice does
// not complete, the nearest of z -+ room / 4, z -+ room / 2 whose slice does (noted, and z is `moved`). Any
// point near z serves to split an interval, and a slice that does not complete is mostly one through a
// degenerate configuration, which a small step off avoids.
double near(LevelSearch& search, double z, double room) {
  if (search.at(z).ok) return z;
  for (const double f : {-0.25, 0.25, -0.5, 0.5}) {
    const double y = z + f * room;
    if (search.at(y).ok && search.at(y).loops > 0) {
      search.note("slice at " + at_level(z) + " did not complete: the level at " + at_level(y) +
                  " is taken instead");
      search.result.moved.push_back(z);
      return y;
    }
    search.result.moved.push_back(y);  // tried, and no better: it decides nothing
  }
  return z;  // no point near z does better: z stays (its slice is kept or left out below)
}

// Step 2: an even coarse set over the extent (one level in the middle for a count of one), then the failed
// slices among them left out.
void choose_coarse_set(LevelSearch& search) {
  const double a = search.result.lo, b = search.result.hi, extent = search.extent;
  const int count = search.count;
  if (!(extent > 0) || count == 1) {
    search.chosen.insert(count == 1 ? near(search, (a + b) / 2, extent / 2) : a);
  } else {
    const int n0 = std::min(count, std::max(3, (count + 1) / 2));
    const double spacing = extent / (n0 - 1);
    if (search.prefetch) {
      std::vector<double> coarse;
      for (int k = 0; k < n0; ++k) coarse.push_back(k == 0 ? a : k == n0 - 1 ? b : a + spacing * k);
      search.prefetch(coarse);
    }
    for (int k = 0; k < n0; ++k) {
      search.chosen.insert(k == 0 ? a : k == n0 - 1 ? b : near(search, a + spacing * k, spacing));
    }
  }
  for (auto it = search.chosen.begin(); it != search.chosen.end();) {
    if (!LevelSearch::usable(search.at(*it))) {
      search.note("slice at " + at_level(*it) + " failed: left out");
      it = search.chosen.erase(it);
    } else {
      ++it;
    }
  }
}

// Step 3: a change in the loop count between z0 and z1, bisected; both ends of the bracket become levels.
void bisect_change(LevelSearch& search, double z0, double z1) {
  if (search.chosen.size() + 2 > static_cast<size_t>(search.count)) {
    search.note("no room left to locate the change in the loop count between " + at_level(z0) + " and " +
                at_level(z1));
    return;
  }
  const int c0 = search.at(z0).loops;
  const double tol = search.options.topology_tolerance * search.extent;
  while (z1 - z0 > tol) {
    const double m = (z0 + z1) / 2;
    if (!(m > z0 && m < z1)) break;
    const SliceSummary& s = search.at(m);
    if (!LevelSearch::usable(s)) {
      search.note("slice at " + at_level(m) + " failed while locating a change in the loop count");
      break;
    }
    (s.loops == c0 ? z0 : z1) = m;
  }
  search.chosen.insert(z0);
  search.chosen.insert(z1);
  search.bracketed.insert(z0);
  search.result.topology_changes.push_back({z0, z1});
}

void bisect_changes(LevelSearch& search) {
  const std::vector<double> initial(search.chosen.begin(), search.chosen.end());
  for (size_t k = 0; k + 1 < initial.size(); ++k)
    if (search.at(initial[k]).loops != search.at(initial[k + 1]).loops)
      bisect_change(search, initial[k], initial[k + 1]);
}

// The profile of the surface in two equivalent radii, rho_P = P / 2 pi and rho_A = sqrt(A / pi) (the radius
// of a circle with that perimeter or area), against z; a level's deviation is its distance from the chord of
// its two neighbours in that (z, rho) plane, the sagitta of the profile: what the loft's straight strips cut
// off there, ~ curvature x chord^2 / 8. Equal sagittas mean levels equally spaced along the meridian, which
// near a sphere's pole (rho ~ sqrt of the depth) is much closer than in z. At the two end levels, the
// deviation of their neighbour.
double deviation(LevelSearch& search, const std::vector<double>& z, size_t i) {
  i = std::clamp<size_t>(i, 1, z.size() - 2);
  auto rho_p = [&](size_t k) { return search.at(z[k]).perimeter / (2 * M_PI); };
  auto rho_a = [&](size_t k) { return std::sqrt(std::abs(search.at(z[k]).area) / M_PI); };
  auto sagitta = [&](auto rho) {
    const Eigen::Vector2d p0(z[i - 1], rho(i - 1)), p1(z[i], rho(i)), p2(z[i + 1], rho(i + 1));
    const Eigen::Vector2d chord = p2 - p0, to_middle = p1 - p0;
    const double length = chord.norm();
    return length > 0 ? std::abs(chord.x() * to_middle.y() - chord.y() * to_middle.x()) / length : 0.0;
  };
  return std::max(sagitta(rho_p), sagitta(rho_a));
}

// Step 4: while fewer than `count`, the interval with the largest sum of its two levels' deviations is halved
// (a new level that changes the loop count is bisected as in step 3). False when no interval may be split.
bool split_most_curved(LevelSearch& search) {
  const std::vector<double> z(search.chosen.begin(), search.chosen.end());
  const size_t n = z.size();
  size_t best = n;
  double worst = -1;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double h = z[i + 1] - z[i];
    if (h < search.options.min_spacing * search.extent || search.bracketed.count(z[i]) ||
        search.unsplittable.count(z[i]))
      continue;
    const double indicator = deviation(search, z, i) + deviation(search, z, i + 1);
    if (indicator > worst) worst = indicator, best = i;
  }
  if (best == n) {
    search.note("every interval is at the minimum spacing: " + std::to_string(search.chosen.size()) +
                " levels instead of " + std::to_string(search.count));
    return false;
  }
  const double m = near(search, (z[best] + z[best + 1]) / 2, (z[best + 1] - z[best]) / 2);
  if (!LevelSearch::usable(search.at(m))) {
    search.unsplittable.insert(z[best]);
    search.note("slice at " + at_level(m) + " failed: interval not refined");
    return true;
  }
  search.chosen.insert(m);
  if (search.at(m).loops != search.at(z[best]).loops)
    bisect_change(search, z[best], m);
  else if (search.at(m).loops != search.at(z[best + 1]).loops)
    bisect_change(search, m, z[best + 1]);
  return true;
}

}  // namespace

LevelPlacement place_levels_report(const std::function<SliceSummary(double level)>& slice_at, double lo,
                                   double hi, int count, const LevelOptions& options,
                                   const std::function<void(const std::vector<double>&)>& prefetch) {
  LevelSearch search(slice_at, count, options, prefetch);
  search.result.lo = lo;
  search.result.hi = hi;
  if (!(hi > lo) || count < 1) {
    search.note("empty level range or count < 1");
    return std::move(search.result);
  }
  widen(search, lo, hi);
  if (!find_extent(search, lo, hi)) return std::move(search.result);
  choose_coarse_set(search);
  bisect_changes(search);
  const auto budget = static_cast<size_t>(count);
  while (search.chosen.size() < budget && search.chosen.size() >= 3 && split_most_curved(search)) {
  }
  LevelPlacement& result = search.result;
  result.levels.assign(search.chosen.begin(), search.chosen.end());
  for (double z : result.levels) {
    result.summaries.push_back(search.at(z));
    if (!search.at(z).ok) result.notes.push_back("slice at " + at_level(z) + " is incomplete: kept");
  }
  return std::move(search.result);
}

std::vector<double> place_levels(const std::function<SliceSummary(double level)>& slice_at, double lo,
                                 double hi, int count, const LevelOptions& options) {
  return place_levels_report(slice_at, lo, hi, count, options).levels;
}

}  // namespace frontier
