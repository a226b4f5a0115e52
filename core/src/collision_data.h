#pragma once
// Private to cfplan_core: the acceleration data of a ContactPair (kept out of public headers).

#include <array>
#include <memory>
#include <vector>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/triangle_contact.h"
#include "triangle_bvh.h"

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
  /// The outer loop's bounding box, in (u, v).
  Eigen::AlignedBox2d box;
};

/// The triangles of one part's face triangulations, with their hierarchy and the map back to faces,
/// and the faces' plane polygons (built once per pair, shared by every query).
struct TriangleMesh {
  /// face_polygons[f]: face f in its plane.
  std::vector<FacePlanePolygon> face_polygons;
  /// The hierarchy over all face triangles, in the part's own frame.
  internal::TriangleBvh bvh;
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
  /// Triangle i in the part's own frame (with its boundary flags), its box and its unit normal
  /// (TriangleUnitNormal): a fixed part's triangles need no placing per query.
  std::vector<OrientedTriangle> part_triangles;
  std::vector<Eigen::AlignedBox3d> part_boxes;
  std::vector<Eigen::Vector3d> triangle_normals;
  /// triangle_edges[i][k]: the polyhedron edge that side k of triangle i (its vertex k to k + 1)
  /// lies on, or an invalid index for a diagonal of the face's triangulation.
  std::vector<std::array<EdgeIndex, 3>> triangle_edges;
  /// Angle-weighted pseudonormals (Baerentzen and Aanaes, 2005) in the part's frame: of each
  /// vertex, and of each triangle side (the normalised sum of its two triangles' normals). At the
  /// point c of the surface closest to p, the sign of pseudonormal . (p - c) tells whether p is
  /// outside (+) or inside (-) the part, whichever feature (face, side, vertex) c lies on.
  std::vector<Eigen::Vector3d> vertex_pseudonormals;
  std::vector<std::array<Eigen::Vector3d, 3>> side_pseudonormals;
  /// face_boxes[f]: the box of face f in the part's frame.
  std::vector<Eigen::AlignedBox3d> face_boxes;
  /// edge_boxes[e]: the box of edge e in the part's frame.
  std::vector<Eigen::AlignedBox3d> edge_boxes;
  /// The star faces of each element (paper §3, the faces "directly connected" to it): the faces
  /// incident to any vertex of its closure, and a face itself; sorted.
  std::vector<std::vector<FaceIndex>> vertex_stars, edge_stars, face_stars;
  const std::vector<FaceIndex>& StarFaces(const ElementRef& u) const {
    switch (u.kind) {
      case ElementKind::kVertex: return vertex_stars[u.vertex()];
      case ElementKind::kEdge: return edge_stars[u.edge()];
      case ElementKind::kFace: break;
    }
    return face_stars[u.face()];
  }
};

/// Builds the triangle mesh of a polyhedron.
TriangleMesh BuildTriangleMesh(const Polyhedron& P);

struct ContactPair::CollisionData {
  TriangleMesh moving;
  TriangleMesh fixed;
};

}  // namespace cfplan
