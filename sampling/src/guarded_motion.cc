#include "cfplan/sampling/guarded_motion.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "cfplan/core/dof.h"
#include "cfplan/core/element_topology.h"
#include "cfplan/core/error.h"
#include "cfplan/core/penetration.h"
#include "cfplan/sampling/sampling_tolerances.h"
#include "guarded_motion_tables.h"

namespace cfplan {
namespace sampling_internal {

EventContext AnchoredContext(const ContactPair& pair, const PolyhedronTables& tables_A,
                             const PolyhedronTables& tables_B, const ContactFormation& cf) {
  EventContext events;
  events.pair = &pair;
  events.tables_A = &tables_A;
  events.tables_B = &tables_B;
  events.on_element_tol = kEventOnElementFactor * pair.tolerances().length;
  for (const PrincipalContact& pc : cf.pcs()) events.AddAnchor(pc);
  return events;
}

}  // namespace sampling_internal

namespace {

void CheckElements(const ContactPair& pair, const ContactFormation& cf) {
  for (const PrincipalContact& pc : cf.pcs()) {
    CheckElementExists(pair.moving(), pc.a, "A");
    CheckElementExists(pair.fixed(), pc.b, "B");
  }
}

// The largest distance from the axis (unit r through c) of A's bounding sphere at X_BA: turns an
// angle into the largest displacement of a point of A.
double RadiusAbout(const ContactPair& pair, const Eigen::Isometry3d& X_BA, const Eigen::Vector3d& r,
                   const Eigen::Vector3d& c) {
  const Eigen::Vector3d centre = X_BA * pair.moving().bounding_box().center();
  const Eigen::Vector3d x = centre - c;
  return (x - x.dot(r) * r).norm() + 0.5 * pair.moving().diagonal();
}

// True when every PC of `inner` is a PC of `outer` or raised to one (its elements in the
// closures of a PC of `outer`: v-f -> e-f -> f-f, e-e-c -> e-f / f-e, ...).
bool KeepsAll(const ContactPair& pair, const ContactFormation& outer,
              const ContactFormation& inner) {
  for (const PrincipalContact& pc : inner.pcs()) {
    if (outer.Contains(pc)) continue;
    const bool raised =
        std::any_of(outer.pcs().begin(), outer.pcs().end(), [&](const PrincipalContact& q) {
          return InClosure(pair.moving(), pc.a, q.a) && InClosure(pair.fixed(), pc.b, q.b);
        });
    if (!raised) return false;
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> FreeTranslationDirections(const ContactPair& pair,
                                                       const ContactFormation& cf,
                                                       const Eigen::Isometry3d& X_BA) {
  std::vector<Eigen::Vector3d> out;
  if (cf.empty()) {
    for (int i = 0; i < 3; ++i) out.push_back(Eigen::Vector3d::Unit(i));
    return out;
  }
  // The force columns of the constraint rows are the contact normals.
  const Eigen::MatrixXd N = ConstraintJacobian(pair, cf, X_BA).leftCols(3);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double threshold = pair.tolerances().rank * (sigma.size() > 0 ? sigma(0) : 0.0);
  int rank = 0;
  for (int i = 0; i < sigma.size(); ++i) rank += sigma(i) > threshold;
  for (int i = rank; i < 3; ++i) out.push_back(svd.matrixV().col(i).normalized());
  return out;
}

std::optional<GuardedStop> GuardedTranslation(const ContactPair& pair, const ContactFormation& cf,
                                              const Eigen::Isometry3d& X_BA,
                                              const Eigen::Vector3d& v_B, double max_distance) {
  CFPLAN_THROW_UNLESS(std::abs(v_B.norm() - 1.0) <= 1e-9, "guarded translation: direction ",
                      v_B.transpose(), " is not a unit vector");
  CFPLAN_THROW_UNLESS(max_distance > 0.0, "guarded translation: max_distance ", max_distance,
                      " must be positive");
  CheckElements(pair, cf);
  const GuardedMotions motions(pair);
  const MotionRange range =
      motions.FreeRange(cf, X_BA, RigidMotion::Translation(v_B), max_distance);
  const double d = range.hi;
  if (d >= max_distance || d <= pair.tolerances().length) return std::nullopt;
  GuardedStop stop;
  stop.X_BA = X_BA;
  stop.X_BA.translation() += d * v_B;
  stop.distance = d;
  return stop;
}

RigidMotion RigidMotion::Translation(const Eigen::Vector3d& v_B) {
  RigidMotion m;
  m.kind = Kind::kTranslation;
  m.direction_B = v_B.normalized();
  return m;
}

RigidMotion RigidMotion::Rotation(const Eigen::Vector3d& r_B, const Eigen::Vector3d& c_B) {
  RigidMotion m;
  m.kind = Kind::kRotation;
  m.direction_B = r_B.normalized();
  m.point_B = c_B;
  return m;
}

RigidMotion RigidMotion::Reversed() const {
  RigidMotion m = *this;
  m.direction_B = -direction_B;
  return m;
}

Eigen::Isometry3d RigidMotion::Apply(const Eigen::Isometry3d& X_BA, double amount) const {
  Eigen::Isometry3d X = X_BA;
  if (kind == Kind::kTranslation) {
    X.translation() += amount * direction_B;
    return X;
  }
  const Eigen::Matrix3d R = Eigen::AngleAxisd(amount, direction_B).toRotationMatrix();
  X.linear() = R * X_BA.linear();
  X.translation() = point_B + R * (X_BA.translation() - point_B);
  return X;
}

GuardedMotions::GuardedMotions(const ContactPair& pair)
    : pair_(&pair), tables_(std::make_unique<Tables>()) {
  tables_->A = sampling_internal::BuildTables(pair.moving());
  tables_->B = sampling_internal::BuildTables(pair.fixed());
}

GuardedMotions::~GuardedMotions() = default;

MotionRange GuardedMotions::FreeRange(const ContactFormation& cf, const Eigen::Isometry3d& X_BA,
                                      const RigidMotion& motion, double limit,
                                      bool pass_convex_rims) const {
  CFPLAN_THROW_UNLESS(limit > 0.0, "guarded motion: limit ", limit, " must be positive");
  CheckElements(*pair_, cf);
  const sampling_internal::EventContext events =
      sampling_internal::AnchoredContext(*pair_, tables_->A, tables_->B, cf);
  MotionRange range;
  if (motion.kind == RigidMotion::Kind::kTranslation) {
    const sampling_internal::TranslationIntervals found =
        sampling_internal::FreeTranslationIntervals(events, X_BA, motion.direction_B, limit);
    const sampling_internal::Interval& interval = pass_convex_rims ? found.anchored : found.strict;
    range.lo = interval.lo;
    range.hi = interval.hi;
  } else {
    const sampling_internal::Interval found =
        sampling_internal::FreeRotationInterval(events, X_BA, motion.direction_B, motion.point_B);
    range.lo = std::max(found.lo, -limit);
    range.hi = std::min(found.hi, limit);
  }
  return range;
}

std::optional<GuardedContact> GuardedMotions::MoveToContact(const ContactFormation& cf,
                                                            const Eigen::Isometry3d& X_BA,
                                                            const RigidMotion& motion, double limit,
                                                            int max_events) const {
  const double tol = pair_->tolerances().length;
  // Amounts below this cause displacements within the contact tolerance: no motion.
  const double blocked = motion.kind == RigidMotion::Kind::kTranslation
                             ? tol
                             : tol / RadiusAbout(*pair_, X_BA, motion.direction_B, motion.point_B);
  Eigen::Isometry3d X = X_BA;
  double travelled = 0.0;
  for (int event = 0; event < max_events; ++event) {
    const double left = limit - travelled;
    if (left <= blocked) return std::nullopt;
    const MotionRange range = FreeRange(cf, X, motion, left);
    if (range.hi >= left || range.hi <= blocked) return std::nullopt;
    X = motion.Apply(X, range.hi);
    travelled += range.hi;
    GuardedContact stop;
    stop.identified = Identify(*pair_, X);
    const ContactFormation& found = stop.identified.cf;
    if (!stop.identified.degenerate.empty() || !KeepsAll(*pair_, found, cf)) return std::nullopt;
    if (found == cf) {
      // A boundary of a PC's region passed a convex edge: the CF is unchanged, move on.
      if (HasLocalPenetration(*pair_, cf, X)) return std::nullopt;
      continue;
    }
    if (HasLocalPenetration(*pair_, found, X)) return std::nullopt;
    stop.X_BA = X;
    stop.amount = travelled;
    return stop;
  }
  return std::nullopt;
}

}  // namespace cfplan
