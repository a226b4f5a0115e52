#include "cfplan/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "cfplan/core/error.h"
#include "file_kind.h"

namespace cfplan {
namespace {

void CheckStat(const struct stat& info, const std::string& path, std::uint64_t max_bytes,
               std::string_view what) {
  CFPLAN_THROW_UNLESS(S_ISREG(info.st_mode), "cannot read ", what, " '", path, "': it is ",
                      internal::FileKindName(info.st_mode), ", not a regular file");
  const auto size = static_cast<std::uint64_t>(info.st_size);
  CFPLAN_THROW_UNLESS(size <= max_bytes, "cannot read ", what, " '", path, "': ", size,
                      " bytes is more than the limit of ", max_bytes,
                      " bytes (max_file_bytes; cfplan --max-file-size)");
}

// Closes a descriptor on scope exit.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::uint64_t CheckInputFile(const std::string& path, std::uint64_t max_bytes,
                             std::string_view what) {
  struct stat info;
  CFPLAN_THROW_UNLESS(::stat(path.c_str(), &info) == 0, "cannot read ", what, " '", path,
                      "': ", std::strerror(errno));
  CheckStat(info, path, max_bytes, what);
  return static_cast<std::uint64_t>(info.st_size);
}

std::string ReadInputFile(const std::string& path, std::uint64_t max_bytes, std::string_view what) {
  CheckInputFile(path, max_bytes, what);
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  CFPLAN_THROW_UNLESS(file.fd >= 0, "cannot read ", what, " '", path, "': ", std::strerror(errno));
  struct stat info;
  CFPLAN_THROW_UNLESS(::fstat(file.fd, &info) == 0, "cannot read ", what, " '", path,
                      "': ", std::strerror(errno));
  CheckStat(info, path, max_bytes, what);  // the file opened is the one checked
  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(file.fd, buffer, sizeof(buffer));
    if (got < 0 && errno == EINTR) continue;
    CFPLAN_THROW_UNLESS(got >= 0, "cannot read ", what, " '", path, "': ", std::strerror(errno));
    if (got == 0) break;
    CFPLAN_THROW_UNLESS(text.size() + static_cast<std::size_t>(got) <= max_bytes, "cannot read ",
                        what, " '", path, "': more than the limit of ", max_bytes,
                        " bytes (max_file_bytes; cfplan --max-file-size)");
    text.append(buffer, static_cast<std::size_t>(got));
  }
  return text;
}

}  // namespace cfplan
