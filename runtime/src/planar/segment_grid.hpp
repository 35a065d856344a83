// A uniform grid over the boxes of the polyline segments of every curve: candidate pairs and point queries
// for the crossings (step 3), the cuts at vertices (step 4) and the clearance of test points (step 6).
#pragma once

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "planar/plane.hpp"

namespace frontier::planar {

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

}  // namespace frontier::planar
