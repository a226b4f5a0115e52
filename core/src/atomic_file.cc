#include "cfplan/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"

namespace cfplan {
namespace {

std::string SystemError(int error_number) { return std::strerror(error_number); }

// Splits `path` into its directory ("." when none) and file name.
void SplitPath(const std::string& path, std::string* directory, std::string* name) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) {
    *directory = ".";
    *name = path;
  } else {
    *directory = slash == 0 ? "/" : path.substr(0, slash);
    *name = path.substr(slash + 1);
  }
}

// Removes the temporary file unless released; closes its descriptor.
class TemporaryFile {
 public:
  TemporaryFile(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  ~TemporaryFile() {
    Close();
    if (!released_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  // Closes the descriptor; returns 0 or the errno of a failed close.
  int Close() {
    if (fd_ < 0) return 0;
    const int result = ::close(fd_);
    fd_ = -1;
    return result == 0 ? 0 : errno;
  }
  void Release() { released_ = true; }

 private:
  int fd_;
  std::string path_;
  bool released_ = false;
};

}  // namespace

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  CFPLAN_THROW_UNLESS(!path.empty(), "cannot write a file with an empty path");
  std::string directory, name;
  SplitPath(path, &directory, &name);
  CFPLAN_THROW_UNLESS(!name.empty() && name != "." && name != "..", "cannot write '", path,
                      "': not a file name");
  struct stat info;
  if (::stat(path.c_str(), &info) == 0) {
    CFPLAN_THROW_UNLESS(!S_ISDIR(info.st_mode), "cannot write '", path, "': it is a directory");
  }

  std::string pattern = directory + "/." + name + ".tmp.XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  CFPLAN_THROW_UNLESS(fd >= 0, "cannot write '", path, "': ", SystemError(errno));
  TemporaryFile temporary(fd, std::string(buffer.data()));
  // mkstemp creates the file with mode 0600; give it the usual mode for new files.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);

  const char* data = contents.data();
  std::size_t remaining = contents.size();
  while (remaining > 0) {
    const ssize_t written = ::write(fd, data, remaining);
    if (written < 0 && errno == EINTR) continue;
    CFPLAN_THROW_UNLESS(written > 0, "cannot write '", path, "': ", SystemError(errno));
    data += written;
    remaining -= static_cast<std::size_t>(written);
  }
  CFPLAN_THROW_UNLESS(::fsync(fd) == 0, "cannot write '", path, "': fsync: ", SystemError(errno));
  const int close_error = temporary.Close();
  CFPLAN_THROW_UNLESS(close_error == 0, "cannot write '", path, "': ", SystemError(close_error));
  CFPLAN_THROW_UNLESS(::rename(temporary.path().c_str(), path.c_str()) == 0, "cannot write '",
                      path, "': rename: ", SystemError(errno));
  temporary.Release();

  // Make the rename itself durable; failure to sync the directory does not undo the write.
  const int directory_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (directory_fd >= 0) {
    ::fsync(directory_fd);
    ::close(directory_fd);
  }
  Logger().debug("wrote {} ({} bytes)", path, contents.size());
}

}  // namespace cfplan
