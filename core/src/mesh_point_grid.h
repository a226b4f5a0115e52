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
  /// @param cell cell size [model units] > 0, at least the query radius.
  PointGrid(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin, double cell)
      : points_(points), origin_(origin), cell_(cell) {}

  /// Adds point `id`.
  void Insert(int id) {
    cells_[CellOf(points_[id])].push_back(static_cast<int>(ids_.size()));
    ids_.push_back(id);
    stamp_.push_back(0);
  }

  /// Calls visit(id) once for every inserted point that may lie within `radius` of the segment
  /// [a, b], in no particular order (callers sort what they keep): the points of the cells that
  /// the boxes of the segment's pieces, each at most a cell long and grown by `radius`, overlap.
  template <typename Visit>
  void ForEachNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                          Visit&& visit) {
    ++query_;
    const int pieces = 1 + static_cast<int>((b - a).norm() / cell_);
    for (int s = 0; s < pieces; ++s) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(s) / pieces);
      const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(s + 1) / pieces);
      const std::array<std::int64_t, 3> low =
          CellOf(p.cwiseMin(q) - Eigen::Vector3d::Constant(radius));
      const std::array<std::int64_t, 3> high =
          CellOf(p.cwiseMax(q) + Eigen::Vector3d::Constant(radius));
      for (std::int64_t x = low[0]; x <= high[0]; ++x) {
        for (std::int64_t y = low[1]; y <= high[1]; ++y) {
          for (std::int64_t z = low[2]; z <= high[2]; ++z) VisitCell({x, y, z}, visit);
        }
      }
    }
  }

 private:
  template <typename Visit>
  void VisitCell(const std::array<std::int64_t, 3>& c, Visit& visit) {
    const auto it = cells_.find(c);
    if (it == cells_.end()) return;
    for (int local : it->second) {
      if (stamp_[local] == query_) continue;
      stamp_[local] = query_;
      visit(ids_[local]);
    }
  }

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
  std::vector<int> ids_;              // Inserted ids; cells hold positions in this list.
  std::vector<std::uint32_t> stamp_;  // Per position, the last query that visited it.
  std::uint32_t query_ = 0;
};

/// A cell size for a PointGrid over segments: the mean length of the segments (so that a segment
/// spans a cell or two), and at least four times the query radius.
inline double GridCellSize(double radius, double mean_segment_length) {
  return std::max(4.0 * radius, mean_segment_length);
}

}  // namespace internal
}  // namespace cfplan
