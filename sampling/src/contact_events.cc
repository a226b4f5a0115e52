#include "contact_events.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"
#include "event_motions.h"

namespace cfplan::sampling_internal {
namespace {

// The elements of one part that the closures exclude (no storage when there are none).
class Exclusions {
 public:
  Exclusions(const std::vector<Closure>& closures, const Polyhedron& P) {
    if (closures.empty()) return;
    vertex_.assign(P.num_vertices(), 0);
    edge_.assign(P.num_edges(), 0);
    face_.assign(P.num_faces(), 0);
    for (const Closure& c : closures) {
      for (int i : c.vertices) vertex_[i] = 1;
      for (int i : c.edges) edge_[i] = 1;
      for (int i : c.faces) face_[i] = 1;
    }
  }
  bool vertex(int i) const { return !vertex_.empty() && vertex_[i]; }
  bool edge(int i) const { return !edge_.empty() && edge_[i]; }
  bool face(int i) const { return !face_.empty() && face_[i]; }

 private:
  std::vector<char> vertex_, edge_, face_;
};



// True when p_P (in P's frame) lies on element e of P, boundary included.
bool PointOnElement(const Polyhedron& P, const PolyhedronTables& T, const ElementRef& e,
                    const Eigen::Vector3d& p_P, double tol) {
  switch (e.kind) {
    case ElementKind::kVertex:
      return (P.vertex(VertexIndex(e.index)).p_P - p_P).norm() <= tol;
    case ElementKind::kEdge: {
      const Edge& edge = P.edge(EdgeIndex(e.index));
      return DistanceToSegment(p_P, P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P) <= tol;
    }
    case ElementKind::kFace: {
      const Face& face = P.face(FaceIndex(e.index));
      return std::abs(face.n_P.dot(p_P) - face.offset) <= tol && PointInFace(T, e.index, p_P, tol, true);
    }
  }
  return false;
}

// True when face y of P has a convex edge of `closure` that passes through p_P.
bool OnConvexEdgeOf(const Polyhedron& P, const Closure& closure, int y, const Eigen::Vector3d& p_P,
                    double tol) {
  for (int e : closure.edges) {
    const Edge& edge = P.edge(EdgeIndex(e));
    if (!edge.convex || (edge.left.value() != y && edge.right.value() != y)) continue;
    if (DistanceToSegment(p_P, P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P) <= tol) return true;
  }
  return false;
}

// Event kinds, for the anchor filter.
bool SkipVertexAFaceB(const EventContext& ctx, int va, int fb, const Eigen::Vector3d& q_B) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.a.kind == ElementKind::kVertex && an.a.index == va) continue;  // the PC's own point
    if (!an.closure_a.HasVertex(va)) continue;
    if (an.b.kind == ElementKind::kFace && an.b.index == fb) continue;
    if (OnConvexEdgeOf(ctx.pair->fixed(), an.closure_b, fb, q_B, ctx.on_element_tol)) return true;
  }
  return false;
}

bool SkipVertexBFaceA(const EventContext& ctx, int vb, int fa, const Eigen::Vector3d& q_A) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.b.kind == ElementKind::kVertex && an.b.index == vb) continue;
    if (!an.closure_b.HasVertex(vb)) continue;
    if (an.a.kind == ElementKind::kFace && an.a.index == fa) continue;
    if (OnConvexEdgeOf(ctx.pair->moving(), an.closure_a, fa, q_A, ctx.on_element_tol)) return true;
  }
  return false;
}

bool SkipEdgeEdge(const EventContext& ctx, int ea, int eb, const Eigen::Vector3d& q_B,
                  const Eigen::Isometry3d& X_BA) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.closure_b.HasEdge(eb) && ctx.pair->fixed().edge(EdgeIndex(eb)).convex &&
        an.a.kind != ElementKind::kVertex &&
        PointOnElement(ctx.pair->moving(), *ctx.tables_A, an.a, X_BA.inverse() * q_B,
                       ctx.on_element_tol))
      return true;
    if (an.closure_a.HasEdge(ea) && ctx.pair->moving().edge(EdgeIndex(ea)).convex &&
        an.b.kind != ElementKind::kVertex &&
        PointOnElement(ctx.pair->fixed(), *ctx.tables_B, an.b, q_B, ctx.on_element_tol))
      return true;
  }
  return false;
}

// The elements of both parts at the start of the motion (A's vertices in B), the bounds of each
// under the motion (two elements can meet during the motion only when their bounds meet), and
// the elements the context excludes.
template <typename Bound>
struct MotionElements {
  template <typename Motion>
  MotionElements(const EventContext& ctx, const Eigen::Isometry3d& X_BA, const Motion& motion)
      : A(ctx.pair->moving()), B(ctx.pair->fixed()), out_A(ctx.exclude_A, A),
        out_B(ctx.exclude_B, B) {
    q_A.resize(A.num_vertices());
    for (int i = 0; i < A.num_vertices(); ++i) q_A[i] = X_BA * A.vertex(VertexIndex(i)).p_P;
    vertex_A.resize(A.num_vertices());
    edge_A.resize(A.num_edges());
    face_A.resize(A.num_faces());
    vertex_B.resize(B.num_vertices());
    edge_B.resize(B.num_edges());
    face_B.resize(B.num_faces());
    for (int i = 0; i < A.num_vertices(); ++i) vertex_A[i] = motion.Point(q_A[i]);
    for (int i = 0; i < A.num_edges(); ++i) {
      const Edge& e = A.edge(EdgeIndex(i));
      edge_A[i] = motion.Segment(q_A[e.v0.value()], q_A[e.v1.value()]);
    }
    for (int i = 0; i < A.num_faces(); ++i) {
      const FacePolygon& poly = ctx.tables_A->faces[i];
      face_A[i] =
          motion.FaceBound(A.face(FaceIndex(i)), vertex_A, X_BA * poly.center_P, poly.radius);
    }
    for (int i = 0; i < B.num_vertices(); ++i) vertex_B[i] = motion.Point(B.vertex(VertexIndex(i)).p_P);
    for (int i = 0; i < B.num_edges(); ++i) {
      const Edge& e = B.edge(EdgeIndex(i));
      edge_B[i] = motion.Segment(B.vertex(e.v0).p_P, B.vertex(e.v1).p_P);
    }
    for (int i = 0; i < B.num_faces(); ++i) {
      const FacePolygon& poly = ctx.tables_B->faces[i];
      face_B[i] = motion.FaceBound(B.face(FaceIndex(i)), vertex_B, poly.center_P, poly.radius);
    }
  }
  const Polyhedron& A;
  const Polyhedron& B;
  std::vector<Eigen::Vector3d> q_A;
  std::vector<Bound> vertex_A, edge_A, face_A, vertex_B, edge_B, face_B;
  const Exclusions out_A, out_B;
};

// The events of the three contact kinds (paper §3.1 and §3.2): vertices of A against faces of B,
// vertices of B against faces of A, edges of A against edges of B. `Motion` (RotationMotion or
// TranslationMotion, event_motions.h) gives each pair's event equation, where its elements are
// at a root, and collects the roots.
template <typename Motion>
void AddContactEvents(const EventContext& ctx, const MotionElements<typename Motion::Bound>& el,
                      Motion& motion) {
  using Param = typename Motion::Param;
  const Polyhedron& A = el.A;
  const Polyhedron& B = el.B;
  const double etol = ctx.on_element_tol;
  for (int v = 0; v < A.num_vertices(); ++v) {
    if (el.out_A.vertex(v)) continue;
    for (int f = 0; f < B.num_faces(); ++f) {
      if (el.out_B.face(f) || !motion.MayMeet(el.vertex_A[v], el.face_B[f])) continue;
      motion.Add(motion.VertexOnFace(el.q_A[v], B.face(FaceIndex(f))), [&](const Param& t) {
        const Eigen::Vector3d q = motion.PointOfA(el.q_A[v], t);
        if (!PointInFace(*ctx.tables_B, f, q, etol, true)) return Verdict::kOff;
        return SkipVertexAFaceB(ctx, v, f, q) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
  for (int f = 0; f < A.num_faces(); ++f) {
    if (el.out_A.face(f)) continue;
    const typename Motion::FaceOfA face = motion.MovingFace(A.face(FaceIndex(f)), ctx.tables_A->faces[f]);
    for (int v = 0; v < B.num_vertices(); ++v) {
      if (el.out_B.vertex(v) || !motion.MayMeet(el.face_A[f], el.vertex_B[v])) continue;
      const Eigen::Vector3d& p = B.vertex(VertexIndex(v)).p_P;
      motion.Add(motion.FaceOnVertex(face, p), [&](const Param& t) {
        const Eigen::Vector3d p_A = motion.PointOfBInA(p, t);
        if (!PointInFace(*ctx.tables_A, f, p_A, etol, true)) return Verdict::kOff;
        return SkipVertexBFaceA(ctx, v, f, p_A) ? Verdict::kSkipped : Verdict::kEvent;
      });
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    if (el.out_A.edge(ea)) continue;
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    const Eigen::Vector3d& q0 = el.q_A[edge_a.v0.value()];
    const Eigen::Vector3d& q1 = el.q_A[edge_a.v1.value()];
    const Eigen::Vector3d u = motion.EdgeDirection(q0, q1, edge_a.length);
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (el.out_B.edge(eb) || !motion.MayMeet(el.edge_A[ea], el.edge_B[eb])) continue;
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
      const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
      typename Motion::Equation equation;
      if (!motion.EdgeOnEdge(u, q0, edge_b, p0, &equation)) continue;
      motion.Add(equation, [&](const Param& t) {
        Eigen::Vector3d q;
        if (SegmentSegmentDistance(motion.PointOfA(q0, t), motion.PointOfA(q1, t), p0, p1, &q) >
            etol) {
          return Verdict::kOff;
        }
        if (ctx.anchors.empty()) return Verdict::kEvent;
        return SkipEdgeEdge(ctx, ea, eb, q, motion.PoseAt(t)) ? Verdict::kSkipped
                                                               : Verdict::kEvent;
      });
    }
  }
}

// In-plane crossings of concave edges. A vertex of one part and an edge of the other that stay
// in one plane during the motion (for a rotation: a plane perpendicular to the axis) have
// edge-edge and vertex-face conditions that are identically zero (or never zero): a face of A
// moving in the plane of B's face past B's concave boundary edge, which enters B, needs the
// vertex-on-edge-line events. Crossing a concave edge starts with a vertex of one part reaching
// it, or with the edge's own end reaching an edge of the other part. `motion.InPlane` selects
// the edges that can move in such a plane. As for the contact events, a pair is tried only when
// the bounds of its elements under the motion meet (an edge's bound holds its ends').
template <typename Motion>
void AddConcaveEdgeEvents(const MotionElements<typename Motion::Bound>& el, Motion& motion) {
  const Polyhedron& A = el.A;
  const Polyhedron& B = el.B;
  for (int eb = 0; eb < B.num_edges(); ++eb) {
    const Edge& edge_b = B.edge(EdgeIndex(eb));
    if (edge_b.convex || el.out_B.edge(eb) || !motion.InPlane(edge_b.direction_P)) continue;
    const Eigen::Vector3d& p0 = B.vertex(edge_b.v0).p_P;
    const Eigen::Vector3d& p1 = B.vertex(edge_b.v1).p_P;
    for (int v = 0; v < A.num_vertices(); ++v) {
      if (!el.out_A.vertex(v) && motion.MayMeet(el.vertex_A[v], el.edge_B[eb])) {
        motion.VertexOfAOnEdgeOfB(el.q_A[v], p0, p1);
      }
    }
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      const Edge& edge_a = A.edge(EdgeIndex(ea));
      const Eigen::Vector3d& q0 = el.q_A[edge_a.v0.value()];
      const Eigen::Vector3d& q1 = el.q_A[edge_a.v1.value()];
      if (el.out_A.edge(ea) || !motion.InPlane(q1 - q0) ||
          !motion.MayMeet(el.edge_A[ea], el.edge_B[eb])) {
        continue;
      }
      for (VertexIndex end : {edge_b.v0, edge_b.v1}) {
        if (!el.out_B.vertex(end.value())) motion.VertexOfBOnEdgeOfA(B.vertex(end).p_P, q0, q1);
      }
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    const Edge& edge_a = A.edge(EdgeIndex(ea));
    const Eigen::Vector3d& q0 = el.q_A[edge_a.v0.value()];
    const Eigen::Vector3d& q1 = el.q_A[edge_a.v1.value()];
    if (edge_a.convex || el.out_A.edge(ea) || !motion.InPlane(q1 - q0)) continue;
    for (int v = 0; v < B.num_vertices(); ++v) {
      if (!el.out_B.vertex(v) && motion.MayMeet(el.edge_A[ea], el.vertex_B[v])) {
        motion.VertexOfBOnEdgeOfA(B.vertex(VertexIndex(v)).p_P, q0, q1);
      }
    }
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      const Edge& edge_b = B.edge(EdgeIndex(eb));
      if (el.out_B.edge(eb) || !motion.InPlane(edge_b.direction_P) ||
          !motion.MayMeet(el.edge_A[ea], el.edge_B[eb])) {
        continue;
      }
      for (VertexIndex end : {edge_a.v0, edge_a.v1}) {
        if (!el.out_A.vertex(end.value())) {
          motion.VertexOfAOnEdgeOfB(el.q_A[end.value()], B.vertex(edge_b.v0).p_P,
                                    B.vertex(edge_b.v1).p_P);
        }
      }
    }
  }
}

}  // namespace

void EventContext::AddAnchor(const PrincipalContact& pc) {
  anchors.push_back({pc.a, pc.b, ClosureOf(pair->moving(), pc.a), ClosureOf(pair->fixed(), pc.b)});
}

double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1,
                              Eigen::Vector3d* mid) {
  const SegmentClosestPoints c = ClosestPointsOfSegments(p0, p1, q0, q1);
  if (mid) *mid = 0.5 * (c.p + c.q);
  return c.distance;
}

Interval FreeRotationInterval(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                              const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B) {
  RotationMotion motion(ctx, X_BA, r_B, c_B);
  const MotionElements<Band> elements(ctx, X_BA, motion);
  AddContactEvents(ctx, elements, motion);
  AddConcaveEdgeEvents(elements, motion);
  motion.AddCrossingAnchorEvents();
  return motion.Result();
}

TranslationIntervals FreeTranslationIntervals(const EventContext& ctx, const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double limit) {
  TranslationMotion motion(ctx, X_BA, v_B, limit);
  const MotionElements<Slab> elements(ctx, X_BA, motion);
  AddContactEvents(ctx, elements, motion);
  AddConcaveEdgeEvents(elements, motion);
  return motion.Result();
}

}  // namespace cfplan::sampling_internal
