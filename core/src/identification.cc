#include "cfplan/core/identification.h"

#include <algorithm>
#include <cmath>

#include <spdlog/spdlog.h>

#include "cfplan/core/error.h"
#include "touch_context.h"

namespace cfplan {
namespace {

using internal::TouchContext;

Eigen::AlignedBox3d SegmentBox(const Eigen::Vector3d& p, const Eigen::Vector3d& q, double tol) {
  Eigen::AlignedBox3d box(p.cwiseMin(q), p.cwiseMax(q));
  box.min().array() -= tol;
  box.max().array() += tol;
  return box;
}

// Every touching element pair, of any type, before domination is applied.
std::vector<Contact> TouchingPairs(const TouchContext& context) {
  const Polyhedron& A = context.A();
  const Polyhedron& B = context.B();
  const double tol = context.tol();
  std::vector<Contact> touching;

  Eigen::AlignedBox3d box_A;
  for (int i = 0; i < A.num_vertices(); ++i) box_A.extend(context.p_BvA(i));
  box_A.min().array() -= tol;
  box_A.max().array() += tol;
  Eigen::AlignedBox3d box_B = B.bounding_box();
  box_B.min().array() -= tol;
  box_B.max().array() += tol;
  if (!box_A.intersects(box_B)) return touching;

  // Vertices that can touch anything of the other part at all.
  std::vector<int> near_A, near_B;
  for (int i = 0; i < A.num_vertices(); ++i) {
    if (box_B.contains(context.p_BvA(i))) near_A.push_back(i);
  }
  for (int j = 0; j < B.num_vertices(); ++j) {
    if (box_A.contains(B.vertex(VertexIndex(j)).p_P)) near_B.push_back(j);
  }
  std::vector<Eigen::AlignedBox3d> edge_boxes_A, edge_boxes_B;
  edge_boxes_A.reserve(A.num_edges());
  for (const Edge& e : A.edges()) {
    edge_boxes_A.push_back(SegmentBox(context.p_BvA(e.v0), context.p_BvA(e.v1), tol));
  }
  edge_boxes_B.reserve(B.num_edges());
  for (const Edge& e : B.edges()) {
    edge_boxes_B.push_back(SegmentBox(B.vertex(e.v0).p_P, B.vertex(e.v1).p_P, tol));
  }

  auto add = [&](ElementRef a, ElementRef b, ContactType type) {
    touching.push_back(Contact{a, b, type});
  };

  // v-v, v-e, e-v.
  for (int i : near_A) {
    for (int j : near_B) {
      if (context.VertexVertex(i, j)) {
        add(ElementRef::Vertex(i), ElementRef::Vertex(j), ContactType::kVertexVertex);
      }
    }
    for (int e = 0; e < B.num_edges(); ++e) {
      if (edge_boxes_B[e].contains(context.p_BvA(i)) && context.VertexEdge(i, e)) {
        add(ElementRef::Vertex(i), ElementRef::Edge(e), ContactType::kVertexEdge);
      }
    }
  }
  for (int j : near_B) {
    const Eigen::Vector3d& p = B.vertex(VertexIndex(j)).p_P;
    for (int e = 0; e < A.num_edges(); ++e) {
      if (edge_boxes_A[e].contains(p) && context.EdgeVertex(e, j)) {
        add(ElementRef::Edge(e), ElementRef::Vertex(j), ContactType::kEdgeVertex);
      }
    }
  }

  // e-e (e-e-c or e-e-t).
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    if (!edge_boxes_A[ea].intersects(box_B)) continue;
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (!edge_boxes_A[ea].intersects(edge_boxes_B[eb])) continue;
      if (const auto type = context.EdgeEdge(ea, eb, nullptr)) {
        add(ElementRef::Edge(ea), ElementRef::Edge(eb), *type);
      }
    }
  }

  // Against each face of B: v-f, e-f, f-f, from A's vertex distances to the face's plane.
  std::vector<double> distance(A.num_vertices());
  std::vector<char> on_plane(A.num_vertices());
  for (int fb = 0; fb < B.num_faces(); ++fb) {
    const Face& face = B.face(FaceIndex(fb));
    bool any = false;
    for (int i = 0; i < A.num_vertices(); ++i) {
      distance[i] = face.n_P.dot(context.p_BvA(i)) - face.offset;
      on_plane[i] = std::abs(distance[i]) <= tol;
      any = any || on_plane[i];
    }
    if (!any) continue;
    for (int i : near_A) {
      if (on_plane[i] && context.VertexFace(i, fb, nullptr)) {
        add(ElementRef::Vertex(i), ElementRef::Face(fb), ContactType::kVertexFace);
      }
    }
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      const Edge& e = A.edge(EdgeIndex(ea));
      if (on_plane[e.v0] && on_plane[e.v1] && context.EdgeFace(ea, fb, nullptr)) {
        add(ElementRef::Edge(ea), ElementRef::Face(fb), ContactType::kEdgeFace);
      }
    }
    for (int fa = 0; fa < A.num_faces(); ++fa) {
      if (context.n_BfA(fa).dot(face.n_P) >= 0.0) continue;
      bool all = true;
      for (const auto& loop : A.face(FaceIndex(fa)).loops) {
        for (VertexIndex v : loop) all = all && on_plane[v];
      }
      if (all && context.FaceFace(fa, fb, nullptr)) {
        add(ElementRef::Face(fa), ElementRef::Face(fb), ContactType::kFaceFace);
      }
    }
  }

  // Against each face of A: f-v, f-e, from B's vertex distances to the face's plane.
  distance.assign(B.num_vertices(), 0.0);
  on_plane.assign(B.num_vertices(), 0);
  for (int fa = 0; fa < A.num_faces(); ++fa) {
    bool any = false;
    for (int j = 0; j < B.num_vertices(); ++j) {
      distance[j] = context.n_BfA(fa).dot(B.vertex(VertexIndex(j)).p_P) - context.offset_BfA(fa);
      on_plane[j] = std::abs(distance[j]) <= tol;
      any = any || on_plane[j];
    }
    if (!any) continue;
    for (int j : near_B) {
      if (on_plane[j] && context.FaceVertex(fa, j, nullptr)) {
        add(ElementRef::Face(fa), ElementRef::Vertex(j), ContactType::kFaceVertex);
      }
    }
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      const Edge& e = B.edge(EdgeIndex(eb));
      if (on_plane[e.v0] && on_plane[e.v1] && context.FaceEdge(fa, eb, nullptr)) {
        add(ElementRef::Face(fa), ElementRef::Edge(eb), ContactType::kFaceEdge);
      }
    }
  }
  return touching;
}

}  // namespace

Identification Identify(const ContactPair& pair, const Eigen::Isometry3d& X_BA) {
  const TouchContext context(pair, X_BA);
  const std::vector<Contact> touching = TouchingPairs(context);
  std::vector<PrincipalContact> principal;
  Identification result;
  for (const Contact& c : touching) {
    bool dominated = false;
    for (const Contact& other : touching) {
      if (other.a == c.a && other.b == c.b) continue;
      if (internal::InClosure(context.A(), c.a, other.a) &&
          internal::InClosure(context.B(), c.b, other.b)) {
        dominated = true;
        break;
      }
    }
    if (dominated) continue;
    if (IsPrincipalType(c.type)) {
      principal.push_back(PrincipalContact{c.a, c.b});
    } else {
      result.degenerate.push_back(c);
    }
  }
  result.cf = ContactFormation(std::move(principal));
  std::sort(result.degenerate.begin(), result.degenerate.end());
  spdlog::trace("Identify: {} touching pairs, CF '{}', {} degenerate", touching.size(),
                result.cf.ToString(), result.degenerate.size());
  return result;
}

bool PrincipalContactHolds(const ContactPair& pair, const PrincipalContact& pc,
                           const Eigen::Isometry3d& X_BA) {
  const ContactType type = pc.type();  // throws for degenerate pairs of kinds
  const TouchContext context(pair, X_BA);
  context.CheckElement(pc.a, true);
  context.CheckElement(pc.b, false);
  const std::optional<ContactType> found = context.Classify(pc.a, pc.b, nullptr);
  if (!found || *found != type) return false;
  // Only pairs of cofaces of uA and uB can dominate pc.
  for (ElementRef a : internal::Cofaces(context.A(), pc.a)) {
    for (ElementRef b : internal::Cofaces(context.B(), pc.b)) {
      if (a == pc.a && b == pc.b) continue;
      if (context.Classify(a, b, nullptr)) return false;
    }
  }
  return true;
}

}  // namespace cfplan
