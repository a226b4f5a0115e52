#pragma once
/// @file
/// Private parts of mesh import (mesh_import.cc drives them): welding, plane grouping, face
/// merging, loop simplification and plane snapping, each in its own file.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace cfplan {
namespace internal {

/// A boundary loop of welded vertex indices.
using Loop = std::vector<int>;

/// A plane {x : n.dot(x) == d}.
struct Plane {
  /// Unit normal.
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  /// Offset.
  double d = 0.0;
  /// Signed distance of x from the plane, positive on n's side.
  double Distance(const Eigen::Vector3d& x) const { return n.dot(x) - d; }
};

/// Least-squares plane through `points` (at least 3), its normal on the side of `reference`.
Plane FitPlane(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& reference);

/// A welded triangle mesh on its way to a polyhedron.
struct TriangleMesh {
  /// Welded vertex positions.
  std::vector<Eigen::Vector3d> vertices;
  /// Triangles of welded indices, counter-clockwise seen from outside.
  std::vector<std::array<int, 3>> triangles;
  /// Unit normal and area of each triangle.
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> areas;
  /// Names the mesh in error messages.
  std::string name;
  /// Import tolerance [model units] and the bounding-box diagonal it derives from.
  double tolerance = 0.0;
  double diagonal = 0.0;
};

/// A face being built: loops (outer first) and its normal.
struct MergedFace {
  /// Welded vertex indices; loops[0] the outer loop.
  std::vector<Loop> loops;
  /// The group's normal, then the face's fitted normal.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Smallest index of the triangles it was merged from (-1: none found inside it).
  int first_triangle = -1;
  /// Index of the plane group it came from.
  int group = -1;
};

/// Triangles grouped by supporting plane.
struct PlaneGroups {
  /// Member triangles of each group, in order of admission.
  std::vector<std::vector<int>> members;
  /// The fitted plane of each group.
  std::vector<Plane> planes;
  /// The units (indices into GroupByPlane's `units`) each group was grown from.
  std::vector<std::vector<int>> units;
};

/// Greedy welding in input order (mesh_weld.cc): a used point joins the nearest representative
/// within `tolerance` (smallest index on ties), else becomes one.
/// @returns per point its representative's index in `welded` (-1 for unused points).
std::vector<int> Weld(const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& used,
                      const Eigen::Vector3d& origin, double tolerance,
                      std::vector<Eigen::Vector3d>* welded);

/// Groups `units` (each a set of triangles, indices into mesh.triangles, never split) by plane
/// (mesh_plane_groups.cc). Seeds at the largest ungrouped unit (the earliest on ties); a group
/// grows over units sharing a vertex with it that face its way and whose every corner lies
/// within `tolerance` of its plane, refitted on its members until the membership is stable.
PlaneGroups GroupByPlane(const TriangleMesh& mesh, const std::vector<std::vector<int>>& units,
                         double tolerance);

/// The faces of one plane group (mesh_face_merge.cc): boundary edges (T-junctions split,
/// opposite pairs cancelled) chained into loops; outer loops take the holes they contain.
/// @param scratch per-vertex work space, reused across groups (resized to the vertex count).
/// @throws InputError naming the mesh when the group's boundary is not closed or manifold.
void MergeGroup(const TriangleMesh& mesh, const std::vector<int>& members, const Plane& plane,
                int group, std::vector<Eigen::Vector2d>* scratch, std::vector<MergedFace>* faces);

/// Drops loop points that are straight in every loop using them, then inserts kept vertices
/// lying on a loop's edge, so that neighbouring faces agree (mesh_face_cleanup.cc).
/// @returns per vertex whether it is kept. @throws InputError for a loop left with < 3 corners.
std::vector<bool> SimplifyLoops(const TriangleMesh& mesh, std::vector<MergedFace>* faces);

/// Fits one plane per face and moves every kept vertex onto the intersection of the planes of
/// its faces (least squares, minimum-norm correction), repeating while that improves the fit
/// (mesh_face_cleanup.cc). Triangular faces follow their corners and constrain nothing.
/// @returns per face the largest distance of its vertices from its fitted plane, or infinity
///          when a vertex of it had to move farther than the import tolerance.
std::vector<double> SnapToPlanes(const std::vector<bool>& kept, std::vector<MergedFace>* faces,
                                 TriangleMesh* mesh);

/// Throws InputError naming `name` when an edge of one face crosses the interior of another
/// face sharing no vertex with it (mesh_self_intersection.cc; sweep over face bounding boxes).
/// @param points vertex positions; @param faces per face its loops of indices into `points`;
/// @param normals per face its unit outward normal; @param tolerance [model units]: crossings
///        within this of a boundary or a plane are touching, not crossing.
void ThrowIfSelfIntersecting(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<std::vector<std::vector<int>>>& faces,
                             const std::vector<Eigen::Vector3d>& normals, const std::string& name,
                             double tolerance);

}  // namespace internal
}  // namespace cfplan
