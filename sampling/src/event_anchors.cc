#include "event_anchors.h"

#include <cmath>

#include "cfplan/core/polyhedron.h"
#include "cfplan/core/predicates.h"
#include "sampling_geometry.h"

namespace cfplan::sampling_internal {
namespace {

// True when p_P (in P's frame) lies on element e of P, boundary included.
bool PointOnElement(const Polyhedron& P, const PolyhedronTables& T, const ElementRef& e,
                    const Eigen::Vector3d& p_P, double tol) {
  switch (e.kind) {
    case ElementKind::kVertex: return (P.vertex(e.vertex()).p_P - p_P).norm() <= tol;
    case ElementKind::kEdge: {
      const Edge& edge = P.edge(e.edge());
      return DistanceToSegment(p_P, P.vertex(edge.v0).p_P, P.vertex(edge.v1).p_P) <= tol;
    }
    case ElementKind::kFace: {
      const Face& face = P.face(e.face());
      return std::abs(face.n_P.dot(p_P) - face.offset) <= tol &&
             PointInFace(T, e.face(), p_P, tol, true);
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

}  // namespace

bool SkipVertexAFaceB(const EventContext& ctx, int va, int fb, const Eigen::Vector3d& q_B) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.a.kind == ElementKind::kVertex && an.a.vertex() == va) continue;  // the PC's own point
    if (!an.closure_a.HasVertex(va)) continue;
    if (an.b.kind == ElementKind::kFace && an.b.face() == fb) continue;
    if (OnConvexEdgeOf(ctx.pair->fixed(), an.closure_b, fb, q_B, ctx.on_element_tol)) return true;
  }
  return false;
}

bool SkipVertexBFaceA(const EventContext& ctx, int vb, int fa, const Eigen::Vector3d& q_A) {
  for (const EventContext::Anchor& an : ctx.anchors) {
    if (an.b.kind == ElementKind::kVertex && an.b.vertex() == vb) continue;
    if (!an.closure_b.HasVertex(vb)) continue;
    if (an.a.kind == ElementKind::kFace && an.a.face() == fa) continue;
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

}  // namespace cfplan::sampling_internal
