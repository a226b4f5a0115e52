// End-to-end test of `cfplan bench plan`: the real binary on the cube-on-L scenario (2 runs per
// planner); its JSON rows, and its --log file read by OMPL's own statistics script
// (/usr/bin/ompl_benchmark_statistics, Debian's ompl-demos/libompl-dev) into an SQLite database
// whose runs are counted, or, where the script is missing, checked line by line against the
// fields of OMPL's benchmark log format (ompl.kavrakilab.org/benchmark.html, "Log files").

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"
#include "test_utilities/planning_fixtures.h"

namespace cfplan {
namespace {

using testing::ReadTextFile;
using testing::RunCfplan;
using testing::RunCommand;
using testing::TemporaryDirectory;

constexpr const char* kOmplStatistics = "/usr/bin/ompl_benchmark_statistics";

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The documented layout of OMPL's benchmark log, one planner block after the header.
::testing::AssertionResult FollowsOmplLogFormat(const std::string& log, int runs) {
  const std::vector<std::string> l = Lines(log);
  std::size_t i = 0;
  const auto expect_prefix = [&](const std::string& prefix) {
    return i < l.size() && l[i++].rfind(prefix, 0) == 0;
  };
  const auto ends_with = [&](const std::string& suffix) {
    if (i >= l.size()) return false;
    const std::string& s = l[i++];
    return s.size() >= suffix.size() &&
           s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (!expect_prefix("OMPL version ") || !expect_prefix("Experiment ") ||
      !ends_with(" experiment properties") || !expect_prefix("Running on ") ||
      !expect_prefix("Starting at ")) {
    return ::testing::AssertionFailure() << "header line " << i;
  }
  for (int block = 0; block < 2; ++block) {  // setup and CPU information, <<<| ... |>>>
    if (!expect_prefix("<<<|")) return ::testing::AssertionFailure() << "line " << i << ": <<<|";
    while (i < l.size() && l[i] != "|>>>") ++i;
    if (i++ >= l.size()) return ::testing::AssertionFailure() << "no |>>>";
  }
  if (!ends_with(" is the random seed") || !ends_with(" seconds per run") ||
      !ends_with(" MB per run") || !ends_with(" runs per planner") ||
      !ends_with(" seconds spent to collect the data") || !ends_with(" enum types") ||
      !ends_with(" planners")) {
    return ::testing::AssertionFailure() << "experiment line " << i;
  }
  for (int planner = 0; planner < 2; ++planner) {
    ++i;  // planner name
    if (i >= l.size()) return ::testing::AssertionFailure() << "planner " << planner << " missing";
    const int common = std::stoi(l[i++]);
    i += common;
    if (i >= l.size() || l[i].find(" properties for each run") == std::string::npos) {
      return ::testing::AssertionFailure() << "line " << i << ": properties for each run";
    }
    const int properties = std::stoi(l[i++]);
    for (int p = 0; p < properties; ++p, ++i) {
      if (i >= l.size() || l[i].find(' ') == std::string::npos) {
        return ::testing::AssertionFailure() << "property " << p << " has no type";
      }
    }
    if (!ends_with(" runs")) return ::testing::AssertionFailure() << "line " << i << ": runs";
    for (int r = 0; r < runs; ++r, ++i) {
      int fields = 0;
      for (char c : l[i]) fields += c == ';' ? 1 : 0;
      if (fields != properties) {
        return ::testing::AssertionFailure() << "run line '" << l[i] << "' has " << fields
                                             << " fields, " << properties << " expected";
      }
    }
    if (i >= l.size() || l[i++] != ".") return ::testing::AssertionFailure() << "no '.' ending";
  }
  return ::testing::AssertionSuccess();
}

TEST(CfplanBenchPlan, PrintsBothPlannersAndWritesAnOmplLog) {
  TemporaryDirectory dir;
  const std::string log = dir.File("bench.log");
  const auto run =
      RunCfplan({"bench", "plan", testing::CubeOnLScenarioPath(), "--runs", "2", "--time-budget",
                 "5", "--compliant", "--log", log, "--json", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json doc = nlohmann::json::parse(run.out);
  ASSERT_EQ(doc["planners"].size(), 2u);
  EXPECT_EQ(doc["planners"][0]["planner"], "cfplan_compliant");
  EXPECT_EQ(doc["planners"][1]["planner"], "geometric_RRTConnect");
  EXPECT_EQ(doc["planners"][0]["solved"], 2);  // the cube slides into the corner every time
  for (const auto& planner : doc["planners"]) EXPECT_EQ(planner["runs"].size(), 2u);

  const std::string text = ReadTextFile(log);
  ASSERT_FALSE(text.empty());
  EXPECT_TRUE(FollowsOmplLogFormat(text, 2)) << text;
  if (!std::filesystem::exists(kOmplStatistics)) {
    GTEST_SKIP() << kOmplStatistics
                 << " not installed: the log was checked against the format only";
  }
  const std::string db = dir.File("bench.db");
  const auto stats = RunCommand({kOmplStatistics, log, "-d", db});
  ASSERT_EQ(stats.exit_code, 0) << stats.out << stats.err;
  // The database holds both planners and 2 runs each, cfplan's both solved.
  const auto count = RunCommand(
      {"/usr/bin/python3", "-c",
       "import sqlite3,sys\n"
       "c=sqlite3.connect(sys.argv[1])\n"
       "print(c.execute('select count(*) from runs').fetchone()[0])\n"
       "print(','.join(r[0] for r in c.execute('select name from plannerConfigs order by id')))\n"
       "print(c.execute(\"select sum(solved) from runs join plannerConfigs on "
       "runs.plannerid=plannerConfigs.id where plannerConfigs.name like "
       "'%cfplan%'\").fetchone()[0])\n",
       db});
  ASSERT_EQ(count.exit_code, 0) << count.err;
  const std::vector<std::string> lines = Lines(count.out);
  ASSERT_EQ(lines.size(), 3u) << count.out;
  EXPECT_EQ(lines[0], "4");
  EXPECT_NE(lines[1].find("cfplan_compliant"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("RRTConnect"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2], "2");
}

}  // namespace
}  // namespace cfplan
