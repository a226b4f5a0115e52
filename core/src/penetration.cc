#include "cfplan/core/penetration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include <fcl/fcl.h>
#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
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

bool IsLoopEdge(const Face& face, VertexIndex u, VertexIndex v) {
  for (const auto& loop : face.loops) {
    const int n = static_cast<int>(loop.size());
    for (int i = 0; i < n; ++i) {
      const VertexIndex p = loop[i];
      const VertexIndex q = loop[(i + 1) % n];
      if ((p == u && q == v) || (p == v && q == u)) return true;
    }
  }
  return false;
}

// Triangle t of face f of P, placed by X (P's frame to B's frame), with its face-boundary flags.
PlacedTriangle Place(const Polyhedron& P, const Face& face, const std::array<VertexIndex, 3>& t,
                     const Eigen::Isometry3d& X) {
  PlacedTriangle placed;
  for (int i = 0; i < 3; ++i) {
    placed.triangle.p_F[i] = X * P.vertex(t[i]).p_P;
    placed.triangle.on_face_boundary[i] = IsLoopEdge(face, t[i], t[(i + 1) % 3]);
    placed.box.extend(placed.triangle.p_F[i]);
  }
  return placed;
}

void AppendFace(const Polyhedron& P, FaceIndex f, const Eigen::Isometry3d& X,
                std::vector<PlacedTriangle>& out) {
  const Face& face = P.face(f);
  for (const auto& t : face.triangles) out.push_back(Place(P, face, t, X));
}

void CheckElement(const Polyhedron& P, const ElementRef& u, const char* part) {
  int count = 0;
  switch (u.kind) {
    case ElementKind::kVertex: count = P.num_vertices(); break;
    case ElementKind::kEdge: count = P.num_edges(); break;
    case ElementKind::kFace: count = P.num_faces(); break;
  }
  CFPLAN_THROW_UNLESS(u.index >= 0 && u.index < count, "element ", part, ".", u.ToString(),
                      " is out of range for '", P.name(), "' (", count, " elements of that kind)");
}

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
  std::set<FaceIndex> faces;
  if (u.kind == ElementKind::kFace) faces.insert(FaceIndex(u.index));
  for (VertexIndex v : closure) {
    for (FaceIndex f : P.vertex(v).faces) faces.insert(f);
  }
  return {faces.begin(), faces.end()};
}

// True when some pair of triangles, one from each set, crosses.
bool AnyCrossing(const std::vector<PlacedTriangle>& as, const std::vector<PlacedTriangle>& bs,
                 double tol) {
  const Vec3 margin = Vec3::Constant(tol);
  for (const PlacedTriangle& a : as) {
    const Eigen::AlignedBox3d box_a(a.box.min() - margin, a.box.max() + margin);
    for (const PlacedTriangle& b : bs) {
      if (!box_a.intersects(b.box)) continue;
      if (ClassifyTrianglePair(a.triangle, b.triangle, tol) == TriangleContact::kCrossing) {
        return true;
      }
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

// True when q (in B's frame) lies inside the closed polyhedron P placed by X, farther than tol
// from its surface: winding number (sum of solid angles / 4 pi) of P's triangles about q.
bool StrictlyInside(const Vec3& q, const Polyhedron& P, const Eigen::Isometry3d& X,
                    const Eigen::AlignedBox3d& box_B, double tol) {
  if (box_B.exteriorDistance(q) > 0.0) return false;
  double solid_angle = 0.0;
  for (const Face& face : P.faces()) {
    for (const auto& t : face.triangles) {
      const std::array<Vec3, 3> p = {X * P.vertex(t[0]).p_P, X * P.vertex(t[1]).p_P,
                                     X * P.vertex(t[2]).p_P};
      if (PointTriangleDistance(q, p) <= tol) return false;
      solid_angle += SolidAngle(p[0] - q, p[1] - q, p[2] - q);
    }
  }
  return solid_angle > 2.0 * M_PI;  // winding number > 1/2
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

// True when a sample point of `inner` (placed by X_inner) lies strictly inside `outer` (placed
// by X_outer).
bool AnyPointStrictlyInside(const Polyhedron& inner, const Eigen::Isometry3d& X_inner,
                            const Polyhedron& outer, const Eigen::Isometry3d& X_outer,
                            double tol) {
  Eigen::AlignedBox3d box;
  for (const Vertex& v : outer.vertices()) box.extend(X_outer * v.p_P);
  for (const Vec3& q : SamplePoints(inner, X_inner)) {
    if (StrictlyInside(q, outer, X_outer, box, tol)) return true;
  }
  return false;
}

}  // namespace

bool HasLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                         const Eigen::Isometry3d& X_BA) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  // Each pair of star faces is classified once, even when PCs share elements.
  std::set<std::pair<FaceIndex, FaceIndex>> done;
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElement(A, pc.a, "A");
    CheckElement(B, pc.b, "B");
    const std::vector<FaceIndex> star_A = StarFaces(A, pc.a);
    const std::vector<FaceIndex> star_B = StarFaces(B, pc.b);
    for (FaceIndex fa : star_A) {
      std::vector<PlacedTriangle> triangles_A;
      AppendFace(A, fa, X_BA, triangles_A);
      for (FaceIndex fb : star_B) {
        if (!done.insert({fa, fb}).second) continue;
        std::vector<PlacedTriangle> triangles_B;
        AppendFace(B, fb, Eigen::Isometry3d::Identity(), triangles_B);
        if (AnyCrossing(triangles_A, triangles_B, tol)) {
          spdlog::trace("local penetration of CF '{}' at PC {}: A.f{} crosses B.f{}",
                        cf.ToString(), pc.ToString(), fa.value(), fb.value());
          return true;
        }
      }
    }
  }
  return false;
}

bool HasGlobalOverlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  const ContactPair::CollisionData& data = pair.collision_data();

  // FCL proposes the triangle pairs that intersect. Every transversal crossing intersects along
  // a segment longer than tol, so FCL cannot miss it.
  fcl::CollisionRequestd request(std::numeric_limits<std::size_t>::max(), false);
  fcl::CollisionResultd result;
  fcl::collide(data.moving.bvh.get(), fcl::Transform3d(X_BA.matrix()), data.fixed.bvh.get(),
               fcl::Transform3d::Identity(), request, result);
  std::vector<fcl::Contactd> contacts;
  result.getContacts(contacts);
  for (const fcl::Contactd& contact : contacts) {
    const int ta = contact.b1;
    const int tb = contact.b2;
    const FaceIndex fa = data.moving.triangle_face[ta];
    const FaceIndex fb = data.fixed.triangle_face[tb];
    const PlacedTriangle a = Place(A, A.face(fa), data.moving.triangles[ta], X_BA);
    const PlacedTriangle b = Place(B, B.face(fb), data.fixed.triangles[tb],
                                   Eigen::Isometry3d::Identity());
    if (ClassifyTrianglePair(a.triangle, b.triangle, tol) == TriangleContact::kCrossing) {
      spdlog::trace("global overlap: A.f{} crosses B.f{}", fa.value(), fb.value());
      return true;
    }
  }

  // No boundary crossing among the proposed pairs: one part may still lie inside the other
  // (or touch the other's surface only from inside, where FCL need not report the pair).
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  if (AnyPointStrictlyInside(A, X_BA, B, I, tol) || AnyPointStrictlyInside(B, I, A, X_BA, tol)) {
    spdlog::trace("global overlap: containment");
    return true;
  }
  return false;
}

}  // namespace cfplan
