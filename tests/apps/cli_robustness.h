#pragma once
// Helpers of the end-to-end robustness tests (issue 13): running the real `cfplan` binary under
// a memory limit or interrupting it with a signal, and checking that a directory holds no
// temporary files.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "test_utilities/cli_runner.h"
#include "test_utilities/sanitizer.h"

namespace cfplan::testing {

/// Runs cfplan with `arguments` under `ulimit -v kib` (address space in KiB), through /bin/sh.
inline CommandResult RunCfplanWithMemoryLimit(long kib, const std::vector<std::string>& arguments) {
  std::vector<std::string> argv = {"/bin/sh", "-c",
                                   "ulimit -v " + std::to_string(kib) + " && exec \"$0\" \"$@\"",
                                   CFPLAN_BINARY};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return RunCommand(argv);
}

/// Starts cfplan with `arguments` (stdout and stderr to /dev/null, SIGINT and SIGTERM at their
/// defaults), waits until `ready()` (polled every 10 ms, at most `timeout`), sends `signal_number`
/// and waits for the process. @returns its wait status, or -1 when it was not ready in time (it is
/// then killed).
inline int RunCfplanAndSignal(const std::vector<std::string>& arguments,
                              const std::function<bool()>& ready, int signal_number,
                              std::chrono::seconds timeout = std::chrono::seconds(60)) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    std::vector<std::string> argv = {CFPLAN_BINARY};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool was_ready = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if ((was_ready = ready())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, was_ready ? signal_number : SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return was_ready ? status : -1;
}

/// Entries of `directory` whose name contains ".tmp." (cfplan's temporaries).
inline std::vector<std::string> Temporaries(const TemporaryDirectory& directory) {
  std::vector<std::string> found;
  for (const std::string& name : directory.Entries()) {
    if (name.find(".tmp.") != std::string::npos) found.push_back(name);
  }
  return found;
}

}  // namespace cfplan::testing
