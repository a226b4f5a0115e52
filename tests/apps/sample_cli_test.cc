// End-to-end tests of `cfplan sample` and `cfplan bench sample`: the real binary on the bundled
// scenarios, checking what it wrote (JSON samples judged by identification, VRML, exit codes).

#include <sys/statvfs.h>

#include <chrono>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/cli_robustness.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/pose.h"
#include "cfplan/core/scenario.h"
#include "cfplan/core/validity.h"
#include "test_utilities/cli_runner.h"

namespace cfplan {
namespace {

using ::testing::HasSubstr;
using testing::ReadTextFile;
using testing::RunCfplan;
using testing::TemporaryDirectory;

const std::string kCubeOnL = std::string(CFPLAN_DATA_DIR) + "/scenarios/cube_on_l.yaml";

TEST(CfplanSample, TheConfigurationMeasureGivesValidSamplesAndNamesItself) {
  TemporaryDirectory dir;
  const auto r = RunCfplan({"sample", kCubeOnL, "-n", "200", "--seed", "2", "--measure",
                            "configuration", "--out", dir.File("s.json"), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(dir.File("s.json")));
  EXPECT_EQ(j["measure"], "configuration");
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  const ContactFormation cf =
      ContactFormation::Parse(j["cf"].get<std::string>(), &pair.moving(), &pair.fixed());
  ASSERT_EQ(j["samples"].size(), 200u);
  for (const auto& pose : j["samples"]) {
    const Eigen::Isometry3d X = PoseFromArray(pose.get<PoseArray>());
    EXPECT_TRUE(CheckConfiguration(pair, cf, X, false).locally_valid);
    EXPECT_EQ(Identify(pair, X).cf, cf);
  }
  const auto bad =
      RunCfplan({"sample", kCubeOnL, "-n", "2", "--measure", "area", "--out", dir.File("t.json")});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--measure"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("t.json")));
}

TEST(CfplanSample, SameSeedGivesByteIdenticalJsonOfValidSamples) {
  TemporaryDirectory dir;
  const auto a =
      RunCfplan({"sample", kCubeOnL, "-n", "300", "--seed", "5", "--strategy", "converge", "--out",
                 dir.File("a.json"), "--vrml", dir.File("a.wrl"), "--vrml-max", "20", "--quiet"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = RunCfplan({"sample", kCubeOnL, "-n", "300", "--seed", "5", "--strategy",
                            "converge", "--out", dir.File("b.json"), "--quiet"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string text = ReadTextFile(dir.File("a.json"));
  EXPECT_EQ(text, ReadTextFile(dir.File("b.json")));
  const auto c = RunCfplan(
      {"sample", kCubeOnL, "-n", "300", "--seed", "6", "--out", dir.File("c.json"), "--quiet"});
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
  for (std::size_t p = vrml.find("USE PartA"); p != std::string::npos;
       p = vrml.find("USE PartA", p + 1))
    ++uses;
  EXPECT_EQ(uses, 19u);                 // 20 instances: one DEF, 19 USE
  EXPECT_EQ(dir.Entries().size(), 4u);  // a.json a.wrl b.json c.json, no temporaries
}

// -j N draws the chains on N threads: the same file for every N; --chain-length 0 is the one
// chain of the paper, each sample drawn from the last.
TEST(CfplanSample, EveryThreadCountWritesTheSameFile) {
  TemporaryDirectory dir;
  std::vector<std::string> texts;
  for (const char* threads : {"1", "2", "0"}) {
    const std::string out = dir.File(std::string("j") + threads + ".json");
    const auto r = RunCfplan(
        {"sample", kCubeOnL, "-n", "1100", "--seed", "4", "-j", threads, "--out", out, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    texts.push_back(ReadTextFile(out));
  }
  EXPECT_EQ(texts[0], texts[1]);
  EXPECT_EQ(texts[0], texts[2]);
  const nlohmann::json doc = nlohmann::json::parse(texts[0]);
  EXPECT_EQ(doc["chain_length"], 64);
  ASSERT_EQ(doc["samples"].size(), 1100u);
  const ContactPair pair = ScenarioContactPair(LoadScenario(kCubeOnL));
  const ContactFormation cf = ContactFormation::Parse(doc["cf"].get<std::string>());
  int invalid = 0;
  for (const auto& s : doc["samples"]) {
    if (!CheckConfiguration(pair, cf, PoseFromArray(s.get<PoseArray>())).valid) ++invalid;
  }
  EXPECT_EQ(invalid, 0);

  const auto single = RunCfplan({"sample", kCubeOnL, "-n", "1100", "--seed", "4", "--chain-length",
                                 "0", "--out", dir.File("one.json"), "--quiet"});
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const nlohmann::json one = nlohmann::json::parse(ReadTextFile(dir.File("one.json")));
  EXPECT_EQ(one["chain_length"], 0);
  EXPECT_NE(one["samples"], doc["samples"]);
  for (const char* bad : {"-1", "x"}) {
    const auto r = RunCfplan(
        {"sample", kCubeOnL, "-n", "5", "--chain-length", bad, "--out", dir.File("bad.json")});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("--chain-length"));
  }
  const auto r =
      RunCfplan({"sample", kCubeOnL, "-n", "5", "-j", "-3", "--out", dir.File("bad.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--threads"));
  EXPECT_FALSE(std::filesystem::exists(dir.File("bad.json")));
}

// Row 16 of issue 13: a seed pose that does not satisfy the CF is bad input that says why (also
// with --quiet), and nothing is written.
TEST(CfplanSample, SeedNotSatisfyingTheCfIsBadInputThatSaysWhy) {
  TemporaryDirectory dir;
  const auto apart =
      RunCfplan({"sample", kCubeOnL, "--cf", "A.f0-B.f2", "--seed-pose", "50,40,35,1,0,0,0", "-n",
                 "10", "--out", dir.File("s.json"), "--quiet"});
  EXPECT_EQ(apart.exit_code, 2);
  EXPECT_THAT(apart.err, HasSubstr("cfplan: error: --seed-pose: the seed pose 50,40,35,1,0,0,0 "
                                   "is not a valid configuration of 'A.f0-B.f2': A does not "
                                   "touch B there"));
  // Two PCs that cannot hold together (the floor with two faces of the cube), from the
  // scenario's start pose: the error names the scenario's key.
  const auto impossible = RunCfplan({"sample", kCubeOnL, "--cf", "A.f0-B.f4+A.f1-B.f4", "-n", "10",
                                     "--out", dir.File("s.json"), "--quiet"});
  EXPECT_EQ(impossible.exit_code, 2);
  EXPECT_THAT(impossible.err, HasSubstr(kCubeOnL + ":"));
  EXPECT_THAT(impossible.err, HasSubstr("start.pose: the seed pose"));
  EXPECT_THAT(impossible.err, HasSubstr("'A.f0-B.f4+A.f1-B.f4': the CF that holds there is "
                                        "'A.f0-B.f4'"));
  // Sunk into the floor.
  const auto sunk =
      RunCfplan({"sample", kCubeOnL, "--cf", "A.f0-B.f4", "--seed-pose", "50,40,25,1,0,0,0", "-n",
                 "10", "--out", dir.File("s.json"), "--vrml", dir.File("s.wrl"), "--quiet"});
  EXPECT_EQ(sunk.exit_code, 2);
  EXPECT_THAT(sunk.err, HasSubstr("--seed-pose: "));
  EXPECT_THAT(sunk.err, HasSubstr("A penetrates B"));
  const auto global = RunCfplan({"sample", kCubeOnL, "--seed-pose", "25,40,30,1,0,0,0", "-n", "10",
                                 "--global", "--out", dir.File("s.json"), "--quiet"});
  EXPECT_EQ(global.exit_code, 2);
  EXPECT_THAT(global.err, HasSubstr("(--global)"));
  EXPECT_THAT(global.err, HasSubstr("A and B overlap"));
  EXPECT_TRUE(dir.Entries().empty());
}

// No sample within the try budget is exit 3, says so, and writes nothing (no partial file).
TEST(CfplanSample, NoSampleWithinTheBudgetIsExitThreeAndWritesNothing) {
  TemporaryDirectory dir;
  const auto run = RunCfplan({"sample", kCubeOnL, "-n", "2000", "--max-tries", "1", "--global",
                              "--out", dir.File("s.json"), "--vrml", dir.File("s.wrl"), "--quiet"});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_THAT(run.err, HasSubstr("cfplan: no sample (budget-exhausted) after "));
  EXPECT_THAT(run.err, HasSubstr(" of 2000 samples: no valid sample of CF 'A.f0-B.f4'"));
  EXPECT_TRUE(dir.Entries().empty());
}

// Row 10 of issue 13: samples stream to the file, so memory does not grow with the count: what
// runs 1000 samples in a given address space runs 200000 in it too (holding the samples took
// ~750 bytes each, 150 MB more here).
TEST(CfplanSample, MemoryDoesNotGrowWithTheCount) {
  if (testing::SanitizerBuild())
    GTEST_SKIP() << "ulimit -v does not apply to sanitizer shadow memory";
  TemporaryDirectory dir;
  constexpr long kLimitKib = 150000;
  const auto small = testing::RunCfplanWithMemoryLimit(
      kLimitKib, {"sample", kCubeOnL, "-n", "1000", "--out", dir.File("small.json"), "--quiet"});
  ASSERT_EQ(small.exit_code, 0) << small.err;
  const auto large = testing::RunCfplanWithMemoryLimit(
      kLimitKib, {"sample", kCubeOnL, "-n", "200000", "--out", dir.File("large.json"), "--vrml",
                  dir.File("large.wrl"), "--quiet"});
  ASSERT_EQ(large.exit_code, 0) << large.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadTextFile(dir.File("large.json")));
  EXPECT_EQ(doc["samples"].size(), 200000u);
  EXPECT_EQ(
      doc["stats"]["paper_samples"].get<int>() + doc["stats"]["projection_samples"].get<int>(),
      200000);
  EXPECT_EQ(dir.Entries().size(), 3u);
}

// Row 10 of issue 13: running out of memory is exit 3 with a message, never an abort, and leaves
// no file.
TEST(CfplanSample, OutOfMemoryIsExitThreeWithAMessage) {
  if (testing::SanitizerBuild())
    GTEST_SKIP() << "ulimit -v does not apply to sanitizer shadow memory";
  TemporaryDirectory dir;
  // A scenario of 1 MB of tiny YAML nodes takes yaml-cpp ~250 MB.
  std::string yaml = "moving: {mesh: " + std::string(CFPLAN_DATA_DIR) +
                     "/models/paper/cube.obj}\nfixed: {mesh: " + std::string(CFPLAN_DATA_DIR) +
                     "/models/paper/l_shape.obj}\ndescription: [";
  for (int i = 0; i < 500000; ++i) yaml += "1,";
  testing::WriteTextFile(dir.File("big.yaml"), yaml + "1]\n");
  const auto run = testing::RunCfplanWithMemoryLimit(
      150000, {"sample", dir.File("big.yaml"), "-n", "5", "--max-file-size", "2M", "--out",
               dir.File("s.json")});
  EXPECT_EQ(run.exit_code, 3) << run.err;
  EXPECT_THAT(run.err, HasSubstr("cfplan: out of memory"));
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"big.yaml"});
}

// Row 10 of issue 13: a count whose file cannot fit on the disk is refused before any work.
TEST(CfplanSample, CountThatCannotFitOnTheDiskIsRefusedUpFront) {
  TemporaryDirectory dir;
  struct statvfs info;
  ASSERT_EQ(::statvfs(dir.path().c_str(), &info), 0);
  const double free_bytes = static_cast<double>(info.f_bavail) * info.f_frsize;
  if (free_bytes > 2147483647.0 * 240) GTEST_SKIP() << "more than 480 GB free";
  const auto start = std::chrono::steady_clock::now();
  const auto run = RunCfplan({"sample", kCubeOnL, "-n", "2147483647", "--out", dir.File("s.json")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("cfplan: error: --count: the samples need up to "));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(CfplanSample, BadOptionsAreBadInput) {
  TemporaryDirectory dir;
  EXPECT_EQ(RunCfplan({"sample", kCubeOnL, "-n", "10", "--k", "1.5", "--out", dir.File("s.json")})
                .exit_code,
            2);
  EXPECT_EQ(
      RunCfplan({"sample", kCubeOnL, "-n", "10", "--cf", "A.f99-B.f2", "--out", dir.File("s.json")})
          .exit_code,
      2);
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(CfplanBenchSample, JsonRowsHaveTheRequiredKeys) {
  const auto r =
      RunCfplan({"bench", "sample", "--json", "--count", "50", "--ompl-count", "20", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 14u);  // 6 direct rows, 4 hybrid rows x 2 strategies
  for (const auto& row : rows) {
    for (const char* key :
         {"cf", "strategy", "seconds_per_1000", "paper_seconds_per_1000", "ratio_vs_paper",
          "valid_fraction", "ompl_valid_per_second", "cfplan_valid_per_second"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row["valid_fraction"], 1.0) << row["cf"];
  }
}

// --row keeps only the named rows (both strategies of a hybrid example), and the same seed gives
// the same samples_digest in another run while another seed gives another; a name that is no
// row's is bad input naming the option and the rows there are.
TEST(CfplanBenchSample, RowOptionSelectsRowsAndTheDigestFollowsTheSamples) {
  const std::vector<std::string> run = {"bench", "sample",       "--json", "--count",
                                        "30",    "--ompl-count", "0",      "--quiet",
                                        "--row", "{f-f}",        "--row",  "{v-f, e-f}"};
  const auto a = RunCfplan(run);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const nlohmann::json rows = nlohmann::json::parse(a.out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0]["cf"], "{f-f}");
  EXPECT_EQ(rows[1]["cf"], "{v-f, e-f}");
  EXPECT_EQ(rows[2]["cf"], "{v-f, e-f}");
  EXPECT_NE(rows[1]["strategy"], rows[2]["strategy"]);
  const auto again = RunCfplan(run);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  std::vector<std::string> other = run;
  other.insert(other.end(), {"--seed", "5"});
  const auto reseeded = RunCfplan(other);
  ASSERT_EQ(reseeded.exit_code, 0) << reseeded.err;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::string digest = rows[k]["samples_digest"];
    EXPECT_EQ(digest.size(), 16u);
    EXPECT_EQ(nlohmann::json::parse(again.out)[k]["samples_digest"], digest);
    EXPECT_NE(nlohmann::json::parse(reseeded.out)[k]["samples_digest"], digest);
  }
  const auto bad = RunCfplan({"bench", "sample", "--row", "{f-x}", "--quiet"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--row: no Table 2 row is named '{f-x}'"));
  EXPECT_THAT(bad.err, HasSubstr("{v-f, v-f}"));
}

// The thread rows: every Table 2 row on one thread and on two, the same samples.
TEST(CfplanBenchSample, ThreadRowsGiveTheSameSamplesOnEveryThreadCount) {
  const auto r = RunCfplan({"bench", "sample", "-j", "2", "--json", "--count", "100", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 14u);
  for (const auto& row : rows) {
    EXPECT_EQ(row["samples"], 100) << row["cf"];
    EXPECT_EQ(row["threads"], 2);
    EXPECT_TRUE(row["same_samples"].get<bool>()) << row["cf"] << " " << row["strategy"];
    EXPECT_GT(row["speed_up"].get<double>(), 0.0);
    EXPECT_EQ(row["valid_fraction"], 1.0) << row["cf"];
  }
  const auto bad = RunCfplan({"bench", "sample", "-j", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--threads"));
}

// The scale rows: v-f and f-f samples on generated parts of ~100 to ~10k faces, each sample
// judged by CheckConfiguration (valid_fraction), the ratio 1 on each family's smallest part.
TEST(CfplanBenchSample, ScaleRowsSampleEveryPartValidly) {
  const auto r = RunCfplan({"bench", "sample", "--scale", "--json", "--count", "5", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rows = nlohmann::json::parse(r.out);
  ASSERT_EQ(rows.size(), 6u);  // icospheres and tori of ~100, 1k and 10k faces
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const nlohmann::json& row = rows[k];
    if (k % 3 != 0) {
      EXPECT_GT(row["faces"], rows[k - 1]["faces"]) << row["mesh"];
    }
    for (const char* type : {"v-f", "f-f"}) {
      SCOPED_TRACE(row["mesh"].get<std::string>() + " " + type);
      EXPECT_EQ(row[type]["samples"], 5);
      EXPECT_EQ(row[type]["valid_fraction"], 1.0);
      if (k % 3 == 0) {
        EXPECT_EQ(row[type]["ratio"], 1.0);
      }
    }
  }
}

}  // namespace
}  // namespace cfplan
