// ScenarioPlanPose: the start and goal of `cfplan plan` and the Python bindings' Scenario.plan.

#include "cfplan/planning/scenario_plan_pose.h"

#include <gtest/gtest.h>

#include "cfplan/core/error.h"
#include "cfplan/core/pose.h"
#include "test_utilities/expect.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::CubeOnLScenarioPath;

TEST(ScenarioPlanPose, AGivenPoseWinsOverTheScenarios) {
  const Scenario scenario = LoadScenario(CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  const Eigen::Isometry3d given = ParsePose("60,40,30,1,0,0,0");
  EXPECT_TRUE(ScenarioPlanPose(scenario, pair, "start", given, "--start-pose").isApprox(given));
  EXPECT_TRUE(ScenarioPlanPose(scenario, pair, "goal", std::nullopt, "--goal-pose")
                  .isApprox(*scenario.goal.X_BA));
}

TEST(ScenarioPlanPose, AScenarioCfMustHoldAtItsPose) {
  Scenario scenario = LoadScenario(CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  scenario.start.cf = ContactFormation::Parse("A.f0-B.f4");  // holds at the start pose
  EXPECT_TRUE(ScenarioPlanPose(scenario, pair, "start", std::nullopt, "--start-pose")
                  .isApprox(*scenario.start.X_BA));
  scenario.start.cf = ContactFormation::Parse("A.f1-B.f4");
  CFPLAN_EXPECT_THROWS_MESSAGE(
      ScenarioPlanPose(scenario, pair, "start", std::nullopt, "--start-pose"),
      "start.cf 'A.f1-B.f4' does not hold at start.pose");
  // Not checked against a pose the caller gives.
  EXPECT_NO_THROW(ScenarioPlanPose(scenario, pair, "start", ParsePose("50,40,30,1,0,0,0"), "x"));
}

TEST(ScenarioPlanPose, AMissingPoseNamesTheOption) {
  Scenario scenario = LoadScenario(CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  scenario.goal.X_BA.reset();
  CFPLAN_EXPECT_THROWS_MESSAGE(ScenarioPlanPose(scenario, pair, "goal", std::nullopt, "goal_pose"),
                               "no goal_pose given and the scenario has no goal.pose");
}

}  // namespace
}  // namespace cfplan
