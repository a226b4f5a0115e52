#pragma once
// Internal geometry of the sampler: face polygons in their own 2D frames, point sampling on
// elements, element closures, and the contact plane / witness point of a PC at a pose.

#include <algorithm>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/core/element_topology.h"
#include "cfplan/core/random.h"

namespace cfplan::sampling_internal {

// One face as a 2D polygon in its face frame F (origin loops[0][0], Z the outward normal).
struct FacePolygon {
  Eigen::Matrix3d R_PF;  // rotation of the face frame in the polyhedron frame P
  Eigen::Vector3d p_PF;  // origin of the face frame in P
  std::vector<std::vector<Eigen::Vector2d>> loops;  // outer then holes, in F
  Eigen::AlignedBox2d box_F;                        // bounding box of the outer loop, in F
  Eigen::Vector3d center_P;                         // centre of the face's bounding sphere, in P
  double radius = 0.0;                              // radius of that sphere
  std::vector<double> cumulative_area;              // of `triangles`, for area-uniform sampling
};

// Per-polyhedron tables, built once per request.
struct PolyhedronTables {
  std::vector<FacePolygon> faces;
  // Bounding boxes of each edge and face, in P (apart from `faces`, which the event searches
  // of large parts read element by element).
  std::vector<Eigen::AlignedBox3d> edge_boxes, face_boxes;
};

PolyhedronTables BuildTables(const Polyhedron& P);

// The gap, along a coordinate axis, beyond which two point sets whose coordinates are at most
// `scale` in size are farther apart than tol, as the closest points of their segments or
// polygons are computed (DistanceToSegment, ClosestPointsOfSegments): tol, plus more than their
// rounding (a few ulps of the coordinates) can take off.
inline double ApartBeyond(double tol, double scale) { return tol + 1e-12 * (1.0 + scale); }

// True when segment [a0, a1] (a point when a0 = a1) lies farther than `reach` from the box
// [lo, hi] along one of the coordinate axes (in 2-D or 3-D).
template <typename Vector>
bool ApartAlongAnAxis(const Vector& a0, const Vector& a1, const Vector& lo, const Vector& hi,
                      double reach) {
  for (int i = 0; i < a0.size(); ++i) {
    if (std::max(a0[i], a1[i]) < lo[i] - reach || std::min(a0[i], a1[i]) > hi[i] + reach) {
      return true;
    }
  }
  return false;
}

// True when segment [a0, a1] lies farther than ApartBeyond(tol, ...) from `box` along one of the
// coordinate axes, so that it is farther than tol from every point of the box.
bool SegmentApartFromBox(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::AlignedBox3d& box, double tol);

// True when p_P (a point of the face's plane, in P) lies in face f: strictly inside when
// `inclusive` is false (at least `tol` from the boundary), inside or within `tol` of the
// boundary when true.
bool PointInFace(const PolyhedronTables& tables, int f, const Eigen::Vector3d& p_P, double tol,
                 bool inclusive);

// A point of element `e` of P, uniform over it (vertex: the vertex; edge: uniform along it;
// face: area-uniform over its triangulation), in P.
Eigen::Vector3d RandomPointOnElement(const Polyhedron& P, const PolyhedronTables& tables,
                                     const ElementRef& e, RandomGenerator& rng);

// Closures: cfplan/core/element_topology.h.
using Closure = ElementClosure;

// The geometry of a PC at a pose, in B.
struct PcGeometry {
  Eigen::Vector3d n_B;    // unit normal of the contact plane, out of B
  Eigen::Vector3d p_B;    // a point of the contact region (a witness)
  bool has_line = false;  // line PC: the contact line's direction
  Eigen::Vector3d line_B = Eigen::Vector3d::Zero();
  bool witness_found = false;  // false when no point of the region was found
};

// Contact plane, contact line and a witness point of `pc` at X_BA (random interior point for
// plane and line PCs, found by rejection on uA's or uB's element).
PcGeometry ComputePcGeometry(const ContactPair& pair, const PolyhedronTables& tables_A,
                             const PolyhedronTables& tables_B, const PrincipalContact& pc,
                             const Eigen::Isometry3d& X_BA, RandomGenerator& rng);

// A's pose translated by d (in B).
Eigen::Isometry3d Translated(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& d_B);

// Rotation by `angle` about the line through c_B with unit direction r_B, applied to A's pose.
Eigen::Isometry3d RotateAbout(const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r_B,
                              const Eigen::Vector3d& c_B, double angle);

// Re-orthonormalises the rotation of a pose (keeps drift from accumulating over long chains).
Eigen::Isometry3d Orthonormalized(const Eigen::Isometry3d& X);

}  // namespace cfplan::sampling_internal
