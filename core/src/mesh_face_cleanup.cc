// Loop simplification and plane snapping for mesh import.

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>
#include <Eigen/Eigenvalues>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/tolerances.h"
#include "mesh_import_internal.h"
#include "mesh_point_grid.h"

namespace cfplan {
namespace internal {
namespace {

using Vector3 = Eigen::Vector3d;

// At most this many plane-fit / vertex-projection rounds.
constexpr int kMaxSnapIterations = 20;
// Stop once every vertex is this close to its faces' planes (relative to the diagonal).
constexpr double kSnapTargetRelativeResidual = 1e-14;
// Stop when a round leaves more than this fraction of the previous residual: snapping converges
// geometrically where the faces can be made planar (the Factory round peg: by 0.15-0.3 a round),
// and stalls where they cannot (groups of a finely tessellated sphere: 0.99).
constexpr double kSnapStallRatio = 0.9;

std::string DescribePoint(const Vector3& p) {
  return StrCat("(", p.x(), ", ", p.y(), ", ", p.z(), ")");
}

bool IsTriangle(const MergedFace& face) {
  return face.loops.size() == 1 && face.loops[0].size() == 3;
}

Plane TrianglePlane(const TriangleMesh& mesh, const MergedFace& face) {
  const Loop& loop = face.loops[0];
  const Vector3& a = mesh.vertices[loop[0]];
  Vector3 n = (mesh.vertices[loop[1]] - a).cross(mesh.vertices[loop[2]] - a).normalized();
  if (n.dot(face.normal) < 0.0) n = -n;
  return {n, n.dot(a)};
}

// Minimum-norm least-squares move of a point onto planes with unit normals rows(N), residuals
// r (normal equations, pseudo-inverse at the rank tolerance).
Vector3 MinimumNormCorrection(const Eigen::Matrix3d& normal_matrix, const Vector3& rhs) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(normal_matrix);
  const Eigen::Vector3d& values = solver.eigenvalues();
  const double largest = values.maxCoeff();
  Vector3 delta = Vector3::Zero();
  for (int k = 0; k < 3; ++k) {
    // Singular values of N are the square roots of the eigenvalues of N^T N.
    if (values(k) <= 0.0 || std::sqrt(values(k)) <= kDefaultRankTolerance * std::sqrt(largest)) {
      continue;
    }
    const Vector3 axis = solver.eigenvectors().col(k);
    delta += axis * (axis.dot(rhs) / values(k));
  }
  return delta;
}

}  // namespace

std::vector<bool> SimplifyLoops(const TriangleMesh& mesh, std::vector<MergedFace>* faces) {
  const std::size_t num_vertices = mesh.vertices.size();
  std::vector<bool> kept(num_vertices, false);
  double length_sum = 0.0;
  std::size_t edge_count = 0;
  for (const MergedFace& face : *faces) {
    for (const Loop& loop : face.loops) {
      const std::size_t n = loop.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Vector3& a = mesh.vertices[loop[(k + n - 1) % n]];
        const Vector3& b = mesh.vertices[loop[(k + 1) % n]];
        if (!PointBetweenSegmentEnds(mesh.vertices[loop[k]], a, b, mesh.tolerance)) {
          kept[loop[k]] = true;
        }
        length_sum += (b - mesh.vertices[loop[k]]).norm();
        ++edge_count;
      }
    }
  }
  const double cell = GridCellSize(mesh.tolerance, edge_count ? length_sum / edge_count : 0.0);
  Eigen::AlignedBox3d box;
  for (std::size_t v = 0; v < num_vertices; ++v) box.extend(mesh.vertices[v]);
  PointGrid grid(mesh.vertices, box.min() - Vector3::Constant(cell), cell);
  for (std::size_t v = 0; v < num_vertices; ++v) {
    if (kept[v]) grid.Insert(static_cast<int>(v));
  }
  for (MergedFace& face : *faces) {
    for (Loop& loop : face.loops) {
      Loop corners;
      for (int v : loop) {
        if (kept[v]) corners.push_back(v);
      }
      Loop result;
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const int a = corners[k];
        const int b = corners[(k + 1) % corners.size()];
        result.push_back(a);
        std::vector<std::pair<double, int>> on_edge;
        grid.ForEachNearSegment(mesh.vertices[a], mesh.vertices[b], mesh.tolerance, [&](int v) {
          double t = 0.0;
          if (v != a && v != b &&
              PointBetweenSegmentEnds(mesh.vertices[v], mesh.vertices[a], mesh.vertices[b],
                                      mesh.tolerance, &t)) {
            on_edge.emplace_back(t, v);
          }
        });
        std::sort(on_edge.begin(), on_edge.end());
        for (const auto& [t, v] : on_edge) result.push_back(v);
      }
      CFPLAN_THROW_UNLESS(result.size() >= 3, mesh.name, ": zero-area face: a boundary loop of ",
                          "the face with normal ", DescribePoint(face.normal), " near ",
                          DescribePoint(mesh.vertices[loop[0]]),
                          " has fewer than 3 corners once collinear points are dropped");
      loop = std::move(result);
    }
  }
  return kept;
}

std::vector<double> SnapToPlanes(const std::vector<bool>& kept, std::vector<MergedFace>* faces,
                                 TriangleMesh* mesh) {
  const int num_faces = static_cast<int>(faces->size());
  // Only faces with more than three corners constrain their vertices.
  std::vector<std::vector<int>> constraining(mesh->vertices.size());
  for (int f = 0; f < num_faces; ++f) {
    if (IsTriangle((*faces)[f])) continue;
    for (const Loop& loop : (*faces)[f].loops) {
      for (int v : loop) constraining[v].push_back(f);
    }
  }
  const std::vector<Vector3> original = mesh->vertices;
  std::vector<Plane> planes(num_faces);
  std::vector<double> residuals(num_faces, 0.0);
  double previous = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < kMaxSnapIterations; ++iteration) {
    for (int f = 0; f < num_faces; ++f) {
      const MergedFace& face = (*faces)[f];
      if (IsTriangle(face)) continue;
      std::vector<Vector3> pts;
      for (const Loop& loop : face.loops) {
        for (int v : loop) pts.push_back(mesh->vertices[v]);
      }
      planes[f] = FitPlane(pts, face.normal);
    }
    std::fill(residuals.begin(), residuals.end(), 0.0);
    for (std::size_t v = 0; v < mesh->vertices.size(); ++v) {
      if (!kept[v] || constraining[v].empty()) continue;
      Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
      Vector3 rhs = Vector3::Zero();
      for (int f : constraining[v]) {
        normal_matrix += planes[f].n * planes[f].n.transpose();
        rhs -= planes[f].n * planes[f].Distance(mesh->vertices[v]);
      }
      mesh->vertices[v] += MinimumNormCorrection(normal_matrix, rhs);
      for (int f : constraining[v]) {
        residuals[f] = std::max(residuals[f], std::abs(planes[f].Distance(mesh->vertices[v])));
      }
    }
    const double residual =
        residuals.empty() ? 0.0 : *std::max_element(residuals.begin(), residuals.end());
    Logger().trace("Import '{}': plane snap iteration {}, residual {}", mesh->name, iteration,
                   residual);
    if (residual <= kSnapTargetRelativeResidual * mesh->diagonal ||
        residual >= kSnapStallRatio * previous) {
      break;
    }
    previous = residual;
  }
  // Nearly parallel planes meet far away: a vertex moved farther than the tolerance shows faces
  // that cannot be made planar near the input.
  for (std::size_t v = 0; v < mesh->vertices.size(); ++v) {
    if ((mesh->vertices[v] - original[v]).norm() <= mesh->tolerance) continue;
    for (int f : constraining[v]) residuals[f] = std::numeric_limits<double>::infinity();
  }
  for (int f = 0; f < num_faces; ++f) {
    MergedFace& face = (*faces)[f];
    face.normal = IsTriangle(face) ? TrianglePlane(*mesh, face).n : planes[f].n;
  }
  return residuals;
}

}  // namespace internal
}  // namespace cfplan
