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

// The triangles of faces of one part placed by X, each face placed once, on first use.
class FacePlacer {
 public:
  FacePlacer(const Polyhedron& P, const TriangleMesh& mesh, const Eigen::Isometry3d& X)
      : P_(P), mesh_(mesh), X_(X), placed_(P.num_faces(), false) {}
  // Face f's triangles, placed: [first, last) of triangles().
  std::pair<int, int> Range(FaceIndex f) {
    const int first = mesh_.first_triangle[f.value()];
    const int last = mesh_.first_triangle[f.value() + 1];
    if (!placed_[f.value()]) {
      placed_[f.value()] = true;
      if (static_cast<int>(triangles_.size()) < last) triangles_.resize(mesh_.triangles.size());
      for (int i = first; i < last; ++i) triangles_[i] = Place(P_, mesh_, i, X_);
    }
    return {first, last};
  }
  const PlacedTriangle& triangle(int i) const { return triangles_[i]; }

 private:
  const Polyhedron& P_;
  const TriangleMesh& mesh_;
  Eigen::Isometry3d X_;
  std::vector<bool> placed_;
  std::vector<PlacedTriangle> triangles_;
};

// The faces directly connected to element u: those incident to any vertex of u's closure
// (paper §3), sorted.
std::vector<FaceIndex> StarFaces(const Polyhedron& P, const ElementRef& u) {
  std::vector<VertexIndex> closure;
  switch (u.kind) {
    case ElementKind::kVertex: closure.push_back(VertexIndex(u.index)); break;
    case ElementKind::kEdge: {
      const Edge& e = P.edge(EdgeIndex(u.index));
      closure = {e.v0, e.v1};
      break;
    }
    case ElementKind::kFace:
      for (const auto& loop : P.face(FaceIndex(u.index)).loops) {
        closure.insert(closure.end(), loop.begin(), loop.end());
      }
      break;
  }
  std::vector<FaceIndex> faces;
  if (u.kind == ElementKind::kFace) faces.push_back(FaceIndex(u.index));
  for (VertexIndex v : closure) {
    faces.insert(faces.end(), P.vertex(v).faces.begin(), P.vertex(v).faces.end());
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

// True when some pair of triangles, one of face fa of A and one of face fb of B, crosses.
bool AnyCrossing(FacePlacer& A, FaceIndex fa, FacePlacer& B, FaceIndex fb, double tol) {
  const Vec3 margin = Vec3::Constant(tol);
  const auto [a_first, a_last] = A.Range(fa);
  const auto [b_first, b_last] = B.Range(fb);
  for (int i = a_first; i < a_last; ++i) {
    const PlacedTriangle& a = A.triangle(i);
    const Eigen::AlignedBox3d box_a(a.box.min() - margin, a.box.max() + margin);
    for (int j = b_first; j < b_last; ++j) {
      const PlacedTriangle& b = B.triangle(j);
      if (box_a.intersects(b.box) && TrianglesCross(a.triangle, b.triangle, tol)) return true;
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
  FacePlacer placer_B(B, data.fixed, Eigen::Isometry3d::Identity());
  std::vector<std::vector<FaceIndex>> stars_A, stars_B;
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElementExists(A, pc.a, "A");
    CheckElementExists(B, pc.b, "B");
    stars_A.push_back(StarFaces(A, pc.a));
    stars_B.push_back(StarFaces(B, pc.b));
    const size_t k = stars_A.size() - 1;
    for (FaceIndex fa : stars_A[k]) {
      for (FaceIndex fb : stars_B[k]) {
        // Already classified for an earlier PC whose stars hold both faces.
        bool done = false;
        for (size_t j = 0; j < k && !done; ++j) {
          done = std::binary_search(stars_A[j].begin(), stars_A[j].end(), fa) &&
                 std::binary_search(stars_B[j].begin(), stars_B[j].end(), fb);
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
        const PlacedTriangle b = Place(B, data.fixed, tb, Eigen::Isometry3d::Identity());
        if (!TrianglesCross(a.triangle, b.triangle, tol)) {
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
