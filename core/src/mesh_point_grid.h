#pragma once
/// @file
/// Private helper of mesh import: a uniform hash grid over points for "which points lie near
/// this segment" queries, so that T-junction splitting and loop repair cost time proportional
/// to the segment's length in cells instead of the number of points.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace cfplan {
namespace internal {

/// Points (by index into a caller's array) hashed into cubic cells.
class PointGrid {
 public:
  /// @param points the positions, indexed by the ids passed to Insert; must outlive the grid.
  /// @param origin cells are counted from here (the bounding box's minimum corner), so that
  ///        their indices stay below diagonal / cell whatever the coordinates' magnitude.
  /// @param cell cell size [model units] > 0; queries find points within cell / 4 of a segment.
  PointGrid(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
            double cell)
      : points_(points), origin_(origin), cell_(cell), stamp_(points.size(), 0) {}

  /// Adds point `id`.
  void Insert(int id) { cells_[CellOf(points_[id])].push_back(id); }

  /// Calls visit(id) once for every inserted point that may lie within `radius` (<= cell / 4)
  /// of the segment [a, b], in no particular order (callers sort what they keep).
  template <typename Visit>
  void ForEachNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                          Visit&& visit) {
    ++query_;
    // Samples every half cell along the segment: a point within radius <= cell/4 of it is
    // within 3/4 cell of a sample, hence in the sample's cell or a neighbouring one.
    (void)radius;  // Documented bound; the walk covers any radius <= cell / 4.
    const double length = (b - a).norm();
    const int steps = 1 + static_cast<int>(std::ceil(2.0 * length / cell_));
    std::array<std::int64_t, 3> previous = {INT64_MIN, INT64_MIN, INT64_MIN};
    for (int s = 0; s <= steps; ++s) {
      const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(s) / steps);
      const std::array<std::int64_t, 3> c = CellOf(q);
      if (c == previous) continue;
      previous = c;
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          for (std::int64_t dz = -1; dz <= 1; ++dz) {
            const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells_.end()) continue;
            for (int id : it->second) {
              if (stamp_[id] == query_) continue;
              stamp_[id] = query_;
              visit(id);
            }
          }
        }
      }
    }
  }

 private:
  struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept {
      std::size_t h = 1469598103934665603ull;
      for (std::int64_t x : c) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
      return h;
    }
  };

  std::array<std::int64_t, 3> CellOf(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = (p - origin_) / cell_;
    return {static_cast<std::int64_t>(std::floor(q.x())),
            static_cast<std::int64_t>(std::floor(q.y())),
            static_cast<std::int64_t>(std::floor(q.z()))};
  }

  const std::vector<Eigen::Vector3d>& points_;
  Eigen::Vector3d origin_;
  double cell_;
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> cells_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t query_ = 0;
};

/// A cell size for a PointGrid over segments: four times `radius` at least, else the mean
/// length of the segments (so that a segment spans a few cells).
inline double GridCellSize(double radius, double mean_segment_length) {
  return std::max(4.0 * radius, mean_segment_length);
}

}  // namespace internal
}  // namespace cfplan
