// Plane grouping for mesh import: region growing over triangles that share a vertex, each
// compared with the group's refitted plane (never only with its neighbour, which would chain the
// triangles of a curved surface into one non-planar face). Linear in the triangles per pass.

#include <algorithm>
#include <numeric>

#include <spdlog/spdlog.h>
#include <Eigen/Eigenvalues>

#include "cfplan/core/logging.h"
#include "mesh_import_internal.h"

namespace cfplan {
namespace internal {
namespace {

// At most this many collect-and-refit rounds when growing one plane group.
constexpr int kMaxGroupingPasses = 32;

// Units around each vertex (compressed rows).
struct VertexUnits {
  std::vector<int> start;  // Per vertex, its first entry in `units`; size V + 1.
  std::vector<int> units;  // Unit indices, ascending per vertex.

  VertexUnits(const TriangleMesh& mesh, const std::vector<std::vector<int>>& unit_triangles) {
    std::vector<std::pair<int, int>> pairs;  // (vertex, unit)
    for (std::size_t u = 0; u < unit_triangles.size(); ++u) {
      for (int t : unit_triangles[u]) {
        for (int v : mesh.triangles[t]) pairs.emplace_back(v, static_cast<int>(u));
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    start.assign(mesh.vertices.size() + 1, 0);
    for (const auto& [v, u] : pairs) ++start[v + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    units.reserve(pairs.size());
    for (const auto& [v, u] : pairs) units.push_back(u);
  }
};

class Grower {
 public:
  Grower(const TriangleMesh& mesh, const std::vector<std::vector<int>>& units, double tolerance)
      : mesh_(mesh), units_(units), adjacency_(mesh, units), tolerance_(tolerance),
        group_of_(units.size(), -1), stamp_(units.size(), 0), normals_(units.size()) {
    for (std::size_t u = 0; u < units.size(); ++u) {
      Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
      for (int t : units[u]) weighted += mesh.areas[t] * mesh.normals[t];
      normals_[u] = weighted.normalized();
    }
  }

  bool grouped(int u) const { return group_of_[u] >= 0; }

  // Grows the group of unit `seed` with the plane fixed, breadth first over shared vertices.
  std::vector<int> Collect(int seed, const Plane& plane) {
    ++pass_;
    std::vector<int> members;
    std::vector<int> queue = {seed};
    stamp_[seed] = pass_;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int u = queue[head];
      if (u != seed && (normals_[u].dot(plane.n) <= 0.0 || !OnPlane(plane, u))) continue;
      members.push_back(u);
      for (int t : units_[u]) {
        for (int v : mesh_.triangles[t]) {
          for (int k = adjacency_.start[v]; k < adjacency_.start[v + 1]; ++k) {
            const int w = adjacency_.units[k];
            if (group_of_[w] >= 0 || stamp_[w] == pass_) continue;
            stamp_[w] = pass_;
            queue.push_back(w);
          }
        }
      }
    }
    return members;
  }

  // Least-squares plane through the corners of member units, oriented by their normals.
  Plane Fit(const std::vector<int>& members) const {
    if (members.size() == 1 && units_[members[0]].size() == 1) {
      // One triangle: its own plane.
      const int t = units_[members[0]][0];
      return {mesh_.normals[t], mesh_.normals[t].dot(mesh_.vertices[mesh_.triangles[t][0]])};
    }
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> corners;
    for (int u : members) {
      for (int t : units_[u]) {
        weighted += mesh_.areas[t] * mesh_.normals[t];
        for (int v : mesh_.triangles[t]) corners.push_back(mesh_.vertices[v]);
      }
    }
    return FitPlane(corners, weighted);
  }

  void Assign(const std::vector<int>& members, int group) {
    for (int u : members) group_of_[u] = group;
  }

 private:
  bool OnPlane(const Plane& plane, int u) const {
    for (int t : units_[u]) {
      for (int v : mesh_.triangles[t]) {
        if (std::abs(plane.Distance(mesh_.vertices[v])) > tolerance_) return false;
      }
    }
    return true;
  }

  const TriangleMesh& mesh_;
  const std::vector<std::vector<int>>& units_;
  VertexUnits adjacency_;
  double tolerance_;
  std::vector<int> group_of_;
  std::vector<unsigned> stamp_;
  std::vector<Eigen::Vector3d> normals_;
  unsigned pass_ = 0;
};

}  // namespace

Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d& origin = points.front();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p - origin;
  centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - origin - centroid;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Vector3d n = solver.eigenvectors().col(0).normalized();
  if (n.dot(reference) < 0.0) n = -n;
  return {n, n.dot(origin + centroid)};
}

PlaneGroups GroupByPlane(const TriangleMesh& mesh, const std::vector<std::vector<int>>& units,
                         double tolerance) {
  std::vector<double> areas(units.size(), 0.0);
  for (std::size_t u = 0; u < units.size(); ++u) {
    for (int t : units[u]) areas[u] += mesh.areas[t];
  }
  std::vector<int> order(units.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return areas[a] > areas[b]; });
  Grower grower(mesh, units, tolerance);
  PlaneGroups groups;
  for (int seed : order) {
    if (grower.grouped(seed)) continue;
    Plane plane = grower.Fit({seed});
    std::vector<int> members;
    // Refitting can admit more units (a small seed's normal may be tilted by noise): repeat
    // until the membership no longer changes.
    for (int pass = 0; pass < kMaxGroupingPasses; ++pass) {
      const std::size_t previous_size = members.size();
      members = grower.Collect(seed, plane);
      plane = grower.Fit(members);
      if (members.size() == previous_size) break;
    }
    std::vector<int> triangles;
    for (int u : members) triangles.insert(triangles.end(), units[u].begin(), units[u].end());
    const int g = static_cast<int>(groups.members.size());
    Logger().trace("Import '{}': plane group {}: {} triangles, normal ({}, {}, {}), offset {}",
                   mesh.name, g, triangles.size(), plane.n.x(), plane.n.y(), plane.n.z(), plane.d);
    grower.Assign(members, g);
    groups.members.push_back(std::move(triangles));
    groups.planes.push_back(plane);
    groups.units.push_back(std::move(members));
  }
  return groups;
}

}  // namespace internal
}  // namespace cfplan
