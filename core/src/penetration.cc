#include "cfplan/core/penetration.h"
#include "cfplan/core/logging.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/predicates.h"
#include "cfplan/core/triangle_contact.h"
#include "collision_data.h"
#include "containment.h"
#include "face_placer.h"
#include "near_triangle_pairs.h"

namespace cfplan {
namespace {

using internal::ClearPointInside;
using internal::FacePlacer;
using internal::Place;
using internal::PlacedTriangle;
using internal::VisitNearTrianglePairs;
using Vec3 = Eigen::Vector3d;

// Gate of the penetration tests, relative to the contact tolerance: triangle pairs that cross by
// this much (TrianglesCross) are candidates, and the depth of the overlap there decides. Below
// the contact tolerance so that no overlap deeper than the tolerance is missed by the triangle
// rules' length-based tests (a sharp vertex pushed in crosses only once its sections exceed the
// gate), above rounding so that exact contacts are not candidates.
constexpr double kRelativeCrossingGate = 0.1;

// The depth of an overlap at one feature pair, with the features (DESIGN.md: penetration is
// reported with its depth and elements).
struct DepthFeature {
  double depth = 0.0;
  ElementRef a, b;
  Vec3 p_B = Vec3::Zero();
};

// The surface point of a part nearest to p (in the part's frame), with the signed distance of p
// to the surface there: negative inside, by the pseudonormal of the feature (face, side or vertex
// of a triangle) the nearest point lies on. Triangles whose boxes are farther than the best so
// far are skipped.
struct NearestSurfacePoint {
  double signed_distance = std::numeric_limits<double>::infinity();
  int triangle = -1;
};

NearestSurfacePoint SignedDistanceToSurface(const TriangleMesh& mesh, const Vec3& p_P) {
  NearestSurfacePoint best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(mesh.triangles.size()); ++i) {
    if (mesh.part_boxes[i].exteriorDistance(p_P) >= best_distance) continue;
    const TriangleClosestPoint c = ClosestPointOnTriangle(p_P, mesh.part_triangles[i].p_F);
    const double distance = (c.point - p_P).norm();
    if (distance >= best_distance) continue;
    best_distance = distance;
    const Vec3& normal = c.feature == 0 ? mesh.triangle_normals[i]
                         : c.feature <= 3
                             ? mesh.side_pseudonormals[i][c.feature - 1]
                             : mesh.vertex_pseudonormals[mesh.triangles[i][c.feature - 4]];
    best.signed_distance = normal.dot(p_P - c.point) < 0.0 ? -distance : distance;
    best.triangle = i;
  }
  return best;
}

// One penetration query at a pose. A local query (paper §3: penetration through the elements
// of a PC and those directly connected to them) counts a point inside the other part only when
// the nearest surface point is on one of that part's star faces; a global query (null stars)
// counts all.
struct DepthQuery {
  const ContactPair& pair;
  Eigen::Isometry3d X_BA;
  Eigen::Isometry3d X_AB;
  const std::vector<FaceIndex>* star_A = nullptr;
  const std::vector<FaceIndex>* star_B = nullptr;
};

// The depth of a point whose nearest surface point on a part is `nearest`: its distance inside,
// or 0 when outside or, for a local query, when the nearest face is not one of the star's.
double DepthInside(const NearestSurfacePoint& nearest, const TriangleMesh& mesh,
                   const std::vector<FaceIndex>* star) {
  if (nearest.triangle < 0 || !(nearest.signed_distance < 0.0)) return 0.0;
  if (star != nullptr &&
      !std::binary_search(star->begin(), star->end(), mesh.triangle_face[nearest.triangle])) {
    return 0.0;
  }
  return -nearest.signed_distance;
}

// When triangle ta of A (placed by X_BA) lies in the plane of triangle tb of B (within the
// tolerance) with the same orientation and they overlap, a point of the overlap (in B).
std::optional<Vec3> CoplanarOverlapPoint(const DepthQuery& q, int ta, int tb) {
  const TriangleMesh& mesh_A = q.pair.collision_data().moving;
  const TriangleMesh& mesh_B = q.pair.collision_data().fixed;
  const double tol = q.pair.tolerances().length;
  const Vec3& n = mesh_B.triangle_normals[tb];
  const std::array<Vec3, 3>& b = mesh_B.part_triangles[tb].p_F;
  if (!(n.dot(q.X_BA.linear() * mesh_A.triangle_normals[ta]) > 0.0)) return std::nullopt;
  std::array<Vec3, 3> a;
  for (int k = 0; k < 3; ++k) {
    a[k] = q.X_BA * mesh_A.part_triangles[ta].p_F[k];
    if (std::abs(n.dot(a[k] - b[0])) > tol) return std::nullopt;
  }
  const std::array<Vec3, 2> basis = PlaneBasis(n);
  std::array<Eigen::Vector2d, 3> a2, b2;
  for (int k = 0; k < 3; ++k) {
    a2[k] = ProjectOntoBasis(basis, a[k]);
    b2[k] = ProjectOntoBasis(basis, b[k]);
  }
  std::vector<Eigen::Vector2d> corners;
  if (TriangleOverlapArea(a2, b2, &corners) <= tol * tol || corners.empty()) return std::nullopt;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& x : corners) centre += x;
  centre /= static_cast<double>(corners.size());
  return basis[0] * centre.x() + basis[1] * centre.y() + n * n.dot(b[0]);
}

// The distance from `origin` (in the part's frame) along the unit direction `dir` to the first
// triangle of the part hit farther than `skip` (Moeller-Trumbore); infinity when none is.
double RayDepth(const TriangleMesh& mesh, const Vec3& origin, const Vec3& dir, double skip) {
  double best = std::numeric_limits<double>::infinity();
  for (const OrientedTriangle& t : mesh.part_triangles) {
    const Vec3 e1 = t.p_F[1] - t.p_F[0], e2 = t.p_F[2] - t.p_F[0];
    const Vec3 h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) <= 1e-300) continue;
    const Vec3 s = origin - t.p_F[0];
    const double u = s.dot(h) / det;
    const Vec3 r = s.cross(e1);
    const double v = dir.dot(r) / det;
    const double distance = e2.dot(r) / det;
    if (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && distance > skip) {
      best = std::min(best, distance);
    }
  }
  return best;
}

// The part [lo, hi] of segment p0 + s (p1 - p0), s in [0, 1], that lies over triangle t (within
// the prism of its sides, in the triangle's frame), or nullopt when none does.
std::optional<std::array<double, 2>> PartOver(const Vec3& p0, const Vec3& p1,
                                              const std::array<Vec3, 3>& t, const Vec3& n) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 inward = n.cross(t[(k + 1) % 3] - t[k]);
    const double s0 = inward.dot(p0 - t[k]), s1 = inward.dot(p1 - t[k]);
    if (s0 < 0.0 && s1 < 0.0) return std::nullopt;
    if (s0 < 0.0) lo = std::max(lo, s0 / (s0 - s1));
    if (s1 < 0.0) hi = std::min(hi, s0 / (s0 - s1));
    if (lo > hi) return std::nullopt;
  }
  return std::array<double, 2>{lo, hi};
}

// Points of segment [p0, p1] over triangle t (unit normal n out of its part) where the segment's
// depth inside that part is measured: the middle of the part over t (a face of one part resting
// on an edge of the other sinks deepest there), and, when that part enters the solid through t,
// the point `behind` behind t's plane past the entry (an edge piercing a thin wall through t
// may already be out of the wall at the middle).
std::array<std::optional<Vec3>, 2> ProbesOver(const Vec3& p0, const Vec3& p1,
                                              const std::array<Vec3, 3>& t, const Vec3& n,
                                              double behind) {
  std::array<std::optional<Vec3>, 2> probes;
  const std::optional<std::array<double, 2>> part = PartOver(p0, p1, t, n);
  if (!part) return probes;
  const auto [lo, hi] = *part;
  probes[0] = p0 + 0.5 * (lo + hi) * (p1 - p0);
  // The height over t's plane is affine along the segment: h(s) = h0 + s (h1 - h0).
  const double h0 = n.dot(p0 - t[0]), h1 = n.dot(p1 - t[0]);
  const double h_lo = h0 + lo * (h1 - h0), h_hi = h0 + hi * (h1 - h0);
  if (std::max(h_lo, h_hi) >= 0.0 && std::min(h_lo, h_hi) < -behind) {
    probes[1] = p0 + ((-behind - h0) / (h1 - h0)) * (p1 - p0);
  }
  return probes;
}

// True when the segment [x0, x1] (in P's frame) crosses the planes of both faces of `edge` at
// points of the faces (within tol of them).
bool CrossesFacesNear(const Polyhedron& P, const TriangleMesh& mesh, const Edge& edge,
                      const Vec3& x0, const Vec3& x1, double tol) {
  for (FaceIndex f : {edge.left, edge.right}) {
    const Face& face = P.face(f);
    const double d0 = face.n_P.dot(x0) - face.offset, d1 = face.n_P.dot(x1) - face.offset;
    if ((d0 > 0.0) == (d1 > 0.0) || d0 == d1) return false;
    const Vec3 x = x0 + (d0 / (d0 - d1)) * (x1 - x0);
    const FacePlanePolygon& fp = mesh.face_polygons[f.value()];
    if (LocatePoint(fp.polygon, ProjectOntoBasis(fp.basis, x), tol) == PointLocation::kOutside) {
      return false;
    }
  }
  return true;
}

// True when the unit direction v (perpendicular to an edge) lies in the cone spanned by the
// edge's two face normals n1, n2, or within kConeSlack [rad] of it: at an edge on a face of the
// other part (e-f, f-e) the direction between the edges is one of the face normals up to the
// rounding of a direction between points a few tolerances apart.
constexpr double kConeSlack = 1e-6;

bool InNormalCone(const Vec3& n1, const Vec3& n2, const Vec3& v) {
  const Vec3 axis = n1.cross(n2).normalized();
  return n1.cross(v).dot(axis) >= -kConeSlack && v.cross(n2).dot(axis) >= -kConeSlack;
}

// The depth of the overlap where triangle ta of A (placed by X_BA) crosses triangle tb of B:
// the largest of the depth inside B of ta's vertices, the depth inside A of tb's vertices, and
// the depth inside one part of the middle of an edge of the other's triangle where it passes
// over the first's, and the distance between a polyhedron edge of ta and one of tb that pass
// through each other. An overlap of two polyhedral surfaces is deepest at such features; the
// depth is the translation that would undo it there.
// One CrossingDepth query: the triangles, their parts and meshes, and the deepest feature so far.
struct CrossingDepthSearch {
  // The deepest of the parts below, or the first part's feature deeper than `enough`.
  DepthFeature Deepest() {
    AddOverhangDepth();
    if (deepest.depth > enough) return deepest;
    AddCoplanarAndVertexDepths();
    if (deepest.depth > enough) return deepest;
    AddEdgeOverDepths();
    if (deepest.depth > enough) return deepest;
    AddEdgeThroughEdgeDepth();
    return deepest;
  }

  void Consider(double depth, ElementRef a, ElementRef b, const Vec3& p_B) {
    if (depth > deepest.depth) deepest = {depth, a, b, p_B};
  }

  // CrossingDepth's part at a concave edge of B: the depth behind tb's face of the part of ta (or
  // of one of its edges) that lies in the plane of the edge's other face.
  void AddOverhangDepth() {
    // Across a concave edge g of B (a side of tb), the plane of g's other face f runs inside B:
    // the part of ta (or of one of its edges) lying in that plane beyond g is as deep inside B as
    // it is behind tb's face. (Nothing else measures a face or an edge of A lying on a face of B
    // and reaching over its concave boundary, in the plane.)
    const double tol_overhang = q.pair.tolerances().length;
    std::array<Vec3, 3> placed;
    for (int k = 0; k < 3; ++k) placed[k] = q.X_BA * mesh_A.part_triangles[ta].p_F[k];
    for (int l = 0; l < 3; ++l) {
      const EdgeIndex g = mesh_B.triangle_edges[tb][l];
      if (!g.is_valid() || B.edge(g).convex) continue;
      const Edge& edge_g = B.edge(g);
      const FaceIndex own = mesh_B.triangle_face[tb];
      const Face& behind = B.face(own);
      const Face& plane = B.face(edge_g.left == own ? edge_g.right : edge_g.left);
      const Vec3& g0 = B.vertex(edge_g.v0).p_P;
      const Vec3& g1 = B.vertex(edge_g.v1).p_P;
      auto in_plane = [&](const Vec3& x) {
        return std::abs(plane.n_P.dot(x) - plane.offset) <= tol_overhang;
      };
      auto depth_of = [&](const Vec3& x) { return behind.offset - behind.n_P.dot(x); };
      // The points of segment [x0, x1] within g's extent: their deepest behind tb's face.
      auto segment_depth = [&](const Vec3& x0, const Vec3& x1) {
        const Vec3 w = edge_g.direction_P;
        const double s0 = w.dot(x0 - g0), s1 = w.dot(x1 - g0), length = w.dot(g1 - g0);
        double lo = 0.0, hi = 1.0;
        if (s0 == s1) {
          if (s0 < 0.0 || s0 > length) return 0.0;
        } else {
          const double t_start = (0.0 - s0) / (s1 - s0), t_end = (length - s0) / (s1 - s0);
          lo = std::max(lo, std::min(t_start, t_end));
          hi = std::min(hi, std::max(t_start, t_end));
          if (lo > hi) return 0.0;
        }
        return std::max(depth_of(x0 + lo * (x1 - x0)), depth_of(x0 + hi * (x1 - x0)));
      };
      const bool whole = in_plane(placed[0]) && in_plane(placed[1]) && in_plane(placed[2]);
      for (int k = 0; k < 3; ++k) {
        const Vec3& x0 = placed[k];
        const Vec3& x1 = placed[(k + 1) % 3];
        const bool edge_in_plane =
            mesh_A.triangle_edges[ta][k].is_valid() && in_plane(x0) && in_plane(x1);
        if (!whole && !edge_in_plane) continue;
        Consider(segment_depth(x0, x1),
                 whole ? ElementRef::Face(mesh_A.triangle_face[ta])
                       : ElementRef::Edge(mesh_A.triangle_edges[ta][k]),
                 ElementRef::Edge(g), x0);
      }
    }
  }

  // CrossingDepth's parts at coplanar faces (the thinner solid's depth) and at the triangles'
  // vertices (their depth inside the other part).
  void AddCoplanarAndVertexDepths() {
    if (const std::optional<Vec3> c = CoplanarOverlapPoint(q, ta, tb)) {
      // Faces in one plane with the same orientation: both solids lie behind it, and overlap as
      // deep as the thinner of them is there.
      const Vec3 into = -mesh_B.triangle_normals[tb];
      const double tol = q.pair.tolerances().length;
      const double depth = std::min(RayDepth(mesh_B, *c, into, tol),
                                    RayDepth(mesh_A, q.X_AB * *c, q.X_AB.linear() * into, tol));
      Consider(depth, ElementRef::Face(mesh_A.triangle_face[ta]),
               ElementRef::Face(mesh_B.triangle_face[tb]), *c);
    }
    for (int k = 0; k < 3; ++k) {
      const VertexIndex v = mesh_A.triangles[ta][k];
      const Vec3 p_B = q.X_BA * A.vertex(v).p_P;
      const NearestSurfacePoint in_B = SignedDistanceToSurface(mesh_B, p_B);
      if (in_B.triangle >= 0) {
        Consider(DepthInside(in_B, mesh_B, q.star_B), ElementRef::Vertex(v),
                 ElementRef::Face(mesh_B.triangle_face[in_B.triangle]), p_B);
      }
      const VertexIndex w = mesh_B.triangles[tb][k];
      const Vec3& q_B = B.vertex(w).p_P;
      const NearestSurfacePoint in_A = SignedDistanceToSurface(mesh_A, q.X_AB * q_B);
      if (in_A.triangle >= 0) {
        Consider(DepthInside(in_A, mesh_A, q.star_A),
                 ElementRef::Face(mesh_A.triangle_face[in_A.triangle]), ElementRef::Vertex(w), q_B);
      }
    }
  }

  // CrossingDepth's part at the triangles' edges passing over the other triangle (ProbesOver).
  void AddEdgeOverDepths() {
    const double behind = 2.0 * q.pair.tolerances().length;
    for (int k = 0; k < 3; ++k) {
      if (mesh_A.triangle_edges[ta][k].is_valid()) {
        const Vec3 p0 = q.X_BA * A.vertex(mesh_A.triangles[ta][k]).p_P;
        const Vec3 p1 = q.X_BA * A.vertex(mesh_A.triangles[ta][(k + 1) % 3]).p_P;
        for (const std::optional<Vec3>& x : ProbesOver(p0, p1, mesh_B.part_triangles[tb].p_F,
                                                       mesh_B.triangle_normals[tb], behind)) {
          if (!x) continue;
          const NearestSurfacePoint in_B = SignedDistanceToSurface(mesh_B, *x);
          Consider(DepthInside(in_B, mesh_B, q.star_B),
                   ElementRef::Edge(mesh_A.triangle_edges[ta][k]),
                   ElementRef::Face(mesh_B.triangle_face[in_B.triangle]), *x);
        }
      }
      if (mesh_B.triangle_edges[tb][k].is_valid()) {
        const Vec3& q0 = B.vertex(mesh_B.triangles[tb][k]).p_P;
        const Vec3& q1 = B.vertex(mesh_B.triangles[tb][(k + 1) % 3]).p_P;
        for (const std::optional<Vec3>& x :
             ProbesOver(q.X_AB * q0, q.X_AB * q1, mesh_A.part_triangles[ta].p_F,
                        mesh_A.triangle_normals[ta], behind)) {
          if (!x) continue;
          const NearestSurfacePoint in_A = SignedDistanceToSurface(mesh_A, *x);
          Consider(DepthInside(in_A, mesh_A, q.star_A),
                   ElementRef::Face(mesh_A.triangle_face[in_A.triangle]),
                   ElementRef::Edge(mesh_B.triangle_edges[tb][k]), q.X_BA * *x);
        }
      }
    }
  }

  // CrossingDepth's part at two convex edges passing through each other.
  void AddEdgeThroughEdgeDepth() {
    const double sin_parallel = std::sin(q.pair.tolerances().angle);
    const double tol = q.pair.tolerances().length;
    for (int k = 0; k < 3; ++k) {
      const EdgeIndex ea = mesh_A.triangle_edges[ta][k];
      if (!ea.is_valid()) continue;
      const Edge& edge_A = A.edge(ea);
      const Vec3 p0 = q.X_BA * A.vertex(edge_A.v0).p_P, p1 = q.X_BA * A.vertex(edge_A.v1).p_P;
      for (int l = 0; l < 3; ++l) {
        const EdgeIndex eb = mesh_B.triangle_edges[tb][l];
        if (!eb.is_valid()) continue;
        const Edge& edge_B = B.edge(eb);
        const Vec3& q0 = B.vertex(edge_B.v0).p_P;
        const Vec3& q1 = B.vertex(edge_B.v1).p_P;
        if ((p1 - p0).normalized().cross((q1 - q0).normalized()).norm() <= sin_parallel) continue;
        const SegmentClosestPoints c = ClosestPointsOfSegments(p0, p1, q0, q1);
        if (!(c.s > 0.0 && c.s < 1.0 && c.t > 0.0 && c.t < 1.0) || !(c.distance > 0.0)) continue;
        // Two convex edges pass through each other by `distance` when m, from A's edge to B's,
        // points into A and out of B (-m among the normals of A's faces at its edge, m among B's):
        // the wedges of their faces then overlap in the tetrahedron whose corners are where each
        // edge crosses the other edge's two face planes, and only the plane of normal m, with A
        // moved back by the distance, separates them. That holds where the faces and edges are
        // there: every corner on its edge and in its face. (A convex edge cannot cross a concave
        // one at a point without penetrating already; vertex and edge-middle depths cover them.)
        if (!edge_A.convex || !edge_B.convex) continue;
        const Vec3 m = (c.q - c.p) / c.distance;
        const Eigen::Matrix3d R_BA = q.X_BA.linear();
        if (!InNormalCone(R_BA * A.face(edge_A.left).n_P, R_BA * A.face(edge_A.right).n_P, -m) ||
            !InNormalCone(B.face(edge_B.left).n_P, B.face(edge_B.right).n_P, m) ||
            !CrossesFacesNear(B, mesh_B, edge_B, p0, p1, tol) ||
            !CrossesFacesNear(A, mesh_A, edge_A, q.X_AB * q0, q.X_AB * q1, tol)) {
          continue;
        }
        Consider(c.distance, ElementRef::Edge(ea), ElementRef::Edge(eb), c.q);
      }
    }
  }

  const DepthQuery& q;
  const int ta, tb;
  const Polyhedron& A;
  const Polyhedron& B;
  const TriangleMesh& mesh_A;
  const TriangleMesh& mesh_B;
  const double enough;
  DepthFeature deepest;
};

// The depth of the overlap where triangle ta of A crosses tb of B: the deepest of its parts, or
// (for a caller that only asks whether it is deeper than `enough`) the first part deeper.
DepthFeature CrossingDepth(const DepthQuery& q, int ta, int tb,
                           double enough = std::numeric_limits<double>::infinity()) {
  const ContactPair::CollisionData& data = q.pair.collision_data();
  CrossingDepthSearch search{q,          ta,     tb, q.pair.moving(), q.pair.fixed(), data.moving,
                             data.fixed, enough, {}};
  return search.Deepest();
}

// The deepest overlap (deeper than `depth_threshold`) where a triangle of face fa of A crosses
// one of face fb of B; with `first`, the first such overlap found.
std::optional<DepthFeature> DeepCrossing(FacePlacer& A, FaceIndex fa, FacePlacer& B, FaceIndex fb,
                                         const DepthQuery& q, double gate, double depth_threshold,
                                         bool first) {
  const Vec3 margin = Vec3::Constant(q.pair.tolerances().length);
  const auto [a_first, a_last] = A.Range(fa);
  const auto [b_first, b_last] = B.Range(fb);
  const Eigen::AlignedBox3d face_a(A.face_box(fa).min() - margin, A.face_box(fa).max() + margin);
  if (!face_a.intersects(B.face_box(fb))) return std::nullopt;
  std::optional<DepthFeature> deepest;
  for (int i = a_first; i < a_last; ++i) {
    const Eigen::AlignedBox3d box_a(A.box(i).min() - margin, A.box(i).max() + margin);
    if (!box_a.intersects(B.face_box(fb))) continue;
    for (int j = b_first; j < b_last; ++j) {
      if (!box_a.intersects(B.box(j)) ||
          !TrianglesCross(A.triangle(i), A.normal(i), B.triangle(j), B.normal(j), gate)) {
        continue;
      }
      const DepthFeature f =
          CrossingDepth(q, i, j, first ? depth_threshold : std::numeric_limits<double>::infinity());
      if (f.depth > depth_threshold && (!deepest || f.depth > deepest->depth)) {
        deepest = f;
        if (first) return deepest;
      }
    }
  }
  return deepest;
}

}  // namespace

std::optional<Penetration> FindLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                                                const Eigen::Isometry3d& X_BA, bool deepest) {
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
  std::optional<DepthFeature> found;
  const std::vector<PrincipalContact>& pcs = cf.pcs();
  for (std::size_t k = 0; k < pcs.size(); ++k) {
    const PrincipalContact& pc = pcs[k];
    CheckElementExists(A, pc.a, "A");
    CheckElementExists(B, pc.b, "B");
    const std::vector<FaceIndex>& star_A = data.moving.StarFaces(pc.a);
    const std::vector<FaceIndex>& star_B = data.fixed.StarFaces(pc.b);
    const DepthQuery query{pair, X_BA, X_BA.inverse(Eigen::Isometry), &star_A, &star_B};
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
        const std::optional<DepthFeature> f = DeepCrossing(
            placer_A, fa, placer_B, fb, query, kRelativeCrossingGate * tol, tol, !deepest);
        if (!f || (found && f->depth <= found->depth)) continue;
        found = f;
        if (Logger().should_log(spdlog::level::trace)) {
          Logger().trace("local penetration of CF '{}' at PC {}: A.f{} crosses B.f{}, depth {}",
                         cf.ToString(), pc.ToString(), fa.value(), fb.value(), f->depth);
        }
        if (!deepest) return Penetration{f->depth, f->a, f->b, f->p_B};
      }
    }
  }
  if (!found) return std::nullopt;
  return Penetration{found->depth, found->a, found->b, found->p_B};
}

bool HasLocalPenetration(const ContactPair& pair, const ContactFormation& cf,
                         const Eigen::Isometry3d& X_BA) {
  return FindLocalPenetration(pair, cf, X_BA, false).has_value();
}

namespace {

// The overlap of A and B at X_BA: the first (or, with `deepest`, the deepest) crossing deeper
// than the tolerance, else containment.
std::optional<Penetration> Overlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA,
                                   bool deepest) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA), "pose X_BA is not a finite rigid transform:\n",
                      X_BA.matrix());
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const double tol = pair.tolerances().length;
  const ContactPair::CollisionData& data = pair.collision_data();
  const Eigen::Isometry3d X_AB = X_BA.inverse(Eigen::Isometry);

  // The hierarchies propose the candidate triangle pairs: every pair whose bounding volumes come
  // within tol (fcl::collide would miss touching-type crossings: coplanar with the same normal,
  // dipping). Each candidate that crosses by the gate has the depth of its overlap measured.
  std::optional<DepthFeature> found;
  VisitNearTrianglePairs(data.moving, X_BA, data.fixed, tol, [&](int ta, int tb) {
    const FaceIndex fa = data.moving.triangle_face[ta];
    const FaceIndex fb = data.fixed.triangle_face[tb];
    const PlacedTriangle a = Place(A, data.moving, ta, X_BA);
    if (!TrianglesCross(a.triangle, X_BA.linear() * data.moving.triangle_normals[ta],
                        data.fixed.part_triangles[tb], data.fixed.triangle_normals[tb],
                        kRelativeCrossingGate * tol)) {
      return false;
    }
    const DepthQuery query{pair, X_BA, X_AB};
    const DepthFeature f =
        CrossingDepth(query, ta, tb, deepest ? std::numeric_limits<double>::infinity() : tol);
    if (f.depth <= tol || (found && f.depth <= found->depth)) return false;
    found = f;
    Logger().trace("global overlap: A.f{} crosses B.f{}, depth {}", fa.value(), fb.value(),
                   f.depth);
    return !deepest;
  });
  if (found) return Penetration{found->depth, found->a, found->b, found->p_B};

  // No boundary crossing: one part may still contain the other.
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  if (const std::optional<Vec3> p_A = ClearPointInside(A, X_BA, B, I, tol)) {
    const NearestSurfacePoint n = SignedDistanceToSurface(data.fixed, *p_A);
    Logger().trace("global overlap: A inside B");
    return Penetration{-n.signed_distance, ElementRef(),
                       ElementRef::Face(data.fixed.triangle_face[n.triangle]), *p_A};
  }
  if (const std::optional<Vec3> q_B = ClearPointInside(B, I, A, X_BA, tol)) {
    const NearestSurfacePoint n = SignedDistanceToSurface(data.moving, X_AB * *q_B);
    Logger().trace("global overlap: B inside A");
    return Penetration{-n.signed_distance, ElementRef::Face(data.moving.triangle_face[n.triangle]),
                       ElementRef(), *q_B};
  }
  return std::nullopt;
}

}  // namespace

bool HasGlobalOverlap(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  return Overlap(pair, X_BA, false).has_value();
}

std::optional<Penetration> FindPenetration(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  return Overlap(pair, X_BA, true);
}

}  // namespace cfplan
