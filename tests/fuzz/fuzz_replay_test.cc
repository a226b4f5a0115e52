// Replays the committed inputs of every fuzz target in the normal build (and under the
// sanitizers of the ASan build): the seed corpus in tests/fuzz/corpus/<target>/ and every crash
// input found by fuzzing and since fixed, in tests/fuzz/regressions/<target>/ (issue 13).

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_inputs.h"

namespace cfplan::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> InputsOf(const std::string& kind, const std::string& target) {
  std::vector<fs::path> files;
  const fs::path folder = fs::path(CFPLAN_FUZZ_DIR) / kind / target;
  if (!fs::is_directory(folder)) return files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class FuzzReplay : public ::testing::TestWithParam<const char*> {};

TEST_P(FuzzReplay, CorpusAndRegressionInputsAreHandled) {
  const Target* target = FindTarget(GetParam());
  ASSERT_NE(target, nullptr);
  const std::vector<fs::path> corpus = InputsOf("corpus", target->name);
  EXPECT_FALSE(corpus.empty()) << "no seed corpus for " << target->name;
  std::vector<fs::path> inputs = corpus;
  for (const fs::path& p : InputsOf("regressions", target->name)) inputs.push_back(p);
  for (const fs::path& path : inputs) {
    SCOPED_TRACE(path.string());
    target->run(Contents(path));  // aborts on a broken invariant; InputError is handled inside
  }
}

INSTANTIATE_TEST_SUITE_P(EveryTarget, FuzzReplay,
                         ::testing::Values("scenario", "mesh_obj", "mesh_stl_ascii",
                                           "mesh_stl_binary", "mesh_off", "mesh_ply", "cf", "pose"),
                         [](const auto& info) { return std::string(info.param); });

TEST(FuzzTargets, EveryTargetIsReplayed) {
  EXPECT_EQ(Targets().size(), 8u);
  for (const Target& target : Targets()) EXPECT_EQ(FindTarget(target.name), &target);
  EXPECT_EQ(FindTarget("nothing"), nullptr);
}

}  // namespace
}  // namespace cfplan::fuzz
