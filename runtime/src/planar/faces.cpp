// The cycles of half-edges that bound the faces of the arrangement of pieces (see faces.hpp).
#include "planar/faces.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace frontier::planar {
namespace {

// The ends of the pieces that are no duplicates: end 2k is piece k's end at t0, end 2k + 1 its end at t1.
// The half-edge that leaves a vertex along end e has the same index e (2k: piece k forwards), and it arrives
// at its other end, e ^ 1.
struct Ends {
  std::vector<Vec> point;
  std::vector<double> angle;  // of the direction in which the piece leaves the end
  std::vector<bool> present;  // false for a duplicate's ends
  std::vector<bool> edge;     // the piece is an edge of the arrangement (is_edge)
};

Ends piece_ends(const PlanarAnalysis& state) {
  const std::size_t n = state.pieces.size();
  Ends ends;
  ends.point.assign(2 * n, Vec::Zero());
  ends.angle.assign(2 * n, 0.0);
  ends.present.assign(2 * n, false);
  ends.edge.assign(2 * n, false);
  for (std::size_t k = 0; k < n; ++k) {
    if (state.out.pieces[k].duplicate_of >= 0) continue;
    const PieceData& piece = state.pieces[k];
    const Track& track = state.tracks[piece.track];
    const double rho = leaving_distance(state, piece);
    for (const bool at_start : {true, false}) {
      const std::size_t e = 2 * k + (at_start ? 0 : 1);
      const Vec d = leaving_direction(track, piece, at_start, rho);
      ends.point[e] = at_start ? piece.points.front() : piece.points.back();
      ends.angle[e] = std::atan2(d.y(), d.x());
      ends.present[e] = true;
      ends.edge[e] = is_edge(state, static_cast<int>(k));
    }
  }
  return ends;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Groups ends within `distance` of each other: `order` holds the ends sorted by x.
void join_within(const Ends& ends, const std::vector<int>& order, double distance, std::vector<int>& parent) {
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const Vec& a = ends.point[order[i]];
      const Vec& b = ends.point[order[j]];
      if (b.x() - a.x() > distance) break;
      if ((a - b).norm() <= distance) parent[find_root(parent, order[i])] = find_root(parent, order[j]);
    }
  }
}

// The vertices: ends within the vertex resolution of each other, grouped transitively (so that every end is
// at exactly one vertex), and the two ends of a piece too short to be an edge; each vertex's edge ends in
// counter-clockwise order of their directions.
std::vector<std::vector<int>> vertices(const PlanarAnalysis& state, const Ends& ends) {
  const int n = static_cast<int>(ends.point.size());
  std::vector<int> order;
  for (int e = 0; e < n; ++e)
    if (ends.present[e]) order.push_back(e);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return ends.point[a].x() < ends.point[b].x() || (ends.point[a].x() == ends.point[b].x() && a < b);
  });
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  join_within(ends, order, vertex_resolution(state), parent);
  // A piece too short to be an edge joins the vertices at its ends into one, and has no place in it.
  for (int e : order)
    if (!ends.edge[e]) parent[find_root(parent, e)] = find_root(parent, e ^ 1);
  std::vector<std::vector<int>> by_root(n);
  for (int e : order)
    if (ends.edge[e]) by_root[find_root(parent, e)].push_back(e);
  std::vector<std::vector<int>> out;
  for (std::vector<int>& v : by_root) {
    if (v.empty()) continue;
    std::sort(v.begin(), v.end(), [&](int a, int b) {
      return ends.angle[a] < ends.angle[b] || (ends.angle[a] == ends.angle[b] && a < b);
    });
    out.push_back(std::move(v));
  }
  return out;
}

// next[h]: the half-edge after h on its cycle. h arrives along end h ^ 1; it goes on along the end next
// clockwise from that one at the vertex (the first turn to the left, which keeps the face on the left), or
// back along its own piece at a dangling end.
std::vector<int> successors(const std::vector<std::vector<int>>& at_vertex, std::size_t ends) {
  std::vector<int> clockwise_next(ends, -1);
  for (const std::vector<int>& v : at_vertex) {
    const std::size_t m = v.size();
    for (std::size_t i = 0; i < m; ++i) clockwise_next[v[i]] = v[(i + m - 1) % m];
  }
  std::vector<int> next(ends, -1);
  for (std::size_t h = 0; h < ends; ++h)
    if (clockwise_next[h ^ 1] >= 0) next[h] = clockwise_next[h ^ 1];
  return next;
}

}  // namespace

double vertex_resolution(const PlanarAnalysis& state) {
  return std::max(state.join, kVertexResolution * state.options.side_offset * state.scale);
}

bool is_edge(const PlanarAnalysis& state, int k) {
  return state.out.pieces[k].duplicate_of < 0 && state.pieces[k].box.extent() > vertex_resolution(state);
}

double leaving_distance(const PlanarAnalysis& state, const PieceData& piece) {
  return std::min(1e-4 * state.scale, 0.1 * piece.box.extent());
}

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

FaceCycles trace_faces(const PlanarAnalysis& state) {
  const Ends ends = piece_ends(state);
  const std::vector<int> next = successors(vertices(state, ends), ends.point.size());
  const std::size_t n = state.pieces.size();
  FaceCycles faces;
  faces.left.assign(n, -1);
  faces.right.assign(n, -1);
  for (std::size_t first = 0; first < next.size(); ++first) {
    if (next[first] < 0 || (first % 2 == 0 ? faces.left : faces.right)[first / 2] >= 0) continue;
    const int cycle = static_cast<int>(faces.cycles.size());
    std::vector<HalfEdge> edges;
    // next is a permutation of the half-edges (each vertex's ends are rotated), so the walk returns to first.
    for (int h = static_cast<int>(first); edges.empty() || h != static_cast<int>(first); h = next[h]) {
      edges.push_back(HalfEdge{h / 2, h % 2 == 0});
      (h % 2 == 0 ? faces.left : faces.right)[h / 2] = cycle;
    }
    faces.cycles.push_back(std::move(edges));
  }
  return faces;
}

}  // namespace frontier::planar
