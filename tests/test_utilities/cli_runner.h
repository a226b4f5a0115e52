#pragma once
// Runs a command (usually the real `cfplan` binary) and captures its stdout, stderr and exit
// code; plus a temporary directory for files the command writes.

#include <string>
#include <vector>

namespace cfplan::testing {

/// What a finished command produced.
struct CommandResult {
  /// Exit status (0-255), or 128 + signal number when killed by a signal.
  int exit_code = -1;
  /// Everything written to stdout.
  std::string out;
  /// Everything written to stderr.
  std::string err;
};

/// Runs `argv[0]` (a path) with arguments `argv[1..]`, stdin closed, and waits for it.
CommandResult RunCommand(const std::vector<std::string>& argv);

/// Runs the cfplan binary (CFPLAN_BINARY) with `arguments`.
CommandResult RunCfplan(const std::vector<std::string>& arguments);

/// A fresh directory under the system's temporary folder, removed with its contents on destruction.
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  /// Absolute path of the directory.
  const std::string& path() const { return path_; }
  /// path() + "/" + name.
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  /// Names of the entries in the directory, sorted.
  std::vector<std::string> Entries() const;

 private:
  std::string path_;
};

/// Writes `contents` to `path` (test setup; not atomic).
void WriteTextFile(const std::string& path, const std::string& contents);
/// The contents of `path`, or "" when it cannot be read.
std::string ReadTextFile(const std::string& path);

}  // namespace cfplan::testing
