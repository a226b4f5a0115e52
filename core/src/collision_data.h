#pragma once
// Private to cfplan_core: FCL acceleration data of a ContactPair (keeps FCL out of public headers).

#include <array>
#include <memory>
#include <vector>

#include <fcl/fcl.h>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/predicates.h"

namespace cfplan {

/// Coordinates of p in the plane basis (u, v).
inline Eigen::Vector2d ProjectOntoBasis(const std::array<Eigen::Vector3d, 2>& basis,
                                        const Eigen::Vector3d& p) {
  return {basis[0].dot(p), basis[1].dot(p)};
}

/// A face as a 2-D polygon in its own plane: basis (u, v) in the part's frame (PlaneBasis of the
/// face normal) and the loops' vertices in (u, v) coordinates. Pose-independent.
struct FacePlanePolygon {
  std::array<Eigen::Vector3d, 2> basis;
  Polygon2d polygon;
};

/// The triangles of one part's face triangulations, as an FCL BVH plus the map back to faces,
/// and the faces' plane polygons (built once per pair, shared by every query).
struct TriangleMesh {
  /// face_polygons[f]: face f in its plane.
  std::vector<FacePlanePolygon> face_polygons;
  /// BVH over all face triangles, in the part's own frame.
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  /// triangles[i]: the vertex indices of triangle i (as in Face::triangles).
  std::vector<std::array<VertexIndex, 3>> triangles;
  /// on_face_boundary[i][k]: the edge from vertex k to k + 1 of triangle i lies on its face's
  /// boundary (a polyhedron edge), not on a diagonal of the triangulation.
  std::vector<std::array<bool, 3>> on_face_boundary;
  /// triangle_face[i]: the face that triangle i belongs to.
  std::vector<FaceIndex> triangle_face;
  /// first_triangle[f]: index of face f's first triangle; face f owns
  /// [first_triangle[f], first_triangle[f + 1]).
  std::vector<int> first_triangle;
};

/// Builds the triangle mesh of a polyhedron.
TriangleMesh BuildTriangleMesh(const Polyhedron& P);

struct ContactPair::CollisionData {
  TriangleMesh moving;
  TriangleMesh fixed;
};

}  // namespace cfplan
