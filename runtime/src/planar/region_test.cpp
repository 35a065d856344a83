// Whether a point lies in a region: the winding number of its loops around the point, and the point's
// distance from their outlines.
#include "planar/region_test.hpp"

#include <cstddef>
#include <vector>

#include "planar/plane.hpp"

namespace frontier::planar {

namespace {

// The winding number of the closed polygon around p (positive counter-clockwise), by crossings of the
// horizontal ray to the right of p.
int winding_number(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  int winding = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double side = (b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y());
    if (a.y() <= p.y() && b.y() > p.y() && side > 0) ++winding;
    if (a.y() > p.y() && b.y() <= p.y() && side < 0) --winding;
  }
  return winding;
}

}  // namespace

bool in_region(const PlanarWorkspace& region, const Eigen::Vector2d& p, double margin) {
  int winding = 0;
  for (const RegionLoop& loop : region.loops) {
    const std::vector<Eigen::Vector2d>& outline = loop.outline;
    for (std::size_t i = 0; i < outline.size(); ++i) {
      if (segment_distance(p, outline[i], outline[(i + 1) % outline.size()]).first <= margin) return true;
    }
    winding += winding_number(outline, p);
  }
  return winding != 0;
}

}  // namespace frontier::planar
