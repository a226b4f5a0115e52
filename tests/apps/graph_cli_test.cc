// End-to-end tests of `cfplan graph`: the real binary on the bundled cube-on-L scenario, checking
// what it wrote (JSON nodes judged by identification at their seeds, DOT, GraphML, exit codes).

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

using testing::ReadTextFile;
using testing::RunCfplan;
using testing::TemporaryDirectory;

const std::string kCubeOnL = std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";

TEST(CfplanGraph, WritesAGraphWhoseSeedsSatisfyTheirCfs) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"graph", kCubeOnL, "--max-nodes", "30", "--seed", "3", "--out",
                              dir.File("g.json"), "--dot", dir.File("g.dot"), "--graphml",
                              dir.File("g.graphml"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("g.json")));
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  ASSERT_EQ(doc["nodes"].size(), 30u);
  EXPECT_TRUE(doc["truncated"].get<bool>());
  EXPECT_TRUE(doc["nodes"][0]["goal"].get<bool>());
  EXPECT_EQ(doc["nodes"][0]["cf"], doc["goal"]["cf"]);
  for (const auto& node : doc["nodes"]) {
    const ContactFormation cf = ContactFormation::Parse(node["cf"].get<std::string>(),
                                                        &pair.moving(), &pair.fixed());
    const Eigen::Isometry3d X = PoseFromArray(node["seed"].get<PoseArray>());
    EXPECT_TRUE(CheckConfiguration(pair, cf, X).valid) << node.dump();
  }
  for (const auto& edge : doc["edges"]) {
    EXPECT_LT(edge["parent"].get<int>(), 30);
    EXPECT_LT(edge["child"].get<int>(), 30);
  }
  const std::string dot = ReadTextFile(dir.File("g.dot"));
  EXPECT_EQ(dot.rfind("graph G {", 0), 0u);
  EXPECT_NE(ReadTextFile(dir.File("g.graphml")).find("<graphml"), std::string::npos);
  // Same seed, same document.
  const auto again = RunCfplan({"graph", kCubeOnL, "--max-nodes", "30", "--seed", "3", "--out",
                                dir.File("h.json"), "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadTextFile(dir.File("g.json")), ReadTextFile(dir.File("h.json")));
}

// A goal pose without contact (the cube above the floor): guarded motions from it give the goal
// CFs; each is a valid configuration of its CF and a goal node of the graph.
TEST(CfplanGraph, GoalWithoutContactStartsFromGuardedMotions) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"graph", kCubeOnL, "--goal-pose", "50,40,60,1,0,0,0", "--max-nodes",
                              "12", "--out", dir.File("g.json"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("g.json")));
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  ASSERT_FALSE(doc["lmc"]["cfs"].empty());
  EXPECT_EQ(doc["lmc"]["walks"].get<int>(), 16);
  for (const auto& found : doc["lmc"]["cfs"]) {
    const ContactFormation cf = ContactFormation::Parse(found["cf"].get<std::string>(),
                                                        &pair.moving(), &pair.fixed());
    EXPECT_TRUE(CheckConfiguration(pair, cf, PoseFromArray(found["pose"].get<PoseArray>())).valid)
        << found.dump();
    bool is_goal_node = false;
    for (const auto& node : doc["nodes"]) {
      is_goal_node |= node["cf"] == found["cf"] && node["goal"].get<bool>();
    }
    EXPECT_TRUE(is_goal_node) << found.dump();
  }
}

// Without guarded motions, a goal pose without contact is bad input; nothing is written.
TEST(CfplanGraph, GoalWithoutContactAndNoWalksIsBadInput) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"graph", kCubeOnL, "--goal-pose", "50,40,60,1,0,0,0",
                              "--lmc-walks", "0", "--out", dir.File("g.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("has no contact"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());  // nothing half-written
}

}  // namespace
}  // namespace cfplan
