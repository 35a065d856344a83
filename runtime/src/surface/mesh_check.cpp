// What a lofted mesh encloses and whether it is a closed manifold: its volume by the divergence theorem,
// and the checks of its edges and vertices that surface.json reports (surface_mesh.hpp).
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>
#include <vector>

#include "frontier/surface_mesh.hpp"

namespace frontier {
namespace {

using Vec3 = Eigen::Vector3d;

}  // namespace

double enclosed_volume(const SurfaceMesh& mesh) {
  if (mesh.vertices.empty()) return 0;
  Vec3 c = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) c += v;
  c /= static_cast<double>(mesh.vertices.size());
  double sum = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[static_cast<size_t>(t[0])] - c;
    const Vec3 b = mesh.vertices[static_cast<size_t>(t[1])] - c;
    const Vec3 d = mesh.vertices[static_cast<size_t>(t[2])] - c;
    sum += a.dot(b.cross(d));
  }
  return sum / 6;
}

MeshCheck check_mesh(const SurfaceMesh& mesh, double tolerance) {
  MeshCheck c;
  c.vertices = static_cast<int>(mesh.vertices.size());
  c.triangles = static_cast<int>(mesh.triangles.size());
  Eigen::AlignedBox3d box;
  for (const Vec3& v : mesh.vertices) box.extend(v);
  const double diag = box.isEmpty() ? 0 : box.diagonal().norm();
  const double tol = tolerance >= 0 ? tolerance : 1e-9 * diag;

  // Duplicates: a sweep over the vertices sorted by x.
  std::vector<size_t> byx(mesh.vertices.size());
  std::iota(byx.begin(), byx.end(), size_t{0});
  std::sort(byx.begin(), byx.end(),
            [&](size_t a, size_t b) { return mesh.vertices[a].x() < mesh.vertices[b].x(); });
  std::vector<bool> duplicate(mesh.vertices.size(), false);
  for (size_t i = 0; i < byx.size(); ++i)
    for (size_t j = i + 1; j < byx.size(); ++j) {
      const Vec3 &a = mesh.vertices[byx[i]], &b = mesh.vertices[byx[j]];
      if (b.x() - a.x() > tol) break;
      if ((a - b).norm() <= tol) duplicate[std::max(byx[i], byx[j])] = true;
    }
  c.duplicate_vertices = static_cast<int>(std::count(duplicate.begin(), duplicate.end(), true));

  struct EdgeUse {
    int count = 0, forward = 0;  // forward: traversed from the smaller index to the larger
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  std::vector<std::vector<std::pair<int, int>>> links(
      mesh.vertices.size());  // per vertex: the opposite edges
  const int nv = c.vertices;
  for (const auto& t : mesh.triangles) {
    if (std::any_of(t.begin(), t.end(), [nv](int v) { return v < 0 || v >= nv; })) {
      ++c.bad_indices;
      continue;
    }
    const Vec3 &a = mesh.vertices[static_cast<size_t>(t[0])], &b = mesh.vertices[static_cast<size_t>(t[1])],
               &d = mesh.vertices[static_cast<size_t>(t[2])];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || (b - a).cross(d - a).norm() / 2 <= tol * tol) {
      ++c.degenerate_triangles;
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    }
    for (int e = 0; e < 3; ++e) {
      const int u = t[static_cast<size_t>(e)], w = t[static_cast<size_t>((e + 1) % 3)];
      const auto lo = static_cast<std::uint64_t>(std::min(u, w)),
                 hi = static_cast<std::uint64_t>(std::max(u, w));
      EdgeUse& use = edges[(lo << 32) | hi];
      ++use.count;
      if (u < w) ++use.forward;
      links[static_cast<size_t>(t[static_cast<size_t>(e)])].emplace_back(t[static_cast<size_t>((e + 1) % 3)],
                                                                         t[static_cast<size_t>((e + 2) % 3)]);
    }
  }
  for (const auto& [key, use] : edges) {
    if (use.count == 1) ++c.boundary_edges;
    if (use.count > 2) ++c.nonmanifold_edges;
    if (use.count == 2 && use.forward != 1) ++c.inconsistent_edges;
  }
  // A vertex is manifold when its opposite edges chain into one cycle (inside) or one path (on a boundary).
  for (const auto& link : links) {
    if (link.empty()) continue;
    std::map<int, int> next;
    std::set<int> targets;
    bool bad = false;
    for (const auto& [a, b] : link) {
      if (!next.emplace(a, b).second) bad = true;
      targets.insert(b);
    }
    if (!bad) {
      int start = link.front().first;
      for (const auto& [a, b] : link)
        if (!targets.count(a)) start = a;  // a path starts where nothing leads in
      size_t walked = 0;
      int at = start;
      for (auto it = next.find(at); it != next.end() && walked <= link.size(); it = next.find(at)) {
        at = it->second;
        ++walked;
        if (at == start) break;
      }
      bad = walked != link.size();
    }
    if (bad) ++c.nonmanifold_vertices;
  }
  c.volume = enclosed_volume(mesh);
  return c;
}

}  // namespace frontier
