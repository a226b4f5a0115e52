#include "cfplan/graph/relaxation.h"

#include <algorithm>

#include "cfplan/core/error.h"

namespace cfplan {
namespace {

// The convex boundary edges of face f of P, in loop order. A reflex edge can carry no line or
// edge-edge PC: near a reflex edge the part fills more than a half-space about the edge, so no
// plane through the edge (the contact plane of e-f / f-e, or the plane of both edges of e-e-c)
// has the part on one side, and every configuration realising such a PC penetrates locally.
std::vector<EdgeIndex> ConvexFaceEdges(const Polyhedron& P, FaceIndex f) {
  std::vector<EdgeIndex> out;
  for (EdgeIndex e : P.face(f).edges) {
    if (P.edge(e).convex) out.push_back(e);
  }
  return out;
}

}  // namespace

const char* RelaxationKindName(RelaxationKind kind) {
  switch (kind) {
    case RelaxationKind::kDropPc: return "drop";
    case RelaxationKind::kReplacePc: return "replace";
  }
  return "?";
}

std::vector<PrincipalContact> TopologicalNeighbours(const Polyhedron& A, const Polyhedron& B,
                                                    const PrincipalContact& pc) {
  CheckElementExists(A, pc.a, "A");
  CheckElementExists(B, pc.b, "B");
  std::vector<PrincipalContact> out;
  auto add = [&](ElementRef a, ElementRef b) { out.push_back(PrincipalContact{a, b}); };
  switch (pc.type()) {
    case ContactType::kFaceFace:
      for (EdgeIndex e : ConvexFaceEdges(A, pc.a.face())) add(ElementRef::Edge(e), pc.b);
      for (EdgeIndex e : ConvexFaceEdges(B, pc.b.face())) add(pc.a, ElementRef::Edge(e));
      break;
    case ContactType::kEdgeFace: {
      const Edge& edge = A.edge(pc.a.edge());
      add(ElementRef::Vertex(edge.v0), pc.b);
      add(ElementRef::Vertex(edge.v1), pc.b);
      for (EdgeIndex e : ConvexFaceEdges(B, pc.b.face())) add(pc.a, ElementRef::Edge(e));
      break;
    }
    case ContactType::kFaceEdge: {
      const Edge& edge = B.edge(pc.b.edge());
      add(pc.a, ElementRef::Vertex(edge.v0));
      add(pc.a, ElementRef::Vertex(edge.v1));
      for (EdgeIndex e : ConvexFaceEdges(A, pc.a.face())) add(ElementRef::Edge(e), pc.b);
      break;
    }
    default: break;  // point PCs: no principal contact of lower dimension
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Relaxation> LessConstrainedNeighbours(const Polyhedron& A, const Polyhedron& B,
                                                  const ContactFormation& cf) {
  std::vector<Relaxation> out;
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElementExists(A, pc.a, "A");
    CheckElementExists(B, pc.b, "B");
  }
  for (const PrincipalContact& pc : cf.pcs()) {
    if (cf.size() >= 2) out.push_back({cf.Without(pc), RelaxationKind::kDropPc, pc, {}});
    for (const PrincipalContact& to : TopologicalNeighbours(A, B, pc)) {
      if (cf.Contains(to)) continue;
      out.push_back({cf.Without(pc).With(to), RelaxationKind::kReplacePc, pc, to});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Relaxation& x, const Relaxation& y) { return x.cf < y.cf; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const Relaxation& x, const Relaxation& y) { return x.cf == y.cf; }),
            out.end());
  return out;
}

}  // namespace cfplan
