#include "cfplan/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "cfplan/core/error.h"
#include "cfplan/core/logging.h"
#include "file_kind.h"
#include "temporary_registry.h"

namespace cfplan {
namespace {

constexpr std::size_t kBufferBytes = 1 << 16;
constexpr const char* kTemporarySuffix = ".tmp.XXXXXX";
constexpr std::size_t kTemporaryExtraBytes = 12;  // "." + ".tmp.XXXXXX"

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

std::size_t NameMax(const std::string& directory) {
  const long limit = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  return limit > 0 ? static_cast<std::size_t>(limit) : 255;
}

// realpath(3) as a string, or "" with errno set.
std::string RealPath(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (resolved == nullptr) return "";
  std::string out(resolved);
  std::free(resolved);
  return out;
}

// Where an output may go: the file replaced (a symbolic link to a regular file resolved) and a
// key that is the same for two paths naming the same file.
struct OutputTarget {
  std::string file;
  std::string key;
};

OutputTarget CheckOutputPath(const std::string& path, const std::string& prefix) {
  CFPLAN_THROW_UNLESS(!path.empty(), prefix, "cannot write a file with an empty path");
  std::string directory, name;
  SplitPath(path, &directory, &name);
  CFPLAN_THROW_UNLESS(!name.empty() && name != "." && name != "..", prefix, "cannot write '", path,
                      "': not a file name");
  const std::size_t given_name_max = NameMax(directory);
  CFPLAN_THROW_UNLESS(name.size() <= given_name_max, prefix, "cannot write '", path,
                      "': the file name is ", name.size(), " bytes long, more than the ",
                      given_name_max, " the file system allows");
  OutputTarget target{path, ""};
  struct stat info;
  if (::lstat(path.c_str(), &info) == 0) {
    if (S_ISLNK(info.st_mode)) {
      const std::string resolved = RealPath(path);
      CFPLAN_THROW_UNLESS(!resolved.empty(), prefix, "cannot write '", path,
                          "': a symbolic link that leads nowhere (", SystemError(errno),
                          "); cfplan writes only regular files");
      CFPLAN_THROW_UNLESS(::stat(resolved.c_str(), &info) == 0 && S_ISREG(info.st_mode), prefix,
                          "cannot write '", path, "': a symbolic link to '", resolved, "', ",
                          internal::FileKindName(info.st_mode),
                          "; cfplan writes only regular files");
      target.file = resolved;
      SplitPath(resolved, &directory, &name);
    }
    CFPLAN_THROW_UNLESS(S_ISREG(info.st_mode), prefix, "cannot write '", path, "': it is ",
                        internal::FileKindName(info.st_mode), "; cfplan writes only regular files");
  } else {
    const int error = errno;
    CFPLAN_THROW_UNLESS(error == ENOENT, prefix, "cannot write '", path, "': ", SystemError(error));
    struct stat directory_info;
    CFPLAN_THROW_UNLESS(::stat(directory.c_str(), &directory_info) == 0, prefix, "cannot write '",
                        path, "': directory '", directory, "': ", SystemError(errno));
    CFPLAN_THROW_UNLESS(S_ISDIR(directory_info.st_mode), prefix, "cannot write '", path, "': '",
                        directory, "' is not a directory");
  }
  const std::string real_directory = RealPath(directory);
  target.key = (real_directory.empty() ? directory : real_directory) + "/" + name;
  return target;
}

}  // namespace

StagedFile::StagedFile(std::string path, std::string what, std::string target,
                       std::string temporary, int fd, int registry_slot)
    : path_(std::move(path)), what_(std::move(what)), target_(std::move(target)),
      temporary_(std::move(temporary)), fd_(fd), registry_slot_(registry_slot) {
  buffer_.reserve(kBufferBytes);
}

StagedFile::~StagedFile() { Discard(); }

std::string StagedFile::Prefix() const {
  return internal::StrCat(what_.empty() ? "" : what_ + ": ", "cannot write '", path_, "': ");
}

void StagedFile::Write(std::string_view bytes) {
  CFPLAN_DEMAND(fd_ >= 0, "write to a finished output file");
  if (buffer_.size() + bytes.size() > kBufferBytes) Flush();
  if (bytes.size() >= kBufferBytes) {
    WriteAll(bytes);
  } else {
    buffer_.append(bytes.data(), bytes.size());
  }
}

void StagedFile::Flush() {
  WriteAll(buffer_);
  buffer_.clear();
}

void StagedFile::WriteAll(std::string_view bytes) {
  const char* data = bytes.data();
  std::size_t remaining = bytes.size();
  while (remaining > 0) {
    const ssize_t written = ::write(fd_, data, remaining);
    if (written < 0 && errno == EINTR) continue;
    CFPLAN_THROW_UNLESS(written > 0, Prefix(), SystemError(written < 0 ? errno : EIO));
    data += written;
    remaining -= static_cast<std::size_t>(written);
  }
}

void StagedFile::Finish() {
  Flush();
  CFPLAN_THROW_UNLESS(::fsync(fd_) == 0, Prefix(), "fsync: ", SystemError(errno));
  const int result = ::close(fd_);
  fd_ = -1;
  CFPLAN_THROW_UNLESS(result == 0, Prefix(), "close: ", SystemError(errno));
}

void StagedFile::Discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!renamed_ && !temporary_.empty()) ::unlink(temporary_.c_str());
  internal::UnregisterTemporary(registry_slot_);
  registry_slot_ = -1;
  temporary_.clear();
}

OutputTransaction::OutputTransaction() = default;

OutputTransaction::~OutputTransaction() = default;  // each StagedFile removes its temporary

StagedFile& OutputTransaction::Stage(const std::string& path, const std::string& what) {
  CFPLAN_DEMAND(!committed_, "stage after commit");
  const std::string prefix = what.empty() ? "" : what + ": ";
  const OutputTarget target = CheckOutputPath(path, prefix);
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    CFPLAN_THROW_UNLESS(keys_[i] != target.key, prefix, "cannot write '", path,
                        "': the same file is already an output of this command (",
                        files_[i]->what_.empty() ? files_[i]->path_ : files_[i]->what_, ")");
  }
  std::string directory, name;
  SplitPath(target.file, &directory, &name);
  const std::size_t name_max = NameMax(directory);
  const std::size_t kept =
      std::min(name.size(), name_max - std::min(name_max, kTemporaryExtraBytes));
  std::string pattern = directory + "/." + name.substr(0, kept) + kTemporarySuffix;
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  const int fd = ::mkostemp(buffer.data(), O_CLOEXEC);
  CFPLAN_THROW_UNLESS(fd >= 0, prefix, "cannot write '", path, "': ", SystemError(errno));
  const std::string temporary(buffer.data());
  const int slot = internal::RegisterTemporary(temporary.c_str());
  files_.push_back(
      std::unique_ptr<StagedFile>(new StagedFile(path, what, target.file, temporary, fd, slot)));
  keys_.push_back(target.key);
  // mkstemp creates the file with mode 0600; give it the usual mode for new files.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  return *files_.back();
}

void OutputTransaction::Commit() {
  CFPLAN_DEMAND(!committed_, "commit twice");
  for (const auto& file : files_) file->Finish();
  // Nothing may have turned an output into something else in the meantime.
  for (const auto& file : files_) {
    struct stat info;
    if (::lstat(file->target_.c_str(), &info) == 0) {
      CFPLAN_THROW_UNLESS(S_ISREG(info.st_mode), file->Prefix(), "it became ",
                          internal::FileKindName(info.st_mode), " while cfplan was writing");
    }
  }
  std::vector<std::string> directories;
  for (const auto& file : files_) {
    CFPLAN_THROW_UNLESS(::rename(file->temporary_.c_str(), file->target_.c_str()) == 0,
                        file->Prefix(), "rename: ", SystemError(errno));
    file->renamed_ = true;
    file->Discard();
    std::string directory, name;
    SplitPath(file->target_, &directory, &name);
    if (std::find(directories.begin(), directories.end(), directory) == directories.end()) {
      directories.push_back(directory);
    }
    Logger().debug("wrote {}", file->path_);
  }
  // Make the renames durable; failure to sync a directory does not undo the writes.
  for (const std::string& directory : directories) {
    const int directory_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory_fd >= 0) {
      ::fsync(directory_fd);
      ::close(directory_fd);
    }
  }
  committed_ = true;
}

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  OutputTransaction transaction;
  transaction.Stage(path, "").Write(contents);
  transaction.Commit();
}

}  // namespace cfplan
