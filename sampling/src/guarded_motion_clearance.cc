// GuardedMotions::NearestOtherContact: the distance from a configuration to the nearest contact
// that is not part of its CF, over the same element pairs as the contact events (a vertex and a
// face, a face and a vertex, two edges).

#include <cmath>
#include <limits>

#include "cfplan/core/element_topology.h"
#include "cfplan/core/error.h"
#include "cfplan/core/predicates.h"
#include "guarded_motion_tables.h"

namespace cfplan {
namespace {

using Closure = ElementClosure;

// Element pairs that belong to a PC of the CF: both elements in the closure of its uA and uB.
class OwnPairs {
 public:
  OwnPairs(const ContactPair& pair, const ContactFormation& cf) {
    for (const PrincipalContact& pc : cf.pcs()) {
      a_.push_back(ClosureOf(pair.moving(), pc.a));
      b_.push_back(ClosureOf(pair.fixed(), pc.b));
    }
  }
  bool VertexFace(int va, int fb) const {
    for (std::size_t i = 0; i < a_.size(); ++i) {
      if (a_[i].HasVertex(va) && b_[i].HasFace(fb)) return true;
    }
    return false;
  }
  bool FaceVertex(int fa, int vb) const {
    for (std::size_t i = 0; i < a_.size(); ++i) {
      if (a_[i].HasFace(fa) && b_[i].HasVertex(vb)) return true;
    }
    return false;
  }
  bool EdgeEdge(int ea, int eb) const {
    for (std::size_t i = 0; i < a_.size(); ++i) {
      if (a_[i].HasEdge(ea) && b_[i].HasEdge(eb)) return true;
    }
    return false;
  }

 private:
  std::vector<Closure> a_, b_;
};

// Distance from p_P to face f of P (tables in P's frame) when p's foot on the face's plane lies
// in the face (boundary included); +infinity otherwise (the nearest point is then on the face's
// boundary, which the edge pairs measure). *foot receives the foot.
double DistanceToFace(const Polyhedron& P, const sampling_internal::PolyhedronTables& tables,
                      FaceIndex f, const Eigen::Vector3d& p_P, double bound,
                      Eigen::Vector3d* foot) {
  const Face& face = P.face(f);
  const double h = face.n_P.dot(p_P) - face.offset;
  if (std::abs(h) >= bound) return std::numeric_limits<double>::infinity();
  *foot = p_P - h * face.n_P;
  if (!sampling_internal::PointInFace(tables, f, *foot, 0.0, true)) {
    return std::numeric_limits<double>::infinity();
  }
  return std::abs(h);
}

}  // namespace

ContactClearance GuardedMotions::NearestOtherContact(const ContactFormation& cf,
                                                     const Eigen::Isometry3d& X_BA) const {
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElementExists(pair_->moving(), pc.a, "A");
    CheckElementExists(pair_->fixed(), pc.b, "B");
  }
  const Polyhedron& A = pair_->moving();
  const Polyhedron& B = pair_->fixed();
  const OwnPairs own(*pair_, cf);
  ContactClearance best;
  best.distance = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> qA(A.num_vertices());
  for (int i = 0; i < A.num_vertices(); ++i) qA[i] = X_BA * A.vertex(VertexIndex(i)).p_P;
  Eigen::Vector3d foot;
  for (VertexIndex v(0); v < A.num_vertices(); ++v) {
    for (FaceIndex f(0); f < B.num_faces(); ++f) {
      if (own.VertexFace(v, f)) continue;
      const double d = DistanceToFace(B, tables_->B, f, qA[v], best.distance, &foot);
      if (d < best.distance) {
        best = {d, ElementRef::Vertex(v), ElementRef::Face(f), qA[v], foot};
      }
    }
  }
  const Eigen::Isometry3d X_AB = X_BA.inverse();
  for (VertexIndex v(0); v < B.num_vertices(); ++v) {
    const Eigen::Vector3d p_A = X_AB * B.vertex(v).p_P;
    for (FaceIndex f(0); f < A.num_faces(); ++f) {
      if (own.FaceVertex(f, v)) continue;
      const double d = DistanceToFace(A, tables_->A, f, p_A, best.distance, &foot);
      if (d < best.distance) {
        best = {d, ElementRef::Face(f), ElementRef::Vertex(v), X_BA * foot, B.vertex(v).p_P};
      }
    }
  }
  for (EdgeIndex ea(0); ea < A.num_edges(); ++ea) {
    const Edge& edge_a = A.edge(ea);
    const Eigen::Vector3d& a0 = qA[edge_a.v0.value()];
    const Eigen::Vector3d& a1 = qA[edge_a.v1.value()];
    for (EdgeIndex eb(0); eb < B.num_edges(); ++eb) {
      if (own.EdgeEdge(ea, eb)) continue;
      const Edge& edge_b = B.edge(eb);
      const SegmentClosestPoints c =
          ClosestPointsOfSegments(a0, a1, B.vertex(edge_b.v0).p_P, B.vertex(edge_b.v1).p_P);
      if (c.distance < best.distance) {
        best = {c.distance, ElementRef::Edge(ea), ElementRef::Edge(eb), c.p, c.q};
      }
    }
  }
  return best;
}

}  // namespace cfplan
