#include "cfplan/core/input_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "test_utilities/cli_runner.h"
#include "test_utilities/expect.h"

namespace cfplan {
namespace {

using cfplan::testing::TemporaryDirectory;
using cfplan::testing::WriteTextFile;

TEST(ReadInputFile, ReadsARegularFileWithinTheLimit) {
  TemporaryDirectory dir;
  WriteTextFile(dir.File("a.yaml"), "abc\n");
  EXPECT_EQ(ReadInputFile(dir.File("a.yaml"), 4, "scenario file"), "abc\n");
  EXPECT_EQ(CheckInputFile(dir.File("a.yaml"), 4, "scenario file"), 4u);
  ASSERT_EQ(::symlink("a.yaml", dir.File("link.yaml").c_str()), 0);
  EXPECT_EQ(ReadInputFile(dir.File("link.yaml"), 4, "scenario file"), "abc\n");
}

TEST(ReadInputFile, RefusesAFileOverTheLimitNamingItAndTheLimit) {
  TemporaryDirectory dir;
  WriteTextFile(dir.File("a.yaml"), "abcde");
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile(dir.File("a.yaml"), 4, "scenario file"),
                               "cannot read scenario file '" + dir.File("a.yaml") +
                                   "': 5 bytes is more than the limit of 4 bytes");
  CFPLAN_EXPECT_THROWS_MESSAGE(CheckInputFile(dir.File("a.yaml"), 4, "moving.mesh"),
                               "--max-file-size");
}

TEST(ReadInputFile, RefusesDevicesDirectoriesAndFifosWithoutBlocking) {
  TemporaryDirectory dir;
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile("/dev/zero", 1 << 20, "scenario file"),
                               "cannot read scenario file '/dev/zero': it is a character device");
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile(dir.path(), 1 << 20, "scenario file"),
                               "it is a directory");
  ASSERT_EQ(::mkfifo(dir.File("fifo").c_str(), 0644), 0);
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile(dir.File("fifo"), 1 << 20, "scenario file"),
                               "it is a FIFO");
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile(dir.File("absent"), 1 << 20, "scenario file"),
                               "No such file or directory");
}

TEST(ReadInputFile, ReadsAtMostTheLimitFromFilesThatMisreportTheirSize) {
  // procfs files report size 0 and have more: the read stops past the limit.
  CFPLAN_EXPECT_THROWS_MESSAGE(ReadInputFile("/proc/self/maps", 16, "scenario file"),
                               "more than the limit of 16 bytes");
}

}  // namespace
}  // namespace cfplan
