// End-to-end tests of `cfplan sample` and `cfplan bench sample`: the real binary on the bundled
// scenarios, checking what it wrote (JSON samples judged by identification, VRML, exit codes).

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

TEST(CfplanSample, SameSeedGivesByteIdenticalJsonOfValidSamples) {
  TemporaryDirectory dir;
  const auto a = RunCfplan({"sample", kCubeOnL, "-n", "300", "--seed", "5", "--strategy",
                            "converge", "--out", dir.File("a.json"), "--vrml", dir.File("a.wrl"),
                            "--vrml-max", "20", "--quiet"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = RunCfplan({"sample", kCubeOnL, "-n", "300", "--seed", "5", "--strategy",
                            "converge", "--out", dir.File("b.json"), "--quiet"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string text = ReadTextFile(dir.File("a.json"));
  EXPECT_EQ(text, ReadTextFile(dir.File("b.json")));
  const auto c = RunCfplan({"sample", kCubeOnL, "-n", "300", "--seed", "6", "--out",
                            dir.File("c.json"), "--quiet"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(text, ReadTextFile(dir.File("c.json")));

  const nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["seed"], 5);
  EXPECT_EQ(doc["status"], "ok");
  ASSERT_EQ(doc["samples"].size(), 300u);
  const Scenario scenario = LoadScenario(kCubeOnL);
  const ContactPair pair = ScenarioContactPair(scenario);
  const ContactFormation cf = ContactFormation::Parse(doc["cf"].get<std::string>());
  int invalid = 0;
  for (const auto& s : doc["samples"]) {
    PoseArray values;
    for (int i = 0; i < 7; ++i) values[i] = s[i].get<double>();
    if (!CheckConfiguration(pair, cf, PoseFromArray(values)).valid) ++invalid;
  }
  EXPECT_EQ(invalid, 0);
  const std::string vrml = ReadTextFile(dir.File("a.wrl"));
  EXPECT_EQ(vrml.rfind("#VRML V2.0 utf8\n", 0), 0u);
  std::size_t uses = 0;
  for (std::size_t p = vrml.find("USE PartA"); p != std::string::npos; p = vrml.find("USE PartA", p + 1)) ++uses;
  EXPECT_EQ(uses, 19u);  // 20 instances: one DEF, 19 USE
  EXPECT_EQ(dir.Entries().size(), 4u);  // a.json a.wrl b.json c.json, no temporaries
}

TEST(CfplanSample, SeedNotSatisfyingTheCfIsBadInput) {
  TemporaryDirectory dir;
  const auto r = RunCfplan({"sample", kCubeOnL, "--cf", "A.f0-B.f2", "--seed-pose",
                            "50,40,35,1,0,0,0", "-n", "10", "--out", dir.File("s.json"), "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("s.json")));
  EXPECT_EQ(doc["status"], "seed-invalid");
  EXPECT_NE(doc["message"].get<std::string>().find("does not satisfy"), std::string::npos);
}

TEST(CfplanSample, BadOptionsAreBadInput) {
  TemporaryDirectory dir;
  EXPECT_EQ(RunCfplan({"sample", kCubeOnL, "-n", "10", "--k", "1.5", "--out", dir.File("s.json")})
                .exit_code,
            2);
  EXPECT_EQ(RunCfplan({"sample", kCubeOnL, "-n", "10", "--cf", "A.f99-B.f2", "--out",
                       dir.File("s.json")})
                .exit_code,
            2);
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(CfplanBenchSample, JsonRowsHaveTheRequiredKeys) {
  const auto r = RunCfplan({"bench", "sample", "--json", "--count", "50", "--ompl-count", "20",
                            "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 14u);  // 6 direct rows, 4 hybrid rows x 2 strategies
  for (const auto& row : rows) {
    for (const char* key : {"cf", "strategy", "seconds_per_1000", "paper_seconds_per_1000",
                            "ratio_vs_paper", "valid_fraction", "ompl_valid_per_second",
                            "cfplan_valid_per_second"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row["valid_fraction"], 1.0) << row["cf"];
  }
}

}  // namespace
}  // namespace cfplan
