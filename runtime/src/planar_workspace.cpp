// Planar workspaces: crossings, pieces, outer/interior classification, loops and area from continuous
// boundary curves. The steps and their special cases are described in planar_workspace.hpp, in the same order
// as here.
#include "frontier/planar_workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace frontier {

const char* to_string(PieceKind kind) {
  switch (kind) {
    case PieceKind::kOuter:
      return "outer";
    case PieceKind::kInterior:
      return "interior";
  }
  return "?";
}

namespace {

using Vec = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

// Gauss-Legendre, 8 points on [-1, 1]: exact for polynomials of degree 15.
constexpr double kGaussNodes[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
constexpr double kGaussWeights[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};

// Two parameters of one curve closer than this (times its length) are the same parameter.
constexpr double kSameParameter = 1e-9;
// Two solutions of point(s_a) = point(s_b) on one curve closer than this (times its length) are the trivial
// solution s_a = s_b, which every curve has; Newton converges slowly to it near a fold.
constexpr double kTrivialSelf = 1e-6;
// A closed chain whose enclosed area is below this times its perimeter squared encloses nothing (a circle
// has 1 / (4 pi) = 0.08).
constexpr double kEmptyLoop = 1e-8;
// Newton iterations for crossings and closest points; both converge in a handful where they converge at all.
constexpr int kNewtonIterations = 60;

struct PlaneBox {
  Vec lo = Vec::Constant(kInf), hi = Vec::Constant(-kInf);
  void add(const Vec& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void inflate(double m) {
    lo.array() -= m;
    hi.array() += m;
  }
  bool overlaps(const PlaneBox& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
  double extent() const { return (hi - lo).maxCoeff(); }
};

std::string number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

std::string describe(const Vec& p) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

// A curve with its samples, the arithmetic of its parameter, and the cuts found for it.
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
  std::string name() const {
    return "curve #" + std::to_string(index) + " (id " + std::to_string(curve->id) + ")";
  }
};

// Distance from x to the segment [a, b], and the segment's parameter in [0, 1] of the closest point.
std::pair<double, double> segment_distance(const Vec& x, const Vec& a, const Vec& b) {
  const Vec r = b - a;
  const double len2 = r.squaredNorm();
  const double lambda = len2 > 0 ? std::clamp((x - a).dot(r) / len2, 0.0, 1.0) : 0.0;
  return {(a + lambda * r - x).norm(), lambda};
}

// Gauss-Newton for the closest point of a curve to x, t in [lo, hi] (unwrapped). The rate is the distance
// times the curvature: fast for the nearby points it is used on. It stops when the distance no longer
// decreases, which is where the rounding of the curve's evaluation (for a branch, of its arclength inversion)
// takes over.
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

// Step 1: the polyline. Uniform samples, then bisection where the curve's midpoint is farther than `flat`
// from the chord, which also records that distance for the candidate boxes of step 3.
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
  for (auto [a, b] : brackets) {
    constexpr double kGolden = 0.6180339887498949;
    double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 200 && b - a > 1e-15 * track.L; ++it) {
      if (f1 <= f2) {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - kGolden * (b - a);
        f1 = f(x1);
      } else {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + kGolden * (b - a);
        f2 = f(x2);
      }
    }
    const double t = track.wrap(0.5 * (a + b));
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

struct Segment {
  int track;
  int i;  // between the track's samples i and i + 1
  PlaneBox box;
};

// A uniform grid over segment boxes: candidate pairs and point queries in time proportional to the output for
// curves spread over the plane.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<Segment>& segments, const PlaneBox& all) : segments_(segments), all_(all) {
    n_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(segments.size())))), 1, 2048);
    const Vec size = all_.hi - all_.lo;
    cell_ = Vec(std::max(size.x(), 1e-300) / n_, std::max(size.y(), 1e-300) / n_);
    cells_.resize(static_cast<std::size_t>(n_) * n_);
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const auto [x0, y0, x1, y1] = range(segments_[k].box);
      for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y)
          cells_[static_cast<std::size_t>(x) * n_ + y].push_back(static_cast<int>(k));
    }
  }

  // Calls f(a, b), a < b, once for every pair of segments whose boxes overlap: in the cell that holds the
  // lower corner of the boxes' intersection.
  template <class F>
  void for_each_pair(F&& f) const {
    for (int x = 0; x < n_; ++x) {
      for (int y = 0; y < n_; ++y) {
        const std::vector<int>& cell = cells_[static_cast<std::size_t>(x) * n_ + y];
        for (std::size_t i = 0; i < cell.size(); ++i) {
          for (std::size_t j = i + 1; j < cell.size(); ++j) {
            const PlaneBox& a = segments_[cell[i]].box;
            const PlaneBox& b = segments_[cell[j]].box;
            if (!a.overlaps(b)) continue;
            const Vec corner = a.lo.cwiseMax(b.lo);
            if (index(corner.x(), 0) != x || index(corner.y(), 1) != y) continue;
            f(std::min(cell[i], cell[j]), std::max(cell[i], cell[j]));
          }
        }
      }
    }
  }

  // Segments whose boxes overlap q, each once.
  std::vector<int> query(const PlaneBox& q) const {
    std::vector<int> out;
    const auto [x0, y0, x1, y1] = range(q);
    for (int x = x0; x <= x1; ++x)
      for (int y = y0; y <= y1; ++y)
        for (int k : cells_[static_cast<std::size_t>(x) * n_ + y])
          if (segments_[k].box.overlaps(q)) out.push_back(k);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  int index(double v, int axis) const {
    const double c = std::floor((v - all_.lo[axis]) / cell_[axis]);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n_ - 1)));
  }
  std::tuple<int, int, int, int> range(const PlaneBox& b) const {
    return {index(b.lo.x(), 0), index(b.lo.y(), 1), index(b.hi.x(), 0), index(b.hi.y(), 1)};
  }

  const std::vector<Segment>& segments_;
  PlaneBox all_;
  int n_ = 1;
  Vec cell_;
  std::vector<std::vector<int>> cells_;
};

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

// A piece of a curve between two cuts, with its polyline.
struct PieceData {
  int track = -1;
  double t0 = 0, t1 = 0;       // unwrapped: t0 < t1, t1 may exceed the length of a closed curve
  std::vector<double> params;  // ascending from t0 to t1, the curve's samples in between
  std::vector<Vec> points;
  PlaneBox box;
};

// Whether the test points of a piece that lie on another (`on`, from the piece's begin to its end) are
// those nearest one of its ends, the begin if `from_begin`: on up to some point, and off beyond it.
bool on_only_near_end(const std::vector<bool>& on, bool from_begin) {
  const auto off = [&](std::size_t i) { return !on[from_begin ? i : on.size() - 1 - i]; };
  for (std::size_t i = 0; i + 1 < on.size(); ++i)
    if (off(i) && !off(i + 1)) return false;
  return true;
}

// Whether piece p leaves piece q (or q leaves p) from an end they share, with so close a contact there that
// test points near it lie on both (two singular curves that osculate where they meet, the distance
// between them growing like a high power of the distance from the vertex): two curves, not one traced
// twice, and both rightly kept. p_on_q and q_on_p are the test points of each on the other.
bool departs_from_shared_end(const PieceData& p, const PieceData& q, const std::vector<bool>& p_on_q,
                             const std::vector<bool>& q_on_p, double join) {
  for (const bool p_begin : {true, false}) {
    for (const bool q_begin : {true, false}) {
      const Vec& a = p_begin ? p.points.front() : p.points.back();
      const Vec& b = q_begin ? q.points.front() : q.points.back();
      if ((a - b).norm() <= join && on_only_near_end(p_on_q, p_begin) && on_only_near_end(q_on_p, q_begin))
        return true;
    }
  }
  return false;
}

PieceData make_piece(const Track& track, double t0, double t1) {
  PieceData piece;
  piece.track = track.index;
  piece.t0 = t0;
  piece.t1 = t1;
  piece.params.push_back(t0);
  // The samples strictly inside (t0, t1), reading a closed curve's samples a second time past its length.
  const double tol = kSameParameter * track.L;
  for (int lap = 0; lap < 2; ++lap) {
    const double shift = lap * track.L;
    for (double s : track.s) {
      const double t = s + shift;
      if (t > t0 + tol && t < t1 - tol && (lap == 0 || s > 0)) piece.params.push_back(t);
    }
    if (!track.closed) break;
  }
  piece.params.push_back(t1);
  for (double t : piece.params) {
    piece.points.push_back(track.at(t));
    piece.box.add(piece.points.back());
  }
  return piece;
}

// The closest point of a piece to x: its parameter and distance. When the polyline is farther than `give_up`
// (which must allow for the polyline's deviation from the curve) the curve is not consulted and the
// polyline's distance is returned.
std::pair<double, double> closest_on_piece(const Track& track, const PieceData& piece, const Vec& x,
                                           double give_up = kInf) {
  double best = kInf, t = piece.t0;
  for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
    const auto [dist, lambda] = segment_distance(x, piece.points[i], piece.points[i + 1]);
    if (dist < best) {
      best = dist;
      t = piece.params[i] + lambda * (piece.params[i + 1] - piece.params[i]);
    }
  }
  if (best > give_up) return {t, best};
  t = refine_closest(track, x, t, piece.t0, piece.t1);
  return {t, (track.at(t) - x).norm()};
}

// 1/2 integral (x y' - y x') over [a, b] of the curve, coordinates relative to `centre`: adaptive
// Gauss-Legendre that bisects until the halves agree with the whole to `tolerance`.
double green_integral(const Track& track, const Vec& centre, double a, double b, double tolerance, int depth,
                      int& unresolved) {
  auto rule = [&](double lo, double hi) {
    const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      for (double sign : {-1.0, 1.0}) {
        const double t = mid + sign * half * kGaussNodes[k];
        sum += kGaussWeights[k] * cross(track.at(t) - centre, track.d(t));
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

// Unit direction in which a piece leaves its end (`at_start`: the end at t0, else the end at t1): the secant
// to the point of the piece at plane distance rho from that end. All pieces at a vertex are compared at the
// same distance, so pieces with the same tangent there (a tangential contact, a cusp) are still told apart by
// how they bend; rho is far below the scale on which curves cross again.
Vec leaving_direction(const Track& track, const PieceData& piece, bool at_start, double rho) {
  const std::size_t n = piece.points.size();
  const Vec origin = at_start ? piece.points.front() : piece.points.back();
  auto point_at = [&](std::size_t k) { return at_start ? piece.points[k] : piece.points[n - 1 - k]; };
  auto param_at = [&](std::size_t k) { return at_start ? piece.params[k] : piece.params[n - 1 - k]; };
  // The first polyline point at least rho away, then bisection on the curve between it and the previous one.
  std::size_t k = 1;
  while (k + 1 < n && (point_at(k) - origin).norm() < rho) ++k;
  double near = param_at(k - 1), far = param_at(k);
  if ((track.at(far) - origin).norm() > rho) {
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (near + far);
      ((track.at(mid) - origin).norm() < rho ? near : far) = mid;
    }
  }
  const Vec secant = track.at(far) - origin;
  return secant.norm() > 0 ? Vec(secant.normalized()) : Vec::Zero();
}

}  // namespace

BranchPlanarCurve planar_curve(const Branch& branch, int id, int first_output, int first_input, int inputs) {
  if (branch.patches.empty()) throw std::invalid_argument("planar_curve: the branch has no patches");
  const int n = static_cast<int>(branch.patches.front().coefficients.rows());
  if (first_output < 0 || first_output + 2 > n) {
    throw std::invalid_argument("planar_curve: expected outputs inside the " + std::to_string(n) +
                                " unknowns of the branch");
  }
  Eigen::MatrixXd plane = Eigen::MatrixXd::Zero(2, n);
  plane(0, first_output) = plane(1, first_output + 1) = 1;
  return planar_curve(branch, id, plane, Eigen::Vector2d::Zero(), first_input, inputs);
}

BranchPlanarCurve planar_curve(const Branch& branch, int id, const Eigen::MatrixXd& plane,
                               const Eigen::Vector2d& offset, int first_input, int inputs) {
  if (branch.patches.empty()) throw std::invalid_argument("planar_curve: the branch has no patches");
  const int n = static_cast<int>(branch.patches.front().coefficients.rows());
  if (plane.rows() != 2 || plane.cols() != n || inputs < 0 ||
      (inputs > 0 && (first_input < 0 || first_input + inputs > n))) {
    throw std::invalid_argument("planar_curve: expected a 2 x " + std::to_string(n) +
                                " projection and inputs inside the unknowns of the branch");
  }
  // Where each patch starts, in t and in arclength.
  auto starts = std::make_shared<std::vector<double>>();
  auto lengths = std::make_shared<std::vector<double>>();
  double t = 0, s = 0;
  for (std::size_t i = 0; i < branch.patches.size(); ++i) {
    starts->push_back(t);
    lengths->push_back(s);
    t += branch.patches[i].a_max;
    s += branch.arclength_in_patch(i, branch.patches[i].a_max);
  }
  const Branch* b = &branch;
  // The patch holding t and the parameter inside it.
  auto locate = [b, starts](double x) {
    const auto it = std::upper_bound(starts->begin(), starts->end(), x);
    const std::size_t i = it == starts->begin() ? 0 : static_cast<std::size_t>(it - starts->begin()) - 1;
    return std::make_pair(i, std::clamp(x - (*starts)[i], 0.0, b->patches[i].a_max));
  };
  BranchPlanarCurve out;
  out.curve.id = id;
  out.curve.length = t;
  out.curve.closed = branch.end == BranchEnd::kClosed;
  out.curve.point = [b, locate, plane, offset](double x) -> Eigen::Vector2d {
    const auto [i, a] = locate(x);
    return plane * b->patches[i].at(a) + offset;
  };
  out.curve.derivative = [b, locate, plane](double x) -> Eigen::Vector2d {
    const auto [i, a] = locate(x);
    return plane * b->patches[i].derivative(a);
  };
  if (inputs > 0) {
    out.curve.inputs = [b, locate, first_input, inputs](double x) -> Eigen::VectorXd {
      const auto [i, a] = locate(x);
      return b->patches[i].at(a).segment(first_input, inputs);
    };
  }
  for (std::size_t i = 1; i < starts->size(); ++i) out.curve.breaks.push_back((*starts)[i]);
  out.arclength = [b, locate, lengths](double x) {
    const auto [i, a] = locate(x);
    return (*lengths)[i] + b->arclength_in_patch(i, a);
  };
  return out;
}

PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const std::function<bool(const Eigen::Vector2d&)>& reachable,
                                         const PlanarWorkspaceOptions& options) {
  if (!reachable) throw std::invalid_argument("analyse_planar_workspace: the reachability test is empty");
  return analyse_planar_workspace(
      curves, [&reachable](const Eigen::Vector2d& point, const Eigen::VectorXd*) { return reachable(point); },
      options);
}

PlanarWorkspace analyse_planar_workspace(const std::vector<PlanarCurve>& curves,
                                         const PlanarReachability& reachable,
                                         const PlanarWorkspaceOptions& options) {
  const std::string where = "analyse_planar_workspace: ";
  if (curves.empty()) throw std::invalid_argument(where + "no curves");
  if (!reachable) throw std::invalid_argument(where + "the reachability test is empty");
  auto positive = [](double x) { return x > 0 && std::isfinite(x); };
  if (!positive(options.side_offset) || !positive(options.flatness) ||
      !positive(options.crossing_tolerance) || !positive(options.join_tolerance) ||
      !positive(options.overlap_tolerance) || !positive(options.degenerate_extent) ||
      !positive(options.fold_speed) || !positive(options.quadrature_tolerance)) {
    throw std::invalid_argument(where + "every tolerance in the options must be positive and finite");
  }
  if (options.classification_points < 1 || options.samples_per_curve < 2 || options.max_refinement < 0) {
    throw std::invalid_argument(where + "expected at least 1 classification point and 2 samples per curve");
  }

  PlanarWorkspace out;
  std::vector<Track> tracks(curves.size());

  // Step 1: uniform samples, the scale, then the refined polylines.
  PlaneBox all;
  for (std::size_t c = 0; c < curves.size(); ++c) {
    Track& track = tracks[c];
    track.curve = &curves[c];
    track.index = static_cast<int>(c);
    track.L = curves[c].length;
    track.closed = curves[c].closed;
    if (!curves[c].point || !curves[c].derivative) {
      throw std::invalid_argument(where + track.name() + " has no point or no derivative function");
    }
    if (!positive(track.L)) {
      throw std::invalid_argument(where + track.name() + " has length " + std::to_string(track.L) +
                                  ", expected a positive finite length");
    }
    for (double b : curves[c].breaks) {
      if (!(b >= 0 && b <= track.L)) {
        throw std::invalid_argument(where + track.name() + " has a break at " + number(b) + ", outside [0, " +
                                    number(track.L) + "]");
      }
    }
    const int n = options.samples_per_curve;
    for (int i = 0; i <= n; ++i) {
      const double s = i == n ? track.L : track.L * i / n;
      const Vec p = curves[c].point(s);
      const Vec d = curves[c].derivative(s);
      if (!p.allFinite() || !d.allFinite()) {
        throw std::invalid_argument(where + track.name() + " is not finite at s = " + number(s));
      }
      track.s.push_back(s);
      track.p.push_back(p);
      track.box.add(p);
      all.add(p);
    }
  }
  out.scale = all.extent();
  if (!(out.scale > 0)) {
    out.notes.push_back("every curve is a single point (" + describe(all.lo) + "): there is no region");
    return out;
  }
  const double scale = out.scale;
  const double join = options.join_tolerance * scale;
  const Vec centre = 0.5 * (all.lo + all.hi);

  std::string points;  // the curves that are one point in the plane
  for (Track& track : tracks) {
    if (track.box.extent() <= options.degenerate_extent * scale) {
      track.degenerate = true;
      points += (points.empty() ? "" : ", ") + track.name() + " at " + describe(track.p.front());
      continue;
    }
    refine_polyline(track, options.flatness * scale, options.max_refinement);
    track.box = PlaneBox();
    for (const Vec& p : track.p) track.box.add(p);
    if (track.closed && (track.p.back() - track.p.front()).norm() > join) {
      out.notes.push_back(track.name() + " is marked closed but ends " +
                          number((track.p.back() - track.p.front()).norm()) +
                          " away from its start; the gap is bridged by a straight segment");
    }
    // The derivative must be the derivative of the points: compare with central differences at a few samples
    // (a wrong derivative would make every area and normal wrong without any other sign).
    for (int k = 1; k <= 3; ++k) {
      const double s = track.L * k / 4, h = 1e-6 * track.L;
      const Vec difference = (curves[track.index].point(s + h) - curves[track.index].point(s - h)) / (2 * h);
      const Vec given = curves[track.index].derivative(s);
      if ((difference - given).norm() >
          1e-4 * std::max(given.norm(), 1e-3 * (track.box.extent() / track.L))) {
        out.notes.push_back(track.name() + ": the derivative at s = " + number(s) + " is " + describe(given) +
                            " but the points change at " + describe(difference));
        break;
      }
    }
    // Step 2.
    find_folds(track, options.fold_speed);
    track.cuts = track.folds;
  }

  if (!points.empty()) {
    out.notes.push_back("skipped, as they stay at one point in the plane while only other unknowns move: " +
                        points);
  }

  // Step 3: crossings and contacts between every pair of segments whose (inflated) boxes overlap.
  std::vector<Segment> segments;
  for (const Track& track : tracks) {
    if (track.degenerate) continue;
    for (std::size_t i = 0; i + 1 < track.s.size(); ++i) {
      Segment seg{track.index, static_cast<int>(i), PlaneBox()};
      seg.box.add(track.p[i]);
      seg.box.add(track.p[i + 1]);
      seg.box.inflate(2 * track.dev[i] + join);
      segments.push_back(seg);
    }
  }
  PlaneBox grid_box = all;
  grid_box.inflate(0.01 * scale);
  const SegmentGrid grid(segments, grid_box);
  struct Contact {
    int a, b;
    Vec point;
  };
  std::vector<Contact> contacts;
  auto near_fold = [&](const Track& track, const Vec& x) {
    for (const Vec& f : track.fold_points)
      if ((f - x).norm() <= join) return true;
    return false;
  };
  const double overlap_band = options.overlap_tolerance * scale;
  auto record_crossing = [&](int a, int b, double sa, double sb) {
    if (a > b || (a == b && sa > sb)) {
      std::swap(a, b);
      std::swap(sa, sb);
    }
    const Track& A = tracks[a];
    const Track& B = tracks[b];
    for (const PlanarCrossing& c : out.crossings) {
      if (c.curve_a == a && c.curve_b == b && A.parameter_distance(c.s_a, sa) <= kTrivialSelf * A.L &&
          B.parameter_distance(c.s_b, sb) <= kTrivialSelf * B.L)
        return;
    }
    out.crossings.push_back(PlanarCrossing{a, b, sa, sb, A.at(sa)});
    tracks[a].cuts.push_back(sa);
    tracks[b].cuts.push_back(sb);
  };
  // Candidate pairs in order along the curves, so that along a stretch where two curves (or two passes of
  // one) overlap, a contact found by one pair excuses the pairs within a few segments: overlapping arcs of
  // smooth curves do not cross that close to where they coincide, and a tangential contact is the same
  // contact there.
  std::vector<std::pair<int, int>> candidates;
  grid.for_each_pair([&](int ia, int ib) { candidates.emplace_back(ia, ib); });
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> first_segment(tracks.size(), 0);  // index in `segments` of each track's first segment
  for (int k = static_cast<int>(segments.size()) - 1; k >= 0; --k) first_segment[segments[k].track] = k;
  auto segment_of = [&](const Track& track, double t) {
    const auto it = std::upper_bound(track.s.begin(), track.s.end(), track.wrap(t));
    const int local =
        std::clamp(static_cast<int>(it - track.s.begin()) - 1, 0, static_cast<int>(track.s.size()) - 2);
    return first_segment[track.index] + local;
  };
  std::set<std::pair<int, int>> excused;
  auto is_excused = [&](int ia, int ib) { return excused.count(std::make_pair(ia, ib)) > 0; };
  // Pairs are visited in increasing order of a's segment, so the band reaches further ahead on a than behind.
  auto excuse_around = [&](const Track& A, double sa, const Track& B, double sb) {
    const int ga = segment_of(A, sa), gb = segment_of(B, sb);
    for (int da = -1; da <= 3; ++da) {
      for (int db = -3; db <= 3; ++db) {
        const int a = ga + da, b = gb + db;
        if (a < 0 || b < 0 || a >= static_cast<int>(segments.size()) ||
            b >= static_cast<int>(segments.size()))
          continue;
        excused.emplace(std::min(a, b), std::max(a, b));
      }
    }
  };
  for (const auto& [ia, ib] : candidates) {
    if (is_excused(ia, ib)) continue;
    const Segment& sa_seg = segments[ia];
    const Segment& sb_seg = segments[ib];
    const Track& A = tracks[sa_seg.track];
    const Track& B = tracks[sb_seg.track];
    if (A.index == B.index) {
      const int gap = std::abs(sa_seg.i - sb_seg.i);
      const int last = static_cast<int>(A.s.size()) - 2;
      if (gap <= 1 || (A.closed && gap == last)) continue;  // neighbours share a point
    }
    // Start from where the chords cross, or their nearest parameters if they do not.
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
    const CrossingSolve sol = solve_crossing(A, B, s0, t0, options.crossing_tolerance * scale);
    if (A.index == B.index && A.parameter_distance(sol.sa, sol.sb) <= kTrivialSelf * A.L) continue;
    if (!(sol.gap <= join)) continue;
    const Vec x = A.at(sol.sa);
    const bool end_a = A.is_open_end(x, join), end_b = B.is_open_end(x, join);
    if (end_a && end_b) continue;  // a corner: ends that meet are joined by the loops, not cut
    // An end on the other curve is a T-junction: it cuts that curve whatever the angle (step 4 finds the
    // same). Otherwise the curves cross where b passes from one side of a to the other; at a tangential
    // contact or along an overlap it stays on one side (or on a), and classification does not change there.
    const double probe = 0.1 * std::min(A.s[sa_seg.i + 1] - A.s[sa_seg.i], B.s[sb_seg.i + 1] - B.s[sb_seg.i]);
    if (sol.converged && (end_a || end_b || passes_through(A, sol.sa, B, sol.sb, probe, overlap_band))) {
      record_crossing(A.index, B.index, sol.sa, sol.sb);
    } else {
      excuse_around(A, sol.sa, B, sol.sb);
      if (!end_a && !end_b && !near_fold(A, x) && !near_fold(B, x))
        contacts.push_back(Contact{A.index, B.index, x});
    }
  }

  // Step 4: an open curve's end on another curve (or on itself, away from that end) cuts it there.
  for (const Track& A : tracks) {
    if (A.degenerate || A.closed) continue;
    for (const double s_end : {0.0, A.L}) {
      const Vec e = A.curve->point(s_end);
      PlaneBox q;
      q.add(e);
      q.inflate(join);
      for (int k : grid.query(q)) {
        const Segment& seg = segments[k];
        const Track& B = tracks[seg.track];
        const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1], h = b1 - b0;
        if (B.index == A.index && std::fabs(0.5 * (b0 + b1) - s_end) <= 2 * h + kTrivialSelf * A.L) continue;
        const double lambda = segment_distance(e, B.p[seg.i], B.p[seg.i + 1]).second;
        const double lo = B.closed ? b0 - h : std::max(0.0, b0 - h),
                     hi = B.closed ? b1 + h : std::min(B.L, b1 + h);
        const double t = refine_closest(B, e, b0 + lambda * h, lo, hi);
        if ((B.at(t) - e).norm() > join || B.is_open_end(B.at(t), join)) continue;
        if (B.index == A.index && A.parameter_distance(t, s_end) <= kTrivialSelf * A.L) continue;
        record_crossing(A.index, B.index, s_end, B.wrap(t));
      }
    }
  }

  // Step 4, continued: every vertex (an open end, a fold, a cut) cuts every curve that passes through it.
  // Where two curves (or two passes of one) overlap along a stretch, this aligns their pieces, so that the
  // same arc gives the same piece and is recognised as a duplicate in step 5; at a crossing it only repeats
  // cuts already made.
  {
    std::vector<Vec> vertices;
    for (const Track& track : tracks) {
      if (track.degenerate) continue;
      if (!track.closed) {
        vertices.push_back(track.p.front());
        vertices.push_back(track.p.back());
      }
      for (double c : track.cuts) vertices.push_back(track.at(c));
    }
    // Vertices closer than the join tolerance are one: each is projected once.
    std::vector<Vec> distinct;
    for (const Vec& v : vertices) {
      bool seen = false;
      for (const Vec& d : distinct) seen = seen || (d - v).norm() <= join;
      if (!seen) distinct.push_back(v);
    }
    for (const Vec& v : distinct) {
      PlaneBox q;
      q.add(v);
      q.inflate(join);
      for (int k : grid.query(q)) {
        const Segment& seg = segments[k];
        Track& B = tracks[seg.track];
        const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1];
        const double lambda = segment_distance(v, B.p[seg.i], B.p[seg.i + 1]).second;
        const double t = refine_closest(B, v, b0 + lambda * (b1 - b0), b0, b1);
        if ((B.at(t) - v).norm() <= join) B.cuts.push_back(t);
      }
    }
  }

  // Step 5: pieces between consecutive cuts.
  std::vector<PieceData> pieces;
  for (Track& track : tracks) {
    if (track.degenerate) continue;
    std::vector<double> cuts;
    for (double c : track.cuts) {
      const double t = track.wrap(c);
      if (!track.closed && (track.parameter_distance(t, 0) <= kSameParameter * track.L ||
                            track.parameter_distance(t, track.L) <= kSameParameter * track.L))
        continue;
      cuts.push_back(t);
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> merged;
    for (double c : cuts)
      if (merged.empty() || c - merged.back() > kSameParameter * track.L) merged.push_back(c);
    if (track.closed && merged.size() > 1 &&
        merged.front() + track.L - merged.back() <= kSameParameter * track.L)
      merged.pop_back();
    track.cuts = merged;
    std::vector<std::pair<double, double>> ranges;
    if (!track.closed) {
      double prev = 0;
      for (double c : merged) {
        ranges.emplace_back(prev, c);
        prev = c;
      }
      ranges.emplace_back(prev, track.L);
    } else if (merged.empty()) {
      ranges.emplace_back(0.0, track.L);
    } else {
      for (std::size_t i = 0; i < merged.size(); ++i) {
        ranges.emplace_back(merged[i], i + 1 < merged.size() ? merged[i + 1] : merged.front() + track.L);
      }
    }
    for (const auto& [t0, t1] : ranges) {
      PieceData piece = make_piece(track, t0, t1);
      // A sliver between two cuts at (almost) the same point: its ends are one vertex for the loops.
      if (piece.box.extent() <= join) continue;
      pieces.push_back(std::move(piece));
    }
  }

  const int n_pieces = static_cast<int>(pieces.size());
  out.pieces.resize(n_pieces);
  for (int k = 0; k < n_pieces; ++k) {
    const PieceData& piece = pieces[k];
    const Track& track = tracks[piece.track];
    PlanarPiece& result = out.pieces[k];
    result.curve = piece.track;
    // t0 < t1 <= t0 + L; past the length, t1 is read from the curve's start again.
    result.s_begin = track.wrap(piece.t0);
    result.s_end = piece.t1 <= track.L ? piece.t1 : piece.t1 - track.L;
    result.begin = piece.points.front();
    result.end = piece.points.back();
  }

  // Step 5, duplicates: every test point of each piece on the other, both ways.
  const double overlap = options.overlap_tolerance * scale;
  constexpr int kOverlapPoints = 7;
  std::vector<std::vector<Vec>> test_points(n_pieces);
  std::vector<double> deviation(n_pieces, 0.0);  // of the piece's polyline from its curve, at most
  for (int k = 0; k < n_pieces; ++k) {
    const PieceData& P = pieces[k];
    for (int j = 0; j < kOverlapPoints; ++j)
      test_points[k].push_back(tracks[P.track].at(P.t0 + (P.t1 - P.t0) * (j + 0.5) / kOverlapPoints));
    const Track& track = tracks[P.track];
    for (double dv : track.dev) deviation[k] = std::max(deviation[k], dv);
  }
  auto on_piece = [&](int p, int q) {  // which test points of piece p lie on piece q
    std::vector<bool> on;
    for (const Vec& x : test_points[p]) {
      const double d =
          closest_on_piece(tracks[pieces[q].track], pieces[q], x, 2 * deviation[q] + overlap).second;
      on.push_back(d <= overlap);
    }
    return on;
  };
  auto count = [](const std::vector<bool>& on) {
    return static_cast<int>(std::count(on.begin(), on.end(), true));
  };
  std::vector<bool> flipped(n_pieces, false);                  // a duplicate that runs against its original
  std::map<std::pair<int, int>, std::vector<int>> duplicated;  // curve pair -> duplicate pieces
  for (int k = 0; k < n_pieces; ++k) {
    const PieceData& P = pieces[k];
    for (int j = 0; j < k; ++j) {
      if (out.pieces[j].duplicate_of >= 0) continue;
      const PieceData& Q = pieces[j];
      PlaneBox qb = Q.box;
      qb.inflate(overlap);
      if (!qb.overlaps(P.box)) continue;
      const std::vector<bool> p_mask = on_piece(k, j);
      const int p_on_q = count(p_mask);
      if (p_on_q == 0) continue;
      const std::vector<bool> q_mask = on_piece(j, k);
      const int q_on_p = count(q_mask);
      if (p_on_q == kOverlapPoints && q_on_p == kOverlapPoints) {
        out.pieces[k].duplicate_of = j;
        const double tm = 0.5 * (P.t0 + P.t1);
        const double tq = closest_on_piece(tracks[Q.track], Q, tracks[P.track].at(tm)).first;
        flipped[k] = tracks[P.track].d(tm).dot(tracks[Q.track].d(tq)) < 0;
        duplicated[std::minmax(P.track, Q.track)].push_back(k);
        break;
      }
      // Pieces not much larger than the tolerance lie within it of everything near them (a corner): no news.
      const bool tiny = std::min(P.box.extent(), Q.box.extent()) <= 10 * overlap;
      if (!tiny && (p_on_q >= 2 || q_on_p >= 2) && !departs_from_shared_end(P, Q, p_mask, q_mask, join)) {
        out.notes.push_back("piece " + std::to_string(k) + " of " + tracks[P.track].name() +
                            " partly overlaps piece " + std::to_string(j) + " of " + tracks[Q.track].name() +
                            " (" + std::to_string(std::max(p_on_q, q_on_p)) + " of " +
                            std::to_string(kOverlapPoints) + " test points shared); both kept");
      }
    }
  }

  for (const auto& [key, list] : duplicated) {
    std::string which;
    for (int k : list) which += (which.empty() ? "" : ", ") + std::to_string(k);
    const std::string who =
        key.first == key.second
            ? tracks[key.first].name() + " traces arcs of itself again"
            : tracks[key.first].name() + " and " + tracks[key.second].name() + " trace the same arcs";
    out.notes.push_back(who + " (pieces " + which + " repeat earlier ones): each arc is counted once");
  }
  // Contacts: one note per pair of curves, unless the pair's overlap was resolved into duplicate pieces.
  {
    std::map<std::pair<int, int>, std::pair<int, Vec>> by_pair;
    for (const Contact& c : contacts) {
      auto key = std::minmax(c.a, c.b);
      auto it = by_pair.find(key);
      if (it == by_pair.end()) {
        by_pair.emplace(key, std::make_pair(1, c.point));
      } else {
        ++it->second.first;
      }
    }
    for (const auto& [key, value] : by_pair) {
      if (duplicated.count(key)) continue;  // the overlap is explained: its pieces are recognised as one
      const std::string who = key.first == key.second
                                  ? tracks[key.first].name() + " touches or overlaps itself"
                                  : tracks[key.first].name() + " and " + tracks[key.second].name() +
                                        " touch tangentially or overlap";
      out.notes.push_back(who + " (" + std::to_string(value.first) + " contact points, e.g. " +
                          describe(value.second) + "); not cut there");
    }
  }

  // Step 6: classification by reachability just off both sides, the middle first.
  // The distance from x (a point of `piece`) to the nearest other curve, up to 4 side offsets: the piece's
  // own segments are left out, and so are curves within the overlap tolerance (the same arc traced again).
  auto clearance = [&](const PieceData& piece, const Vec& x) {
    double nearest = 4 * options.side_offset * scale;
    PlaneBox q;
    q.add(x);
    q.inflate(nearest);
    const Track& own = tracks[piece.track];
    for (int k : grid.query(q)) {
      const Segment& seg = segments[k];
      const Track& B = tracks[seg.track];
      const double b0 = B.s[seg.i], b1 = B.s[seg.i + 1], mid = 0.5 * (b0 + b1);
      if (B.index == own.index && ((mid > piece.t0 && mid < piece.t1) ||
                                   (own.closed && mid + own.L > piece.t0 && mid + own.L < piece.t1)))
        continue;
      const auto [polyline, lambda] = segment_distance(x, B.p[seg.i], B.p[seg.i + 1]);
      if (polyline - 2 * B.dev[seg.i] > nearest) continue;
      const double t = refine_closest(B, x, b0 + lambda * (b1 - b0), b0, b1);
      const double d = (B.at(t) - x).norm();
      if (d > overlap) nearest = std::min(nearest, d);
    }
    return nearest;
  };
  std::vector<double> fractions;
  {
    const int m = options.classification_points;
    for (int k = 0; k < m; ++k) fractions.push_back((k + 0.5) / m);
    std::stable_sort(fractions.begin(), fractions.end(),
                     [](double a, double b) { return std::fabs(a - 0.5) < std::fabs(b - 0.5); });
  }
  for (int k = 0; k < n_pieces; ++k) {
    if (out.pieces[k].duplicate_of >= 0) continue;
    const PieceData& piece = pieces[k];
    const Track& track = tracks[piece.track];
    // Test points at fractions of the piece's length in the plane, not of its parameter: next to a fold the
    // plane distance grows with the square of the parameter, and a parameter fraction would put a test point
    // almost on the piece's end, where the offset would reach past the curve that meets it there.
    std::vector<double> along{0.0};
    for (std::size_t i = 0; i + 1 < piece.points.size(); ++i)
      along.push_back(along.back() + (piece.points[i + 1] - piece.points[i]).norm());
    const double plane_length = along.back();
    int left = 0, right = 0, tested = 0;
    double smallest_offset = kInf;
    for (double f : fractions) {
      const std::size_t i = static_cast<std::size_t>(
          std::upper_bound(along.begin(), along.end(), f * plane_length) - along.begin() - 1);
      const std::size_t j = std::min(i, along.size() - 2);
      const double w =
          along[j + 1] > along[j] ? (f * plane_length - along[j]) / (along[j + 1] - along[j]) : 0.0;
      const double t = piece.params[j] + std::clamp(w, 0.0, 1.0) * (piece.params[j + 1] - piece.params[j]);
      // The offset stays well below the distance to the piece's ends and to every other curve, so that the
      // test points are beside this piece and not beyond a curve that meets it at an end or runs close beside
      // it (a curve that leaves another tangentially is only ~d^2 away from it at a distance d from where it
      // leaves).
      const double offset = std::min({options.side_offset * scale, 0.1 * std::min(f, 1 - f) * plane_length,
                                      0.25 * clearance(piece, track.at(t))});
      smallest_offset = std::min(smallest_offset, offset);
      Vec d = track.d(t);
      if (!(d.norm() > 0))
        d = track.at(t + 1e-6 * (piece.t1 - piece.t0)) - track.at(t - 1e-6 * (piece.t1 - piece.t0));
      if (!(d.norm() > 0)) continue;
      const Vec normal = Vec(-d.y(), d.x()).normalized();
      const Vec x = track.at(t);
      Eigen::VectorXd hint;
      const Eigen::VectorXd* hint_ptr = nullptr;
      if (track.curve->inputs) {
        hint = track.curve->inputs(track.wrap(t));
        hint_ptr = &hint;
      }
      left += reachable(x + offset * normal, hint_ptr) ? 1 : 0;
      right += reachable(x - offset * normal, hint_ptr) ? 1 : 0;
      ++tested;
    }
    if (smallest_offset < 1e-3 * options.side_offset * scale) {
      out.notes.push_back("piece " + std::to_string(k) + " of " + track.name() + " is only " +
                          number(plane_length) + " long: its sides are tested as close as " +
                          number(smallest_offset));
    }
    PlanarPiece& result = out.pieces[k];
    result.reachable_left = 2 * left > tested;
    result.reachable_right = 2 * right > tested;
    if ((left != 0 && left != tested) || (right != 0 && right != tested)) {
      out.notes.push_back("piece " + std::to_string(k) + " of " + track.name() +
                          ": reachability changes along it (left " + std::to_string(left) + " of " +
                          std::to_string(tested) + ", right " + std::to_string(right) + " of " +
                          std::to_string(tested) + " test points); the majority decides");
    }
    result.kind = result.reachable_left != result.reachable_right ? PieceKind::kOuter : PieceKind::kInterior;
    if (!result.reachable_left && !result.reachable_right) {
      out.notes.push_back(
          "piece " + std::to_string(k) + " of " + track.name() +
          " is unreachable on both sides (a curve of zero thickness, or outside the workspace): "
          "treated as interior");
    }
  }
  for (int k = 0; k < n_pieces; ++k) {
    PlanarPiece& result = out.pieces[k];
    if (result.duplicate_of < 0) continue;
    const PlanarPiece& original = out.pieces[result.duplicate_of];
    result.kind = original.kind;
    result.reachable_left = flipped[k] ? original.reachable_right : original.reachable_left;
    result.reachable_right = flipped[k] ? original.reachable_left : original.reachable_right;
  }

  // Step 7: loops of outer pieces, each oriented with the reachable side on its left.
  std::vector<int> outer;
  for (int k = 0; k < n_pieces; ++k)
    if (out.pieces[k].kind == PieceKind::kOuter && out.pieces[k].duplicate_of < 0) outer.push_back(k);
  auto oriented_begin = [&](int k) {
    return out.pieces[k].reachable_left ? out.pieces[k].begin : out.pieces[k].end;
  };
  auto oriented_end = [&](int k) {
    return out.pieces[k].reachable_left ? out.pieces[k].end : out.pieces[k].begin;
  };
  // Directions at a vertex: leaving it along a piece, and back along the piece that arrives there.
  auto rho = [&](int k) { return std::min(1e-4 * scale, 0.1 * pieces[k].box.extent()); };
  auto outgoing = [&](int k) {
    return leaving_direction(tracks[pieces[k].track], pieces[k], out.pieces[k].reachable_left, rho(k));
  };
  auto arriving_back = [&](int k) {
    return leaving_direction(tracks[pieces[k].track], pieces[k], !out.pieces[k].reachable_left, rho(k));
  };
  std::vector<bool> used(n_pieces, false);
  std::vector<int> unchained;
  std::vector<double> bridged;  // gaps closed by a straight segment
  const double quadrature = options.quadrature_tolerance * scale * scale;
  int unresolved = 0;
  std::vector<double> integral(n_pieces, 0.0);
  for (int k : outer) {
    // Start from every 64th polyline segment (a quarter of a circle at the default sampling): 8-point
    // Gauss-Legendre is exact to rounding over such a stretch of a smooth curve, and the bisection adds
    // points only where it is not (the patch junctions of a branch).
    const PieceData& p = pieces[k];
    const Track& track = tracks[p.track];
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
        integral[k] += green_integral(track, centre, nodes[i], nodes[i + 1], quadrature, 0, unresolved);
      }
    }
  }
  std::vector<bool> banned(n_pieces, false);  // dead ends: outer pieces after which no piece goes on
  // Follows outer pieces from `first` until it is back at `first`'s start; false at a dead end. The pieces of
  // the chain are marked used while it is built and released when it fails.
  auto follow = [&](int first, std::vector<int>& chain, std::vector<double>& gaps) {
    chain.assign(1, first);
    gaps.clear();
    used[first] = true;
    bool closed = false;
    while (chain.size() <= outer.size()) {
      const int current = chain.back();
      const Vec e = oriented_end(current);
      const Vec back = arriving_back(current);
      int best = -1;
      double best_angle = kInf;
      for (int k : outer) {
        if ((used[k] && k != first) || banned[k]) continue;
        if ((oriented_begin(k) - e).norm() > join) continue;
        const Vec d = outgoing(k);
        // Clockwise angle from `back` to d, in (0, 2 pi]: the first edge clockwise is the next edge of the
        // face on the left.
        double cw = std::atan2(-cross(back, d), back.dot(d));
        if (cw <= 0) cw += 2 * M_PI;
        if (cw < best_angle) {
          best_angle = cw;
          best = k;
        }
      }
      if (best < 0) {
        // No piece starts here: a piece too small to classify (at a corner, below the side offset) may be
        // missing. Bridge to the nearest start within the side offset, with a straight segment that the area
        // includes; its error is of the order of the gap squared.
        double nearest = options.side_offset * scale;
        for (int k : outer) {
          if ((used[k] && k != first) || banned[k]) continue;
          if (k == first && chain.size() == 1) continue;  // a piece does not close on itself through a gap
          const double gap = (oriented_begin(k) - e).norm();
          if (gap <= nearest) {
            nearest = gap;
            best = k;
          }
        }
        if (best < 0) break;
        gaps.push_back(nearest);
      }
      if (best == first) {
        closed = true;
        break;
      }
      chain.push_back(best);
      used[best] = true;
    }
    if (!closed)
      for (int k : chain) used[k] = false;
    return closed;
  };
  for (int first : outer) {
    if (used[first] || banned[first]) continue;
    std::vector<int> chain;
    std::vector<double> gaps;
    bool closed = false;
    // A dead end (a misclassified piece that dangles from the boundary, or a gap) is left out and the chain
    // is tried again: the vertices before it choose their next best way on.
    while (!(closed = follow(first, chain, gaps)) && chain.size() > 1) banned[chain.back()] = true;
    if (!closed) {
      banned[first] = true;
      continue;
    }
    RegionLoop loop;
    const int loop_index = static_cast<int>(out.loops.size());
    for (std::size_t i = 0; i < chain.size(); ++i) {
      const int k = chain[i];
      const PieceData& p = pieces[k];
      const bool reversed = !out.pieces[k].reachable_left;
      loop.pieces.push_back(k);
      loop.reversed.push_back(reversed);
      out.pieces[k].loop = loop_index;
      loop.signed_area += reversed ? -integral[k] : integral[k];
      // The straight gap to the next piece's start (zero up to the join tolerance) closes the loop exactly.
      const Vec next_begin = oriented_begin(chain[(i + 1) % chain.size()]);
      loop.signed_area += 0.5 * cross(oriented_end(k) - centre, next_begin - centre);
      const std::size_t n = p.points.size();
      for (std::size_t j = 0; j + 1 < n; ++j)
        loop.outline.push_back(reversed ? p.points[n - 1 - j] : p.points[j]);
    }
    // A chain that runs out along a curve and back along another trace of it (two branches on one arc,
    // classified apart) closes without enclosing anything: no loop, and its pieces stay unchained.
    double perimeter = 0.0;
    for (std::size_t j = 0; j < loop.outline.size(); ++j)
      perimeter += (loop.outline[(j + 1) % loop.outline.size()] - loop.outline[j]).norm();
    if (std::fabs(loop.signed_area) <= kEmptyLoop * perimeter * perimeter) {
      for (int k : chain) out.pieces[k].loop = -1;
      out.notes.push_back(
          "a chain of outer pieces closes without enclosing any area (it runs back along "
          "itself); it is no loop");
      continue;
    }
    bridged.insert(bridged.end(), gaps.begin(), gaps.end());
    out.area += loop.signed_area;
    out.loops.push_back(std::move(loop));
  }
  for (int k : outer)
    if (out.pieces[k].loop < 0) unchained.push_back(k);
  if (!unchained.empty()) {
    std::string list;
    for (int k : unchained) list += (list.empty() ? "" : ", ") + std::to_string(k);
    out.notes.push_back("outer pieces that do not chain into a closed loop, left out of the area: " + list);
  }
  if (!bridged.empty()) {
    out.notes.push_back(std::to_string(bridged.size()) +
                        " gap(s) in the loops bridged by straight segments, up to " +
                        number(*std::max_element(bridged.begin(), bridged.end())) + " long");
  }
  if (unresolved > 0) {
    out.notes.push_back("the area integral did not reach its tolerance on " + std::to_string(unresolved) +
                        " subintervals (a curve that is not smooth there?)");
  }
  return out;
}

}  // namespace frontier
