// Self-intersection test of the merged faces of an imported mesh: a grid over face bounding
// boxes finds the candidate pairs, each judged exactly (an edge crossing the other face's
// interior), in order of the pair's face indices.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Geometry>

#include "cfplan/core/constants.h"
#include "cfplan/core/error.h"
#include "cfplan/core/predicates.h"
#include "mesh_import_internal.h"

namespace cfplan {
namespace internal {
namespace {

using Vector3 = Eigen::Vector3d;
using Loops = std::vector<std::vector<int>>;

struct PlanarFace {
  const Loops* loops;
  Vector3 n;
  double offset = 0.0;
  Eigen::AlignedBox3d box;
  std::vector<int> sorted_vertices;  // Distinct, ascending.
};

// True when x (on the face's plane) lies inside the face, farther than `tolerance` from its
// boundary.
bool StrictlyInsideFace(const std::vector<Vector3>& points, const PlanarFace& face,
                        const Vector3& x, double tolerance) {
  for (const auto& loop : *face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (DistanceToSegment(x, points[loop[i]], points[loop[(i + 1) % loop.size()]]) <= tolerance) {
        return false;
      }
    }
  }
  // Winding number about the face normal: the boundary's subtended angles sum to 2 pi for a point
  // inside (outer loop 2 pi, holes around it 0) and to 0 outside or inside a hole.
  double winding = 0.0;
  for (const auto& loop : *face.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3 a = points[loop[i]] - x;
      const Vector3 b = points[loop[(i + 1) % loop.size()]] - x;
      winding += std::atan2(a.cross(b).dot(face.n), a.dot(b));
    }
  }
  return std::abs(winding) > kPi;
}

bool SharesVertex(const PlanarFace& f, const PlanarFace& g) {
  auto a = f.sorted_vertices.begin();
  auto b = g.sorted_vertices.begin();
  while (a != f.sorted_vertices.end() && b != g.sorted_vertices.end()) {
    if (*a == *b) return true;
    if (*a < *b) {
      ++a;
    } else {
      ++b;
    }
  }
  return false;
}

// Finds a boundary edge of face f crossing face g's interior; returns the crossing point.
bool EdgeOfFaceCrosses(const std::vector<Vector3>& points, const PlanarFace& f, const PlanarFace& g,
                       double tolerance, Vector3* crossing) {
  for (const auto& loop : *f.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vector3& p0 = points[loop[i]];
      const Vector3& p1 = points[loop[(i + 1) % loop.size()]];
      const double d0 = g.n.dot(p0) - g.offset;
      const double d1 = g.n.dot(p1) - g.offset;
      if (!((d0 > tolerance && d1 < -tolerance) || (d0 < -tolerance && d1 > tolerance))) continue;
      const Vector3 x = p0 + d0 / (d0 - d1) * (p1 - p0);
      if (StrictlyInsideFace(points, g, x, tolerance)) {
        *crossing = x;
        return true;
      }
    }
  }
  return false;
}

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const noexcept {
    std::size_t h = 1469598103934665603ull;
    for (std::int64_t x : c) h = (h ^ static_cast<std::size_t>(x)) * 1099511628211ull;
    return h;
  }
};

// Faces whose boxes span more cells than this are paired with every face by box test alone.
constexpr std::int64_t kMaxCellsPerFace = 64;
// The grid's cells are at least this fraction of the model's size (flat faces have thin boxes).
constexpr double kMinRelativeCellSize = 1e-3;

// Pairs (f < g) of faces with overlapping boxes, sorted: a uniform grid with cells the size of a
// median face box, each pair found in the cell holding the low corner of the boxes' overlap.
std::vector<std::pair<int, int>> CandidatePairs(const std::vector<PlanarFace>& faces,
                                                const Eigen::AlignedBox3d& all) {
  const int n = static_cast<int>(faces.size());
  std::vector<double> extents(n);
  for (int f = 0; f < n; ++f) extents[f] = faces[f].box.sizes().maxCoeff();
  std::nth_element(extents.begin(), extents.begin() + n / 2, extents.end());
  const double cell = std::max(extents[n / 2], kMinRelativeCellSize * all.sizes().maxCoeff());
  auto cell_of = [&](const Vector3& p) {
    const Vector3 q = (p - all.min()) / cell;
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>(std::floor(q.x())),
                                       static_cast<std::int64_t>(std::floor(q.y())),
                                       static_cast<std::int64_t>(std::floor(q.z()))};
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> grid;
  std::vector<int> big;
  for (int f = 0; f < n; ++f) {
    const auto lo = cell_of(faces[f].box.min());
    const auto hi = cell_of(faces[f].box.max());
    if ((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1) > kMaxCellsPerFace) {
      big.push_back(f);
      continue;
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) grid[{x, y, z}].push_back(f);
      }
    }
  }
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [c, members] : grid) {
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (std::size_t j = i + 1; j < members.size(); ++j) {
        const Eigen::AlignedBox3d& a = faces[members[i]].box;
        const Eigen::AlignedBox3d& b = faces[members[j]].box;
        if (!a.intersects(b) || cell_of(a.min().cwiseMax(b.min())) != c) continue;
        pairs.emplace_back(std::min(members[i], members[j]), std::max(members[i], members[j]));
      }
    }
  }
  for (int f : big) {
    for (int g = 0; g < n; ++g) {
      const bool g_big = std::binary_search(big.begin(), big.end(), g);
      if (g == f || (g_big && g < f) || !faces[f].box.intersects(faces[g].box)) continue;
      pairs.emplace_back(std::min(f, g), std::max(f, g));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

void ThrowIfSelfIntersecting(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<std::vector<std::vector<int>>>& faces,
                             const std::vector<Eigen::Vector3d>& normals, const std::string& name,
                             double tolerance) {
  const int n = static_cast<int>(faces.size());
  std::vector<PlanarFace> planar(n);
  Eigen::AlignedBox3d all;
  for (int f = 0; f < n; ++f) {
    planar[f].loops = &faces[f];
    planar[f].n = normals[f];
    double sum = 0.0;
    int count = 0;
    for (const auto& loop : faces[f]) {
      for (int v : loop) {
        planar[f].box.extend(points[v]);
        sum += normals[f].dot(points[v]);
        ++count;
        planar[f].sorted_vertices.push_back(v);
      }
    }
    std::sort(planar[f].sorted_vertices.begin(), planar[f].sorted_vertices.end());
    planar[f].offset = sum / count;
    planar[f].box.min().array() -= tolerance;
    planar[f].box.max().array() += tolerance;
    all.extend(planar[f].box);
  }
  for (const auto& [f, g] : CandidatePairs(planar, all)) {
    if (SharesVertex(planar[f], planar[g])) continue;
    Vector3 x;
    const bool crosses = EdgeOfFaceCrosses(points, planar[f], planar[g], tolerance, &x) ||
                         EdgeOfFaceCrosses(points, planar[g], planar[f], tolerance, &x);
    CFPLAN_THROW_UNLESS(!crosses, name, ": self-intersecting: faces ", f, " and ", g, " cross at (",
                        x.x(), ", ", x.y(), ", ", x.z(), ")");
  }
}

}  // namespace internal
}  // namespace cfplan
