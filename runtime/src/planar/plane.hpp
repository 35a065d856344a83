// Geometry of the output plane shared by the stages of the planar analysis: points, boxes, segment distances,
// the way numbers are printed in notes, and the relative tolerances that every stage uses alike.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace frontier::planar {

using Vec = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two parameters of one curve closer than this (times its length) are the same parameter.
constexpr double kSameParameter = 1e-9;
// Two solutions of point(s_a) = point(s_b) on one curve closer than this (times its length) are the trivial
// solution s_a = s_b, which every curve has; Newton converges slowly to it near a fold.
constexpr double kTrivialSelf = 1e-6;
// Newton iterations for crossings and closest points; both converge in a handful where they converge at all.
constexpr int kNewtonIterations = 60;

inline double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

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

// A box around a point, `margin` on every side.
inline PlaneBox box_around(const Vec& p, double margin) {
  PlaneBox q;
  q.add(p);
  q.inflate(margin);
  return q;
}

// Distance from x to the segment [a, b], and the segment's parameter in [0, 1] of the closest point.
inline std::pair<double, double> segment_distance(const Vec& x, const Vec& a, const Vec& b) {
  const Vec r = b - a;
  const double len2 = r.squaredNorm();
  const double lambda = len2 > 0 ? std::clamp((x - a).dot(r) / len2, 0.0, 1.0) : 0.0;
  return {(a + lambda * r - x).norm(), lambda};
}

// A number in a note: three significant digits.
inline std::string number(double x) {
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

// A point in a note: six significant digits.
inline std::string describe(const Vec& p) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

// "a, b, c": a list in a note.
template <class Range, class Format>
std::string join_list(const Range& items, Format format) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + format(item);
  return text;
}

}  // namespace frontier::planar
