#include "cfplan/core/atomic_file.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

}  // namespace
}  // namespace cfplan
