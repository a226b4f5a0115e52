// Vertex welding for mesh import: a hash grid of cells one tolerance wide.

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "mesh_import_internal.h"

namespace cfplan {
namespace internal {
namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (std::int64_t x : c) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

// Representatives are pairwise farther apart than `tolerance`. Cells are counted from `origin`
// (the bounding box's minimum corner), so their indices stay below diagonal / tolerance whatever
// the coordinates' magnitude.
std::vector<int> Weld(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& used,
                      const Eigen::Vector3d& origin, double tolerance,
                      std::vector<Eigen::Vector3d>* welded) {
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  auto cell = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = (p - origin) / tolerance;
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(q.x())),
                                       static_cast<std::int64_t>(std::floor(q.y())),
                                       static_cast<std::int64_t>(std::floor(q.z()))};
  };
  std::vector<int> map(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!used[i]) continue;
    const Eigen::Vector3d& p = points[i];
    const auto c = cell(p);
    int found = -1;
    double best = tolerance;
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int r : it->second) {
            const double d = ((*welded)[r] - p).norm();
            if (d <= best && (found < 0 || d < best || r < found)) {
              best = d;
              found = r;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(welded->size());
      welded->push_back(p);
      grid[c].push_back(found);
    }
    map[i] = found;
  }
  return map;
}

}  // namespace internal
}  // namespace cfplan
