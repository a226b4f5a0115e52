#pragma once
// Private to cfplan_core: the element-pair touch classifier shared by TouchingRegion,
// ClassifyTouch, Identify and PrincipalContactHolds. One object per (pair, pose) query; it holds
// A's geometry transformed into B's frame and lazily built 2-D face polygons.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/element_topology.h"
#include "cfplan/core/predicates.h"
#include "collision_data.h"

namespace cfplan::internal {

/// Classifies element pairs of A (at X_BA) and B. Every geometric quantity is in B's frame unless
/// named otherwise. A's elements are placed when asked for, so a query costs what it looks at,
/// not the size of A.
class TouchContext {
 public:
  TouchContext(const ContactPair& pair, const Eigen::Isometry3d& X_BA);

  /// The type of contact between a (of A) and b (of B) when they touch with a region of the
  /// type their kinds imply (e-e: e-e-c or e-e-t); std::nullopt otherwise. When `region` is
  /// non-null and the type is principal, fills it.
  std::optional<ContactType> Classify(ElementRef a, ElementRef b, ContactRegion* region) const;

  /// Throws InputError unless `e` names an element of A (`of_moving`) or B.
  void CheckElement(ElementRef e, bool of_moving) const;

  const ContactPair& pair() const { return pair_; }
  const Polyhedron& A() const { return A_; }
  const Polyhedron& B() const { return B_; }
  double tol() const { return tol_; }
  const Eigen::Isometry3d& X_BA() const { return X_BA_; }
  /// A's vertex i, in B.
  Eigen::Vector3d p_BvA(int i) const { return X_BA_ * A_.vertex(VertexIndex(i)).p_P; }
  /// Outward normal of A's face g, in B.
  Eigen::Vector3d n_BfA(int g) const { return X_BA_.linear() * A_.face(FaceIndex(g)).n_P; }
  /// Plane offset of A's face g, in B.
  double offset_BfA(int g) const {
    return A_.face(FaceIndex(g)).offset + n_BfA(g).dot(X_BA_.translation());
  }

  // Individual predicates (indices must be valid).
  bool VertexVertex(int vA, int vB) const;
  bool VertexEdge(int vA, int eB) const;
  bool EdgeVertex(int eA, int vB) const;
  bool VertexFace(int vA, int fB, ContactRegion* region) const;
  bool FaceVertex(int fA, int vB, ContactRegion* region) const;
  bool EdgeFace(int eA, int fB, ContactRegion* region) const;
  bool FaceEdge(int fA, int eB, ContactRegion* region) const;
  bool FaceFace(int fA, int fB, ContactRegion* region) const;
  std::optional<ContactType> EdgeEdge(int eA, int eB, ContactRegion* region) const;

 private:
  // The parameter intervals of the segment a-b (projected into the face's plane; its ends at
  // signed distances d0, d1 from the plane) lying over the face, when the whole part over the
  // face is within tol of the plane and longer than tol; empty otherwise.
  std::vector<std::array<double, 2>> SegmentOverFace(const FacePlanePolygon& fp,
                                                     const Eigen::Vector2d& a,
                                                     const Eigen::Vector2d& b, double d0,
                                                     double d1) const;
  // Faces in their planes (basis in the face's own part), precomputed by the pair.
  const FacePlanePolygon& PolygonOfB(int f) const;
  const FacePlanePolygon& PolygonOfA(int f) const;  // in A's frame

  const ContactPair& pair_;
  const Polyhedron& A_;
  const Polyhedron& B_;
  Eigen::Isometry3d X_BA_;
  Eigen::Isometry3d X_AB_;
  double tol_;
  double angle_tol_;
  double area_tol_;
  const std::vector<FacePlanePolygon>& polygons_A_;
  const std::vector<FacePlanePolygon>& polygons_B_;
};

}  // namespace cfplan::internal
