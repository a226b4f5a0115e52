#pragma once
// Test fixtures for the planner: the cube-on-L pair and an independent judge of plans that
// trusts none of the planner's bookkeeping (it measures steps itself and judges every waypoint
// with contact identification and the validity predicates).

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "cfplan/core/contact.h"
#include "cfplan/core/contact_pair.h"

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

}  // namespace cfplan::testing
