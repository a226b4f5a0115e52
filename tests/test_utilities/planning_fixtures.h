#pragma once
// Test fixtures for the planner: the cube-on-L pair and an independent judge of plans that
// trusts none of the planner's bookkeeping (it measures steps itself and judges every waypoint
// with contact identification and the validity predicates).

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"
#include "cfplan/planning/contact_planner.h"

namespace cfplan::testing {

/// data/scenarios/cube_on_l.yaml.
std::string CubeOnLScenarioPath();

/// The cube-on-L pair of the scenario.
ContactPair CubeOnLPair();

/// A configuration claimed by a plan: the CF it is said to satisfy and the pose.
struct ClaimedWaypoint {
  ContactFormation cf;
  Eigen::Isometry3d X_BA = Eigen::Isometry3d::Identity();
};

/// A pose X_BA with rotation `angle` [rad] about the z axis through A's origin, at (x, y, z).
Eigen::Isometry3d PoseAt(double x, double y, double z, double angle_z = 0.0);

/// Judges a dense path independently: every waypoint is identified and must satisfy exactly its
/// claimed CF with no local penetration (and no overlap anywhere when `check_global`); consecutive
/// waypoints must be within the resolution (translation of A's bounding-box centre, rotation
/// angle, measured here), and their SE(3) midpoint, projected onto either waypoint's CF, must be
/// a valid configuration of one of the two CFs (a re-walk of the segment at a finer step).
::testing::AssertionResult PathIsCompliant(const ContactPair& pair,
                                           const std::vector<ClaimedWaypoint>& waypoints,
                                           double max_translation_step, double max_rotation_step,
                                           bool check_global);

/// A segment as a plan claims it (from a PlanResult or from plan.json).
struct ClaimedSegment {
  /// "compliant", "guarded-approach", "guarded-move" or "free".
  std::string kind;
  ContactFormation cf;
  int first = 0;
  int last = 0;
  /// Compliant segments: the reference point and the constrained and free directions.
  Eigen::Vector3d o_B = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, 6> constrained;
  Eigen::Matrix<double, Eigen::Dynamic, 6> free;
};

/// A plan as it claims to be: the dense path, the segments and the waypoints' path indices.
struct ClaimedPlan {
  std::vector<ClaimedWaypoint> path;
  std::vector<ClaimedSegment> segments;
  std::vector<int> waypoint_indices;
  std::vector<ClaimedWaypoint> waypoints;
};

/// The claims of a library plan.
ClaimedPlan ClaimsOf(const PlanResult& plan);
/// The claims of a plan.json document (CFs parsed against the pair's parts).
ClaimedPlan ClaimsOf(const ContactPair& pair, const nlohmann::json& document);

/// Judges a whole plan independently: the dense path by PathIsCompliant (every pose has its
/// claimed CF, or the transition's, with no penetration and no overlap when `check_global`; every
/// step within the resolution); it runs from X_start to X_goal with the CFs identified there;
/// the segments cover the path in order; every pose of a compliant segment lies on the segment's
/// contact equations; a compliant plan has no pose without contact except in one guarded approach
/// (first segment, from a start without contact) and one guarded move (last segment, to a goal
/// without contact), each a straight translation; each compliant segment's constrained
/// directions are the contact-constraint Jacobian at its first pose about A's bounding-box
/// centre, and its free directions are independent twists those rows annihilate, 6 - rank of them;
/// the waypoints are path poses at increasing indices, the ends included.
::testing::AssertionResult PlanIsSound(const ContactPair& pair, const ClaimedPlan& plan,
                                       const Eigen::Isometry3d& X_start,
                                       const Eigen::Isometry3d& X_goal, double max_translation_step,
                                       double max_rotation_step, bool check_global, bool compliant);

}  // namespace cfplan::testing
