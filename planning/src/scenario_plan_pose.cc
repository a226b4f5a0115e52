#include "cfplan/planning/scenario_plan_pose.h"

#include "cfplan/core/error.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"

namespace cfplan {

Eigen::Isometry3d ScenarioPlanPose(const Scenario& scenario, const ContactPair& pair,
                                   const std::string& key,
                                   const std::optional<Eigen::Isometry3d>& given,
                                   const std::string& option) {
  if (given) return *given;
  CFPLAN_DEMAND(key == "start" || key == "goal", "key ", key);
  const ScenarioState& state = key == "start" ? scenario.start : scenario.goal;
  CFPLAN_THROW_UNLESS(state.X_BA.has_value(), scenario.path, ": no ", option,
                      " given and the scenario has no ", key, ".pose");
  if (state.cf) {
    const ContactFormation identified = Identify(pair, *state.X_BA).cf;
    CFPLAN_THROW_UNLESS(identified == *state.cf, scenario.path, ": ", key, ".cf '",
                        state.cf->ToString(), "' does not hold at ", key, ".pose (",
                        PoseToText(*state.X_BA), " has '", identified.ToString(), "')");
  }
  return *state.X_BA;
}

}  // namespace cfplan
