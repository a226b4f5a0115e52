// cfplan identify: penetration reported (text and JSON) and --snap.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

using testing::RunCfplan;

const std::string kScenario = std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";

TEST(IdentifyCli, ReportsPenetrationDepthAndElements) {
  // The cube (side 20) sunk 1e-3 into the L's floor (top z = 20).
  const auto r = RunCfplan({"identify", kScenario, "--pose", "50,40,29.999,1,0,0,0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["penetration"].is_object()) << r.out;
  EXPECT_NEAR(j["penetration"]["depth"].get<double>(), 1e-3, 1e-9);
  EXPECT_EQ(j["penetration"]["b"].get<std::string>().rfind("B.f", 0), 0u) << r.out;
  EXPECT_FALSE(j["locally_valid"].get<bool>() && j["globally_valid"].get<bool>());
  const auto text = RunCfplan({"identify", kScenario, "--pose", "50,40,29.999,1,0,0,0"});
  EXPECT_NE(text.out.find("penetration: A."), std::string::npos) << text.out;
  // Resting: none.
  const auto rest = RunCfplan({"identify", kScenario, "--pose", "50,40,30,1,0,0,0", "--json"});
  EXPECT_TRUE(nlohmann::json::parse(rest.out)["penetration"].is_null()) << rest.out;
}

TEST(IdentifyCli, SnapMovesThePoseOntoTheCfItAlmostHasAndSaysHowFar) {
  const auto r = RunCfplan(
      {"identify", kScenario, "--pose", "50,40,30.000004,1,0,0,0", "--snap", "1e-5", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["snap"]["snapped"].get<bool>()) << r.out;
  EXPECT_NEAR(j["snap"]["moved"].get<double>(), 4e-6, 1e-9);
  EXPECT_EQ(j["cf"], j["snap"]["cf"]);
  EXPECT_NEAR(j["pose"][2].get<double>(), 30.0, 1e-9);
  EXPECT_TRUE(j["penetration"].is_null());
  // Too far to snap: the pose is identified as given, and the reason is printed.
  const auto far =
      RunCfplan({"identify", kScenario, "--pose", "50,40,30.01,1,0,0,0", "--snap", "1e-5"});
  ASSERT_EQ(far.exit_code, 0) << far.err;
  EXPECT_NE(far.out.find("not snapped: no contact within"), std::string::npos) << far.out;
  // A distance out of range is bad input.
  const auto bad = RunCfplan({"identify", kScenario, "--snap", "1e9"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("snap distance"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace cfplan
