// End-to-end tests of `cfplan graph`: the real binary on the bundled cube-on-L scenario, checking
// what it wrote (JSON nodes judged by identification at their seeds, DOT, GraphML, exit codes).

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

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
  const auto run =
      RunCfplan({"graph", kCubeOnL, "--max-nodes", "30", "--seed", "3", "--out", dir.File("g.json"),
                 "--dot", dir.File("g.dot"), "--graphml", dir.File("g.graphml"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("g.json")));
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  ASSERT_EQ(doc["nodes"].size(), 30u);
  EXPECT_TRUE(doc["truncated"].get<bool>());
  EXPECT_TRUE(doc["nodes"][0]["goal"].get<bool>());
  EXPECT_EQ(doc["nodes"][0]["cf"], doc["goal"]["cf"]);
  for (const auto& node : doc["nodes"]) {
    const ContactFormation cf =
        ContactFormation::Parse(node["cf"].get<std::string>(), &pair.moving(), &pair.fixed());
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
    const ContactFormation cf =
        ContactFormation::Parse(found["cf"].get<std::string>(), &pair.moving(), &pair.fixed());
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
  const auto run = RunCfplan({"graph", kCubeOnL, "--goal-pose", "50,40,60,1,0,0,0", "--lmc-walks",
                              "0", "--out", dir.File("g.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("has no contact"), std::string::npos) << run.err;
  EXPECT_TRUE(dir.Entries().empty());  // nothing half-written
}

// The document does not depend on the thread count: byte-identical JSON for -j1 and -j2.
TEST(CfplanGraph, OneAndTwoThreadsWriteTheSameDocument) {
  TemporaryDirectory dir;
  const std::string slab = std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_slab.yaml";
  for (const std::string& scenario : {kCubeOnL, slab}) {
    SCOPED_TRACE(scenario);
    const auto one = RunCfplan({"graph", scenario, "--max-nodes", "80", "--seed", "11", "-j", "1",
                                "--out", dir.File("j1.json"), "--quiet"});
    const auto two = RunCfplan({"graph", scenario, "--max-nodes", "80", "--seed", "11", "-j", "2",
                                "--out", dir.File("j2.json"), "--quiet"});
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(two.exit_code, 0) << two.err;
    const std::string a = ReadTextFile(dir.File("j1.json"));
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, ReadTextFile(dir.File("j2.json")));
  }
}

// `--load g.json --stats`: the counts of a written graph, recounted here from its JSON.
TEST(CfplanGraph, LoadStatsCountsTheWrittenGraph) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"graph", kCubeOnL, "--max-nodes", "40", "--seed", "2", "--out",
                              dir.File("g.json"), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("g.json")));
  std::map<std::string, int> by_types, by_reason;
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& node : doc["nodes"]) {
    ++by_types[node["types"].get<std::string>()];
    if (node["margin"].is_number()) smallest = std::min(smallest, node["margin"].get<double>());
  }
  for (const auto& u : doc["unseeded_candidates"]) ++by_reason[u["reason"].get<std::string>()];

  const auto text = RunCfplan({"graph", "--load", dir.File("g.json"), "--stats"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("CFs: " + std::to_string(doc["nodes"].size()) + ", edges: " +
                          std::to_string(doc["edges"].size()) + ", connected components: 1"),
            std::string::npos)
      << text.out;
  for (const auto& [types, count] : by_types) {
    EXPECT_NE(text.out.find("  " + types + ": " + std::to_string(count)), std::string::npos)
        << types << "\n"
        << text.out;
  }
  EXPECT_NE(
      text.out.find("unseeded candidates: " + std::to_string(doc["unseeded_candidates"].size())),
      std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("smallest margin: "), std::string::npos) << text.out;

  const auto json = RunCfplan({"graph", "--load", dir.File("g.json"), "--stats", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json stats = nlohmann::json::parse(json.out)["stats"];
  EXPECT_EQ(stats["nodes"], doc["nodes"].size());
  EXPECT_EQ(stats["edges"], doc["edges"].size());
  EXPECT_EQ(stats["components"], 1);
  using Counts = std::map<std::string, int>;
  EXPECT_EQ(stats["by_types"].get<Counts>(), by_types);
  EXPECT_EQ(stats["unseeded_by_reason"].get<Counts>(), by_reason);
  EXPECT_DOUBLE_EQ(stats["smallest_margin"]["margin"].get<double>(), smallest);
  int by_dof = 0;
  for (const auto& d : stats["by_dof"]) by_dof += d["count"].get<int>();
  EXPECT_EQ(by_dof, static_cast<int>(doc["nodes"].size()));
}

// Bad bounds are bad input (exit 2) with a message naming the option; nothing is written.
TEST(CfplanGraph, BadBoundsAreBadInputNamingTheOption) {
  TemporaryDirectory dir;
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--region-box", "1,2,3"}, "--region-box"},
      {{"--region-box", "0,0,0,1,1,x"}, "--region-box"},
      {{"--region-box", "10,10,10,0,0,0"}, "--region-box"},
      {{"--region-distance", "-1"}, "--region-distance"},
      {{"--max-nodes", "0"}, "--max-nodes"},
      {{"--max-depth", "-2"}, "--max-depth"},
      {{"--time-limit", "-1"}, "--time-limit"},
      {{"-j", "-1"}, "--threads"},
  };
  for (const auto& [options, name] : cases) {
    std::vector<std::string> arguments = {"graph", kCubeOnL, "--out", dir.File("g.json")};
    arguments.insert(arguments.end(), options.begin(), options.end());
    const auto run = RunCfplan(arguments);
    EXPECT_EQ(run.exit_code, 2) << options.front() << " " << options.back() << "\n" << run.err;
    EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
  }
  EXPECT_TRUE(dir.Entries().empty());
  const auto both = RunCfplan({"graph", kCubeOnL, "--load", dir.File("none.json")});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--load"), std::string::npos) << both.err;
}

// `cfplan bench graph` on one small scenario: one row with its columns, and the same graph on
// one thread and on two.
TEST(CfplanBenchGraph, PrintsTimesCountsAndSpeedUpPerScenario) {
  const auto text =
      RunCfplan({"bench", "graph", "--scenario", "cube_on_slab", "-j", "2", "--quiet"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* column :
       {"scenario", "CFs", "edges", "cut", "1t wall", "1t CPU", "2t wall", "speed-up", "same"}) {
    EXPECT_NE(text.out.find(column), std::string::npos) << column << "\n" << text.out;
  }
  EXPECT_NE(text.out.find("cube_on_slab"), std::string::npos) << text.out;
  const auto json =
      RunCfplan({"bench", "graph", "--scenario", "cube_on_slab", "-j", "2", "--json", "--quiet"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json rows = nlohmann::json::parse(json.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["scenario"], "cube_on_slab");
  EXPECT_EQ(rows[0]["nodes"], 26);  // every way the cube rests on the slab's top face
  EXPECT_EQ(rows[0]["edges"], 48);
  EXPECT_EQ(rows[0]["threads"], 2);
  EXPECT_TRUE(rows[0]["same_graph"].get<bool>());
  EXPECT_GT(rows[0]["wall_seconds_1_thread"].get<double>(), 0.0);
  EXPECT_GT(rows[0]["speedup"].get<double>(), 0.0);
  const auto unknown = RunCfplan({"bench", "graph", "--scenario", "no_such_scenario"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--scenario"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace cfplan
