// End-to-end tests of bad input to the `cfplan` binary (issue 13, rows 7, 8, 11-13, 19): each
// asserts the exit code, that stderr names the file, line, key or option, and that nothing was
// written (no output, no temporary).

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_robustness.h"
#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

namespace fs = std::filesystem;
using cfplan::testing::CommandResult;
using cfplan::testing::ReadTextFile;
using cfplan::testing::RunCfplan;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;
using ::testing::HasSubstr;
using ::testing::Not;

std::string Data(const std::string& relative) {
  return (fs::path(CFPLAN_DATA_DIR) / relative).string();
}
const std::string kCubeOnL = Data("scenarios/cube_on_l.yaml");
const std::string kParts = "moving: {mesh: " + Data("models/paper/cube.obj") +
                           "}\nfixed: {mesh: " + Data("models/paper/l_shape.obj") + "}\n";
const std::string kStart = "start: {pose: [50, 40, 30, 1, 0, 0, 0]}\n";

// True when `text` has a run of 40 or more digits (the largest double printed in full has 309).
bool HasLongNumber(const std::string& text) {
  int run = 0;
  for (char c : text) {
    run = c >= '0' && c <= '9' ? run + 1 : 0;
    if (run >= 40) return true;
  }
  return false;
}

// Runs `arguments` + "--out <dir>/out.json" and expects exit 2, every `expected` text on stderr
// and an empty directory.
void ExpectBadInput(const std::vector<std::string>& arguments,
                    const std::vector<std::string>& expected) {
  TemporaryDirectory dir;
  std::vector<std::string> with_out = arguments;
  with_out.insert(with_out.end(), {"--out", dir.File("out.json")});
  const CommandResult result = RunCfplan(with_out);
  const std::string context = ::testing::PrintToString(with_out);
  EXPECT_EQ(result.exit_code, 2) << context << "\n" << result.err;
  EXPECT_THAT(result.err, HasSubstr("cfplan: error: ")) << context;
  for (const std::string& text : expected) EXPECT_THAT(result.err, HasSubstr(text)) << context;
  EXPECT_TRUE(dir.Entries().empty()) << context;
}

// Row 7: scenario paths must be regular files under a size limit (no endless read of /dev/zero,
// no blocking on a FIFO).
TEST(CfplanInput, ScenarioMustBeARegularFileUnderTheSizeLimit) {
  const auto start = std::chrono::steady_clock::now();
  ExpectBadInput({"identify", "/dev/zero"}, {"'/dev/zero'", "character device"});
  TemporaryDirectory dir;
  ASSERT_EQ(::mkfifo(dir.File("fifo.yaml").c_str(), 0644), 0);
  ExpectBadInput({"identify", dir.File("fifo.yaml")}, {dir.File("fifo.yaml"), "FIFO"});
  ExpectBadInput({"identify", dir.path()}, {dir.path(), "directory"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));

  const std::string big = dir.File("big.yaml");
  WriteTextFile(big, kParts + kStart + "# " + std::string(300 << 10, 'x') + "\n");
  ExpectBadInput({"identify", big},
                 {big, "more than the limit of 262144 bytes", "--max-file-size"});
  const CommandResult raised = RunCfplan({"identify", big, "--max-file-size", "1M", "--json"});
  EXPECT_EQ(raised.exit_code, 0) << raised.err;
  EXPECT_EQ(nlohmann::json::parse(raised.out)["cf"], "A.f0-B.f4");
  // The same option limits the meshes (cube.obj is larger than 200 bytes), in every command.
  const std::string small = dir.File("small.yaml");
  WriteTextFile(small, kParts + kStart);
  ExpectBadInput({"identify", small, "--max-file-size", "200"},
                 {"moving.mesh", Data("models/paper/cube.obj"), "limit of 200 bytes"});
  ExpectBadInput({"inspect", Data("models/paper/cube.obj"), "--max-file-size", "200"},
                 {"mesh file", "cube.obj", "limit of 200 bytes"});
  ExpectBadInput({"inspect", "/dev/zero"}, {"'/dev/zero'", "character device"});
  for (const char* size : {"0", "-1", "1X", "1.5M", "nan", "99999999999999999999", "16777216T"}) {
    ExpectBadInput({"identify", small, "--max-file-size", size}, {"--max-file-size"});
  }
}

// Row 8: yaml-cpp keeps the first of two equal keys; cfplan refuses them at every level.
TEST(CfplanInput, DuplicateScenarioKeysNameTheFileLineAndKey) {
  TemporaryDirectory dir;
  const std::string path = dir.File("s.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kParts + "moving: {mesh: " + Data("models/paper/cube.obj") + "}\n" + kStart,
       ":3:1: duplicate key 'moving' (first at 1:1)"},
      {kParts + kStart + kStart, ":4:1: duplicate key 'start' (first at 3:1)"},
      {kParts + kStart + "tolerance: {contact: 1e-9, contact: 1e-3}\n",
       ":4:28: duplicate key 'tolerance.contact' (first at 4:13)"},
      {kParts + "start: {pose: [50, 40, 30, 1, 0, 0, 0], pose: [30, 40, 30, 1, 0, 0, 0]}\n",
       ":3:41: duplicate key 'start.pose' (first at 3:9)"},
      {kParts + kStart + "---\n" + kParts, ":4:1: a second YAML document"},
  };
  for (const auto& [yaml, expected] : cases) {
    WriteTextFile(path, yaml);
    ExpectBadInput({"identify", path}, {path + expected});
  }
}

// Row 11: seeds are unsigned 64-bit integers, nothing else.
TEST(CfplanInput, SeedOutOfRangeOrSignedIsRefusedNamingTheOption) {
  for (const char* seed : {"-1", "18446744073709551616", "1e3", "", "+5", "0x10", "seven"}) {
    ExpectBadInput({"identify", kCubeOnL, "--seed", seed}, {"--seed"});
  }
  TemporaryDirectory dir;
  const CommandResult largest =
      RunCfplan({"sample", kCubeOnL, "-n", "2", "--seed", "18446744073709551615", "--out",
                 dir.File("s.json"), "--quiet"});
  ASSERT_EQ(largest.exit_code, 0) << largest.err;
  const std::string text = ReadTextFile(dir.File("s.json"));
  EXPECT_THAT(text, HasSubstr("\"seed\": 18446744073709551615"));
}

// Row 12: every numeric option refuses non-finite, malformed and out-of-range values, naming
// itself; no range message prints the largest double in full.
TEST(CfplanInput, EveryNumericOptionRefusesBadValuesNamingItself) {
  struct Option {
    std::vector<std::string> command;
    std::string name;
    std::vector<std::string> out_of_range;
  };
  const std::vector<std::string> plan = {"plan", kCubeOnL};
  const std::vector<std::string> sample = {"sample", kCubeOnL, "-n", "3"};
  const std::vector<std::string> graph = {"graph", kCubeOnL};
  const std::vector<std::string> inspect = {"inspect", Data("models/paper/cube.obj")};
  const std::vector<Option> options = {
      {plan, "--resolution", {"0", "-1"}},
      {plan, "--time-budget", {"-1", "1e9"}},
      {plan, "--max-nodes", {"0", "-5", "3000000000"}},
      {plan, "--roadmap-samples", {"0"}},
      {plan, "--max-attempts", {"0"}},
      {plan, "--vrml-max", {"0"}},
      {{"sample", kCubeOnL}, "--count", {"-1", "2147483648"}},
      {sample, "--k", {"0", "1", "1.5"}},
      {sample, "--max-tries", {"0"}},
      {sample, "--vrml-max", {"0"}},
      {sample, "--chain-length", {"-1"}},
      {sample, "--threads", {"-1", "5000"}},
      {{"bench", "sample"}, "--threads", {"1"}},
      {graph, "--lmc-walks", {"-1"}},
      {graph, "--max-nodes", {"0"}},
      {inspect, "--import-tolerance", {"0", "0.5", "-1e-5"}},
      {inspect, "--scale", {"0", "-2", "1e7"}},
      {{"bench", "core", "--scenario", kCubeOnL}, "--min-time", {"0", "1e5"}},
      {{"bench", "sample"}, "--count", {"0"}},
      {{"bench", "sample"}, "--ompl-count", {"-1"}},
  };
  for (const Option& option : options) {
    std::vector<std::string> values = {"nan", "inf", "-inf", "1e400", "abc", ""};
    values.insert(values.end(), option.out_of_range.begin(), option.out_of_range.end());
    for (const std::string& value : values) {
      TemporaryDirectory dir;
      std::vector<std::string> arguments = option.command;
      arguments.insert(arguments.end(), {option.name, value, "--out", dir.File("out.json")});
      const CommandResult result = RunCfplan(arguments);
      const std::string context = option.name + " " + value;
      EXPECT_EQ(result.exit_code, 2) << context << "\n" << result.err;
      EXPECT_THAT(result.err, HasSubstr("cfplan: error: " + option.name)) << context;
      EXPECT_FALSE(HasLongNumber(result.err)) << result.err;
      EXPECT_TRUE(dir.Entries().empty()) << context;
    }
  }
}

// Row 13: a resolution absurdly fine for the model is refused at once, naming the option.
TEST(CfplanInput, AbsurdResolutionIsRefusedUpFront) {
  const auto start = std::chrono::steady_clock::now();
  ExpectBadInput({"plan", kCubeOnL, "--resolution", "1e-300"},
                 {"--resolution: 1e-300 is finer than 0.0001 x A's bounding-box diagonal"});
  ExpectBadInput({"plan", kCubeOnL, "--resolution", "1e-320"}, {"--resolution"});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

// Row 19: tolerances out of range are scenario errors naming the file, line and key.
TEST(CfplanInput, TolerancesOutOfRangeNameTheFileLineAndKey) {
  TemporaryDirectory dir;
  const std::string path = dir.File("s.yaml");
  WriteTextFile(path, kParts + kStart + "tolerance: {contact: 1e10}\n");
  ExpectBadInput({"identify", path},
                 {path + ":4:22: tolerance.contact: 1e10 is too large: the range is (0, 0.01)"});
  WriteTextFile(path, kParts + kStart + "tolerance: {import: 1e10}\n");
  ExpectBadInput({"identify", path}, {path + ":4:21: tolerance.import: 1e10 is too large"});
  WriteTextFile(path, kParts + kStart + "tolerance: {angle: .nan}\n");
  ExpectBadInput({"identify", path}, {path + ":4:20: tolerance.angle: '.nan' is not a finite"});
}

// Row 19: a pose far outside the models is named where it enters, not blamed on a mesh.
TEST(CfplanInput, PosesFarOutsideTheModelsAreNamedWhereTheyEnter) {
  TemporaryDirectory dir;
  const std::string path = dir.File("s.yaml");
  const std::vector<std::string> not_the_mesh = {"zero-length", "face 0"};
  auto expect = [&](const std::vector<std::string>& arguments, const std::string& text) {
    ExpectBadInput(arguments, {text, "more than 10000 x"});
    const CommandResult result = RunCfplan(arguments);
    for (const std::string& wrong : not_the_mesh) EXPECT_THAT(result.err, Not(HasSubstr(wrong)));
  };
  expect({"identify", kCubeOnL, "--pose", "1e300,40,30,1,0,0,0"}, "--pose: puts A 1e+300 from B");
  expect({"sample", kCubeOnL, "-n", "2", "--seed-pose", "0,0,-1e9,1,0,0,0"}, "--seed-pose: puts A");
  expect({"plan", kCubeOnL, "--goal-pose", "0,1e300,0,1,0,0,0"}, "--goal-pose: puts A");
  expect({"graph", kCubeOnL, "--goal-pose", "0,1e300,0,1,0,0,0"}, "--goal-pose: puts A");
  WriteTextFile(path, kParts + "start: {pose: [1e300, 40, 30, 1, 0, 0, 0]}\n");
  expect({"identify", path}, path + ":3:15: start.pose: puts A 1e+300 from B");
  WriteTextFile(path, "moving: {mesh: " + Data("models/paper/cube.obj") +
                          ", pose: [1e300, 0, 0, 1, 0, 0, 0]}\nfixed: {mesh: " +
                          Data("models/paper/l_shape.obj") + "}\n" + kStart);
  expect({"identify", path}, path + ":1:");
  expect({"identify", path}, "moving.pose: moves the mesh by 1e+300");
}

// Row 19: a goal CF that holds at a pose where A also penetrates B says so (it used to say
// "identified 'X'" for the very CF X asked for).
TEST(CfplanInput, PenetratingGoalSaysItPenetrates) {
  // On the floor (A.f0-B.f4 holds) but 5 deep in the wall.
  const std::string pose = "25,40,30,1,0,0,0";
  ExpectBadInput({"graph", kCubeOnL, "--goal-pose", pose, "--goal-cf", "A.f0-B.f4"},
                 {"--goal-cf: the goal pose 25,40,30,1,0,0,0 is not a valid configuration of "
                  "'A.f0-B.f4'",
                  "A penetrates B"});
  ExpectBadInput({"graph", kCubeOnL, "--goal-pose", pose}, {"A penetrates B"});
  TemporaryDirectory dir;
  const std::string path = dir.File("s.yaml");
  WriteTextFile(path, kParts + kStart + "goal: {pose: [25, 40, 30, 1, 0, 0, 0], cf: A.f0-B.f4}\n");
  ExpectBadInput({"plan", path},
                 {path + ":4:44: goal.cf: 'A.f0-B.f4' is not a valid", "penetrates"});
  ExpectBadInput({"graph", path}, {path + ":4:44: goal.cf", "penetrates"});
}

// Row 19: "--cf ''" and "--cf '  '" are both the empty CF (no contact), as "" is in every file;
// a given option is always parsed.
TEST(CfplanInput, EmptyAndBlankCfAreTheSameEmptyCf) {
  const CommandResult empty = RunCfplan({"dof", kCubeOnL, "--cf", "", "--json"});
  const CommandResult blank = RunCfplan({"dof", kCubeOnL, "--cf", "   ", "--json"});
  ASSERT_EQ(empty.exit_code, 0) << empty.err;
  ASSERT_EQ(blank.exit_code, 0) << blank.err;
  EXPECT_EQ(empty.out, blank.out);
  const nlohmann::json doc = nlohmann::json::parse(empty.out);
  EXPECT_EQ(doc["cf"], "");
  EXPECT_EQ(doc["cf_source"], "--cf");
  EXPECT_EQ(doc["dof"]["total"], 6);
  for (const char* cf : {"", "   "}) {
    ExpectBadInput({"sample", kCubeOnL, "-n", "2", "--cf", cf}, {"--cf: ", "is the empty CF"});
  }
  // A pose option given empty or blank is parsed too (and is no pose), as is any other text.
  for (const char* pose : {"", "   "}) {
    ExpectBadInput({"identify", kCubeOnL, "--pose", pose}, {"--pose: expected 7 numbers"});
    ExpectBadInput({"plan", kCubeOnL, "--goal-pose", pose}, {"--goal-pose: expected 7 numbers"});
  }
  // Without --cf: the CF at the pose.
  const CommandResult identified = RunCfplan({"dof", kCubeOnL, "--json"});
  EXPECT_EQ(nlohmann::json::parse(identified.out)["cf_source"], "identified");
}

// Row 19: numbers are read alike on the command line and in scenario files: subnormals are
// accepted by both, overflow refused by both.
TEST(CfplanInput, NumbersAreReadAlikeInOptionsAndScenarioFiles) {
  TemporaryDirectory dir;
  const std::string path = dir.File("s.yaml");
  WriteTextFile(path, kParts + "start: {pose: [1e-320, 40, 45, 1, 0, 0, 0]}\n");
  const CommandResult from_file = RunCfplan({"identify", path, "--json"});
  const CommandResult from_option =
      RunCfplan({"identify", kCubeOnL, "--pose", "1e-320,40,45,1,0,0,0", "--json"});
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  ASSERT_EQ(from_option.exit_code, 0) << from_option.err;
  const nlohmann::json a = nlohmann::json::parse(from_file.out);
  const nlohmann::json b = nlohmann::json::parse(from_option.out);
  EXPECT_EQ(a["pose"], b["pose"]);
  EXPECT_EQ(a["pose"][0].get<double>(), 1e-320);
  WriteTextFile(path, kParts + "start: {pose: [1e400, 40, 45, 1, 0, 0, 0]}\n");
  ExpectBadInput({"identify", path}, {path + ":3:16: start.pose[0]: '1e400' is out of range"});
  ExpectBadInput({"identify", kCubeOnL, "--pose", "1e400,40,45,1,0,0,0"},
                 {"--pose[0]: '1e400' is out of range"});
}

// Found by the cf fuzz target: CF parsing was quadratic in the text's length (0.7 s of CPU at
// 200 KB, minutes at 4 MB). Now 400000 repeated PCs (4 MB) take a moment.
TEST(CfplanInput, LongCfTextIsParsedInLinearTime) {
  TemporaryDirectory dir;
  std::string cf;
  for (int i = 0; i < 400000; ++i) cf += "A.f0-B.f4+";
  WriteTextFile(dir.File("s.yaml"),
                kParts + "start: {pose: [50, 40, 30, 1, 0, 0, 0], cf: \"" + cf + "A.f0-B.f4\"}\n");
  const auto start = std::chrono::steady_clock::now();
  const CommandResult result =
      RunCfplan({"dof", dir.File("s.yaml"), "--max-file-size", "8M", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json doc = nlohmann::json::parse(result.out);
  EXPECT_EQ(doc["cf"], "A.f0-B.f4");  // repeated PCs are one
  EXPECT_EQ(doc["cf_source"], "start.cf");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
}

}  // namespace
}  // namespace cfplan
