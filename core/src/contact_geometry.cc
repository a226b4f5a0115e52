#include "cfplan/core/contact_geometry.h"

#include <algorithm>
#include <cmath>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "touch_context.h"

namespace cfplan {
namespace internal {
namespace {

Eigen::Vector2d Project(const std::array<Eigen::Vector3d, 2>& basis, const Eigen::Vector3d& p) {
  return ProjectOntoBasis(basis, p);
}

double DistanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& origin,
                      const Eigen::Vector3d& unit_direction) {
  const Eigen::Vector3d r = x - origin;
  return (r - unit_direction * unit_direction.dot(r)).norm();
}

}  // namespace

TouchContext::TouchContext(const ContactPair& pair, const Eigen::Isometry3d& X_BA)
    : pair_(pair), A_(pair.moving()), B_(pair.fixed()), X_BA_(X_BA), tol_(pair.tolerances().length),
      angle_tol_(pair.tolerances().angle),
      area_tol_(pair.tolerances().length * pair.tolerances().scale),
      polygons_A_(pair.collision_data().moving.face_polygons),
      polygons_B_(pair.collision_data().fixed.face_polygons) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_BA), "pose X_BA is not a finite rigid transform:\n",
                      X_BA.matrix());
  X_AB_ = X_BA_.inverse(Eigen::Isometry);
}

void TouchContext::CheckElement(ElementRef e, bool of_moving) const {
  CheckElementExists(of_moving ? A_ : B_, e, of_moving ? "A" : "B");
}

const FacePlanePolygon& TouchContext::PolygonOfB(int f) const { return polygons_B_[f]; }

const FacePlanePolygon& TouchContext::PolygonOfA(int f) const { return polygons_A_[f]; }

bool TouchContext::VertexVertex(int vA, int vB) const {
  return (p_BvA(vA) - B_.vertex(VertexIndex(vB)).p_P).norm() <= tol_;
}

bool TouchContext::VertexEdge(int vA, int eB) const {
  const Edge& e = B_.edge(EdgeIndex(eB));
  return PointInsideSegment(p_BvA(vA), B_.vertex(e.v0).p_P, B_.vertex(e.v1).p_P, tol_);
}

bool TouchContext::EdgeVertex(int eA, int vB) const {
  const Edge& e = A_.edge(EdgeIndex(eA));
  return PointInsideSegment(B_.vertex(VertexIndex(vB)).p_P, p_BvA(e.v0), p_BvA(e.v1), tol_);
}

bool TouchContext::VertexFace(int vA, int fB, ContactRegion* region) const {
  const Face& face = B_.face(FaceIndex(fB));
  const Eigen::Vector3d& p = p_BvA(vA);
  const double d = SignedDistanceToPlane(face.n_P, face.offset, p);
  if (std::abs(d) > tol_) return false;
  const FacePlanePolygon& fp = PolygonOfB(fB);
  if (LocatePoint(fp.polygon, Project(fp.basis, p), tol_) != PointLocation::kInside) return false;
  if (region != nullptr) {
    region->n_B = face.n_P;
    region->p_B = p - d * face.n_P;
    region->points_B = {region->p_B};
  }
  return true;
}

bool TouchContext::FaceVertex(int fA, int vB, ContactRegion* region) const {
  const Eigen::Vector3d& p_B = B_.vertex(VertexIndex(vB)).p_P;
  const double d = SignedDistanceToPlane(n_BfA(fA), offset_BfA(fA), p_B);
  if (std::abs(d) > tol_) return false;
  const FacePlanePolygon& fp = PolygonOfA(fA);
  const Eigen::Vector3d p_A = X_AB_ * p_B;
  if (LocatePoint(fp.polygon, Project(fp.basis, p_A), tol_) != PointLocation::kInside) {
    return false;
  }
  if (region != nullptr) {
    region->n_B = -n_BfA(fA);
    region->p_B = p_B;
    region->points_B = {p_B};
  }
  return true;
}

bool TouchContext::EdgeFace(int eA, int fB, ContactRegion* region) const {
  const Edge& edge = A_.edge(EdgeIndex(eA));
  const Face& face = B_.face(FaceIndex(fB));
  const Eigen::Vector3d& p0 = p_BvA(edge.v0);
  const Eigen::Vector3d& p1 = p_BvA(edge.v1);
  const double d0 = SignedDistanceToPlane(face.n_P, face.offset, p0);
  const double d1 = SignedDistanceToPlane(face.n_P, face.offset, p1);
  const FacePlanePolygon& fp = PolygonOfB(fB);
  const auto intervals = SegmentOverFace(fp, Project(fp.basis, p0), Project(fp.basis, p1), d0, d1);
  if (intervals.empty()) return false;
  if (region != nullptr) {
    auto on_plane = [&](double s) {
      const Eigen::Vector3d x = p0 + s * (p1 - p0);
      return Eigen::Vector3d(x - SignedDistanceToPlane(face.n_P, face.offset, x) * face.n_P);
    };
    region->n_B = face.n_P;
    region->points_B = {on_plane(intervals.front()[0]), on_plane(intervals.back()[1])};
    region->p_B = region->points_B[0];
  }
  return true;
}

bool TouchContext::FaceEdge(int fA, int eB, ContactRegion* region) const {
  const Edge& edge = B_.edge(EdgeIndex(eB));
  const Eigen::Vector3d& q0 = B_.vertex(edge.v0).p_P;
  const Eigen::Vector3d& q1 = B_.vertex(edge.v1).p_P;
  const double d0 = SignedDistanceToPlane(n_BfA(fA), offset_BfA(fA), q0);
  const double d1 = SignedDistanceToPlane(n_BfA(fA), offset_BfA(fA), q1);
  const FacePlanePolygon& fp = PolygonOfA(fA);
  const auto intervals =
      SegmentOverFace(fp, Project(fp.basis, X_AB_ * q0), Project(fp.basis, X_AB_ * q1), d0, d1);
  if (intervals.empty()) return false;
  if (region != nullptr) {
    region->n_B = -n_BfA(fA);
    region->points_B = {q0 + intervals.front()[0] * (q1 - q0),
                        q0 + intervals.back()[1] * (q1 - q0)};
    region->p_B = region->points_B[0];
  }
  return true;
}

std::vector<std::array<double, 2>> TouchContext::SegmentOverFace(const FacePlanePolygon& fp,
                                                                 const Eigen::Vector2d& a,
                                                                 const Eigen::Vector2d& b,
                                                                 double d0, double d1) const {
  // One rule for the whole region (DESIGN.md, "PC holds"): the segment touches the face along
  // the part of it that lies over the face, when every point of that part is within tol of the
  // face's plane (the distance is linear along the segment: its ends decide) and the part is
  // longer than tol. An edge tilted so little that its part over the face stays within tol is
  // e-f, wherever its ends are.
  if ((d0 > tol_ && d1 > tol_) || (d0 < -tol_ && d1 < -tol_)) return {};
  // The part of the segment within tol of the plane must reach over the face's box.
  double s_lo = 0.0, s_hi = 1.0;
  if (d1 != d0) {
    const double s_a = (tol_ - d0) / (d1 - d0), s_b = (-tol_ - d0) / (d1 - d0);
    s_lo = std::max(0.0, std::min(s_a, s_b));
    s_hi = std::min(1.0, std::max(s_a, s_b));
  }
  Eigen::AlignedBox2d in_slab(a + s_lo * (b - a));
  in_slab.extend(a + s_hi * (b - a));
  in_slab.min().array() -= tol_;
  in_slab.max().array() += tol_;
  if (!in_slab.intersects(fp.box)) return {};
  // An end beyond the tolerance over the face would be part of the overlap: not a line contact
  // (the common case of an edge rising from a vertex on the face, decided without clipping).
  auto over_face = [&](const Eigen::Vector2d& q) {
    return fp.box.contains(q) && LocatePoint(fp.polygon, q, 0.0) == PointLocation::kInside;
  };
  if ((std::abs(d0) > tol_ && over_face(a)) || (std::abs(d1) > tol_ && over_face(b))) return {};
  auto intervals = ClipSegmentToPolygonInterior(fp.polygon, a, b, tol_);
  if (intervals.empty()) return {};
  const double s0 = intervals.front()[0], s1 = intervals.back()[1];
  const double e0 = d0 + s0 * (d1 - d0), e1 = d0 + s1 * (d1 - d0);
  if (std::abs(e0) > tol_ || std::abs(e1) > tol_) return {};
  const double length = std::sqrt((b - a).squaredNorm() + (d1 - d0) * (d1 - d0));
  double fraction = 0.0;
  for (const auto& iv : intervals) fraction += iv[1] - iv[0];
  if (fraction * length <= tol_) return {};
  return intervals;
}

bool TouchContext::FaceFace(int fA, int fB, ContactRegion* region) const {
  const Face& faceA = A_.face(FaceIndex(fA));
  const Face& faceB = B_.face(FaceIndex(fB));
  const Eigen::Vector3d& n = faceB.n_P;
  // Antiparallel planes; the overlap (of the faces seen along B's normal) within tol of B's
  // plane everywhere (the height of A's plane is affine: the overlap's corners decide), so that a
  // face tilted within the tolerance over a smaller face is f-f wherever its own corners are.
  const Eigen::Vector3d& nA = n_BfA(fA);
  const double cosine = nA.dot(n);
  if (cosine >= 0.0) return false;
  // Overlap area by clipping triangle pairs (the triangulations tile each face exactly, so the
  // sum is the overlap area; convex clipping is robust to coincident edges).
  const FacePlanePolygon& fpB = PolygonOfB(fB);
  const auto& basis = fpB.basis;
  auto basis_of_B = [&](const Eigen::Vector2d& q) {
    return Eigen::Vector3d(basis[0] * q.x() + basis[1] * q.y() + n * faceB.offset);
  };
  auto height_of_A = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector3d x = basis_of_B(q);
    return (offset_BfA(fA) - nA.dot(x)) / cosine;
  };
  auto triangle = [&](const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                      const Eigen::Vector3d& p2) {
    std::array<Eigen::Vector2d, 3> t = {Project(basis, p0), Project(basis, p1), Project(basis, p2)};
    if (Orient2d(t[0], t[1], t[2]) < 0.0) std::swap(t[1], t[2]);
    return t;
  };
  auto box_of = [](const std::array<Eigen::Vector2d, 3>& t) {
    Eigen::AlignedBox2d box(t[0]);
    box.extend(t[1]);
    box.extend(t[2]);
    return box;
  };
  double area = 0.0;
  std::vector<Eigen::Vector2d> piece_points;
  // A's triangles in B's face basis, placed once.
  std::vector<std::array<Eigen::Vector2d, 3>> placed_A;
  placed_A.reserve(faceA.triangles.size());
  for (const auto& ta : faceA.triangles) {
    placed_A.push_back(triangle(p_BvA(ta[0]), p_BvA(ta[1]), p_BvA(ta[2])));
  }
  for (const auto& tb : faceB.triangles) {
    const auto b = triangle(B_.vertex(tb[0]).p_P, B_.vertex(tb[1]).p_P, B_.vertex(tb[2]).p_P);
    const Eigen::AlignedBox2d box_b = box_of(b);
    for (const auto& a : placed_A) {
      if (!box_of(a).intersects(box_b)) continue;
      area += TriangleOverlapArea(a, b, &piece_points);
    }
  }
  if (area <= area_tol_) return false;
  for (const Eigen::Vector2d& q : piece_points) {
    if (std::abs(height_of_A(q)) > tol_) return false;
  }
  if (region != nullptr) {
    // A's face loops, seen in B's face basis, run clockwise: reverse them.
    Polygon2d polygonA;
    for (const auto& loop : faceA.loops) {
      polygonA.emplace_back();
      for (auto it = loop.rbegin(); it != loop.rend(); ++it) {
        polygonA.back().push_back(Project(basis, p_BvA(*it)));
      }
    }
    std::vector<Eigen::Vector2d> outline;
    const std::vector<Polygon2d> overlap = IntersectPolygons(fpB.polygon, polygonA);
    for (const Polygon2d& component : overlap) {
      outline.insert(outline.end(), component[0].begin(), component[0].end());
    }
    if (outline.size() < 3) outline = ConvexHull(piece_points);
    region->n_B = n;
    region->points_B.clear();
    for (const Eigen::Vector2d& q : outline) {
      region->points_B.push_back(basis[0] * q.x() + basis[1] * q.y() + n * faceB.offset);
    }
    region->p_B = region->points_B.front();
  }
  return true;
}

std::optional<ContactType> TouchContext::EdgeEdge(int eA, int eB, ContactRegion* region) const {
  const Edge& edgeA = A_.edge(EdgeIndex(eA));
  const Edge& edgeB = B_.edge(EdgeIndex(eB));
  const Eigen::Vector3d& p0 = p_BvA(edgeA.v0);
  const Eigen::Vector3d& p1 = p_BvA(edgeA.v1);
  const Eigen::Vector3d& q0 = B_.vertex(edgeB.v0).p_P;
  const Eigen::Vector3d& q1 = B_.vertex(edgeB.v1).p_P;
  const double length_A = (p1 - p0).norm();
  const double length_B = (q1 - q0).norm();
  const Eigen::Vector3d u_A = (p1 - p0) / length_A;
  const Eigen::Vector3d u_B = (q1 - q0) / length_B;
  const bool collinear =
      (DistanceToLine(p0, q0, u_B) <= tol_ && DistanceToLine(p1, q0, u_B) <= tol_) ||
      (DistanceToLine(q0, p0, u_A) <= tol_ && DistanceToLine(q1, p0, u_A) <= tol_);
  if (collinear) {
    // e-e-t: the projections of A's edge onto B's edge overlap with positive length.
    const double t0 = u_B.dot(p0 - q0);
    const double t1 = u_B.dot(p1 - q0);
    const double lo = std::max(0.0, std::min(t0, t1));
    const double hi = std::min(length_B, std::max(t0, t1));
    if (hi - lo > tol_) return ContactType::kEdgeEdgeTouch;
    return std::nullopt;
  }
  if (AreParallel(u_A, u_B, angle_tol_)) return std::nullopt;
  const SegmentClosestPoints cp = ClosestPointsOfSegments(p0, p1, q0, q1);
  if (cp.distance > tol_) return std::nullopt;
  const double s = cp.s * length_A;
  const double t = cp.t * length_B;
  if (s <= tol_ || s >= length_A - tol_ || t <= tol_ || t >= length_B - tol_) return std::nullopt;
  if (region != nullptr) {
    Eigen::Vector3d n = u_A.cross(u_B).normalized();
    const double along_B = n.dot(edgeB.n_P);
    if (std::abs(along_B) > std::sin(angle_tol_)) {
      if (along_B < 0.0) n = -n;
    } else if (n.dot(X_BA_.linear() * edgeA.n_P) > 0.0) {
      n = -n;
    }
    region->n_B = n;
    region->p_B = cp.q;
    region->points_B = {cp.q};
  }
  return ContactType::kEdgeEdgeCross;
}

std::optional<ContactType> TouchContext::Classify(ElementRef a, ElementRef b,
                                                  ContactRegion* region) const {
  using K = ElementKind;
  auto when = [](bool touching, ContactType type) -> std::optional<ContactType> {
    if (touching) return type;
    return std::nullopt;
  };
  switch (a.kind) {
    case K::kVertex:
      switch (b.kind) {
        case K::kVertex:
          return when(VertexVertex(a.vertex(), b.vertex()), ContactType::kVertexVertex);
        case K::kEdge: return when(VertexEdge(a.vertex(), b.edge()), ContactType::kVertexEdge);
        case K::kFace:
          return when(VertexFace(a.vertex(), b.face(), region), ContactType::kVertexFace);
      }
      break;
    case K::kEdge:
      switch (b.kind) {
        case K::kVertex: return when(EdgeVertex(a.edge(), b.vertex()), ContactType::kEdgeVertex);
        case K::kEdge: return EdgeEdge(a.edge(), b.edge(), region);
        case K::kFace: return when(EdgeFace(a.edge(), b.face(), region), ContactType::kEdgeFace);
      }
      break;
    case K::kFace:
      switch (b.kind) {
        case K::kVertex:
          return when(FaceVertex(a.face(), b.vertex(), region), ContactType::kFaceVertex);
        case K::kEdge: return when(FaceEdge(a.face(), b.edge(), region), ContactType::kFaceEdge);
        case K::kFace: return when(FaceFace(a.face(), b.face(), region), ContactType::kFaceFace);
      }
      break;
  }
  CFPLAN_DEMAND(false, "unknown element kind");
  return std::nullopt;
}

}  // namespace internal

std::optional<ContactRegion> TouchingRegion(const ContactPair& pair, const PrincipalContact& pc,
                                            const Eigen::Isometry3d& X_BA) {
  const ContactType type = pc.type();  // throws for degenerate pairs of kinds
  internal::TouchContext context(pair, X_BA);
  context.CheckElement(pc.a, true);
  context.CheckElement(pc.b, false);
  ContactRegion region;
  const std::optional<ContactType> found = context.Classify(pc.a, pc.b, &region);
  if (!found || *found != type) return std::nullopt;
  return region;
}

std::optional<Contact> ClassifyTouch(const ContactPair& pair, ElementRef a, ElementRef b,
                                     const Eigen::Isometry3d& X_BA) {
  internal::TouchContext context(pair, X_BA);
  context.CheckElement(a, true);
  context.CheckElement(b, false);
  const std::optional<ContactType> found = context.Classify(a, b, nullptr);
  if (!found) return std::nullopt;
  return Contact{a, b, *found};
}

}  // namespace cfplan
