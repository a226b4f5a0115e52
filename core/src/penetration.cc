#include "cfplan/core/penetration.h"
#include "cfplan/core/logging.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fcl/fcl.h>
#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/triangle_contact.h"
#include "collision_data.h"

namespace cfplan {
namespace {

using Vec3 = Eigen::Vector3d;

// A triangle of a part in B's frame with its bounding box, for pairwise classification.
struct PlacedTriangle {
  OrientedTriangle triangle;
  Eigen::AlignedBox3d box;
};

// Triangle i of a part's mesh, placed by X (the part's frame to B's frame).
PlacedTriangle Place(const Polyhedron& P, const TriangleMesh& mesh, int i,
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

// True when some pair of triangles, one of face fa of A and one of face fb of B, crosses.
bool AnyCrossing(FacePlacer& A, FaceIndex fa, FacePlacer& B, FaceIndex fb, double tol) {
  const Vec3 margin = Vec3::Constant(tol);
  const auto [a_first, a_last] = A.Range(fa);
  const auto [b_first, b_last] = B.Range(fb);
  const Eigen::AlignedBox3d face_a(A.face_box(fa).min() - margin, A.face_box(fa).max() + margin);
  if (!face_a.intersects(B.face_box(fb))) return false;
  for (int i = a_first; i < a_last; ++i) {
    const Eigen::AlignedBox3d box_a(A.box(i).min() - margin, A.box(i).max() + margin);
    if (!box_a.intersects(B.face_box(fb))) continue;
    for (int j = b_first; j < b_last; ++j) {
      if (box_a.intersects(B.box(j)) &&
          TrianglesCross(A.triangle(i), A.normal(i), B.triangle(j), B.normal(j), tol))
        return true;
    }
  }
  return false;
}

// Solid angle of triangle (a, b, c) seen from the origin, signed by orientation (Van Oosterom
// and Strackee, 1983).
double SolidAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

// Where q (in B's frame) lies relative to the closed polyhedron P placed by X: on its surface
// (within tol), or inside or outside by the winding number (sum of solid angles / 4 pi).
enum class PointLocation { kOnSurface, kInside, kOutside };

PointLocation Locate(const Vec3& q, const Polyhedron& P, const Eigen::Isometry3d& X,
                     const Eigen::AlignedBox3d& box, double tol) {
  if (box.exteriorDistance(q) > tol) return PointLocation::kOutside;
  double solid_angle = 0.0;
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      const std::array<Vec3, 3> p = {X * P.vertex(t[0]).p_P, X * P.vertex(t[1]).p_P,
                                     X * P.vertex(t[2]).p_P};
      if (PointTriangleDistance(q, p) <= tol) return PointLocation::kOnSurface;
      solid_angle += SolidAngle(p[0] - q, p[1] - q, p[2] - q);
    }
  }
  // The winding number of a closed oriented surface is an integer: 1 inside, 0 outside.
  return solid_angle > 2.0 * M_PI ? PointLocation::kInside : PointLocation::kOutside;
}

// Sample points of P placed by X: its vertices and the centroids of its face triangles.
std::vector<Vec3> SamplePoints(const Polyhedron& P, const Eigen::Isometry3d& X) {
  std::vector<Vec3> points;
  for (const Vertex& v : P.vertices()) points.push_back(X * v.p_P);
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      points.push_back(X * ((P.vertex(t[0]).p_P + P.vertex(t[1]).p_P + P.vertex(t[2]).p_P) / 3.0));
    }
  }
  return points;
}

// True when the first sample point of `inner` (placed by X_inner) that is off the surface of
// `outer` (placed by X_outer) lies inside `outer`. Without boundary crossings, the boundary of
// `inner` is inside, outside or on that of `outer`, so one such point decides.
bool ClearPointInside(const Polyhedron& inner, const Eigen::Isometry3d& X_inner,
                      const Polyhedron& outer, const Eigen::Isometry3d& X_outer, double tol) {
  Eigen::AlignedBox3d box;
  for (const Vertex& v : outer.vertices()) box.extend(X_outer * v.p_P);
  for (const Vec3& q : SamplePoints(inner, X_inner)) {
    const PointLocation location = Locate(q, outer, X_outer, box, tol);
    if (location != PointLocation::kOnSurface) return location == PointLocation::kInside;
  }
  return false;
}

// Calls visit(triangle of A, triangle of B) for every pair of BVH leaves whose bounding volumes
// (the RSS part of FCL's OBBRSS) come within tol, by a simultaneous descent of both trees.
// Stops and returns true as soon as visit does.
template <typename Visit>
bool VisitNearTrianglePairs(const fcl::BVHModel<fcl::OBBRSSd>& bvh_A,
                            const Eigen::Isometry3d& X_BA,
                            const fcl::BVHModel<fcl::OBBRSSd>& bvh_B, double tol, Visit visit) {
  if (bvh_A.getNumBVs() == 0 || bvh_B.getNumBVs() == 0) return false;
  // fcl::distance(R, T, b1, b2) takes (R, T) as the pose of b2's frame in b1's, as FCL's own
  // traversal nodes compute it (relativeTransform): here B's frame in A's.
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  const Eigen::Matrix3d R = X_AB.linear();
  const Vec3 T = X_AB.translation();
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const fcl::BVNode<fcl::OBBRSSd>& node_A = bvh_A.getBV(i);
    const fcl::BVNode<fcl::OBBRSSd>& node_B = bvh_B.getBV(j);
    if (fcl::distance(R, T, node_A.bv, node_B.bv) > tol) continue;
    if (node_A.isLeaf() && node_B.isLeaf()) {
      if (visit(node_A.primitiveId(), node_B.primitiveId())) return true;
      continue;
    }
    if (!node_A.isLeaf() && (node_B.isLeaf() || node_A.bv.size() >= node_B.bv.size())) {
      stack.emplace_back(node_A.leftChild(), j);
      stack.emplace_back(node_A.rightChild(), j);
    } else {
      stack.emplace_back(i, node_B.leftChild());
      stack.emplace_back(i, node_B.rightChild());
    }
  }
  return false;
}

}  // namespace

bool HasLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                         const Eigen::Isometry3d& X_BA) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA), "pose X_BA is not a finite rigid transform:\n",
                      X_BA.matrix());
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  // Faces are placed once per call and each pair of star faces is classified once, even when
  // PCs share elements.
  const ContactPair::CollisionData& data = pair.collision_data();
  FacePlacer placer_A(A, data.moving, X_BA);
  FacePlacer placer_B(B, data.fixed);
  const std::vector<PrincipalContact>& pcs = cf.pcs();
  for (std::size_t k = 0; k < pcs.size(); ++k) {
    const PrincipalContact& pc = pcs[k];
    CheckElementExists(A, pc.a, "A");
    CheckElementExists(B, pc.b, "B");
    const std::vector<FaceIndex>& star_A = data.moving.StarFaces(pc.a);
    const std::vector<FaceIndex>& star_B = data.fixed.StarFaces(pc.b);
    for (FaceIndex fa : star_A) {
      for (FaceIndex fb : star_B) {
        // Already classified for an earlier PC whose stars hold both faces.
        bool done = false;
        for (std::size_t j = 0; j < k && !done; ++j) {
          const std::vector<FaceIndex>& earlier_A = data.moving.StarFaces(pcs[j].a);
          const std::vector<FaceIndex>& earlier_B = data.fixed.StarFaces(pcs[j].b);
          done = std::binary_search(earlier_A.begin(), earlier_A.end(), fa) &&
                 std::binary_search(earlier_B.begin(), earlier_B.end(), fb);
        }
        if (done) continue;
        if (AnyCrossing(placer_A, fa, placer_B, fb, tol)) {
          if (Logger().should_log(spdlog::level::trace)) {
            Logger().trace("local penetration of CF '{}' at PC {}: A.f{} crosses B.f{}",
                           cf.ToString(), pc.ToString(), fa.value(), fb.value());
          }
          return true;
        }
      }
    }
  }
  return false;
}

bool HasGlobalOverlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA), "pose X_BA is not a finite rigid transform:\n",
                      X_BA.matrix());
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  const ContactPair::CollisionData& data = pair.collision_data();

  // FCL's BVHs propose the candidate triangle pairs: every pair whose bounding volumes come
  // within tol. fcl::collide would report only pairs that intersect exactly, and miss the
  // touching-type crossings (coplanar with the same normal within tol, dipping); a transversal
  // crossing intersects along more than tol and is proposed either way. Each candidate is
  // classified exactly.
  const bool crossing = VisitNearTrianglePairs(
      *data.moving.bvh, X_BA, *data.fixed.bvh, tol, [&](int ta, int tb) {
        const FaceIndex fa = data.moving.triangle_face[ta];
        const FaceIndex fb = data.fixed.triangle_face[tb];
        const PlacedTriangle a = Place(A, data.moving, ta, X_BA);
        if (!TrianglesCross(a.triangle, X_BA.linear() * data.moving.triangle_normals[ta],
                            data.fixed.part_triangles[tb], data.fixed.triangle_normals[tb], tol)) {
          return false;
        }
        Logger().trace("global overlap: A.f{} crosses B.f{}", fa.value(), fb.value());
        return true;
      });
  if (crossing) return true;

  // No boundary crossing: one part may still contain the other.
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  if (ClearPointInside(A, X_BA, B, I, tol) || ClearPointInside(B, I, A, X_BA, tol)) {
    Logger().trace("global overlap: containment");
    return true;
  }
  return false;
}

}  // namespace cfplan
