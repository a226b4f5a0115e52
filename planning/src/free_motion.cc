#include "cfplan/planning/free_motion.h"

#include <algorithm>

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/validity.h"
#include "cfplan/planning/planning_tolerances.h"
#include "cfplan/sampling/guarded_motion.h"

namespace cfplan {
namespace {

// Appends v (normalised) unless it is zero or already in `directions`.
void AddDirection(const Eigen::Vector3d& v, std::vector<Eigen::Vector3d>* directions) {
  const double norm = v.norm();
  if (!(norm > 0.0)) return;
  const Eigen::Vector3d u = v / norm;
  const bool known =
      std::any_of(directions->begin(), directions->end(),
                  [&](const Eigen::Vector3d& w) { return w.dot(u) > kDirectionDuplicateCosine; });
  if (!known) directions->push_back(u);
}

// B's axes and A's axes at X (both signs), in that order.
std::vector<Eigen::Vector3d> AxisDirections(const Eigen::Isometry3d& X) {
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i < 3; ++i) {
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(Eigen::Vector3d::Unit(i)), Eigen::Vector3d(X.linear().col(i))}) {
      AddDirection(axis, &directions);
      AddDirection(-axis, &directions);
    }
  }
  return directions;
}

double Reach(const ContactPair& pair) {
  return kGuardedReachFactor * (pair.moving().diagonal() + pair.fixed().diagonal());
}

}  // namespace

std::vector<FirstContact> GuardedContacts(const ContactPair& pair, const Eigen::Isometry3d& X_free,
                                          const Eigen::Isometry3d& X_towards,
                                          const PathResolution& resolution) {
  CFPLAN_THROW_UNLESS(IsRigidTransform(X_free) && IsRigidTransform(X_towards),
                      "guarded contacts: a pose is not a rigid transform");
  const PoseMetric metric(pair);
  const Eigen::Vector3d p_AC = pair.moving().bounding_box().center();
  std::vector<Eigen::Vector3d> directions;
  AddDirection(X_towards * p_AC - X_free * p_AC, &directions);
  for (const Eigen::Vector3d& v : AxisDirections(X_free)) AddDirection(v, &directions);
  CompliantPathOptions options;
  options.resolution = resolution;
  std::vector<FirstContact> contacts;
  for (const Eigen::Vector3d& v : directions) {
    const std::optional<GuardedStop> stop =
        GuardedTranslation(pair, ContactFormation{}, X_free, v, Reach(pair));
    if (!stop) continue;
    const ContactFormation cf = Identify(pair, stop->X_BA).cf;
    if (cf.empty() || !IsValidConfiguration(pair, cf, stop->X_BA, true)) continue;
    // Every pose before the stop must be free (the stop is the first event by construction;
    // this re-judges it at the resolution, the stop itself excepted).
    const CompliantPathResult path = PlanFreePath(pair, stop->X_BA, X_free, options);
    if (!path.ok()) continue;
    contacts.push_back({X_free, stop->X_BA, cf, v, stop->distance});
  }
  std::stable_sort(
      contacts.begin(), contacts.end(), [&](const FirstContact& a, const FirstContact& b) {
        return metric.Distance(a.X_contact, X_towards) < metric.Distance(b.X_contact, X_towards);
      });
  return contacts;
}

std::vector<Eigen::Isometry3d> EscapePoints(const ContactPair& pair, const Eigen::Isometry3d& X,
                                            const PathResolution& resolution) {
  std::vector<Eigen::Isometry3d> points;
  for (const Eigen::Vector3d& v : AxisDirections(X)) {
    const std::optional<GuardedStop> stop =
        GuardedTranslation(pair, ContactFormation{}, X, v, Reach(pair));
    const double d = stop ? 0.5 * stop->distance : Reach(pair);
    if (d <= resolution.max_translation_step) continue;
    Eigen::Isometry3d escape = X;
    escape.translation() += d * v;
    points.push_back(escape);
  }
  return points;
}

std::optional<FreeMotion> PlanFreeMotion(const ContactPair& pair, const Eigen::Isometry3d& X_depart,
                                         const Eigen::Isometry3d& X_arrive,
                                         const std::vector<Eigen::Isometry3d>& escapes,
                                         const CompliantPathOptions& options) {
  const CompliantPathResult direct = PlanFreePath(pair, X_depart, X_arrive, options);
  if (direct.ok()) {
    return FreeMotion{{direct.waypoints.begin() + 1, direct.waypoints.end()}, {}};
  }
  const PoseMetric metric(pair);
  std::vector<const Eigen::Isometry3d*> order;
  for (const Eigen::Isometry3d& X : escapes) order.push_back(&X);
  std::stable_sort(order.begin(), order.end(),
                   [&](const Eigen::Isometry3d* a, const Eigen::Isometry3d* b) {
                     return metric.Distance(X_depart, *a) < metric.Distance(X_depart, *b);
                   });
  for (const Eigen::Isometry3d* via : order) {
    const CompliantPathResult out = PlanFreePath(pair, X_depart, *via, options);
    if (!out.ok()) continue;
    const CompliantPathResult in = PlanFreePath(pair, *via, X_arrive, options);
    if (!in.ok()) continue;
    FreeMotion motion;
    motion.poses.assign(out.waypoints.begin() + 1, out.waypoints.end());
    motion.corners.push_back(static_cast<int>(motion.poses.size()) - 1);
    motion.poses.insert(motion.poses.end(), in.waypoints.begin() + 1, in.waypoints.end());
    return motion;
  }
  return std::nullopt;
}

}  // namespace cfplan
