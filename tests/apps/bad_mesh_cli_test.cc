// End-to-end: `cfplan inspect` and `cfplan identify` on malformed meshes (issue 13, rows 1-5, and
// files that are not regular): exit code 2, an error naming the file, and nothing written.

#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_utilities/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using cfplan::testing::CommandResult;
using cfplan::testing::RunCfplan;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;
using ::testing::HasSubstr;

std::string Data(const std::string& relative) {
  return std::string(CFPLAN_DATA_DIR) + "/" + relative;
}

// A bad mesh of data/invalid/ and what the error must say about it.
struct BadMesh {
  const char* file;
  const char* problem;
};

const BadMesh kBadMeshes[] = {
    {"ply_index_out_of_range_ascii.ply", "line 25: face 2 refers to vertex 100000000"},
    {"ply_index_out_of_range_binary.ply", "face 3 refers to vertex 100000000"},
    {"off_garbled_face_line.off", "line 16: face 0: corner 5 of 6 is '(mm),'"},
    {"off_counts_exceed_data.off", "line 3: the file ends after 1 of the 8 vertices"},
    {"ply_header_only.ply", "the PLY header has no 'end_header' line"},
    {"off_index_out_of_range.off", "line 10: face 2 refers to vertex 77, but there are 4"},
    {"obj_overflowing_coordinate.obj", "line 5: coordinate '1e400' is too large for a double"},
};

// Runs `arguments` and checks a bad-input exit naming `named` and `problem`, with `dir` holding
// only `expected_entries` afterwards (no output file, no temporary).
void ExpectBadInputWritingNothing(const std::vector<std::string>& arguments,
                                  const std::string& named, const std::string& problem,
                                  const TemporaryDirectory& dir,
                                  const std::vector<std::string>& expected_entries) {
  const CommandResult result = RunCfplan(arguments);
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_THAT(result.err, HasSubstr("cfplan: error: "));
  EXPECT_THAT(result.err, HasSubstr(named));
  EXPECT_THAT(result.err, HasSubstr(problem));
  EXPECT_EQ(dir.Entries(), expected_entries);
}

TEST(CfplanBadMesh, InspectExitsWithBadInputAndWritesNothing) {
  for (const BadMesh& bad : kBadMeshes) {
    SCOPED_TRACE(bad.file);
    TemporaryDirectory dir;
    const std::string mesh = dir.File(bad.file);
    fs::copy_file(Data(std::string("invalid/") + bad.file), mesh);
    ExpectBadInputWritingNothing({"inspect", mesh, "--json", "--out", dir.File("inspect.json")},
                                 mesh, bad.problem, dir, {bad.file});
  }
}

TEST(CfplanBadMesh, IdentifyOnAScenarioWithABadMeshExitsWithBadInputAndWritesNothing) {
  for (const BadMesh& bad : kBadMeshes) {
    for (const char* part : {"moving", "fixed"}) {
      SCOPED_TRACE(std::string(bad.file) + " as the " + part + " part");
      TemporaryDirectory dir;
      fs::copy_file(Data(std::string("invalid/") + bad.file), dir.File(bad.file));
      const std::string good = Data("models/paper/cube.obj");
      const bool moving = std::string(part) == "moving";
      WriteTextFile(dir.File("scenario.yaml"),
                    std::string("moving: {mesh: ") + (moving ? bad.file : good) + "}\n" +
                        "fixed: {mesh: " + (moving ? good : bad.file) + "}\n" +
                        "start: {pose: [0, 0, 100, 1, 0, 0, 0]}\n");
      ExpectBadInputWritingNothing(
          {"identify", dir.File("scenario.yaml"), "--json", "--out", dir.File("identify.json")},
          bad.file, bad.problem, dir, {bad.file, "scenario.yaml"});
    }
  }
}

TEST(CfplanBadMesh, FilesThatAreNotRegularAreRefusedWithoutReading) {
  TemporaryDirectory dir;
  const std::string fifo = dir.File("pipe.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(dir.File("folder.obj"));
  // A FIFO would block and /dev/zero never ends if they were read.
  for (const auto& [path, problem] :
       {std::make_pair(fifo, std::string("not a regular file")),
        std::make_pair(std::string("/dev/zero"), std::string("not a regular file")),
        std::make_pair(dir.File("folder.obj"), std::string("it is a directory"))}) {
    SCOPED_TRACE(path);
    ExpectBadInputWritingNothing({"inspect", path, "--json", "--out", dir.File("inspect.json")},
                                 path, problem, dir, {"folder.obj", "pipe.obj"});
  }
}

}  // namespace
