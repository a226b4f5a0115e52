// End-to-end tests of the outputs of the `cfplan` binary (issue 13, rows 9, 14, 15, 17, 18): all
// of a command's files or none, only regular files written, no temporary left by a failure or a
// signal, temporaries that fit NAME_MAX, valid JSON whatever the bytes of a path.

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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
using cfplan::testing::Temporaries;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;
using ::testing::HasSubstr;

std::string Data(const std::string& relative) {
  return (fs::path(CFPLAN_DATA_DIR) / relative).string();
}
const std::string kCubeOnL = Data("scenarios/cube_on_l.yaml");

// Row 9: a path with a byte that is not UTF-8 still gives valid JSON (the byte replaced).
TEST(CfplanOutput, PathsThatAreNotUtf8StillGiveValidJson) {
  TemporaryDirectory dir;
  const std::string folder = dir.File("d\xff\xfe");
  ASSERT_TRUE(fs::create_directory(folder));
  const std::string scenario = folder + "/s\xc3.yaml";
  WriteTextFile(scenario, "moving: {mesh: " + Data("models/paper/cube.obj") +
                              "}\nfixed: {mesh: " + Data("models/paper/l_shape.obj") +
                              "}\nstart: {pose: [50, 40, 30, 1, 0, 0, 0]}\n");
  const std::string out = folder + "/o\xff.json";
  const CommandResult identify = RunCfplan({"identify", scenario, "--json", "--out", out});
  ASSERT_EQ(identify.exit_code, 0) << identify.err;
  const nlohmann::json printed = nlohmann::json::parse(identify.out);
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(out)), printed);
  EXPECT_THAT(printed["scenario"].get<std::string>(), HasSubstr("d\xef\xbf\xbd\xef\xbf\xbd"));
  EXPECT_EQ(printed["cf"], "A.f0-B.f4");
  // A mesh path (inspect) and the other JSON writers.
  const std::string mesh = folder + "/cube\xff.obj";
  fs::copy_file(Data("models/paper/cube.obj"), mesh);
  const CommandResult inspect = RunCfplan({"inspect", mesh, "--json"});
  ASSERT_EQ(inspect.exit_code, 0) << inspect.err;
  EXPECT_THAT(nlohmann::json::parse(inspect.out)["mesh"].get<std::string>(),
              HasSubstr("cube\xef\xbf\xbd"));
  const CommandResult graph = RunCfplan({"graph", scenario, "--max-nodes", "2", "--goal-pose",
                                         "30,40,30,1,0,0,0", "--json", "--quiet"});
  ASSERT_EQ(graph.exit_code, 0) << graph.err;
  EXPECT_EQ(nlohmann::json::parse(graph.out)["nodes"].size(), 2u);
  const CommandResult plan =
      RunCfplan({"plan", scenario, "--goal-pose", "30,40,30,1,0,0,0", "--max-nodes", "12", "--out",
                 folder + "/p.json", "--quiet"});
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(folder + "/p.json"))["status"], "ok");
}

// Row 14: outputs onto non-regular files are refused; /dev/null is never replaced; a symbolic
// link to a regular file is followed (the file is replaced, the link stays).
TEST(CfplanOutput, OnlyRegularFilesAreWritten) {
  TemporaryDirectory dir;
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0644), 0);
  ASSERT_EQ(::symlink("/dev/null", dir.File("null-link").c_str()), 0);
  ASSERT_EQ(::symlink("absent.json", dir.File("dangling").c_str()), 0);
  ASSERT_EQ(::mkdir(dir.File("sub").c_str(), 0755), 0);
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"/dev/null", "it is a character device"},
      {dir.File("fifo"), "it is a FIFO"},
      {dir.File("null-link"), "a symbolic link to '/dev/null', a character device"},
      {dir.File("dangling"), "a symbolic link that leads nowhere"},
      {dir.File("sub"), "it is a directory"},
  };
  for (const auto& [path, reason] : refused) {
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"identify", kCubeOnL, "--out", path},
          {"sample", kCubeOnL, "-n", "2", "--out", dir.File("s.json"), "--vrml", path},
          {"graph", kCubeOnL, "--max-nodes", "2", "--dot", path}}) {
      const CommandResult result = RunCfplan(command);
      EXPECT_EQ(result.exit_code, 2) << path;
      EXPECT_THAT(result.err, HasSubstr("cannot write '" + path + "': " + reason));
      EXPECT_THAT(result.err, HasSubstr(command[command.size() - 2] + ": "));
    }
  }
  struct stat info;
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  ASSERT_EQ(::lstat(dir.File("fifo").c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"dangling", "fifo", "null-link", "sub"}));

  WriteTextFile(dir.File("sub/real.json"), "old");
  ASSERT_EQ(::symlink("sub/real.json", dir.File("link.json").c_str()), 0);
  const CommandResult linked = RunCfplan({"identify", kCubeOnL, "--out", dir.File("link.json")});
  ASSERT_EQ(linked.exit_code, 0) << linked.err;
  ASSERT_EQ(::lstat(dir.File("link.json").c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(dir.File("sub/real.json")))["cf"], "A.f0-B.f4");
  EXPECT_TRUE(Temporaries(dir).empty());
}

// Row 15: all of a command's files or none: one bad output path fails the command before its
// work, and the good ones are not written.
TEST(CfplanOutput, AllOfACommandsFilesOrNone) {
  TemporaryDirectory dir;
  const std::string missing = dir.File("missing-dir");
  const std::vector<std::vector<std::string>> commands = {
      {"graph", kCubeOnL, "--max-nodes", "3", "--dot", dir.File("ok.dot"), "--graphml",
       dir.File("ok.graphml"), "--out", missing + "/g.json"},
      {"graph", kCubeOnL, "--max-nodes", "3", "--dot", missing + "/g.dot", "--graphml",
       dir.File("ok.graphml"), "--out", dir.File("g.json")},
      {"sample", kCubeOnL, "-n", "5", "--out", dir.File("s.json"), "--vrml", missing + "/s.wrl"},
      {"plan", kCubeOnL, "--max-nodes", "12", "--out", dir.File("p.json"), "--vrml",
       missing + "/p.wrl"},
      {"sample", kCubeOnL, "-n", "5", "--out", dir.File("same.json"), "--vrml",
       dir.File("same.json")},
  };
  for (const std::vector<std::string>& command : commands) {
    const CommandResult result = RunCfplan(command);
    EXPECT_EQ(result.exit_code, 2) << ::testing::PrintToString(command);
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: --"));
    EXPECT_TRUE(dir.Entries().empty()) << ::testing::PrintToString(dir.Entries());
  }
  EXPECT_THAT(RunCfplan(commands[0]).err,
              HasSubstr("--out: cannot write '" + missing + "/g.json': directory '" + missing));
  EXPECT_THAT(RunCfplan(commands.back()).err,
              HasSubstr("--vrml: cannot write '" + dir.File("same.json") +
                        "': the same file is already an output of this command (--out)"));
  // No solution (exit 3) writes none of the files either.
  const CommandResult no_plan = RunCfplan({"plan", kCubeOnL, "--max-nodes", "1", "--out",
                                           dir.File("p.json"), "--vrml", dir.File("p.wrl")});
  EXPECT_EQ(no_plan.exit_code, 3);
  EXPECT_TRUE(dir.Entries().empty());
  // All good: every file.
  const CommandResult good =
      RunCfplan({"graph", kCubeOnL, "--max-nodes", "3", "--dot", dir.File("g.dot"), "--graphml",
                 dir.File("g.graphml"), "--out", dir.File("g.json"), "--quiet"});
  ASSERT_EQ(good.exit_code, 0) << good.err;
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"g.dot", "g.graphml", "g.json"}));
}

// Row 17: SIGINT or SIGTERM while `sample` writes removes its temporaries; the signal still ends
// the process.
TEST(CfplanOutput, SignalWhileWritingRemovesTheTemporaries) {
  for (int signal_number : {SIGINT, SIGTERM}) {
    TemporaryDirectory dir;
    ASSERT_TRUE(fs::create_directory(dir.File("d")));
    const std::string folder = dir.File("d");
    // Ready once samples stream into the JSON temporary (its first 64 KiB were flushed).
    const auto writing = [&] {
      for (const auto& entry : fs::directory_iterator(folder)) {
        std::error_code error;
        const std::string name = entry.path().filename().string();
        if (name.rfind(".s.json.tmp.", 0) == 0 && fs::file_size(entry.path(), error) > 0) {
          return true;
        }
      }
      return false;
    };
    const int status =
        testing::RunCfplanAndSignal({"sample", kCubeOnL, "-n", "1000000", "--out",
                                     folder + "/s.json", "--vrml", folder + "/s.wrl", "--quiet"},
                                    writing, signal_number);
    ASSERT_NE(status, -1) << "sample never started writing";
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_TRUE(fs::is_empty(folder)) << signal_number;
  }
}

// Row 18: a file name of NAME_MAX bytes is written (the temporary's name is shortened to fit); a
// longer one is refused naming the option.
TEST(CfplanOutput, LongestFileNameIsWrittenAndLongerIsRefused) {
  TemporaryDirectory dir;
  const std::string name = std::string(250, 'a') + ".json";  // 255 bytes
  const CommandResult result = RunCfplan({"identify", kCubeOnL, "--out", dir.File(name)});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{name});
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(dir.File(name)))["cf"], "A.f0-B.f4");
  const CommandResult sample =
      RunCfplan({"sample", kCubeOnL, "-n", "3", "--out", dir.File(std::string(250, 's') + ".json"),
                 "--vrml", dir.File(std::string(251, 's') + ".wrl"), "--quiet"});
  ASSERT_EQ(sample.exit_code, 0) << sample.err;
  EXPECT_EQ(dir.Entries().size(), 3u);
  const std::string longer = dir.File(std::string(251, 'b') + ".json");  // 256 bytes
  const CommandResult refused = RunCfplan({"identify", kCubeOnL, "--out", longer});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("--out: cannot write '" + longer +
                                     "': the file name is 256 bytes long, more than the 255"));
  EXPECT_EQ(dir.Entries().size(), 3u);
  EXPECT_TRUE(Temporaries(dir).empty());
}

// A report that cannot reach stdout (a full disk) is an error, not a silent success.
TEST(CfplanOutput, StdoutThatCannotBeWrittenIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const char* json : {"", "--json"}) {
    const CommandResult result =
        testing::RunCommand({"/bin/sh", "-c", "exec \"$0\" identify \"$1\" $2 > /dev/full",
                             CFPLAN_BINARY, kCubeOnL, json});
    EXPECT_EQ(result.exit_code, 2) << json;
    EXPECT_THAT(result.err, HasSubstr("cfplan: error: cannot write to standard output: No space"));
  }
}

}  // namespace
}  // namespace cfplan
