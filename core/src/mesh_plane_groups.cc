// Plane grouping for mesh import: region growing over triangles that share a vertex, each
// compared with the group's refitted plane (never only with its neighbour, which would chain the
// triangles of a curved surface into one non-planar face). Linear in the triangles per pass.

#include <algorithm>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <spdlog/spdlog.h>

#include "cfplan/core/logging.h"
#include "mesh_import_internal.h"

namespace cfplan {
namespace internal {
namespace {

// At most this many collect-and-refit rounds when growing one plane group.
constexpr int kMaxGroupingPasses = 32;

// Triangles around each vertex (compressed rows), for the triangles of `subset`.
struct VertexTriangles {
  std::vector<int> start;      // Per vertex, its first entry in `triangles`; size V + 1.
  std::vector<int> triangles;  // Triangle indices, ascending per vertex.

  VertexTriangles(const TriangleMesh& mesh, const std::vector<int>& subset) {
    start.assign(mesh.vertices.size() + 1, 0);
    for (int t : subset) {
      for (int v : mesh.triangles[t]) ++start[v + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    triangles.resize(start.back());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int t : subset) {  // `subset` is ascending, so each row is too.
      for (int v : mesh.triangles[t]) triangles[fill[v]++] = t;
    }
  }
};

bool OnPlane(const TriangleMesh& mesh, const Plane& plane, int t, double tolerance) {
  for (int v : mesh.triangles[t]) {
    if (std::abs(plane.Distance(mesh.vertices[v])) > tolerance) return false;
  }
  return true;
}

Plane FitMembers(const TriangleMesh& mesh, const std::vector<int>& members) {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(3 * members.size());
  for (int t : members) {
    weighted += mesh.areas[t] * mesh.normals[t];
    for (int v : mesh.triangles[t]) corners.push_back(mesh.vertices[v]);
  }
  return FitPlane(corners, weighted);
}

class Grower {
 public:
  Grower(const TriangleMesh& mesh, const std::vector<int>& subset, double tolerance)
      : mesh_(mesh), adjacency_(mesh, subset), tolerance_(tolerance),
        group_of_(mesh.triangles.size(), -1), stamp_(mesh.triangles.size(), 0) {}

  bool grouped(int t) const { return group_of_[t] >= 0; }

  // Grows the group of `seed` with the plane fixed, breadth first over shared vertices.
  std::vector<int> Collect(int seed, const Plane& plane) {
    ++pass_;
    std::vector<int> members;
    std::vector<int> queue = {seed};
    stamp_[seed] = pass_;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int t = queue[head];
      if (t != seed && (mesh_.normals[t].dot(plane.n) <= 0.0 ||
                        !OnPlane(mesh_, plane, t, tolerance_))) {
        continue;
      }
      members.push_back(t);
      for (int v : mesh_.triangles[t]) {
        for (int k = adjacency_.start[v]; k < adjacency_.start[v + 1]; ++k) {
          const int u = adjacency_.triangles[k];
          if (group_of_[u] >= 0 || stamp_[u] == pass_) continue;
          stamp_[u] = pass_;
          queue.push_back(u);
        }
      }
    }
    return members;
  }

  void Assign(const std::vector<int>& members, int group) {
    for (int t : members) group_of_[t] = group;
  }

 private:
  const TriangleMesh& mesh_;
  VertexTriangles adjacency_;
  double tolerance_;
  std::vector<int> group_of_;
  std::vector<unsigned> stamp_;
  unsigned pass_ = 0;
};

}  // namespace

Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d origin = points.front();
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

PlaneGroups GroupByPlane(const TriangleMesh& mesh, std::vector<int> subset, double tolerance) {
  std::sort(subset.begin(), subset.end());
  std::vector<int> order = subset;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mesh.areas[a] > mesh.areas[b]; });
  Grower grower(mesh, subset, tolerance);
  PlaneGroups groups;
  for (int seed : order) {
    if (grower.grouped(seed)) continue;
    const auto& corner = mesh.vertices[mesh.triangles[seed][0]];
    Plane plane{mesh.normals[seed], mesh.normals[seed].dot(corner)};
    std::vector<int> members;
    // Refitting can admit more triangles (a small seed's normal may be tilted by noise): repeat
    // until the membership no longer changes.
    for (int pass = 0; pass < kMaxGroupingPasses; ++pass) {
      const std::size_t previous_size = members.size();
      members = grower.Collect(seed, plane);
      plane = FitMembers(mesh, members);
      if (members.size() == previous_size) break;
    }
    const int g = static_cast<int>(groups.members.size());
    Logger().trace("Import '{}': plane group {}: {} triangles, normal ({}, {}, {}), offset {}",
                   mesh.name, g, members.size(), plane.n.x(), plane.n.y(), plane.n.z(), plane.d);
    grower.Assign(members, g);
    groups.members.push_back(std::move(members));
    groups.planes.push_back(plane);
  }
  return groups;
}

}  // namespace internal
}  // namespace cfplan
