// Steps 3 and 4 of the planar analysis: where curves cross (cut both), where they only touch (noted), and the
// cuts that open ends and vertices make on the curves through them.
#include <algorithm>
#include <cmath>
#include <utility>

#include "planar/analysis.hpp"

namespace frontier::planar {
namespace {

struct CrossingSolve {
  double sa = 0, sb = 0;
  double gap = kInf;  // |point_a(s_a) - point_b(s_b)|
  bool converged = false;
};

// Step 3: damped Newton on point_a(s_a) - point_b(s_b) = 0. Where the Jacobian [a', -b'] is singular (curves
// tangent or overlapping there) it moves s_b to the point of b closest to a(s_a) instead, so that tangential
// contacts and overlaps are seen as such (a small gap without a transversal crossing).
CrossingSolve solve_crossing(const Track& A, const Track& B, double sa, double sb, double target) {
  CrossingSolve out;
  sa = A.wrap(sa);
  sb = B.wrap(sb);
  Vec F = A.at(sa) - B.at(sb);
  double gap = F.norm();
  bool polished = false;
  double gap_before = kInf;  // two iterations ago
  for (int it = 0; it < kNewtonIterations && std::isfinite(gap); ++it) {
    if (gap <= target) {
      if (polished) break;
      polished = true;  // one more step takes the crossing from the target to rounding
    } else if (it >= 2 && gap > 0.25 * gap_before) {
      break;  // Newton converges quadratically at a crossing; this slowly is a miss or a tangency
    }
    if (it % 2 == 0) gap_before = gap;
    const Vec da = A.d(sa), db = B.d(sb);
    const double det = -cross(da, db);
    double na = sa, nb = sb;
    // Below this sine of the angle between the curves the Newton step is huge and almost always rejected: the
    // curves run (nearly) parallel here, and a crossing at such an angle is a tangential contact in all but
    // name.
    constexpr double kParallel = 1e-6;
    if (std::fabs(det) > kParallel * da.norm() * db.norm()) {
      const double x = (F.x() * db.y() - db.x() * F.y()) / det;  // Cramer's rule on [a' -b'] (x, y) = -F
      const double y = (da.x() * -F.y() + da.y() * F.x()) / det;
      // Halve the step until |F| decreases: far from a crossing the full step can overshoot.
      double factor = 1.0;
      bool better = false;
      for (int h = 0; h < 8; ++h, factor *= 0.5) {
        na = A.wrap(sa + factor * x);
        nb = B.wrap(sb + factor * y);
        const double g = (A.at(na) - B.at(nb)).norm();
        if (g < gap) {
          better = true;
          break;
        }
      }
      if (!better) break;
    } else {
      // Tangent or overlapping here: the distance from a(s_a) to b is what tells a contact from a near miss,
      // and Newton cannot go further.
      const double lo = B.closed ? -kInf : 0.0, hi = B.closed ? kInf : B.L;
      nb = B.wrap(refine_closest(B, A.at(sa), sb, lo, hi));
      const double g = (A.at(sa) - B.at(nb)).norm();
      if (g < gap) {
        sb = nb;
        gap = g;
      }
      out.sa = sa;
      out.sb = sb;
      out.gap = gap;
      return out;  // not converged: at best a contact
    }
    sa = na;
    sb = nb;
    F = A.at(sa) - B.at(sb);
    gap = F.norm();
  }
  out.sa = sa;
  out.sb = sb;
  out.gap = gap;
  out.converged = gap <= target;
  return out;
}

// Whether b passes from one side of a to the other at the common point a(sa) = b(sb): the signed distances
// from a of b(sb - h) and b(sb + h) have opposite signs. h must exceed the distance from the true contact
// point at which Newton stops (about sqrt(crossing tolerance / curvature difference) at a tangency) and stay
// below the distance to the next crossing; a tenth of a polyline segment does both. Points within `band` of a
// are on it (an overlap), on neither side.
bool passes_through(const Track& A, double sa, const Track& B, double sb, double h, double band) {
  double side[2];
  for (int k = 0; k < 2; ++k) {
    const Vec x = B.at(sb + (k == 0 ? -h : h));
    const double width = 4 * h * std::max(1.0, B.d(sb).norm() / std::max(A.d(sa).norm(), 1e-300));
    const double lo = A.closed ? sa - width : std::max(0.0, sa - width);
    const double hi = A.closed ? sa + width : std::min(A.L, sa + width);
    const double foot = refine_closest(A, x, sa, lo, hi);
    const Vec d = A.d(foot);
    side[k] = d.norm() > 0 ? cross(d.normalized(), x - A.at(foot)) : 0.0;
  }
  return (side[0] < -band && side[1] > band) || (side[0] > band && side[1] < -band);
}

// The candidate pairs of segments of step 3 and the pairs a contact already accounts for.
struct CrossingSearch {
  explicit CrossingSearch(PlanarAnalysis& analysis) : state(analysis) {}

  PlanarAnalysis& state;
  std::vector<int> first_segment;  // index in `segments` of each track's first segment
  // Every pair of segments whose boxes overlap, (lower, higher index), sorted; `excused` is parallel to it.
  // Only candidates are ever looked up, so a flag per candidate holds all that a set of pairs would.
  std::vector<std::pair<int, int>> candidates;
  std::vector<char> excused;
};

// The segments of every curve that is not a point, each box inflated by the segment's deviation from its
// curve and the join tolerance, and their grid.
void build_segments(PlanarAnalysis& state) {
  for (const Track& track : state.tracks) {
    if (track.degenerate) continue;
    for (std::size_t i = 0; i + 1 < track.s.size(); ++i) {
      Segment seg{track.index, static_cast<int>(i), PlaneBox()};
      seg.box.add(track.p[i]);
      seg.box.add(track.p[i + 1]);
      seg.box.inflate(2 * track.dev[i] + state.join);
      state.segments.push_back(seg);
    }
  }
  PlaneBox grid_box = state.all;
  grid_box.inflate(0.01 * state.scale);
  state.grid = std::make_unique<SegmentGrid>(state.segments, grid_box);
}

// A crossing of curves a and b at their parameters sa and sb, unless it is one already recorded; it cuts
// both.
void record_crossing(PlanarAnalysis& state, int a, int b, double sa, double sb) {
  if (a > b || (a == b && sa > sb)) {
    std::swap(a, b);
    std::swap(sa, sb);
  }
  const Track& A = state.tracks[a];
  const Track& B = state.tracks[b];
  for (const PlanarCrossing& c : state.out.crossings) {
    if (c.curve_a == a && c.curve_b == b && A.parameter_distance(c.s_a, sa) <= kTrivialSelf * A.L &&
        B.parameter_distance(c.s_b, sb) <= kTrivialSelf * B.L)
      return;
  }
  state.out.crossings.push_back(PlanarCrossing{a, b, sa, sb, A.at(sa)});
  state.tracks[a].cuts.push_back(sa);
  state.tracks[b].cuts.push_back(sb);
}

// The index in `segments` of the segment of `track` that holds parameter t.
int segment_of(const CrossingSearch& search, const Track& track, double t) {
  const auto it = std::upper_bound(track.s.begin(), track.s.end(), track.wrap(t));
  const int local =
      std::clamp(static_cast<int>(it - track.s.begin()) - 1, 0, static_cast<int>(track.s.size()) - 2);
  return search.first_segment[track.index] + local;
}

// Along a stretch where two curves (or two passes of one) overlap, a contact found by one pair excuses the
// pairs within a few segments: overlapping arcs of smooth curves do not cross that close to where they
// coincide, and a tangential contact is the same contact there. Pairs are visited in increasing order of a's
// segment, so the band reaches further ahead on a than behind.
void excuse_around(CrossingSearch& search, const Track& A, double sa, const Track& B, double sb) {
  const int ga = segment_of(search, A, sa), gb = segment_of(search, B, sb);
  const int n = static_cast<int>(search.state.segments.size());
  for (int da = -1; da <= 3; ++da) {
    for (int db = -3; db <= 3; ++db) {
      const int a = ga + da, b = gb + db;
      if (a < 0 || b < 0 || a >= n || b >= n) continue;
      const std::pair<int, int> pair(std::min(a, b), std::max(a, b));
      const auto it = std::lower_bound(search.candidates.begin(), search.candidates.end(), pair);
      if (it != search.candidates.end() && *it == pair) search.excused[it - search.candidates.begin()] = 1;
    }
  }
}

// One candidate pair of segments: Newton from where their chords cross (or their nearest parameters if they
// do not), then a crossing, a contact, or nothing.
void examine_pair(CrossingSearch& search, int ia, int ib) {
  PlanarAnalysis& state = search.state;
  const double join = state.join;
  const Segment& sa_seg = state.segments[ia];
  const Segment& sb_seg = state.segments[ib];
  const Track& A = state.tracks[sa_seg.track];
  const Track& B = state.tracks[sb_seg.track];
  if (A.index == B.index) {
    const int gap = std::abs(sa_seg.i - sb_seg.i);
    const int last = static_cast<int>(A.s.size()) - 2;
    if (gap <= 1 || (A.closed && gap == last)) return;  // neighbours share a point
  }
  const Vec p0 = A.p[sa_seg.i], p1 = A.p[sa_seg.i + 1];
  const Vec q0 = B.p[sb_seg.i], q1 = B.p[sb_seg.i + 1];
  const Vec r = p1 - p0, q = q1 - q0;
  double lambda = 0.5, mu = 0.5;
  const double denom = cross(r, q);
  if (std::fabs(denom) > 1e-300) {
    lambda = std::clamp(cross(q0 - p0, q) / denom, 0.0, 1.0);
    mu = std::clamp(cross(q0 - p0, r) / denom, 0.0, 1.0);
  }
  const double s0 = A.s[sa_seg.i] + lambda * (A.s[sa_seg.i + 1] - A.s[sa_seg.i]);
  const double t0 = B.s[sb_seg.i] + mu * (B.s[sb_seg.i + 1] - B.s[sb_seg.i]);
  const CrossingSolve sol = solve_crossing(A, B, s0, t0, state.options.crossing_tolerance * state.scale);
  if (A.index == B.index && A.parameter_distance(sol.sa, sol.sb) <= kTrivialSelf * A.L) return;
  if (!(sol.gap <= join)) return;
  const Vec x = A.at(sol.sa);
  const bool end_a = A.is_open_end(x, join), end_b = B.is_open_end(x, join);
  if (end_a && end_b) return;  // a corner: ends that meet are joined by the loops, not cut
  // An end on the other curve is a T-junction: it cuts that curve whatever the angle (step 4 finds the
  // same). Otherwise the curves cross where b passes from one side of a to the other; at a tangential
  // contact or along an overlap it stays on one side (or on a), and classification does not change there.
  const double probe = 0.1 * std::min(A.s[sa_seg.i + 1] - A.s[sa_seg.i], B.s[sb_seg.i + 1] - B.s[sb_seg.i]);
  if (sol.converged && (end_a || end_b || passes_through(A, sol.sa, B, sol.sb, probe, state.overlap()))) {
    record_crossing(state, A.index, B.index, sol.sa, sol.sb);
  } else {
    excuse_around(search, A, sol.sa, B, sol.sb);
    if (!end_a && !end_b && !A.near_fold(x, join) && !B.near_fold(x, join))
      state.contacts.push_back(Contact{A.index, B.index, x});
  }
}

// Step 4: an open curve's end on another curve (or on itself, away from that end) cuts it there.
void cut_at_open_ends(PlanarAnalysis& state) {
  const double join = state.join;
  for (const Track& A : state.tracks) {
    if (A.degenerate || A.closed) continue;
    for (const double s_end : {0.0, A.L}) {
      const Vec e = A.curve->point(s_end);
      for (int k : state.grid->query(box_around(e, join))) {
        const Segment& seg = state.segments[k];
        const Track& B = state.tracks[seg.track];
        const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1], h = b1 - b0;
        if (B.index == A.index && std::fabs(0.5 * (b0 + b1) - s_end) <= 2 * h + kTrivialSelf * A.L) continue;
        const double lambda = segment_distance(e, B.p[seg.i], B.p[seg.i + 1]).second;
        const double lo = B.closed ? b0 - h : std::max(0.0, b0 - h),
                     hi = B.closed ? b1 + h : std::min(B.L, b1 + h);
        const double t = refine_closest(B, e, b0 + lambda * h, lo, hi);
        if ((B.at(t) - e).norm() > join || B.is_open_end(B.at(t), join)) continue;
        if (B.index == A.index && A.parameter_distance(t, s_end) <= kTrivialSelf * A.L) continue;
        record_crossing(state, A.index, B.index, s_end, B.wrap(t));
      }
    }
  }
}

// The vertices of every curve (open ends, folds, cuts), those closer than the join tolerance taken as one.
std::vector<Vec> distinct_vertices(const PlanarAnalysis& state) {
  std::vector<Vec> vertices;
  for (const Track& track : state.tracks) {
    if (track.degenerate) continue;
    if (!track.closed) {
      vertices.push_back(track.p.front());
      vertices.push_back(track.p.back());
    }
    for (double c : track.cuts) vertices.push_back(track.at(c));
  }
  std::vector<Vec> distinct;
  for (const Vec& v : vertices) {
    bool seen = false;
    for (const Vec& d : distinct) seen = seen || (d - v).norm() <= state.join;
    if (!seen) distinct.push_back(v);
  }
  return distinct;
}

// Step 4, continued: every vertex cuts every curve that passes through it. Where two curves (or two passes of
// one) overlap along a stretch, this aligns their pieces, so that the same arc gives the same piece and is
// recognised as a duplicate in step 5; at a crossing it only repeats cuts already made.
void cut_at_vertices(PlanarAnalysis& state) {
  for (const Vec& v : distinct_vertices(state)) {
    for (int k : state.grid->query(box_around(v, state.join))) {
      const Segment& seg = state.segments[k];
      Track& B = state.tracks[seg.track];
      const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1];
      const double lambda = segment_distance(v, B.p[seg.i], B.p[seg.i + 1]).second;
      const double t = refine_closest(B, v, b0 + lambda * (b1 - b0), b0, b1);
      if ((B.at(t) - v).norm() <= state.join) B.cuts.push_back(t);
    }
  }
}

}  // namespace

void find_crossings(PlanarAnalysis& state) {
  build_segments(state);
  CrossingSearch search(state);
  search.first_segment.assign(state.tracks.size(), 0);
  for (int k = static_cast<int>(state.segments.size()) - 1; k >= 0; --k)
    search.first_segment[state.segments[k].track] = k;
  // Candidate pairs in order along the curves, for excuse_around().
  state.grid->for_each_pair([&](int ia, int ib) { search.candidates.emplace_back(ia, ib); });
  std::sort(search.candidates.begin(), search.candidates.end());
  search.excused.assign(search.candidates.size(), 0);
  for (std::size_t k = 0; k < search.candidates.size(); ++k) {
    if (!search.excused[k]) examine_pair(search, search.candidates[k].first, search.candidates[k].second);
  }
}

void cut_at_ends_and_vertices(PlanarAnalysis& state) {
  cut_at_open_ends(state);
  cut_at_vertices(state);
}

}  // namespace frontier::planar
