#pragma once
/// @file
/// The start and goal configurations of a plan for a scenario file, as `cfplan plan` and the
/// Python bindings' `Scenario.plan` take them: a pose the caller gives, else the scenario's.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "cfplan/core/contact_pair.h"
#include "cfplan/core/scenario.h"

namespace cfplan {

/// The start or goal configuration: `given` when set, else the scenario's `<key>.pose`. When the
/// scenario's pose is used and the scenario names a CF for that state (`<key>.cf`), the CF must
/// be the one contact identification finds at the pose.
/// @param key "start" or "goal".
/// @param option how the caller names `given` in messages ("--start-pose", "start_pose").
/// @throws InputError "<scenario>: no <option> given and the scenario has no <key>.pose", or
///         "<scenario>: <key>.cf '<cf>' does not hold at <key>.pose (<pose> has '<found>')".
Eigen::Isometry3d ScenarioPlanPose(const Scenario& scenario, const ContactPair& pair,
                                   const std::string& key,
                                   const std::optional<Eigen::Isometry3d>& given,
                                   const std::string& option);

}  // namespace cfplan
