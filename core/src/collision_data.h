#pragma once
// Private to cfplan_core: FCL acceleration data of a ContactPair (keeps FCL out of public headers).

#include <array>
#include <memory>
#include <vector>

#include <fcl/fcl.h>

#include "cfplan/core/contact_pair.h"

namespace cfplan {

/// The triangles of one part's face triangulations, as an FCL BVH plus the map back to faces.
struct TriangleMesh {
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
