#pragma once
// Self-registering commands of the `cfplan` tool. Each command lives in its own file
// `apps/command_<name>.cc` (a sub-benchmark of `cfplan bench` in `apps/bench_<name>.cc`) and
// registers itself with CFPLAN_REGISTER_COMMAND; adding a command means adding a file.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace cfplan::app {

/// Exit codes of the tool (documented in `cfplan --help` and apps/README.md).
enum ExitCode : int {
  kExitSuccess = 0,        ///< the command did what was asked
  kExitInternalError = 1,  ///< a bug or an unexpected system failure
  kExitBadInput = 2,       ///< bad input: a file, value or option (InputError, parse error)
  kExitNoSolution = 3,     ///< no solution within the budget (no sample, no plan, out of memory)
};

/// Options every command takes: `--seed`, `--max-file-size`, `-v/--verbose`, `--quiet`.
struct CommonOptions {
  /// Seed of the command's RandomGenerator (logged at debug level).
  std::uint64_t seed = 0;
  /// `--max-file-size`: the size limit of every input file [bytes]; unset: the defaults
  /// (kDefaultMaxScenarioFileBytes for scenarios, ImportOptions::max_file_bytes for meshes).
  std::optional<std::uint64_t> max_file_bytes;
  /// Number of `-v`: 1 debug, 2 trace.
  int verbosity = 0;
  /// Only errors on stderr, no progress bar.
  bool quiet = false;
};

/// One command (or sub-benchmark) of the tool.
class Command {
 public:
  virtual ~Command() = default;
  /// Adds the command's own arguments and options to `app` (the common ones are added for it).
  virtual void Configure(CLI::App& app) = 0;
  /// Runs the command after a successful parse.
  /// @returns an ExitCode. @throws InputError for bad input (the tool maps it to exit code 2).
  virtual int Run(const CommonOptions& common) = 0;
};

/// A registered command.
struct CommandInfo {
  /// Space-separated path: "identify", or "bench core" for a sub-command of the group "bench".
  std::string path;
  /// One-line description shown in --help.
  std::string description;
  /// Makes the command; empty for a group, which only holds sub-commands.
  std::function<std::unique_ptr<Command>()> make;
};

/// Registers a command or group; returns true (for static registration).
bool RegisterCommand(CommandInfo info);

/// Every registered command and group, sorted by path (groups before their sub-commands).
std::vector<CommandInfo> RegisteredCommands();

}  // namespace cfplan::app

#define CFPLAN_COMMAND_CONCAT_INNER(a, b) a##b
#define CFPLAN_COMMAND_CONCAT(a, b) CFPLAN_COMMAND_CONCAT_INNER(a, b)

/// Registers `Type` (a cfplan::app::Command with a default constructor) as `path`.
#define CFPLAN_REGISTER_COMMAND(Type, path, description)                                          \
  namespace {                                                                                     \
  [[maybe_unused]] const bool CFPLAN_COMMAND_CONCAT(registered_command_, __LINE__) =              \
      ::cfplan::app::RegisterCommand({path, description, [] {                                     \
                                        return std::unique_ptr<::cfplan::app::Command>(new Type); \
                                      }});                                                        \
  }

/// Registers a group of sub-commands (e.g. "bench").
#define CFPLAN_REGISTER_COMMAND_GROUP(path, description)                           \
  namespace {                                                                      \
  [[maybe_unused]] const bool CFPLAN_COMMAND_CONCAT(registered_group_, __LINE__) = \
      ::cfplan::app::RegisterCommand({path, description, nullptr});                \
  }
