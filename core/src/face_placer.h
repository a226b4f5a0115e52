#pragma once
// Private to cfplan_core: the triangles of a part's faces placed in B's frame on first use, for
// the penetration tests (core/src/penetration.cc).

#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/triangle_contact.h"
#include "collision_data.h"

namespace cfplan::internal {

// A triangle of a part in B's frame with its bounding box, for pairwise classification.
struct PlacedTriangle {
  OrientedTriangle triangle;
  Eigen::AlignedBox3d box;
};

// Triangle i of a part's mesh, placed by X (the part's frame to B's frame).
inline PlacedTriangle Place(const Polyhedron& P, const TriangleMesh& mesh, int i,
                     const Eigen::Isometry3d& X) {
  PlacedTriangle placed;
  for (int k = 0; k < 3; ++k) {
    placed.triangle.p_F[k] = X * P.vertex(mesh.triangles[i][k]).p_P;
    placed.box.extend(placed.triangle.p_F[k]);
  }
  placed.triangle.on_face_boundary = mesh.on_face_boundary[i];
  return placed;
}

// The triangles of faces of one part in B's frame: a moving part's faces are placed by X (with
// their normals and boxes) once per query, on first use; a fixed part's (X = identity) are the
// mesh's own.
class FacePlacer {
 public:
  // Places the moving part's triangles by X.
  FacePlacer(const Polyhedron& P, const TriangleMesh& mesh, const Eigen::Isometry3d& X)
      : P_(P), mesh_(mesh), X_(X), placed_(P.num_faces(), false), fixed_(false) {}
  // The fixed part's triangles, as stored.
  FacePlacer(const Polyhedron& P, const TriangleMesh& mesh)
      : P_(P), mesh_(mesh), X_(Eigen::Isometry3d::Identity()), fixed_(true) {}
  // Face f's triangles, placed: [first, last) of triangle().
  std::pair<int, int> Range(FaceIndex f) {
    const int first = mesh_.first_triangle[f.value()];
    const int last = mesh_.first_triangle[f.value() + 1];
    if (!fixed_ && !placed_[f.value()]) {
      placed_[f.value()] = true;
      if (triangles_.empty()) {
        triangles_.resize(mesh_.triangles.size());
        normals_.resize(mesh_.triangles.size());
        face_boxes_.resize(P_.num_faces());
      }
      Eigen::AlignedBox3d face_box;
      for (int i = first; i < last; ++i) {
        triangles_[i] = Place(P_, mesh_, i, X_);
        normals_[i] = X_.linear() * mesh_.triangle_normals[i];
        face_box.extend(triangles_[i].box);
      }
      face_boxes_[f.value()] = face_box;
    }
    return {first, last};
  }
  // Valid after Range(face of triangle i).
  const OrientedTriangle& triangle(int i) const {
    return fixed_ ? mesh_.part_triangles[i] : triangles_[i].triangle;
  }
  const Eigen::AlignedBox3d& box(int i) const {
    return fixed_ ? mesh_.part_boxes[i] : triangles_[i].box;
  }
  const Eigen::Vector3d& normal(int i) const {
    return fixed_ ? mesh_.triangle_normals[i] : normals_[i];
  }
  // Valid after Range(f).
  const Eigen::AlignedBox3d& face_box(FaceIndex f) const {
    return fixed_ ? mesh_.face_boxes[f.value()] : face_boxes_[f.value()];
  }

 private:
  const Polyhedron& P_;
  const TriangleMesh& mesh_;
  Eigen::Isometry3d X_;
  std::vector<bool> placed_;
  bool fixed_;
  std::vector<PlacedTriangle> triangles_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::AlignedBox3d> face_boxes_;
};

}  // namespace cfplan::internal
