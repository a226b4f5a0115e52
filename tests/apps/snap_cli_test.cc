// Snapping from printed dimensions: a binary STL stores float32, so a pose computed from the part's
// printed decimals misses the contact by ~1e-7 relative. The scenario's `snap:` key and `--snap`
// move the start, seed and goal poses onto the CF they almost have (identify, sample, plan).

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

using testing::RunCfplan;
using testing::TemporaryDirectory;
using testing::WriteTextFile;

// A box of half sides (hx, hy, hz) about the origin as a binary STL (float32 by format).
void WriteBoxStl(const std::string& path, double hx, double hy, double hz) {
  const std::array<std::array<double, 3>, 8> v = {{{-hx, -hy, -hz},
                                                   {hx, -hy, -hz},
                                                   {hx, hy, -hz},
                                                   {-hx, hy, -hz},
                                                   {-hx, -hy, hz},
                                                   {hx, -hy, hz},
                                                   {hx, hy, hz},
                                                   {-hx, hy, hz}}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string bytes(80, ' ');
  const std::uint32_t count = 12;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : faces) {
    float values[12] = {0, 0, 0};  // the normal: readers recompute it
    for (int c = 0; c < 3; ++c) {
      for (int k = 0; k < 3; ++k) values[3 + 3 * c + k] = static_cast<float>(v[f[c]][k]);
    }
    bytes.append(reinterpret_cast<const char*>(values), sizeof(values));
    bytes.append(2, '\0');
  }
  std::ofstream(path, std::ios::binary) << bytes;
}

// A block 20.3 x 20.3 x 20.3 (binary STL) on the L-shape's floor (z = 20), from printed decimals.
class SnapCli : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteBoxStl(dir_.File("block.stl"), 10.15, 10.15, 10.15);
    scenario_ = dir_.File("block_on_l.yaml");
    WriteTextFile(scenario_, Scenario(snap_key_));
  }
  std::string Scenario(const std::string& snap_line) const {
    return "moving: {mesh: " + dir_.File("block.stl") + "}\n" +
           "fixed: {mesh: " + std::string(CFPLAN_DATA_DIR) + "/models/paper/l_shape.obj}\n" +
           snap_line + "start: {pose: [50.2, 40.1, 30.15, 1, 0, 0, 0]}\n" +  // 20 + 10.15
           "goal: {pose: [30.15, 40.1, 30.15, 1, 0, 0, 0]}\n";               // wall x = 20
  }
  TemporaryDirectory dir_;
  std::string snap_key_ = "snap: 1e-5\n";
  std::string scenario_;
};

TEST_F(SnapCli, PrintedDimensionsOfAFloat32MeshDoNotTouchWithoutSnapping) {
  WriteTextFile(dir_.File("plain.yaml"), Scenario(""));
  const ContactPair pair = ScenarioContactPair(LoadScenario(dir_.File("plain.yaml")));
  const Eigen::Isometry3d X = ParsePose("50.2,40.1,30.15,1,0,0,0");
  const Identification found = Identify(pair, X);
  const bool valid_ff =
      found.cf.size() == 1 && CheckConfiguration(pair, found.cf, X, true).globally_valid;
  EXPECT_FALSE(valid_ff) << found.cf.ToString();  // float32(10.15) != 10.15
  const auto r =
      RunCfplan({"sample", dir_.File("plain.yaml"), "-n", "3", "--out", dir_.File("s.json")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(SnapCli, TheScenarioKeySnapsIdentifySampleAndPlanPoses) {
  const ContactPair pair = ScenarioContactPair(LoadScenario(scenario_));
  const auto id = RunCfplan({"identify", scenario_, "--json"});
  ASSERT_EQ(id.exit_code, 0) << id.err;
  const nlohmann::json j = nlohmann::json::parse(id.out);
  ASSERT_TRUE(j["snap"]["snapped"].get<bool>()) << id.out;
  EXPECT_GT(j["snap"]["moved"].get<double>(), 0.0);
  EXPECT_LT(j["snap"]["moved"].get<double>(), 1e-5);
  EXPECT_EQ(j["pcs"].size(), 1u);
  EXPECT_TRUE(j["locally_valid"].get<bool>() && j["globally_valid"].get<bool>());

  const auto s =
      RunCfplan({"sample", scenario_, "-n", "20", "--seed", "3", "--out", dir_.File("s.json")});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_NE(s.out.find("seed pose: snapped onto CF"), std::string::npos) << s.out;
  const nlohmann::json samples = nlohmann::json::parse(testing::ReadTextFile(dir_.File("s.json")));
  EXPECT_TRUE(samples["snap"]["snapped"].get<bool>());
  const ContactFormation cf =
      ContactFormation::Parse(samples["cf"].get<std::string>(), &pair.moving(), &pair.fixed());
  for (const auto& pose : samples["samples"]) {
    const Eigen::Isometry3d X = PoseFromArray(pose.get<PoseArray>());
    EXPECT_EQ(Identify(pair, X).cf, cf);  // judged by identification
  }

  const auto p = RunCfplan({"plan", scenario_, "--seed", "1", "--out", dir_.File("p.json")});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const nlohmann::json plan = nlohmann::json::parse(testing::ReadTextFile(dir_.File("p.json")));
  EXPECT_TRUE(plan["snap"]["start"]["snapped"].get<bool>()) << plan["snap"].dump();
  EXPECT_TRUE(plan["snap"]["goal"]["snapped"].get<bool>()) << plan["snap"].dump();
  // The goal is the corner: two PCs (floor and wall), judged by identification.
  const std::vector<double> goal = plan["goal"]["pose"].get<std::vector<double>>();
  PoseArray goal_array;
  std::copy(goal.begin(), goal.end(), goal_array.begin());
  EXPECT_EQ(Identify(pair, PoseFromArray(goal_array)).cf.size(), 2u);
}

TEST_F(SnapCli, BadSnapDistancesNameTheKeyOrOption) {
  WriteTextFile(dir_.File("bad.yaml"), Scenario("snap: -1\n"));
  const auto negative = RunCfplan({"identify", dir_.File("bad.yaml")});
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("bad.yaml:3"), std::string::npos) << negative.err;
  EXPECT_NE(negative.err.find("snap: -1 must be positive"), std::string::npos) << negative.err;
  WriteTextFile(dir_.File("big.yaml"), Scenario("snap: 1e3\n"));
  const auto big = RunCfplan({"identify", dir_.File("big.yaml")});
  EXPECT_EQ(big.exit_code, 2);
  EXPECT_NE(big.err.find("big.yaml:3"), std::string::npos) << big.err;
  EXPECT_NE(big.err.find("snap"), std::string::npos) << big.err;
  const auto option =
      RunCfplan({"sample", scenario_, "-n", "1", "--snap", "nan", "--out", dir_.File("s.json")});
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_NE(option.err.find("--snap"), std::string::npos) << option.err;
}

}  // namespace
}  // namespace cfplan
