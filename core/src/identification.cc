#include "cfplan/core/identification.h"
#include "cfplan/core/logging.h"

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

// Every touching element pair of any type that is not dominated by another touching pair.
// Pairs are visited in decreasing dimension (f-f; e-f, f-e; v-f, f-v, e-e; v-e, e-v; v-v): a
// pair can only be dominated by a pair of higher total dimension, so a candidate already
// dominated by a pair found earlier is skipped without being classified.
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

  // Per-thread scratch buffers, reused across calls (identification runs once per candidate
  // configuration in the samplers' inner loops).
  struct Scratch {
    std::vector<int> near_A, near_B;
    std::vector<Eigen::AlignedBox3d> edge_boxes_A, edge_boxes_B;
    std::vector<signed char> side_of_B, side_of_A;
    std::vector<char> plane_of_B_hit, plane_of_A_hit;
    std::vector<Eigen::AlignedBox3d> face_boxes_A;
  };
  thread_local Scratch scratch;
  // Vertices that can touch anything of the other part at all.
  std::vector<int>& near_A = scratch.near_A;
  std::vector<int>& near_B = scratch.near_B;
  near_A.clear();
  near_B.clear();
  for (int i = 0; i < A.num_vertices(); ++i) {
    if (box_B.contains(context.p_BvA(i))) near_A.push_back(i);
  }
  for (int j = 0; j < B.num_vertices(); ++j) {
    if (box_A.contains(B.vertex(VertexIndex(j)).p_P)) near_B.push_back(j);
  }
  std::vector<Eigen::AlignedBox3d>& edge_boxes_A = scratch.edge_boxes_A;
  std::vector<Eigen::AlignedBox3d>& edge_boxes_B = scratch.edge_boxes_B;
  edge_boxes_A.clear();
  for (const Edge& e : A.edges()) {
    edge_boxes_A.push_back(SegmentBox(context.p_BvA(e.v0), context.p_BvA(e.v1), tol));
  }
  edge_boxes_B.clear();
  for (const Eigen::AlignedBox3d& box : context.pair().collision_data().fixed.edge_boxes) {
    edge_boxes_B.emplace_back(box.min().array() - tol, box.max().array() + tol);
  }

  // side_of_B[fb * nA + i]: where A's vertex i lies relative to the plane of B's face fb: 0
  // within tol of it, +1 above, -1 below; and the same for B's vertices and A's faces. A plane
  // is `hit` when some vertex lies on it or vertices lie on both sides (an element tilted within
  // the tolerance over a face can have its ends beyond the tolerance on either side).
  const int nA = A.num_vertices();
  const int nB = B.num_vertices();
  auto side = [tol](double d) -> signed char { return d > tol ? 1 : (d < -tol ? -1 : 0); };
  std::vector<signed char>& side_of_B = scratch.side_of_B;
  std::vector<char>& plane_of_B_hit = scratch.plane_of_B_hit;
  side_of_B.resize(static_cast<std::size_t>(B.num_faces()) * nA);
  plane_of_B_hit.assign(B.num_faces(), 0);
  for (int fb = 0; fb < B.num_faces(); ++fb) {
    const Face& face = B.face(FaceIndex(fb));
    int seen = 0;  // bit 0: below, bit 1: on, bit 2: above
    for (int i = 0; i < nA; ++i) {
      const signed char k = side(face.n_P.dot(context.p_BvA(i)) - face.offset);
      side_of_B[fb * nA + i] = k;
      seen |= 1 << (k + 1);
    }
    plane_of_B_hit[fb] = (seen & 2) != 0 || seen == 5;
  }
  std::vector<signed char>& side_of_A = scratch.side_of_A;
  std::vector<char>& plane_of_A_hit = scratch.plane_of_A_hit;
  side_of_A.resize(static_cast<std::size_t>(A.num_faces()) * nB);
  plane_of_A_hit.assign(A.num_faces(), 0);
  for (int fa = 0; fa < A.num_faces(); ++fa) {
    int seen = 0;
    for (int j = 0; j < nB; ++j) {
      const signed char k = side(context.n_BfA(fa).dot(B.vertex(VertexIndex(j)).p_P) -
                                 context.offset_BfA(fa));
      side_of_A[fa * nB + j] = k;
      seen |= 1 << (k + 1);
    }
    plane_of_A_hit[fa] = (seen & 2) != 0 || seen == 5;
  }
  // An edge can lie over a face within tol unless both its ends are beyond tol on one side.
  auto may_touch = [](signed char s0, signed char s1) { return s0 * s1 != 1; };
  std::vector<Eigen::AlignedBox3d>& face_boxes_A = scratch.face_boxes_A;
  face_boxes_A.clear();
  for (const Face& f : A.faces()) {
    Eigen::AlignedBox3d box;
    for (VertexIndex v : f.loops.front()) box.extend(context.p_BvA(v));
    box.min().array() -= tol;
    box.max().array() += tol;
    face_boxes_A.push_back(box);
  }
  const std::vector<Eigen::AlignedBox3d>& face_boxes_B = context.pair().collision_data().fixed.face_boxes;

  auto dominated = [&](ElementRef a, ElementRef b) {
    for (const Contact& c : touching) {
      if (InClosure(A, a, c.a) && InClosure(B, b, c.b)) return true;
    }
    return false;
  };
  auto add = [&](ElementRef a, ElementRef b, ContactType type) {
    touching.push_back(Contact{a, b, type});
  };

  // f-f: antiparallel faces whose boxes meet, A's face not wholly beyond tol on one side. A face
  // contact needs an overlap of area above tol × scale, so of diameter D above sqrt(tol scale),
  // within tol of the plane: tilted by at most 2 tol / D = 2 sqrt(tol / scale) (twice that here).
  const double max_tilt = 4.0 * std::sqrt(tol / context.pair().tolerances().scale);
  const double antiparallel = -(1.0 - 0.5 * max_tilt * max_tilt);
  for (int fb = 0; fb < B.num_faces(); ++fb) {
    if (!plane_of_B_hit[fb]) continue;
    const Face& face = B.face(FaceIndex(fb));
    for (int fa = 0; fa < A.num_faces(); ++fa) {
      if (context.n_BfA(fa).dot(face.n_P) > antiparallel ||
          !face_boxes_A[fa].intersects(face_boxes_B[fb])) {
        continue;
      }
      int seen = 0;
      for (VertexIndex v : A.face(FaceIndex(fa)).loops.front()) {
        seen |= 1 << (side_of_B[fb * nA + v] + 1);
      }
      if ((seen == 1 || seen == 4) || !context.FaceFace(fa, fb, nullptr)) continue;
      add(ElementRef::Face(fa), ElementRef::Face(fb), ContactType::kFaceFace);
    }
  }

  // e-f, f-e.
  for (int fb = 0; fb < B.num_faces(); ++fb) {
    if (!plane_of_B_hit[fb]) continue;
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      const Edge& e = A.edge(EdgeIndex(ea));
      if (!may_touch(side_of_B[fb * nA + e.v0], side_of_B[fb * nA + e.v1]) ||
          !edge_boxes_A[ea].intersects(face_boxes_B[fb])) {
        continue;
      }
      const ElementRef a = ElementRef::Edge(ea), b = ElementRef::Face(fb);
      if (!dominated(a, b) && context.EdgeFace(ea, fb, nullptr)) {
        add(a, b, ContactType::kEdgeFace);
      }
    }
  }
  for (int fa = 0; fa < A.num_faces(); ++fa) {
    if (!plane_of_A_hit[fa]) continue;
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      const Edge& e = B.edge(EdgeIndex(eb));
      if (!may_touch(side_of_A[fa * nB + e.v0], side_of_A[fa * nB + e.v1]) ||
          !edge_boxes_B[eb].intersects(face_boxes_A[fa])) {
        continue;
      }
      const ElementRef a = ElementRef::Face(fa), b = ElementRef::Edge(eb);
      if (!dominated(a, b) && context.FaceEdge(fa, eb, nullptr)) {
        add(a, b, ContactType::kFaceEdge);
      }
    }
  }

  // v-f, f-v, e-e.
  for (int fb = 0; fb < B.num_faces(); ++fb) {
    if (!plane_of_B_hit[fb]) continue;
    for (int i : near_A) {
      if (side_of_B[fb * nA + i] != 0) continue;
      const ElementRef a = ElementRef::Vertex(i), b = ElementRef::Face(fb);
      if (!dominated(a, b) && context.VertexFace(i, fb, nullptr)) {
        add(a, b, ContactType::kVertexFace);
      }
    }
  }
  for (int fa = 0; fa < A.num_faces(); ++fa) {
    if (!plane_of_A_hit[fa]) continue;
    for (int j : near_B) {
      if (side_of_A[fa * nB + j] != 0) continue;
      const ElementRef a = ElementRef::Face(fa), b = ElementRef::Vertex(j);
      if (!dominated(a, b) && context.FaceVertex(fa, j, nullptr)) {
        add(a, b, ContactType::kFaceVertex);
      }
    }
  }
  for (int ea = 0; ea < A.num_edges(); ++ea) {
    if (!edge_boxes_A[ea].intersects(box_B)) continue;
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (!edge_boxes_A[ea].intersects(edge_boxes_B[eb])) continue;
      const ElementRef a = ElementRef::Edge(ea), b = ElementRef::Edge(eb);
      if (dominated(a, b)) continue;
      if (const auto type = context.EdgeEdge(ea, eb, nullptr)) add(a, b, *type);
    }
  }

  // v-e, e-v.
  for (int i : near_A) {
    for (int eb = 0; eb < B.num_edges(); ++eb) {
      if (!edge_boxes_B[eb].contains(context.p_BvA(i))) continue;
      const ElementRef a = ElementRef::Vertex(i), b = ElementRef::Edge(eb);
      if (!dominated(a, b) && context.VertexEdge(i, eb)) add(a, b, ContactType::kVertexEdge);
    }
  }
  for (int j : near_B) {
    const Eigen::Vector3d& p = B.vertex(VertexIndex(j)).p_P;
    for (int ea = 0; ea < A.num_edges(); ++ea) {
      if (!edge_boxes_A[ea].contains(p)) continue;
      const ElementRef a = ElementRef::Edge(ea), b = ElementRef::Vertex(j);
      if (!dominated(a, b) && context.EdgeVertex(ea, j)) add(a, b, ContactType::kEdgeVertex);
    }
  }

  // v-v.
  for (int i : near_A) {
    for (int j : near_B) {
      const ElementRef a = ElementRef::Vertex(i), b = ElementRef::Vertex(j);
      if (!dominated(a, b) && context.VertexVertex(i, j)) add(a, b, ContactType::kVertexVertex);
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
    if (IsPrincipalType(c.type)) {
      principal.push_back(PrincipalContact{c.a, c.b});
    } else {
      result.degenerate.push_back(c);
    }
  }
  result.cf = ContactFormation(std::move(principal));
  std::sort(result.degenerate.begin(), result.degenerate.end());
  if (Logger().should_log(spdlog::level::trace)) {
    Logger().trace("Identify: {} touching pairs, CF '{}', {} degenerate", touching.size(),
                  result.cf.ToString(), result.degenerate.size());
  }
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
  for (ElementRef a : Cofaces(context.A(), pc.a)) {
    for (ElementRef b : Cofaces(context.B(), pc.b)) {
      if (a == pc.a && b == pc.b) continue;
      if (context.Classify(a, b, nullptr)) return false;
    }
  }
  return true;
}

}  // namespace cfplan
