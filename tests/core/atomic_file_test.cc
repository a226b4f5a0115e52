#include "cfplan/core/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_utilities/cli_runner.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using cfplan::testing::ReadTextFile;
using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;

TEST(WriteFileAtomically, WritesContentsAndLeavesNoTemporaryFile) {
  TemporaryDirectory dir;
  const std::string path = dir.File("out.json");
  WriteFileAtomically(path, "{\"a\": 1}\n");
  EXPECT_EQ(ReadTextFile(path), "{\"a\": 1}\n");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.json"});
}

TEST(WriteFileAtomically, ReplacesAnExistingFile) {
  TemporaryDirectory dir;
  const std::string path = dir.File("out.txt");
  WriteTextFile(path, "old contents that are longer than the new ones");
  WriteFileAtomically(path, "new");
  EXPECT_EQ(ReadTextFile(path), "new");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, WritesEmptyAndBinaryContents) {
  TemporaryDirectory dir;
  WriteFileAtomically(dir.File("empty"), "");
  EXPECT_EQ(ReadTextFile(dir.File("empty")), "");
  const std::string binary("a\0b\xff", 4);
  WriteFileAtomically(dir.File("binary"), binary);
  EXPECT_EQ(ReadTextFile(dir.File("binary")), binary);
}

TEST(WriteFileAtomically, GivesTheUsualPermissions) {
  TemporaryDirectory dir;
  const std::string path = dir.File("mode");
  WriteFileAtomically(path, "x");
  struct stat info;
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  // Readable by the owner and not the 0600 of a bare mkstemp file unless the umask says so.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask);
}

TEST(WriteFileAtomically, MissingDirectoryThrowsNamingThePathAndLeavesNothing) {
  TemporaryDirectory dir;
  const std::string path = dir.File("missing/out.json");
  CFPLAN_EXPECT_THROWS_MESSAGE(WriteFileAtomically(path, "x"), path);
  EXPECT_TRUE(dir.Entries().empty());
}

TEST(WriteFileAtomically, DirectoryAsTargetThrowsAndKeepsIt) {
  TemporaryDirectory dir;
  ASSERT_EQ(::mkdir(dir.File("sub").c_str(), 0755), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(WriteFileAtomically(dir.File("sub"), "x"), "is a directory");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"sub"});
}

TEST(WriteFileAtomically, UnwritableDirectoryThrowsAndKeepsTheOldFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  TemporaryDirectory dir;
  const std::string path = dir.File("out.txt");
  WriteTextFile(path, "old");
  ASSERT_EQ(::chmod(dir.path().c_str(), 0555), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(WriteFileAtomically(path, "new"), path);
  ::chmod(dir.path().c_str(), 0755);
  EXPECT_EQ(ReadTextFile(path), "old");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, FailedWriteRemovesTheTemporaryFileAndKeepsTheOldFile) {
  TemporaryDirectory dir;
  const std::string path = dir.File("out.txt");
  WriteTextFile(path, "old");
  // In a child limited to 8-byte files, a longer write fails part-way (EFBIG).
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit = {8, 8};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 1;
    try {
      WriteFileAtomically(path, std::string(100, 'x'));
    } catch (const InputError& e) {
      code = std::string(e.what()).find(path) != std::string::npos ? 0 : 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no InputError, 2: message does not name the path";
  EXPECT_EQ(ReadTextFile(path), "old");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, EmptyPathThrows) {
  CFPLAN_EXPECT_THROWS_MESSAGE(WriteFileAtomically("", "x"), "empty path");
}

TEST(OutputTransaction, WritesEveryFileOnlyAtCommit) {
  TemporaryDirectory dir;
  WriteTextFile(dir.File("b.txt"), "old b");
  {
    OutputTransaction outputs;
    outputs.Stage(dir.File("a.txt"), "--a").Write("new a");
    StagedFile& b = outputs.Stage(dir.File("b.txt"), "--b");
    b.Write("new ");
    b.Write(std::string(200000, 'b'));  // more than the buffer
    // Before the commit: the old file, and one temporary per output.
    EXPECT_EQ(ReadTextFile(dir.File("b.txt")), "old b");
    EXPECT_EQ(dir.Entries().size(), 3u);
    outputs.Commit();
    EXPECT_TRUE(outputs.committed());
  }
  EXPECT_EQ(ReadTextFile(dir.File("a.txt")), "new a");
  EXPECT_EQ(ReadTextFile(dir.File("b.txt")), "new " + std::string(200000, 'b'));
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(OutputTransaction, WithoutCommitNothingIsWritten) {
  TemporaryDirectory dir;
  WriteTextFile(dir.File("b.txt"), "old b");
  {
    OutputTransaction outputs;
    outputs.Stage(dir.File("a.txt"), "--a").Write("new a");
    outputs.Stage(dir.File("b.txt"), "--b").Write("new b");
  }  // an exception or an early return
  EXPECT_EQ(ReadTextFile(dir.File("b.txt")), "old b");
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{"b.txt"});
}

TEST(OutputTransaction, ABadSecondOutputFailsBeforeAnythingIsWritten) {
  TemporaryDirectory dir;
  OutputTransaction outputs;
  outputs.Stage(dir.File("good.json"), "--out");
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.File("missing/bad.wrl"), "--vrml"),
                               "--vrml: cannot write '" + dir.File("missing/bad.wrl") +
                                   "': directory '" + dir.File("missing") + "'");
}

TEST(OutputTransaction, RefusesDevicesFifosAndLinksToThem) {
  TemporaryDirectory dir;
  OutputTransaction outputs;
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage("/dev/null", "--out"),
                               "--out: cannot write '/dev/null': it is a character device");
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0644), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.File("fifo"), "--out"), "it is a FIFO");
  ASSERT_EQ(::symlink("/dev/null", dir.File("null-link").c_str()), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.File("null-link"), "--out"),
                               "a symbolic link to '/dev/null', a character device");
  ASSERT_EQ(::symlink("nowhere", dir.File("dangling").c_str()), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.File("dangling"), "--out"),
                               "a symbolic link that leads nowhere");
  struct stat info;
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"dangling", "fifo", "null-link"}));
}

TEST(OutputTransaction, FollowsASymbolicLinkToARegularFile) {
  TemporaryDirectory dir;
  ASSERT_EQ(::mkdir(dir.File("real").c_str(), 0755), 0);
  WriteTextFile(dir.File("real/target.json"), "old");
  ASSERT_EQ(::symlink("real/target.json", dir.File("link.json").c_str()), 0);
  WriteFileAtomically(dir.File("link.json"), "new");
  struct stat info;
  ASSERT_EQ(::lstat(dir.File("link.json").c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));  // the link stays a link
  EXPECT_EQ(ReadTextFile(dir.File("real/target.json")), "new");
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"link.json", "real"}));
}

TEST(OutputTransaction, RefusesTheSameFileTwice) {
  TemporaryDirectory dir;
  ASSERT_EQ(::symlink("a.json", dir.File("b.json").c_str()), 0);
  WriteTextFile(dir.File("a.json"), "a");
  OutputTransaction outputs;
  outputs.Stage(dir.File("a.json"), "--out");
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.path() + "/./a.json", "--vrml"),
                               "the same file is already an output of this command (--out)");
  CFPLAN_EXPECT_THROWS_MESSAGE(outputs.Stage(dir.File("b.json"), "--dot"), "(--out)");
}

TEST(OutputTransaction, TemporaryOfTheLongestFileNameFitsNameMax) {
  TemporaryDirectory dir;
  const std::string name(255, 'n');
  OutputTransaction outputs;
  outputs.Stage(dir.File(name), "--out").Write("x");
  for (const std::string& entry : dir.Entries()) EXPECT_LE(entry.size(), 255u);
  outputs.Commit();
  EXPECT_EQ(dir.Entries(), std::vector<std::string>{name});
  CFPLAN_EXPECT_THROWS_MESSAGE(WriteFileAtomically(dir.File(name + "n"), "x"),
                               "the file name is 256 bytes long, more than the 255");
}

TEST(OutputTransaction, FatalSignalRemovesTheTemporaries) {
  TemporaryDirectory dir;
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGABRT}) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::signal(signal_number, SIG_DFL);
      RemoveOutputTemporariesOnSignals();
      OutputTransaction outputs;
      outputs.Stage(dir.File("a.json"), "--out").Write("a");
      outputs.Stage(dir.File("b.wrl"), "--vrml").Write("b");
      ::raise(signal_number);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << signal_number;
    EXPECT_EQ(WTERMSIG(status), signal_number);  // the signal still ends the process
    EXPECT_TRUE(dir.Entries().empty()) << signal_number;
  }
}

TEST(OutputTransaction, IgnoredSignalStaysIgnored) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGHUP, SIG_IGN);  // as under nohup
    RemoveOutputTemporariesOnSignals();
    ::raise(SIGHUP);
    ::_exit(7);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
}

}  // namespace
}  // namespace cfplan
