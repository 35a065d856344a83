// Slices to surfaces: lofting, caps and slice volumes (level placement is in level_placement.cpp, the
// mesh's enclosed volume and checks in mesh_check.cpp, the PLY/OBJ/SVG writers in cli/output/mesh_files.cpp).
// The method and its special cases are described in surface_mesh.hpp; comments here say why the code does
// what it does.
#include "frontier/surface_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <locale>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace frontier {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double shoelace(const std::vector<Vec2>& p) {
  double s = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i) s += cross2(p[i], p[(i + 1) % n]);
  return s / 2;
}

// Even-odd rule; a point exactly on an edge may go either way, which the callers tolerate (they look at
// many points).
bool inside_polygon(const Vec2& q, const std::vector<Vec2>& poly) {
  bool in = false;
  for (size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) in = !in;
    }
  }
  return in;
}

// Proper crossing of segments ab and cd (touching at an end does not count).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double point_segment_distance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

std::vector<Vec2> planar(const std::vector<Vec3>& p) {
  std::vector<Vec2> q;
  q.reserve(p.size());
  for (const Vec3& v : p) q.emplace_back(v.x(), v.y());
  return q;
}

// n points equally spaced in arclength along a polyline (closed: round the loop from the first point; open:
// from the first point to the last, both included).
std::vector<Vec2> resample(const std::vector<Vec2>& p, int n, bool closed) {
  const size_t m = p.size();
  const size_t segments = closed ? m : m - 1;
  std::vector<double> s(segments + 1, 0.0);
  for (size_t i = 0; i < segments; ++i) s[i + 1] = s[i] + (p[(i + 1) % m] - p[i]).norm();
  const double total = s.back();
  std::vector<Vec2> out;
  out.reserve(static_cast<size_t>(n));
  if (total <= 0) {
    out.assign(static_cast<size_t>(n), p[0]);
    return out;
  }
  size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double target = closed ? total * k / n : total * k / (n - 1);
    while (seg + 1 < segments && s[seg + 1] <= target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(p[seg] + t * (p[(seg + 1) % m] - p[seg]));
  }
  if (!closed) out.back() = p.back();  // exactly the end, not the end plus rounding
  return out;
}

double polyline_length(const std::vector<Vec2>& p, bool closed) {
  double l = 0;
  for (size_t i = 0; i + 1 < p.size(); ++i) l += (p[i + 1] - p[i]).norm();
  if (closed && p.size() > 1) l += (p.front() - p.back()).norm();
  return l;
}

struct Builder {
  SurfaceMesh mesh;
  int add(const Vec2& p, double z) {
    mesh.vertices.emplace_back(p.x(), p.y(), z);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }
  void triangle(int a, int b, int c) { mesh.triangles.push_back({a, b, c}); }
};

// One resampled loop of one level, with its vertices in the mesh.
struct Ring {
  int level = 0;
  int input = 0;  // index of the loop in its slice, for notes
  double z = 0;
  bool hole = false;
  bool apex = false;
  std::vector<Vec2> pts;  // resampled, or the apex alone
  std::vector<int> ids;   // vertex indices, parallel to pts
  Vec2 centroid = Vec2::Zero();
  double area = 0;                    // |shoelace| of the input loop
  bool below = false, above = false;  // joined to a loop of the previous / next level
};

bool regions_overlap(const Ring& a, const Ring& b) {
  if (a.apex && b.apex) return false;
  if (a.apex) return inside_polygon(a.pts[0], b.pts);
  if (b.apex) return inside_polygon(b.pts[0], a.pts);
  // Disjoint boxes: nothing below is quadratic in the loops' sizes for loops far apart.
  Eigen::AlignedBox2d box_a, box_b;
  for (const Vec2& p : a.pts) box_a.extend(p);
  for (const Vec2& p : b.pts) box_b.extend(p);
  if (!box_a.intersects(box_b)) return false;
  for (const Vec2& p : a.pts)
    if (inside_polygon(p, b.pts)) return true;
  for (const Vec2& p : b.pts)
    if (inside_polygon(p, a.pts)) return true;
  const size_t n = a.pts.size(), m = b.pts.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j)
      if (segments_cross(a.pts[i], a.pts[(i + 1) % n], b.pts[j], b.pts[(j + 1) % m])) return true;
  return false;
}

// An open strip between two chains, the lower at one level and the upper at the next; the first points of
// the two chains are joined, and so are the last points. The strip advances on the chain that is less far
// along in normalised arclength; on a tie the shorter diagonal is taken, except at the very last step, where
// `last_tie_lower` decides (the pants need the single loop's side to advance first there, see the header).
// Triangles: advancing on the lower chain gives (l, l', u), on the upper (l, u', u): both have the outward
// normal when the chains run with the solid on their left.
void stitch_chains(const std::vector<int>& lid, const std::vector<Vec3>& lp, const std::vector<int>& uid,
                   const std::vector<Vec3>& up, bool last_tie_lower, Builder& out) {
  auto parameters = [](const std::vector<Vec3>& p) {
    std::vector<double> t(p.size(), 0.0);
    for (size_t i = 1; i < p.size(); ++i) t[i] = t[i - 1] + (p[i] - p[i - 1]).norm();
    const double total = t.back();
    for (size_t i = 0; i < p.size(); ++i)
      t[i] = total > 0 ? t[i] / total : static_cast<double>(i) / static_cast<double>(p.size() - 1);
    t.back() = 1;
    return t;
  };
  const std::vector<double> tl = parameters(lp), tu = parameters(up);
  const size_t nl = lp.size(), nu = up.size();
  size_t i = 0, j = 0;
  constexpr double kTie = 1e-12;
  while (i + 1 < nl || j + 1 < nu) {
    bool lower;
    if (i + 1 == nl) {
      lower = false;
    } else if (j + 1 == nu) {
      lower = true;
    } else if (std::abs(tl[i + 1] - tu[j + 1]) <= kTie) {
      if (i + 2 == nl && j + 2 == nu)
        lower = last_tie_lower;
      else
        lower = (lp[i + 1] - up[j]).squaredNorm() <= (lp[i] - up[j + 1]).squaredNorm();
    } else {
      lower = tl[i + 1] < tu[j + 1];
    }
    if (lower) {
      out.triangle(lid[i], lid[i + 1], uid[j]);
      ++i;
    } else {
      out.triangle(lid[i], uid[j + 1], uid[j]);
      ++j;
    }
  }
}

Vec3 lift(const Vec2& p, double z) { return Vec3(p.x(), p.y(), z); }

// The chain of ring r from position `from` forward `steps` steps (positions taken modulo the ring's size).
void ring_chain(const Ring& r, size_t from, size_t steps, std::vector<int>& ids, std::vector<Vec3>& pts) {
  ids.clear();
  pts.clear();
  const size_t n = r.pts.size();
  for (size_t k = 0; k <= steps; ++k) {
    ids.push_back(r.ids[(from + k) % n]);
    pts.push_back(lift(r.pts[(from + k) % n], r.z));
  }
}

// One loop to one loop (or to an apex).
void stitch_rings(const Ring& lo, const Ring& hi, Builder& out) {
  if (lo.apex && hi.apex) return;
  if (lo.apex || hi.apex) {
    const Ring& ring = lo.apex ? hi : lo;
    const int apex = lo.apex ? lo.ids[0] : hi.ids[0];
    const size_t n = ring.ids.size();
    for (size_t i = 0; i < n; ++i) {
      const int a = ring.ids[i], b = ring.ids[(i + 1) % n];
      if (lo.apex)
        out.triangle(apex, b, a);
      else
        out.triangle(a, b, apex);
    }
    return;
  }
  // The start alignment without twist: relative to the centroids, the cyclic shift with the least sum of
  // squared distances between points that are equally far along.
  const size_t n = lo.pts.size(), m = hi.pts.size();
  size_t best_shift = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < m; ++s) {
    double sum = 0;
    for (size_t i = 0; i < n; ++i) {
      const size_t j = (s + (i * m + n / 2) / n) % m;
      sum += ((lo.pts[i] - lo.centroid) - (hi.pts[j] - hi.centroid)).squaredNorm();
    }
    if (sum < best) best = sum, best_shift = s;
  }
  std::vector<int> lid, uid;
  std::vector<Vec3> lp, up;
  ring_chain(lo, 0, n, lid, lp);
  ring_chain(hi, best_shift, m, uid, up);
  stitch_chains(lid, lp, uid, up, true, out);
}

// One loop at one level to two at the other: see the header. Returns false (nothing emitted) when the
// single loop cannot be cut at two distinct vertices.
bool stitch_pants(const Ring& single, const Ring& b1_in, const Ring& b2_in, bool single_lower, Builder& out) {
  const Ring* b1 = &b1_in;
  const Ring* b2 = &b2_in;
  size_t pi = 0, qi = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < b1->pts.size(); ++i)
    for (size_t j = 0; j < b2->pts.size(); ++j) {
      const double d = (b1->pts[i] - b2->pts[j]).squaredNorm();
      if (d < best) best = d, pi = i, qi = j;
    }
  const Vec2 p = b1->pts[pi], q = b2->pts[qi];
  if (!(best > 0)) return false;
  const Vec2 d = (q - p).normalized();
  // Walking the loops in their direction (solid on the left), a_s is where the single loop passes the
  // bridge on the side that the walk reaches going from B1 to B2: to the right of d for outer loops
  // (counter-clockwise), to the left for holes.
  const Vec2 n = single.hole ? Vec2(-d.y(), d.x()) : Vec2(d.y(), -d.x());
  const Vec2 mid = (p + q) / 2;
  size_t as = 0, at = 0;
  double best_s = -2, best_t = -2;
  for (size_t k = 0; k < single.pts.size(); ++k) {
    const Vec2 r = single.pts[k] - mid;
    const double len = r.norm();
    if (!(len > 0)) continue;
    const double c = r.dot(n) / len;
    if (c > best_s) best_s = c, as = k;
    if (-c > best_t) best_t = -c, at = k;
  }
  if (as == at || best_s <= 0 || best_t <= 0) return false;
  const size_t ns = single.pts.size();
  const int P = b1->ids[pi], Q = b2->ids[qi], AS = single.ids[as], AT = single.ids[at];
  std::vector<int> sid, cid;
  std::vector<Vec3> sp, cp;
  // B1: the single loop from a_t forward to a_s, B1 from p all the way round to p.
  ring_chain(single, at, (as + ns - at) % ns, sid, sp);
  ring_chain(*b1, pi, b1->pts.size(), cid, cp);
  if (single_lower)
    stitch_chains(sid, sp, cid, cp, true, out);
  else
    stitch_chains(cid, cp, sid, sp, false, out);
  // The crotch at a_s (from B1 to B2 across the bridge), then B2, then the crotch at a_t.
  if (single_lower)
    out.triangle(AS, Q, P);
  else
    out.triangle(P, Q, AS);
  ring_chain(single, as, (at + ns - as) % ns, sid, sp);
  ring_chain(*b2, qi, b2->pts.size(), cid, cp);
  if (single_lower)
    stitch_chains(sid, sp, cid, cp, true, out);
  else
    stitch_chains(cid, cp, sid, sp, false, out);
  if (single_lower)
    out.triangle(AT, P, Q);
  else
    out.triangle(Q, P, AT);
  return true;
}

// Ear clipping of a simple polygon, counter-clockwise, possibly with repeated vertices (bridges to holes):
// positions that carry the same vertex id as a corner of the candidate ear are not tested against it.
// Among the valid ears the one with the largest smallest angle is clipped, which keeps slivers out of caps.
// Returns false if it had to clip a non-ear (a polygon that is not simple).
bool ear_clip(std::vector<int> ids, std::vector<Vec2> pts, std::vector<std::array<int, 3>>& tris) {
  bool clean = true;
  auto min_angle_cos = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    auto cosine = [](const Vec2& o, const Vec2& x, const Vec2& y) {
      const Vec2 u = x - o, v = y - o;
      return u.dot(v) / std::max(u.norm() * v.norm(), 1e-300);
    };
    return std::max({cosine(a, b, c), cosine(b, c, a), cosine(c, a, b)});
  };
  while (ids.size() > 3) {
    const size_t n = ids.size();
    double area_scale = 0;
    for (size_t i = 0; i < n; ++i)
      area_scale = std::max(area_scale, (pts[(i + 1) % n] - pts[i]).squaredNorm());
    std::vector<bool> reflex(n);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 &a = pts[(i + n - 1) % n], &b = pts[i], &c = pts[(i + 1) % n];
      reflex[i] = cross2(b - a, c - b) <= 1e-14 * area_scale;
    }
    size_t best = n;
    double best_cos = 2;
    for (size_t i = 0; i < n; ++i) {
      if (reflex[i]) continue;
      const size_t ia = (i + n - 1) % n, ic = (i + 1) % n;
      const Vec2 &a = pts[ia], &b = pts[i], &c = pts[ic];
      bool ok = true;
      for (size_t k = 0; k < n && ok; ++k) {
        if (!reflex[k] || k == ia || k == i || k == ic) continue;
        if (ids[k] == ids[ia] || ids[k] == ids[i] || ids[k] == ids[ic]) continue;
        const Vec2& x = pts[k];
        // Inside or on the ear (a reflex vertex on its diagonal would make the diagonal leave the polygon).
        if (cross2(b - a, x - a) >= 0 && cross2(c - b, x - b) >= 0 && cross2(a - c, x - c) >= 0) ok = false;
      }
      if (!ok) continue;
      const double mc = min_angle_cos(a, b, c);
      if (mc < best_cos) best_cos = mc, best = i;
    }
    if (best == n) {
      // Not simple (or rounding): clip the most convex corner so that the cap still closes the loop.
      clean = false;
      double most = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < n; ++i) {
        const double c = cross2(pts[i] - pts[(i + n - 1) % n], pts[(i + 1) % n] - pts[i]);
        if (c > most) most = c, best = i;
      }
    }
    const size_t ia = (best + n - 1) % n, ic = (best + 1) % n;
    tris.push_back({ids[ia], ids[best], ids[ic]});
    ids.erase(ids.begin() + static_cast<std::ptrdiff_t>(best));
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (ids.size() == 3) tris.push_back({ids[0], ids[1], ids[2]});
  return clean;
}

// A flat face at one level: an outer loop with the holes inside it, or a hole alone. Holes are joined to
// the polygon by a bridge between the closest pair of vertices whose segment crosses no edge.
void cap_face(const Ring* outer, const std::vector<const Ring*>& holes, bool ending, Builder& out,
              std::vector<std::string>& notes) {
  std::vector<int> ids;
  std::vector<Vec2> pts;
  const Ring* first = outer ? outer : holes.front();
  ids = first->ids;
  pts = first->pts;
  const bool face_outer = outer != nullptr;
  if (!face_outer) {  // a hole alone is clockwise: triangulate it counter-clockwise
    std::reverse(ids.begin(), ids.end());
    std::reverse(pts.begin(), pts.end());
  }
  std::vector<std::pair<Vec2, Vec2>> edges;  // every edge of the face, to test bridges against
  auto add_edges = [&edges](const std::vector<Vec2>& p) {
    for (size_t i = 0; i < p.size(); ++i) edges.emplace_back(p[i], p[(i + 1) % p.size()]);
  };
  add_edges(pts);
  if (face_outer)
    for (const Ring* h : holes) add_edges(h->pts);
  if (face_outer) {
    for (const Ring* h : holes) {
      size_t bi = 0, bj = 0;
      double best = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < pts.size(); ++i)
        for (size_t j = 0; j < h->pts.size(); ++j) {
          const double d = (pts[i] - h->pts[j]).squaredNorm();
          if (d >= best) continue;
          bool clear = true;
          for (const auto& e : edges)
            if (segments_cross(pts[i], h->pts[j], e.first, e.second)) {
              clear = false;
              break;
            }
          if (clear) best = d, bi = i, bj = j;
        }
      // The polygon goes ... pts[bi], hole from bj round to bj, pts[bi] ...
      std::vector<int> nid(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(bi + 1));
      std::vector<Vec2> npt(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(bi + 1));
      const size_t m = h->pts.size();
      for (size_t k = 0; k <= m; ++k) {
        nid.push_back(h->ids[(bj + k) % m]);
        npt.push_back(h->pts[(bj + k) % m]);
      }
      nid.insert(nid.end(), ids.begin() + static_cast<std::ptrdiff_t>(bi), ids.end());
      npt.insert(npt.end(), pts.begin() + static_cast<std::ptrdiff_t>(bi), pts.end());
      ids = std::move(nid);
      pts = std::move(npt);
    }
  }
  std::vector<std::array<int, 3>> tris;
  if (!ear_clip(ids, pts, tris))
    notes.push_back("cap at z = " + std::to_string(first->z) +
                    ": the face is not a simple polygon; some cap triangles may leave it");
  // Counter-clockwise triangles have the normal +z: right for an outer face that ends and a hole that starts.
  const bool keep = ending == face_outer;
  for (const auto& t : tris) {
    if (keep)
      out.triangle(t[0], t[1], t[2]);
    else
      out.triangle(t[0], t[2], t[1]);
  }
}

std::vector<size_t> level_order(const std::vector<SliceContours>& slices, std::vector<std::string>& notes) {
  std::vector<size_t> order(slices.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return slices[a].level < slices[b].level; });
  std::vector<size_t> kept;
  for (size_t k : order) {
    if (!kept.empty() && slices[k].level == slices[kept.back()].level) {
      notes.push_back("two slices at z = " + std::to_string(slices[k].level) + ": the second is left out");
      continue;
    }
    kept.push_back(k);
  }
  return kept;
}

double slices_scale(const std::vector<SliceContours>& slices) {
  Eigen::AlignedBox2d box;
  for (const auto& s : slices) {
    for (const auto& l : s.loops)
      for (const Vec3& p : l) box.extend(Vec2(p.x(), p.y()));
    for (const auto& l : s.open_pieces)
      for (const Vec3& p : l) box.extend(Vec2(p.x(), p.y()));
  }
  double scale = box.isEmpty() ? 0 : box.sizes().maxCoeff();
  if (!slices.empty()) scale = std::max(scale, slices.back().level - slices.front().level);
  return scale > 0 ? scale : 1;
}

// The mesh without the vertices that no triangle uses (loops left out, apexes of nothing), so that it has no
// stray points; indices renumbered in order.
SurfaceMesh compacted(SurfaceMesh mesh) {
  std::vector<int> index(mesh.vertices.size(), -1);
  for (const auto& t : mesh.triangles)
    for (int v : t) index[static_cast<size_t>(v)] = 0;
  SurfaceMesh result;
  for (size_t v = 0; v < index.size(); ++v)
    if (index[v] == 0) {
      index[v] = static_cast<int>(result.vertices.size());
      result.vertices.push_back(mesh.vertices[v]);
    }
  for (const auto& t : mesh.triangles)
    result.triangles.push_back({index[static_cast<size_t>(t[0])], index[static_cast<size_t>(t[1])],
                                index[static_cast<size_t>(t[2])]});
  result.notes = std::move(mesh.notes);
  return result;
}

}  // namespace

SurfaceMesh loft_outer(const std::vector<SliceContours>& slices, const LoftOptions& options) {
  Builder out;
  std::vector<std::string>& notes = out.mesh.notes;
  const std::vector<size_t> order = level_order(slices, notes);
  const double scale = slices_scale(slices);
  const int samples = std::max(options.samples, 3);

  // 1. Rings: every loop resampled once.
  std::vector<std::vector<Ring>> rings(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const SliceContours& s = slices[order[k]];
    for (size_t l = 0; l < s.loops.size(); ++l) {
      if (s.loops[l].empty()) continue;
      Ring r;
      r.level = static_cast<int>(k);
      r.input = static_cast<int>(l);
      r.z = s.level;
      const std::vector<Vec2> p = planar(s.loops[l]);
      const double a = shoelace(p);
      r.hole = a < 0;
      r.area = std::abs(a);
      Eigen::AlignedBox2d box;
      for (const Vec2& v : p) box.extend(v);
      Vec2 c = Vec2::Zero();
      for (const Vec2& v : p) c += v;
      r.centroid = c / static_cast<double>(p.size());
      if (p.size() < 3 || box.sizes().maxCoeff() <= options.apex_fraction * scale) {
        r.apex = true;
        r.hole = false;
        r.pts = {r.centroid};
      } else {
        r.pts = s.placed ? p : resample(p, samples, true);
        Vec2 rc = Vec2::Zero();
        for (const Vec2& v : r.pts) rc += v;
        r.centroid = rc / static_cast<double>(r.pts.size());
      }
      for (const Vec2& v : r.pts) r.ids.push_back(out.add(v, r.z));
      rings[k].push_back(std::move(r));
    }
    // Orientation is trusted, not repaired: a clockwise loop outside every outer loop is most likely an
    // outer loop traversed the wrong way, and its solid will come out inside out.
    for (const Ring& h : rings[k]) {
      if (!h.hole) continue;
      const bool enclosed = std::any_of(rings[k].begin(), rings[k].end(), [&h](const Ring& o) {
        return !o.hole && !o.apex && inside_polygon(h.pts[0], o.pts);
      });
      if (!enclosed)
        notes.push_back("hole (clockwise loop) " + std::to_string(h.input) + " at " + at_level(h.z) +
                        " lies in no outer loop: is it an outer loop traversed clockwise?");
    }
  }

  // 2. Joining consecutive levels, component by component of the overlap graph.
  for (size_t k = 0; k + 1 < rings.size(); ++k) {
    std::vector<Ring>& lo = rings[k];
    std::vector<Ring>& hi = rings[k + 1];
    const size_t nl = lo.size(), nh = hi.size();
    std::vector<size_t> parent(nl + nh);
    std::iota(parent.begin(), parent.end(), size_t{0});
    auto root_of = [&parent](size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (size_t i = 0; i < nl; ++i)
      for (size_t j = 0; j < nh; ++j)
        if (lo[i].hole == hi[j].hole && regions_overlap(lo[i], hi[j])) parent[root_of(i)] = root_of(nl + j);
    std::map<size_t, std::pair<std::vector<size_t>, std::vector<size_t>>> components;
    for (size_t i = 0; i < nl; ++i) components[root_of(i)].first.push_back(i);
    for (size_t j = 0; j < nh; ++j) components[root_of(nl + j)].second.push_back(j);
    for (const auto& component : components) {
      const std::vector<size_t>& ls = component.second.first;
      const std::vector<size_t>& hs = component.second.second;
      if (ls.empty() || hs.empty()) continue;  // capped in step 3
      bool joined = false;
      if (ls.size() == 1 && hs.size() == 1) {
        stitch_rings(lo[ls[0]], hi[hs[0]], out);
        joined = true;
      } else if ((ls.size() == 1 && hs.size() == 2) || (ls.size() == 2 && hs.size() == 1)) {
        const bool single_lower = ls.size() == 1;
        const Ring& single = single_lower ? lo[ls[0]] : hi[hs[0]];
        const Ring& b1 = single_lower ? hi[hs[0]] : lo[ls[0]];
        const Ring& b2 = single_lower ? hi[hs[1]] : lo[ls[1]];
        if (!single.apex && !b1.apex && !b2.apex) joined = stitch_pants(single, b1, b2, single_lower, out);
        notes.push_back(std::string(joined ? "joined" : "could not join") + " a " +
                        (single_lower ? "split" : "merge") + (single.hole ? " of holes" : "") + " between " +
                        at_level(lo[0].z) + " and " + at_level(hi[0].z) +
                        (joined ? " (pair of pants, bridge at the saddle)" : "; capped instead"));
      } else {
        notes.push_back(std::to_string(ls.size()) + " loops joined to " + std::to_string(hs.size()) +
                        " between " + at_level(lo[0].z) + " and " + at_level(hi[0].z) +
                        ": capped, not joined (the slab is missing from the mesh)");
      }
      if (joined) {
        for (size_t i : ls) lo[i].above = true;
        for (size_t j : hs) hi[j].below = true;
      }
    }
  }

  // 3. Caps, level by level: the loops that end there and the loops that start there.
  for (size_t k = 0; k < rings.size(); ++k) {
    for (const bool ending : {true, false}) {
      std::vector<const Ring*> outers, holes;
      for (const Ring& r : rings[k]) {
        const bool joined_other = ending ? r.below : r.above;
        const bool joined_this = ending ? r.above : r.below;
        if (joined_this) continue;
        if (!joined_other) {
          // Isolated: noted once (on the ending pass), never capped.
          if (ending)
            notes.push_back("loop " + std::to_string(r.input) + " at " + at_level(r.z) +
                            " joins no loop above or below: left out");
          continue;
        }
        if (r.apex) continue;
        (r.hole ? holes : outers).push_back(&r);
      }
      // Each hole goes with the smallest outer loop around it.
      std::vector<std::vector<const Ring*>> face_holes(outers.size());
      std::vector<const Ring*> lone;
      for (const Ring* h : holes) {
        size_t best = outers.size();
        for (size_t o = 0; o < outers.size(); ++o)
          if (inside_polygon(h->pts[0], outers[o]->pts) &&
              (best == outers.size() || outers[o]->area < outers[best]->area))
            best = o;
        if (best < outers.size())
          face_holes[best].push_back(h);
        else
          lone.push_back(h);
      }
      for (size_t o = 0; o < outers.size(); ++o) cap_face(outers[o], face_holes[o], ending, out, notes);
      for (const Ring* h : lone) cap_face(nullptr, {h}, ending, out, notes);
    }
  }

  return compacted(std::move(out.mesh));
}

SurfaceMesh loft_open(const std::vector<SliceContours>& slices, const LoftOptions& options) {
  Builder out;
  std::vector<std::string>& notes = out.mesh.notes;
  const std::vector<size_t> order = level_order(slices, notes);
  const int samples = std::max(options.samples, 2);
  struct Piece {
    std::vector<Vec2> pts;
    std::vector<int> ids;
    double z = 0, length = 0;
    bool flip = false;                  // traversed backwards, so that ribbons of one sheet agree
    bool below = false, above = false;  // matched
  };
  std::vector<std::vector<Piece>> pieces(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    const SliceContours& s = slices[order[k]];
    for (const auto& raw : s.open_pieces) {
      if (raw.size() < 2) continue;
      Piece p;
      const std::vector<Vec2> q = planar(raw);
      p.length = polyline_length(q, false);
      if (!(p.length > 0)) continue;
      p.pts = resample(q, samples, false);
      p.z = s.level;
      for (const Vec2& v : p.pts) p.ids.push_back(out.add(v, p.z));
      pieces[k].push_back(std::move(p));
    }
  }
  auto mean_distance = [](const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    double sum = 0;
    for (const Vec2& x : a) {
      double d = std::numeric_limits<double>::infinity();
      for (size_t j = 0; j + 1 < b.size(); ++j) d = std::min(d, point_segment_distance(x, b[j], b[j + 1]));
      sum += d;
    }
    return sum / static_cast<double>(a.size());
  };
  int ribbons = 0;
  for (size_t k = 0; k + 1 < pieces.size(); ++k) {
    std::vector<Piece>& lo = pieces[k];
    std::vector<Piece>& hi = pieces[k + 1];
    const double dz = hi.empty() || lo.empty() ? 0 : hi[0].z - lo[0].z;
    std::vector<std::tuple<double, size_t, size_t>> candidates;
    for (size_t i = 0; i < lo.size(); ++i)
      for (size_t j = 0; j < hi.size(); ++j) {
        const double d = std::max(mean_distance(lo[i].pts, hi[j].pts), mean_distance(hi[j].pts, lo[i].pts));
        if (d < 0.5 * std::min(lo[i].length, hi[j].length) + dz) candidates.emplace_back(d, i, j);
      }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& candidate : candidates) {
      Piece& a = lo[std::get<1>(candidate)];
      Piece& b = hi[std::get<2>(candidate)];
      if (a.above || b.below) continue;
      a.above = b.below = true;
      // Direction: ends meet ends, and b inherits a's flip so that the sheet is consistently oriented.
      const double same = (a.pts.front() - b.pts.front()).norm() + (a.pts.back() - b.pts.back()).norm();
      const double crossed = (a.pts.front() - b.pts.back()).norm() + (a.pts.back() - b.pts.front()).norm();
      b.flip = a.flip != (crossed < same);
      auto chain = [](const Piece& p, std::vector<int>& ids, std::vector<Vec3>& pts) {
        ids = p.ids;
        pts.clear();
        for (const Vec2& v : p.pts) pts.push_back(lift(v, p.z));
        if (p.flip) {
          std::reverse(ids.begin(), ids.end());
          std::reverse(pts.begin(), pts.end());
        }
      };
      std::vector<int> lid, uid;
      std::vector<Vec3> lp, up;
      chain(a, lid, lp);
      chain(b, uid, up);
      stitch_chains(lid, lp, uid, up, true, out);
      ++ribbons;
    }
  }
  int unmatched = 0;
  for (const auto& level : pieces)
    for (const Piece& p : level)
      if (!p.below && !p.above) ++unmatched;
  if (unmatched > 0)
    notes.push_back(std::to_string(unmatched) +
                    " open pieces match no piece on either neighbouring level: left out");
  notes.push_back(std::to_string(ribbons) + " ribbons");
  return compacted(std::move(out.mesh));
}

double slice_area(const SliceContours& slice) {
  double a = 0;
  for (const auto& loop : slice.loops) a += shoelace(planar(loop));
  return a;
}

double slice_volume(const std::vector<SliceContours>& slices) {
  std::vector<std::string> ignored;
  const std::vector<size_t> order = level_order(slices, ignored);
  const size_t n = order.size();
  if (n < 2) return 0;
  std::vector<double> z(n), f(n);
  for (size_t k = 0; k < n; ++k) z[k] = slices[order[k]].level, f[k] = slice_area(slices[order[k]]);
  if (n == 2) return (z[1] - z[0]) * (f[0] + f[1]) / 2;
  double v = 0;
  size_t k = 0;
  // Simpson on uneven pairs of intervals: the integral of the quadratic through (z_k, z_k+1, z_k+2).
  for (; k + 2 < n; k += 2) {
    const double h0 = z[k + 1] - z[k], h1 = z[k + 2] - z[k + 1];
    v += (h0 + h1) / 6 *
         ((2 - h1 / h0) * f[k] + (h0 + h1) * (h0 + h1) / (h0 * h1) * f[k + 1] + (2 - h0 / h1) * f[k + 2]);
  }
  if (k + 1 < n) {
    // One interval left: the last three levels' quadratic, integrated over the last interval only.
    const double h0 = z[n - 2] - z[n - 3], h1 = z[n - 1] - z[n - 2];
    v += h1 * (f[n - 1] * (2 * h1 + 3 * h0) / (6 * (h0 + h1)) + f[n - 2] * (h1 + 3 * h0) / (6 * h0) -
               f[n - 3] * h1 * h1 / (6 * h0 * (h0 + h1)));
  }
  return v;
}
}  // namespace frontier
