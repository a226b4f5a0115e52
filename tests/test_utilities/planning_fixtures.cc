#include "test_utilities/planning_fixtures.h"

#include <cmath>

#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "cfplan/core/contact_constraints.h"
#include "cfplan/core/projection.h"

namespace cfplan::testing {

std::string CubeOnLScenarioPath() {
  return std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";
}

ContactPair CubeOnLPair() { return ScenarioContactPair(LoadScenario(CubeOnLScenarioPath())); }

Eigen::Isometry3d PoseAt(double x, double y, double z, double angle_z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle_z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

namespace {

std::string Judge(const ContactPair& pair, const ContactFormation& cf, const Eigen::Isometry3d& X,
                  bool check_global) {
  const ValidityReport report = CheckConfiguration(pair, cf, X, check_global);
  if (report.valid) return "";
  return "claimed " + cf.ToString() + ", identified '" + report.identified.cf.ToString() + "'" +
         (report.identified.degenerate.empty() ? "" : " with degenerate contacts") +
         (report.locally_valid ? "" : ", local penetration") +
         (check_global && !report.globally_valid ? ", overlap" : "") + " at " + PoseToText(X);
}

}  // namespace

::testing::AssertionResult PathIsCompliant(const ContactPair& pair,
                                           const std::vector<ClaimedWaypoint>& waypoints,
                                           double max_translation_step, double max_rotation_step,
                                           bool check_global) {
  if (waypoints.empty()) return ::testing::AssertionFailure() << "no waypoints";
  const Eigen::Vector3d p_AC = pair.moving().bounding_box().center();
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const ClaimedWaypoint& w = waypoints[i];
    const std::string problem = Judge(pair, w.cf, w.X_BA, check_global);
    if (!problem.empty()) {
      return ::testing::AssertionFailure() << "waypoint " << i << ": " << problem;
    }
    if (i == 0) continue;
    const ClaimedWaypoint& v = waypoints[i - 1];
    const double translation = (w.X_BA * p_AC - v.X_BA * p_AC).norm();
    const double rotation =
        Eigen::AngleAxisd(v.X_BA.linear().transpose() * w.X_BA.linear()).angle();
    if (translation > max_translation_step || rotation > max_rotation_step) {
      return ::testing::AssertionFailure()
             << "waypoints " << i - 1 << " and " << i << " are " << translation << " and "
             << rotation << " rad apart (resolution " << max_translation_step << ", "
             << max_rotation_step << " rad)";
    }
    // Re-walk: the midpoint, projected onto one of the two CFs, satisfies it.
    const Eigen::Quaterniond q_v(v.X_BA.linear());
    const Eigen::Quaterniond q_w(w.X_BA.linear());
    Eigen::Isometry3d mid = Eigen::Isometry3d::Identity();
    mid.linear() = q_v.slerp(0.5, q_w).normalized().toRotationMatrix();
    mid.translation() = 0.5 * (v.X_BA * p_AC + w.X_BA * p_AC) - mid.linear() * p_AC;
    bool mid_ok = false;
    std::string mid_problem;
    for (const ContactFormation* cf : {&v.cf, &w.cf}) {
      // Free space (the empty CF) has no equations to project onto.
      const std::optional<Eigen::Isometry3d> projected =
          cf->empty() ? std::optional<Eigen::Isometry3d>(mid)
                      : ProjectOntoContactFormation(pair, *cf, mid);
      if (!projected) continue;
      mid_problem = Judge(pair, *cf, *projected, check_global);
      if (mid_problem.empty()) mid_ok = true;
    }
    if (!mid_ok) {
      return ::testing::AssertionFailure() << "midpoint of waypoints " << i - 1 << " and " << i
                                           << " is not valid: " << mid_problem;
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace cfplan::testing
