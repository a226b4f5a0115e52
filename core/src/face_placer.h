#pragma once
// Private to cfplan_core: the triangles of a part's faces placed in B's frame on first use, for
// the penetration tests (core/src/penetration.cc).

#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/stamped_set.h"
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

// FacePlacer's storage, kept per thread between queries: the placed faces' triangles in the
// order placed, and per placed face (those in `is_placed`) where they start and the face's box.
struct PlacedFaceStore {
  std::vector<PlacedTriangle> triangles;
  std::vector<Eigen::Vector3d> normals;
  StampedSet is_placed;
  std::vector<int> start;
  std::vector<Eigen::AlignedBox3d> face_boxes;

  void Reset(int faces) {
    triangles.clear();
    normals.clear();
    is_placed.Clear(faces);
    if (static_cast<int>(start.size()) < faces) {
      start.resize(faces);
      face_boxes.resize(faces);
    }
  }
};

// The triangles of faces of one part in B's frame: a moving part's faces are placed by X (with
// their normals and boxes) once per query, on first use, into storage that holds only the faces
// placed, so a query costs what it looks at, not the part's size; a fixed part's (X = identity)
// are the mesh's own.
class FacePlacer {
 public:
  // Places the moving part's triangles by X.
  FacePlacer(const Polyhedron& P, const TriangleMesh& mesh, const Eigen::Isometry3d& X)
      : P_(P), mesh_(mesh), X_(X), fixed_(false), store_(std::move(spare_)) {
    store_.Reset(P.num_faces());
  }
  // The fixed part's triangles, as stored.
  FacePlacer(const Polyhedron& P, const TriangleMesh& mesh)
      : P_(P), mesh_(mesh), X_(Eigen::Isometry3d::Identity()), fixed_(true) {}
  ~FacePlacer() {
    if (!fixed_) spare_ = std::move(store_);
  }
  FacePlacer(const FacePlacer&) = delete;
  FacePlacer& operator=(const FacePlacer&) = delete;

  // Face f's triangles, placed: [first, last) of triangle().
  std::pair<int, int> Range(FaceIndex f) {
    const int first = mesh_.first_triangle[f.value()];
    const int last = mesh_.first_triangle[f.value() + 1];
    if (!fixed_ && store_.is_placed.Insert(f.value())) {
      store_.start[f.value()] = static_cast<int>(store_.triangles.size());
      Eigen::AlignedBox3d face_box;
      for (int i = first; i < last; ++i) {
        store_.triangles.push_back(Place(P_, mesh_, i, X_));
        store_.normals.push_back(X_.linear() * mesh_.triangle_normals[i]);
        face_box.extend(store_.triangles.back().box);
      }
      store_.face_boxes[f.value()] = face_box;
    }
    return {first, last};
  }
  // Valid after Range(face of triangle i).
  const OrientedTriangle& triangle(int i) const {
    return fixed_ ? mesh_.part_triangles[i] : store_.triangles[Slot(i)].triangle;
  }
  const Eigen::AlignedBox3d& box(int i) const {
    return fixed_ ? mesh_.part_boxes[i] : store_.triangles[Slot(i)].box;
  }
  const Eigen::Vector3d& normal(int i) const {
    return fixed_ ? mesh_.triangle_normals[i] : store_.normals[Slot(i)];
  }
  // Valid after Range(f).
  const Eigen::AlignedBox3d& face_box(FaceIndex f) const {
    return fixed_ ? mesh_.face_boxes[f.value()] : store_.face_boxes[f.value()];
  }

 private:
  // Position of triangle i (of a placed face) in the store.
  int Slot(int i) const {
    const int f = mesh_.triangle_face[i].value();
    return store_.start[f] + i - mesh_.first_triangle[f];
  }

  static inline thread_local PlacedFaceStore spare_;

  const Polyhedron& P_;
  const TriangleMesh& mesh_;
  Eigen::Isometry3d X_;
  bool fixed_;
  PlacedFaceStore store_;
};

}  // namespace cfplan::internal
