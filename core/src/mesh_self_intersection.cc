// Self-intersection test of the merged faces of an imported mesh: a sweep over face bounding
// boxes finds the candidate pairs, each judged exactly (an edge crossing the other face's interior).

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "cfplan/core/error.h"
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
      const Vector3& a = points[loop[i]];
      const Vector3& b = points[loop[(i + 1) % loop.size()]];
      const Vector3 ab = b - a;
      const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((a + t * ab - x).norm() <= tolerance) return false;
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
  return std::abs(winding) > M_PI;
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
bool EdgeOfFaceCrosses(const std::vector<Vector3>& points, const PlanarFace& f,
                       const PlanarFace& g, double tolerance, Vector3* crossing) {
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
  // Sweep and prune along the longest axis of the model: pairs whose boxes overlap on it.
  int axis = 0;
  all.sizes().maxCoeff(&axis);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::make_pair(planar[a].box.min()[axis], a) < std::make_pair(planar[b].box.min()[axis], b);
  });
  for (int i = 0; i < n; ++i) {
    const PlanarFace& fi = planar[order[i]];
    for (int j = i + 1; j < n && planar[order[j]].box.min()[axis] <= fi.box.max()[axis]; ++j) {
      const int f = std::min(order[i], order[j]);
      const int g = std::max(order[i], order[j]);
      if (!planar[f].box.intersects(planar[g].box)) continue;
      if (SharesVertex(planar[f], planar[g])) continue;
      Vector3 x;
      const bool crosses = EdgeOfFaceCrosses(points, planar[f], planar[g], tolerance, &x) ||
                           EdgeOfFaceCrosses(points, planar[g], planar[f], tolerance, &x);
      CFPLAN_THROW_UNLESS(!crosses, name, ": self-intersecting: faces ", f, " and ", g,
                          " cross at (", x.x(), ", ", x.y(), ", ", x.z(), ")");
    }
  }
}

}  // namespace internal
}  // namespace cfplan
