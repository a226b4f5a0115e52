// End-to-end tests of `cfplan plan`: the real binary on the bundled cube-on-L scenario; the plan
// file is judged independently (every waypoint identified, steps within the resolution it states),
// is byte-identical for equal seeds, and nothing is written for bad input or no solution.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "test_utilities/cli_runner.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::ClaimedWaypoint;
using testing::CubeOnLScenarioPath;
using testing::ReadTextFile;
using testing::RunCfplan;
using testing::TemporaryDirectory;

TEST(CfplanPlan, WritesACompliantPlanFromStartToGoal) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "12", "--seed", "4",
                              "--out", dir.File("p.json"), "--vrml", dir.File("p.wrl"),
                              "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;  // --quiet
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("p.json")));
  const Scenario scenario = LoadScenario(CubeOnLScenarioPath());
  const ContactPair pair = ScenarioContactPair(scenario);
  EXPECT_EQ(doc["seed"], 4);
  EXPECT_EQ(doc["status"], "ok");
  const auto& waypoints = doc["waypoints"];
  ASSERT_GE(waypoints.size(), 2u);
  std::vector<ClaimedWaypoint> claimed;
  for (const auto& w : waypoints) {
    claimed.push_back({ContactFormation::Parse(w["cf"].get<std::string>(), &pair.moving(),
                                               &pair.fixed()),
                       PoseFromArray(w["pose"].get<PoseArray>())});
  }
  EXPECT_TRUE(claimed.front().X_BA.isApprox(*scenario.start.X_BA, 1e-12));
  EXPECT_TRUE(claimed.back().X_BA.isApprox(*scenario.goal.X_BA, 1e-12));
  EXPECT_EQ(claimed.back().cf, Identify(pair, *scenario.goal.X_BA).cf);
  // The CF sequence starts and ends with the start's and goal's CFs; every waypoint's CF is in it.
  const auto& sequence = doc["cf_sequence"];
  ASSERT_GE(sequence.size(), 2u);
  EXPECT_EQ(sequence.front(), Identify(pair, *scenario.start.X_BA).cf.ToString());
  EXPECT_EQ(sequence.back(), waypoints.back()["cf"]);
  for (const auto& w : waypoints) {
    EXPECT_NE(std::find(sequence.begin(), sequence.end(), w["cf"]), sequence.end()) << w.dump();
  }
  EXPECT_TRUE(testing::PathIsCompliant(pair, claimed,
                                       doc["resolution"]["max_translation_step"].get<double>(),
                                       doc["resolution"]["max_rotation_step"].get<double>(),
                                       doc["global"].get<bool>()));
  EXPECT_NE(ReadTextFile(dir.File("p.wrl")).find("#VRML V2.0"), std::string::npos);
  // Same seed, byte-identical plan.
  const auto again = RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "12", "--seed",
                                "4", "--out", dir.File("q.json"), "--quiet"});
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
  const auto run = RunCfplan({"plan", CubeOnLScenarioPath(), "--max-nodes", "1", "--out",
                              dir.File("p.json")});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_NE(run.err.find("no plan"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());
}

}  // namespace
}  // namespace cfplan
