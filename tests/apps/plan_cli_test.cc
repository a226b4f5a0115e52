// End-to-end tests of `cfplan plan`: the real binary on the bundled cube-on-L scenario; the plan
// file is judged independently (every waypoint identified, steps within the resolution it states),
// is byte-identical for equal seeds, and nothing is written for bad input or no solution.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "test_utilities/cli_runner.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::CubeOnLScenarioPath;
using testing::ReadTextFile;
using testing::RunCfplan;
using testing::TemporaryDirectory;

TEST(CfplanPlan, WritesACompliantPlanFromStartToGoal) {
  TemporaryDirectory dir;
  const auto run =
      RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "12", "--seed", "4", "--compliant",
                 "--out", dir.File("p.json"), "--vrml", dir.File("p.wrl"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;  // --quiet
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("p.json")));
  const Scenario scenario = LoadScenario(CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  EXPECT_EQ(doc["seed"], 4);
  EXPECT_EQ(doc["status"], "ok");
  const testing::ClaimedPlan claims = testing::ClaimsOf(pair, doc);
  EXPECT_TRUE(testing::PlanIsSound(pair, claims, *scenario.start.X_BA, *scenario.goal.X_BA,
                                   doc["resolution"]["max_translation_step"].get<double>(),
                                   doc["resolution"]["max_rotation_step"].get<double>(),
                                   doc["global"].get<bool>(), doc["compliant"].get<bool>()));
  // The CF sequence starts and ends with the start's and goal's CFs; every pose's CF is in it.
  const auto& sequence = doc["cf_sequence"];
  ASSERT_GE(sequence.size(), 2u);
  EXPECT_EQ(sequence.front(), Identify(pair, *scenario.start.X_BA).cf.ToString());
  EXPECT_EQ(sequence.back(), Identify(pair, *scenario.goal.X_BA).cf.ToString());
  for (const auto& w : doc["path"]) {
    EXPECT_NE(std::find(sequence.begin(), sequence.end(), w["cf"]), sequence.end()) << w.dump();
  }
  EXPECT_TRUE(doc["motions_without_contact"].empty());
  EXPECT_NE(ReadTextFile(dir.File("p.wrl")).find("#VRML V2.0"), std::string::npos);
  // Same seed, byte-identical plan.
  const auto again = RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "12", "--seed", "4",
                                "--compliant", "--out", dir.File("q.json"), "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadTextFile(dir.File("p.json")), ReadTextFile(dir.File("q.json")));
}

TEST(CfplanPlan, StartOverlappingWithoutContactIsBadInputAndWritesNothing) {
  TemporaryDirectory dir;
  // Sunk 5 into the floor: no touching pair, but A and B overlap.
  const auto run = RunCfplan({"plan", CubeOnLScenarioPath(), "--start-pose", "50,40,25,1,0,0,0",
                              "--out", dir.File("p.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("has no contact but A overlaps B"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(CfplanPlan, FreeStartIsPlannedFromAFreeMotion) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"plan", CubeOnLScenarioPath(), "--start-pose", "50,40,45,1,0,0,0",
                              "--max-nodes", "12", "--out", dir.File("p.json"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("p.json")));
  ASSERT_FALSE(doc["waypoints"].empty());
  EXPECT_EQ(doc["waypoints"][0]["cf"], "");
  EXPECT_EQ(doc["cf_sequence"][0], "");
  const ContactPair pair = testing::CubeOnLPair();
  const Eigen::Isometry3d X_last = PoseFromArray(doc["waypoints"].back()["pose"].get<PoseArray>());
  EXPECT_EQ(Identify(pair, X_last).cf.ToString(), doc["waypoints"].back()["cf"].get<std::string>());
}

TEST(CfplanPlan, CompliantFreeStartNamesItsGuardedApproach) {
  TemporaryDirectory dir;
  const auto run =
      RunCfplan({"plan", CubeOnLScenarioPath(), "--start-pose", "50,40,45,1,0,0,0", "--compliant",
                 "--max-nodes", "12", "--out", dir.File("p.json"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("p.json")));
  const ContactPair pair = testing::CubeOnLPair();
  const Eigen::Isometry3d X_start = ParsePose("50,40,45,1,0,0,0");
  const Eigen::Isometry3d X_goal = PoseFromArray(doc["goal"]["pose"].get<PoseArray>());
  EXPECT_TRUE(doc["compliant"].get<bool>());
  EXPECT_TRUE(testing::PlanIsSound(pair, testing::ClaimsOf(pair, doc), X_start, X_goal,
                                   doc["resolution"]["max_translation_step"].get<double>(),
                                   doc["resolution"]["max_rotation_step"].get<double>(), true,
                                   true));
  ASSERT_EQ(doc["motions_without_contact"].size(), 1u);
  EXPECT_EQ(doc["motions_without_contact"][0]["kind"], "guarded-approach");
  EXPECT_EQ(doc["motions_without_contact"][0]["segment"], 0);
  EXPECT_EQ(doc["segments"][0]["kind"], "guarded-approach");
}

TEST(CfplanPlan, CompliantScenarioKeyIsReadAndABadValueNamesTheKey) {
  TemporaryDirectory dir;
  const std::string models = std::string(CFPLAN_DATA_DIR) + "/models/paper/";
  const std::string body = "moving: {mesh: " + models + "cube.obj}\n" + "fixed: {mesh: " + models +
                           "l_shape.obj}\n" + "start: {pose: [50, 40, 45, 1, 0, 0, 0]}\n" +
                           "goal: {pose: [30, 40, 30, 1, 0, 0, 0]}\n";
  testing::WriteTextFile(dir.File("s.yaml"), body + "compliant: true\n");
  const auto run = RunCfplan(
      {"plan", dir.File("s.yaml"), "--max-nodes", "12", "--out", dir.File("p.json"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("p.json")));
  EXPECT_TRUE(doc["compliant"].get<bool>());
  EXPECT_EQ(doc["segments"][0]["kind"], "guarded-approach");
  testing::WriteTextFile(dir.File("t.yaml"), body + "compliant: sometimes\n");
  const auto bad = RunCfplan({"plan", dir.File("t.yaml"), "--out", dir.File("q.json")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("t.yaml:5:12: compliant: expected true or false, got 'sometimes'"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("q.json")));
}

TEST(CfplanPlan, InvalidStartIsBadInputAndWritesNothing) {
  TemporaryDirectory dir;
  // On the floor, but 5 deep in the wall: its CF is not validly held there.
  const auto run = RunCfplan({"plan", CubeOnLScenarioPath(), "--start-pose", "25,40,30,1,0,0,0",
                              "--out", dir.File("p.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("not a valid configuration"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(CfplanPlan, StartCfThatDoesNotHoldIsBadInputAndWritesNothing) {
  TemporaryDirectory dir;
  const std::string models = std::string(CFPLAN_DATA_DIR) + "/models/paper/";
  const std::string scenario = dir.File("s.yaml");
  // The start pose rests on the floor (A.f0-B.f4); the file claims the wall CF instead.
  testing::WriteTextFile(scenario, "moving: {mesh: " + models + "cube.obj}\n" +
                                       "fixed: {mesh: " + models + "l_shape.obj}\n" +
                                       "start: {pose: [50, 40, 30, 1, 0, 0, 0], cf: A.f4-B.f5}\n" +
                                       "goal: {pose: [30, 40, 30, 1, 0, 0, 0]}\n");
  const auto run = RunCfplan({"plan", scenario, "--out", dir.File("p.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(scenario + ":3:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("start.cf: 'A.f4-B.f5' is not a valid configuration at start.pose"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("the CF that holds there is 'A.f0-B.f4'"), std::string::npos) << run.err;
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"s.yaml"});
}

TEST(CfplanPlan, NoPlanIsExitThreeAndWritesNothing) {
  TemporaryDirectory dir;
  // A one-CF graph holds the goal's CF only: the start's CF is not in it.
  const auto run =
      RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "1", "--out", dir.File("p.json")});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("no plan"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());
}

}  // namespace
}  // namespace cfplan
