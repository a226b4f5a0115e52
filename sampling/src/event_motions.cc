#include "event_motions.h"

#include <limits>

#include "cfplan/core/constants.h"
#include "cfplan/core/predicates.h"

namespace cfplan::sampling_internal {

Interval RotationAccumulator::Result() const {
  Interval iv;
  if (up_ >= 4.0 && down_ >= 4.0) {
    iv.lo = -kPi;  // no event: the whole circle
    iv.hi = kPi;
    return iv;
  }
  // hi - lo <= 2 pi; the interval may extend past +-pi.
  const double hi = hi_root_.Angle(), lo = lo_root_.Angle();
  iv.hi = up_ >= 4.0 ? 2.0 * kPi : (hi > 0.0 ? hi : hi + 2.0 * kPi);
  iv.lo = down_ >= 4.0 ? -2.0 * kPi : (lo < 0.0 ? lo : lo - 2.0 * kPi);
  return iv;
}

void RotationMotion::VertexOfAOnEdgeOfB(const Eigen::Vector3d& x_B, const Eigen::Vector3d& p0,
                                        const Eigen::Vector3d& p1) {
  if (std::abs(r_.dot(x_B - p0)) > etol_) return;
  const Eigen::Vector3d x = x_B - c_;
  const Eigen::Vector3d n_e = r_.cross((p1 - p0).normalized());
  TrigTerms g;
  g.AddDotRotated(n_e, x, r_, n_e.dot(c_ - p0));
  acc_.AddRoots(g, [&](const RootDirection& root) {
    return PointInsideSegment(c_ + root.Rotate(r_, x), p0, p1, etol_);
  });
}

void RotationMotion::VertexOfBOnEdgeOfA(const Eigen::Vector3d& p, const Eigen::Vector3d& q0,
                                        const Eigen::Vector3d& q1) {
  if (std::abs(r_.dot(p - q0)) > etol_) return;
  const Eigen::Vector3d m = r_.cross((q1 - q0).normalized());
  TrigTerms g;
  g.AddDotRotated(p - c_, m, r_, -m.dot(q0 - c_));
  acc_.AddRoots(g, [&](const RootDirection& root) {
    return PointInsideSegment(p, c_ + root.Rotate(r_, q0 - c_), c_ + root.Rotate(r_, q1 - c_),
                              etol_);
  });
}

void RotationMotion::AddCrossingAnchorEvents() {
  const Polyhedron& A = ctx_.pair->moving();
  const Polyhedron& B = ctx_.pair->fixed();
  for (const EventContext::Anchor& an : ctx_.anchors) {
    if (an.a.kind != ElementKind::kEdge || an.b.kind != ElementKind::kEdge) continue;
    const Edge& edge_a = A.edge(an.a.edge());
    const Edge& edge_b = B.edge(an.b.edge());
    const Eigen::Vector3d u = X_BA_.linear() * edge_a.direction_P;
    // Scaled by the edges' lengths: the conditions as distances, comparable with tol.
    for (FaceIndex fb : {edge_b.left, edge_b.right}) {
      TrigTerms g;
      g.AddDotRotated(edge_a.length * B.face(fb).n_P, u, r_, 0.0);
      acc_.AddRoots(g, [](const RootDirection&) { return true; });
    }
    for (FaceIndex fa : {edge_a.left, edge_a.right}) {
      TrigTerms g;
      g.AddDotRotated(edge_b.length * edge_b.direction_P, X_BA_.linear() * A.face(fa).n_P, r_, 0.0);
      acc_.AddRoots(g, [](const RootDirection&) { return true; });
    }
  }
}

void TranslationMotion::VertexOnEdge(const Eigen::Vector3d& x, const Eigen::Vector3d& p0,
                                     const Eigen::Vector3d& p1, double sign) {
  const Eigen::Vector3d w = (p1 - p0).normalized();
  const Eigen::Vector3d plane = v_.cross(w);
  if (plane.norm() < angle_tol_) return;
  const Eigen::Vector3d n_plane = plane.normalized();
  if (std::abs(n_plane.dot(x - p0)) > etol_) return;
  const Eigen::Vector3d n_e = n_plane.cross(w);
  acc_.AddRoot({n_e.dot(x - p0), sign * n_e.dot(v_)}, [&](double d) {
    return PointInsideSegment(x + sign * d * v_, p0, p1, etol_) ? Verdict::kEvent : Verdict::kOff;
  });
}

}  // namespace cfplan::sampling_internal
