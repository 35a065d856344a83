// Step 7 of the planar analysis: the outer pieces, oriented with the reachable side on their left, chained
// end to end into closed loops, and the area they enclose by Green's theorem.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "frontier/gauss_legendre.hpp"
#include "planar/analysis.hpp"
#include "planar/faces.hpp"

namespace frontier::planar {
namespace {

// A closed chain whose enclosed area is below this times its perimeter squared encloses nothing (a circle
// has 1 / (4 pi) = 0.08).
constexpr double kEmptyLoop = 1e-8;

// 1/2 integral (x y' - y x') over [a, b] of the curve, coordinates relative to `centre`: adaptive
// Gauss-Legendre that bisects until the halves agree with the whole to `tolerance`.
double green_integral(const Track& track, const Vec& centre, double a, double b, double tolerance, int depth,
                      int& unresolved) {
  auto rule = [&](double lo, double hi) {
    const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    double sum = 0;
    // The nodes in pairs from the middle outwards: -x_k, then +x_k.
    constexpr int kHalf = kGaussLegendrePoints / 2;
    for (int k = 0; k < kHalf; ++k) {
      for (const int node : {kHalf - 1 - k, kHalf + k}) {
        const double t = mid + half * kGaussLegendreNodes[node];
        sum += kGaussLegendreWeights[node] * cross(track.at(t) - centre, track.d(t));
      }
    }
    return 0.5 * half * sum;
  };
  struct Interval {
    double lo, hi, whole;
    int depth;
  };
  double total = 0;
  std::vector<Interval> stack{{a, b, rule(a, b), depth}};
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (iv.lo + iv.hi);
    const double left = rule(iv.lo, mid), right = rule(mid, iv.hi);
    if (std::fabs(left + right - iv.whole) <= tolerance || iv.depth >= 30) {
      if (iv.depth >= 30) ++unresolved;
      total += left + right;
    } else {
      stack.push_back({iv.lo, mid, left, iv.depth + 1});
      stack.push_back({mid, iv.hi, right, iv.depth + 1});
    }
  }
  return total;
}

// The outer pieces that are no duplicates, their integrals, and the state of the chains built from them.
struct LoopBuilder {
  explicit LoopBuilder(PlanarAnalysis& analysis) : state(analysis) {
    const int n = static_cast<int>(state.pieces.size());
    for (int k = 0; k < n; ++k)
      if (state.out.pieces[k].kind == PieceKind::kOuter && state.out.pieces[k].duplicate_of < 0)
        outer.push_back(k);
    used.assign(n, false);
    banned.assign(n, false);
    integral.assign(n, 0.0);
  }

  // A piece's ends in the loop's direction, and the directions at a vertex: leaving it along a piece, and
  // back along the piece that arrives there.
  Vec oriented_begin(int k) const {
    return state.out.pieces[k].reachable_left ? state.out.pieces[k].begin : state.out.pieces[k].end;
  }
  Vec oriented_end(int k) const {
    return state.out.pieces[k].reachable_left ? state.out.pieces[k].end : state.out.pieces[k].begin;
  }
  double rho(int k) const { return leaving_distance(state, state.pieces[k]); }
  Vec outgoing(int k) const {
    return leaving_direction(state.tracks[state.pieces[k].track], state.pieces[k],
                             state.out.pieces[k].reachable_left, rho(k));
  }
  Vec arriving_back(int k) const {
    return leaving_direction(state.tracks[state.pieces[k].track], state.pieces[k],
                             !state.out.pieces[k].reachable_left, rho(k));
  }
  bool available(int k, int first) const { return !(used[k] && k != first) && !banned[k]; }

  PlanarAnalysis& state;
  std::vector<int> outer;
  std::vector<bool> used;
  std::vector<bool> banned;  // dead ends: outer pieces after which no piece goes on
  std::vector<double> integral;
  int unresolved = 0;  // quadrature subintervals that did not reach the tolerance
};

// Green's integral over an outer piece. It starts from every 64th polyline segment (a quarter of a circle at
// the default sampling): 8-point Gauss-Legendre is exact to rounding over such a stretch of a smooth curve,
// and the bisection adds points only where it is not (the patch junctions of a branch).
void integrate_piece(LoopBuilder& loops, int k) {
  const PlanarAnalysis& state = loops.state;
  const PieceData& p = state.pieces[k];
  const Track& track = state.tracks[p.track];
  const double quadrature = state.options.quadrature_tolerance * state.scale * state.scale;
  constexpr std::size_t kStride = 64;
  std::vector<double> nodes;
  for (std::size_t i = 0; i < p.params.size(); i += kStride) nodes.push_back(p.params[i]);
  nodes.push_back(p.params.back());
  for (double b : track.curve->breaks) {
    for (double t : {b, b + track.L}) {
      if (t > p.t0 && t < p.t1 && (track.closed || t == b)) nodes.push_back(t);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    if (nodes[i + 1] > nodes[i]) {
      loops.integral[k] +=
          green_integral(track, state.centre, nodes[i], nodes[i + 1], quadrature, 0, loops.unresolved);
    }
  }
}

// The next piece after `current` in a chain from `first`: of the pieces that start where it ends, the first
// clockwise from the reverse of its direction there (the next edge of the face on the left); -1 if none.
int next_at_vertex(const LoopBuilder& loops, int current, int first) {
  const Vec e = loops.oriented_end(current);
  const Vec back = loops.arriving_back(current);
  int best = -1;
  double best_angle = kInf;
  for (int k : loops.outer) {
    if (!loops.available(k, first)) continue;
    if ((loops.oriented_begin(k) - e).norm() > loops.state.join) continue;
    const Vec d = loops.outgoing(k);
    // Clockwise angle from `back` to d, in (0, 2 pi].
    double cw = std::atan2(-cross(back, d), back.dot(d));
    if (cw <= 0) cw += 2 * M_PI;
    if (cw < best_angle) {
      best_angle = cw;
      best = k;
    }
  }
  return best;
}

// No piece starts where `current` ends: a piece too small to classify (at a corner, below the side offset)
// may be missing. The nearest start within the side offset, bridged by a straight segment that the area
// includes (its error is of the order of the gap squared); -1 if none.
int next_across_gap(const LoopBuilder& loops, int current, int first, std::size_t chain_size, double& gap) {
  const Vec e = loops.oriented_end(current);
  double nearest = loops.state.options.side_offset * loops.state.scale;
  int best = -1;
  for (int k : loops.outer) {
    if (!loops.available(k, first)) continue;
    if (k == first && chain_size == 1) continue;  // a piece does not close on itself through a gap
    const double distance = (loops.oriented_begin(k) - e).norm();
    if (distance <= nearest) {
      nearest = distance;
      best = k;
    }
  }
  gap = nearest;
  return best;
}

// Follows outer pieces from `first` until it is back at `first`'s start; false at a dead end. The pieces of
// the chain are marked used while it is built and released when it fails.
bool follow(LoopBuilder& loops, int first, std::vector<int>& chain, std::vector<double>& gaps) {
  chain.assign(1, first);
  gaps.clear();
  loops.used[first] = true;
  bool closed = false;
  while (chain.size() <= loops.outer.size()) {
    const int current = chain.back();
    int best = next_at_vertex(loops, current, first);
    if (best < 0) {
      double gap = 0;
      best = next_across_gap(loops, current, first, chain.size(), gap);
      if (best < 0) break;
      gaps.push_back(gap);
    }
    if (best == first) {
      closed = true;
      break;
    }
    chain.push_back(best);
    loops.used[best] = true;
  }
  if (!closed)
    for (int k : chain) loops.used[k] = false;
  return closed;
}

// The loop of a closed chain: its pieces, their directions, its outline and its signed area.
RegionLoop loop_of(const LoopBuilder& loops, const std::vector<int>& chain) {
  const PlanarAnalysis& state = loops.state;
  RegionLoop loop;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const int k = chain[i];
    const PieceData& p = state.pieces[k];
    const bool reversed = !state.out.pieces[k].reachable_left;
    loop.pieces.push_back(k);
    loop.reversed.push_back(reversed);
    loop.signed_area += reversed ? -loops.integral[k] : loops.integral[k];
    // The straight gap to the next piece's start (zero up to the join tolerance) closes the loop exactly.
    const Vec next_begin = loops.oriented_begin(chain[(i + 1) % chain.size()]);
    loop.signed_area += 0.5 * cross(loops.oriented_end(k) - state.centre, next_begin - state.centre);
    const std::size_t n = p.points.size();
    for (std::size_t j = 0; j + 1 < n; ++j)
      loop.outline.push_back(reversed ? p.points[n - 1 - j] : p.points[j]);
  }
  return loop;
}

// A chain that runs out along a curve and back along another trace of it (two branches on one arc,
// classified apart) closes without enclosing anything.
bool encloses_nothing(const RegionLoop& loop) {
  double perimeter = 0.0;
  for (std::size_t j = 0; j < loop.outline.size(); ++j)
    perimeter += (loop.outline[(j + 1) % loop.outline.size()] - loop.outline[j]).norm();
  return std::fabs(loop.signed_area) <= kEmptyLoop * perimeter * perimeter;
}

// The notes on what the loops leave out or add: unchained pieces, bridged gaps, unresolved quadrature.
void note_loops(PlanarAnalysis& state, const LoopBuilder& loops, const std::vector<double>& bridged) {
  std::vector<int> unchained;
  for (int k : loops.outer)
    if (state.out.pieces[k].loop < 0) unchained.push_back(k);
  if (!unchained.empty()) {
    state.out.notes.push_back("outer pieces that do not chain into a closed loop, left out of the area: " +
                              join_list(unchained, [](int k) { return std::to_string(k); }));
  }
  if (!bridged.empty()) {
    state.out.notes.push_back(std::to_string(bridged.size()) +
                              " gap(s) in the loops bridged by straight segments, up to " +
                              number(*std::max_element(bridged.begin(), bridged.end())) + " long");
  }
  if (loops.unresolved > 0) {
    state.out.notes.push_back("the area integral did not reach its tolerance on " +
                              std::to_string(loops.unresolved) +
                              " subintervals (a curve that is not smooth there?)");
  }
}

}  // namespace

void chain_loops(PlanarAnalysis& state) {
  LoopBuilder loops(state);
  for (int k : loops.outer) integrate_piece(loops, k);
  std::vector<double> bridged;  // gaps closed by a straight segment
  for (int first : loops.outer) {
    if (loops.used[first] || loops.banned[first]) continue;
    std::vector<int> chain;
    std::vector<double> gaps;
    bool closed = false;
    // A dead end (a misclassified piece that dangles from the boundary, or a gap) is left out and the chain
    // is tried again: the vertices before it choose their next best way on.
    while (!(closed = follow(loops, first, chain, gaps)) && chain.size() > 1)
      loops.banned[chain.back()] = true;
    if (!closed) {
      loops.banned[first] = true;
      continue;
    }
    RegionLoop loop = loop_of(loops, chain);
    if (encloses_nothing(loop)) {
      state.out.notes.push_back(
          "a chain of outer pieces closes without enclosing any area (it runs back along itself); it is no "
          "loop");
      continue;
    }
    for (int k : chain) state.out.pieces[k].loop = static_cast<int>(state.out.loops.size());
    bridged.insert(bridged.end(), gaps.begin(), gaps.end());
    state.out.area += loop.signed_area;
    state.out.loops.push_back(std::move(loop));
  }
  note_loops(state, loops, bridged);
}

}  // namespace frontier::planar
