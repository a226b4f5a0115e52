// ConstructNeighbourSeed: the motion that realises a less constrained neighbour by construction
// (DESIGN.md, "Contact-state graph", step 4).

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "cfplan/core/contact_geometry.h"
#include "cfplan/core/dof.h"
#include "cfplan/core/error.h"
#include "cfplan/core/projection.h"
#include "cfplan/core/validity.h"
#include "cfplan/sampling/seed_search.h"
#include "guarded_motion_tables.h"

namespace cfplan {
namespace {

using sampling_internal::PolyhedronTables;

// Fraction of the smaller of A's diagonal and the face's size by which a point brought onto a
// face is kept inside its boundary.
constexpr double kInsetFraction = 0.05;
// Inward steps tried (each half the previous) to find a point inside a face near its boundary.
constexpr int kInsetHalvings = 8;
// A separating motion must lift p's region at least this fast somewhere, relative to the
// region's fastest point (dimensionless), and nowhere push it in faster than kSlack of that.
constexpr double kMinLift = 1e-3;
constexpr double kSlack = 1e-9;

Eigen::Vector3d EdgeMidpoint(const Polyhedron& P, EdgeIndex e) {
  const Edge& edge = P.edge(e);
  return 0.5 * (P.vertex(edge.v0).p_P + P.vertex(edge.v1).p_P);
}

// A point strictly inside face f of P (in P's frame) near p_P: p's foot on the face's plane when
// it is inside by `inset`, else the nearest point of the face's boundary moved inward.
std::optional<Eigen::Vector3d> InteriorPointNear(const Polyhedron& P, const PolyhedronTables& T,
                                                 FaceIndex f, const Eigen::Vector3d& p_P,
                                                 double inset, double tol) {
  const Face& face = P.face(f);
  const Eigen::Vector3d foot = p_P - (face.n_P.dot(p_P) - face.offset) * face.n_P;
  if (sampling_internal::PointInFace(T, f, foot, inset, false)) return foot;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d c = foot, inward = Eigen::Vector3d::Zero();
  for (EdgeIndex e : face.edges) {
    const Edge& edge = P.edge(e);
    const Eigen::Vector3d& a = P.vertex(edge.v0).p_P;
    const double s = std::clamp((foot - a).dot(edge.direction_P), 0.0, edge.length);
    const Eigen::Vector3d q = a + s * edge.direction_P;
    if ((q - foot).norm() < best) {
      best = (q - foot).norm();
      c = q;
      // The face lies to the left of its loops (counter-clockwise about the normal).
      const Eigen::Vector3d along = edge.left.value() == f ? edge.direction_P : -edge.direction_P;
      inward = face.n_P.cross(along);
    }
  }
  for (int i = 0; i < kInsetHalvings; ++i, inset *= 0.5) {
    const Eigen::Vector3d x = c + inset * inward;
    if (sampling_internal::PointInFace(T, f, x, tol, false)) return x;
  }
  return std::nullopt;
}

// The translation (in B) that brings q's elements together at X_BA: an edge's midpoint or a
// vertex into the other part's face, or the midpoints of two edges onto each other.
std::optional<Eigen::Vector3d> Alignment(const GuardedMotions& motions, const PrincipalContact& q,
                                         const Eigen::Isometry3d& X_BA) {
  const ContactPair& pair = motions.pair();
  const Polyhedron& A = pair.moving();
  const Polyhedron& B = pair.fixed();
  const GuardedMotions::Tables& tables = motions.internal_tables();
  const double tol = pair.tolerances().length;
  auto inset = [&](const Polyhedron& P, FaceIndex f) {
    const double size = 2.0 * P.face(f).area / std::max(P.diagonal(), tol);
    return kInsetFraction * std::min(A.diagonal(), std::sqrt(P.face(f).area) + size);
  };
  auto onto_B = [&](const Eigen::Vector3d& m_B) -> std::optional<Eigen::Vector3d> {
    const std::optional<Eigen::Vector3d> y =
        InteriorPointNear(B, tables.B, q.b.face(), m_B, inset(B, q.b.face()), tol);
    if (!y) return std::nullopt;
    return *y - m_B;
  };
  auto onto_A = [&](const Eigen::Vector3d& m_B) -> std::optional<Eigen::Vector3d> {
    const std::optional<Eigen::Vector3d> y =
        InteriorPointNear(A, tables.A, q.a.face(), X_BA.inverse() * m_B, inset(A, q.a.face()), tol);
    if (!y) return std::nullopt;
    return m_B - X_BA * *y;
  };
  switch (q.type()) {
    case ContactType::kEdgeFace: return onto_B(X_BA * EdgeMidpoint(A, q.a.edge()));
    case ContactType::kVertexFace: return onto_B(X_BA * A.vertex(q.a.vertex()).p_P);
    case ContactType::kFaceEdge: return onto_A(EdgeMidpoint(B, q.b.edge()));
    case ContactType::kFaceVertex: return onto_A(B.vertex(q.b.vertex()).p_P);
    case ContactType::kEdgeEdgeCross:
      return EdgeMidpoint(B, q.b.edge()) - X_BA * EdgeMidpoint(A, q.a.edge());
    default: return std::nullopt;
  }
}

// How well `motion` lifts the region of p (points x with normal n out of B): the largest lift
// rate relative to the fastest point, or a negative value when it pushes some point in.
double LiftQuality(const RigidMotion& motion, const ContactRegion& p) {
  double lift = 0.0, sink = 0.0, speed = 0.0;
  for (const Eigen::Vector3d& x : p.points_B) {
    const Eigen::Vector3d velocity = motion.kind == RigidMotion::Kind::kTranslation
                                         ? motion.direction_B
                                         : motion.direction_B.cross(x - motion.point_B);
    const double rate = p.n_B.dot(velocity);
    lift = std::max(lift, rate);
    sink = std::min(sink, rate);
    speed = std::max(speed, velocity.norm());
  }
  if (!(speed > 0.0) || sink < -kSlack * speed) return -1.0;
  return lift / speed;
}

// The first-order lift: the twist of the null space of target's constraint rows nearest to the
// sum of p's rows (taken about the centroid of p's region), as a translation or a rotation about
// its axis (a screw's pitch dropped); it keeps target's PCs to first order only, so its end is
// projected onto them.
std::optional<RigidMotion> FirstOrderLift(const ContactPair& pair, const ContactFormation& target,
                                          const ContactRegion& p, const Eigen::Isometry3d& X_BA) {
  Eigen::Matrix<double, Eigen::Dynamic, 6> J;
  try {
    J = ConstraintJacobian(pair, target, X_BA);
  } catch (const InputError&) {
    return std::nullopt;
  }
  const double s = pair.tolerances().scale;
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : p.points_B) ref += x;
  ref /= static_cast<double>(p.points_B.size());
  for (int i = 0; i < J.rows(); ++i) {
    const Eigen::Vector3d n = J.row(i).head<3>().transpose();
    J.row(i).tail<3>() -= (ref.cross(n) / s).transpose();
  }
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  for (const Eigen::Vector3d& x : p.points_B) {
    g.head<3>() += p.n_B;
    g.tail<3>() += (x - ref).cross(p.n_B) / s;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double threshold = pair.tolerances().rank * (sigma.size() > 0 ? sigma(0) : 0.0);
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > threshold;
  const Eigen::MatrixXd N = svd.matrixV().rightCols(6 - rank);
  if (N.cols() == 0) return std::nullopt;
  const Eigen::Matrix<double, 6, 1> xi = N * (N.transpose() * g);
  const Eigen::Vector3d v = xi.head<3>(), w = xi.tail<3>() / s;
  const double radius = pair.moving().diagonal();
  if (!(xi.norm() > kMinLift)) return std::nullopt;
  if (w.norm() * radius <= kMinLift * v.norm()) return RigidMotion::Translation(v);
  return RigidMotion::Rotation(w, ref + w.cross(v) / w.squaredNorm());
}

// The exact motion of `target` that best lifts p (its region at X_BA), translations first; else
// the first-order lift.
std::optional<RigidMotion> SeparatingMotion(const GuardedMotions& motions,
                                            const ContactFormation& target, const ContactRegion& p,
                                            const Eigen::Isometry3d& X_BA) {
  std::vector<RigidMotion> candidates;
  try {
    Eigen::Vector3d lift = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& b : FreeTranslationDirections(motions.pair(), target, X_BA)) {
      lift += p.n_B.dot(b) * b;
    }
    if (lift.norm() > kMinLift) candidates.push_back(RigidMotion::Translation(lift));
  } catch (const InputError&) {
    return std::nullopt;  // a PC of the target does not touch
  }
  const std::vector<RigidMotion> free = motions.FreeMotions(target, X_BA);
  candidates.insert(candidates.end(), free.begin(), free.end());
  std::optional<RigidMotion> best;
  double best_quality = kMinLift;
  for (const RigidMotion& m : candidates) {
    const double quality = LiftQuality(m, p);
    if (quality > best_quality + 1e-9) {
      best_quality = quality;
      best = m;
    }
  }
  if (best) return best;
  const std::optional<RigidMotion> first_order = FirstOrderLift(motions.pair(), target, p, X_BA);
  if (first_order && LiftQuality(*first_order, p) > kMinLift) return first_order;
  return std::nullopt;
}

ConstructedSeed Fail(ConstructionOutcome outcome, std::string detail) {
  ConstructedSeed out;
  out.outcome = outcome;
  out.detail = std::move(detail);
  return out;
}

// The slide that brings q's elements together keeping `parent`; X is moved on success.
std::optional<ConstructedSeed> SlideToTouch(const GuardedMotions& motions,
                                            const ContactFormation& parent,
                                            const PrincipalContact& q, Eigen::Isometry3d* X) {
  const ContactPair& pair = motions.pair();
  const double tol = pair.tolerances().length;
  const std::optional<Eigen::Vector3d> t = Alignment(motions, q, *X);
  if (!t) return Fail(ConstructionOutcome::kApart, "no point of " + q.ToString() + " to meet");
  Eigen::Vector3d slide = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& b : FreeTranslationDirections(pair, parent, *X))
    slide += t->dot(b) * b;
  if ((slide - *t).norm() > 1e3 * tol) {
    return Fail(ConstructionOutcome::kApart,
                "no slide that keeps the parent brings " + q.ToString() + " together");
  }
  const double length = slide.norm();
  if (length > tol) {
    const RigidMotion motion = RigidMotion::Translation(slide);
    const MotionRange range = motions.FreeRange(parent, *X, motion, length, true);
    if (range.hi < length - tol) {
      return Fail(ConstructionOutcome::kBlocked,
                  "the slide that brings " + q.ToString() + " together meets another contact");
    }
    *X = motion.Apply(*X, length);
  }
  if (!TouchingRegion(pair, q, *X)) {
    return Fail(ConstructionOutcome::kRejected, q.ToString() + " does not touch after the slide");
  }
  return std::nullopt;
}

}  // namespace

ConstructedSeed ConstructNeighbourSeed(const GuardedMotions& motions,
                                       const ContactFormation& parent,
                                       const Eigen::Isometry3d& X_parent,
                                       const ContactFormation& target,
                                       const SeedConstructionOptions& options) {
  const ContactPair& pair = motions.pair();
  for (const ContactFormation* cf : {&parent, &target}) {
    for (const PrincipalContact& pc : cf->pcs()) {
      CheckElementExists(pair.moving(), pc.a, "A");
      CheckElementExists(pair.fixed(), pc.b, "B");
    }
  }
  std::vector<PrincipalContact> removed, added;
  for (const PrincipalContact& pc : parent.pcs()) {
    if (!target.Contains(pc)) removed.push_back(pc);
  }
  for (const PrincipalContact& pc : target.pcs()) {
    if (!parent.Contains(pc)) added.push_back(pc);
  }
  if (removed.size() != 1 || added.size() > 1) {
    return Fail(ConstructionOutcome::kNotOneStep, "not one PC dropped or replaced");
  }
  const PrincipalContact& p = removed.front();
  Eigen::Isometry3d X = X_parent;
  if (!added.empty() && !TouchingRegion(pair, added.front(), X)) {
    if (std::optional<ConstructedSeed> failed = SlideToTouch(motions, parent, added.front(), &X)) {
      return *failed;
    }
  }
  const std::optional<ContactRegion> region = TouchingRegion(pair, p, X);
  if (!region) return Fail(ConstructionOutcome::kRejected, p.ToString() + " no longer touches");
  const std::optional<RigidMotion> motion = SeparatingMotion(motions, target, *region, X);
  if (!motion) {
    return Fail(ConstructionOutcome::kNoMotion,
                "no motion that keeps the target lifts " + p.ToString());
  }
  const bool turning = motion->kind == RigidMotion::Kind::kRotation;
  const double limit =
      turning ? options.max_rotation : options.max_translation * pair.moving().diagonal();
  const MotionRange range = motions.FreeRange(target, X, *motion, limit);
  double amount = std::min(0.5 * range.hi, limit);
  const double radius = turning
                            ? (X * pair.moving().bounding_box().center() - motion->point_B).norm() +
                                  pair.moving().diagonal()
                            : 1.0;
  if (amount * radius <= 10.0 * pair.tolerances().length) {
    return Fail(ConstructionOutcome::kBlocked,
                "the motion that lifts " + p.ToString() + " meets another contact at once");
  }
  std::string last;
  for (int i = 0; i <= options.shorter_tries; ++i, amount *= 0.25) {
    const std::optional<Eigen::Isometry3d> P =
        ProjectOntoContactFormation(pair, target, motion->Apply(X, amount));
    if (!P) continue;
    const ValidityReport report = CheckConfiguration(pair, target, *P, options.globally_valid);
    if (report.valid) {
      ConstructedSeed out;
      out.seed = *P;
      out.outcome = ConstructionOutcome::kRealised;
      return out;
    }
    last = report.identified.cf.ToString();
  }
  return Fail(ConstructionOutcome::kRejected, "the motion's end is '" + last + "'");
}

}  // namespace cfplan
