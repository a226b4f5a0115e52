#pragma once
// What a path that is not a regular file is, for messages ("a directory", "a FIFO", ...): one
// wording for the input and the output side.

#include <sys/stat.h>

namespace cfplan::internal {

inline const char* FileKindName(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace cfplan::internal
