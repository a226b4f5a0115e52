// The `cfplan` command-line tool: builds the command tree from the registered commands, parses
// the arguments, runs the chosen command and maps failures to exit codes.

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cfplan/core/atomic_file.h"
#include "cfplan/core/error.h"
#include "cfplan/core/version.h"
#include "cli_common.h"
#include "command_registry.h"

namespace {

constexpr const char* kExitCodeHelp =
    "Exit codes:\n"
    "  0  success\n"
    "  1  internal error (a bug or an unexpected system failure)\n"
    "  2  bad input (unreadable or invalid file, bad value or option)\n"
    "  3  no solution (e.g. no sample or no plan within the budget, out of memory)\n";

constexpr const char* kOutOfMemory =
    "cfplan: out of memory: the command needs more memory than the process may use (ulimit -v); "
    "nothing was written\n";

// Writes a constant message without allocating (the heap may be exhausted).
void WriteToStderr(const char* message) {
  const ssize_t ignored = ::write(2, message, std::strlen(message));
  (void)ignored;
}

// std::terminate: an exception escaped a destructor, a noexcept function or a thread. Out of
// memory is still exit 3 with a message; anything else is a bug. Temporaries are removed first.
[[noreturn]] void OnTerminate() {
  bool out_of_memory = false;
  if (const std::exception_ptr exception = std::current_exception()) {
    try {
      std::rethrow_exception(exception);
    } catch (const std::bad_alloc&) {
      out_of_memory = true;
    } catch (...) {
    }
  }
  cfplan::RemoveOutputTemporaries();
  if (out_of_memory) {
    WriteToStderr(kOutOfMemory);
    std::_Exit(cfplan::app::kExitNoSolution);
  }
  WriteToStderr("cfplan: internal error: an exception escaped (std::terminate)\n");
  std::abort();
}

struct CommandSlot {
  CLI::App* app = nullptr;
  std::unique_ptr<cfplan::app::Command> command;  // null for a group
  std::string path;
};

int Main(int argc, char** argv) {
  using cfplan::app::kExitBadInput;
  using cfplan::app::kExitInternalError;
  CLI::App app{"cfplan: contact-motion planning between two rigid polyhedra (Ji & Xiao 2000).",
               "cfplan"};
  app.set_version_flag("--version", "cfplan " CFPLAN_VERSION);
  app.footer(kExitCodeHelp);
  app.require_subcommand(1);

  cfplan::app::CommonOptions common;
  std::vector<CommandSlot> slots;
  std::map<std::string, CLI::App*> apps_by_path;
  for (cfplan::app::CommandInfo& info : cfplan::app::RegisteredCommands()) {
    const std::size_t space = info.path.find_last_of(' ');
    CLI::App* parent = &app;
    std::string name = info.path;
    if (space != std::string::npos) {
      const auto found = apps_by_path.find(info.path.substr(0, space));
      CFPLAN_DEMAND(found != apps_by_path.end(), "command '", info.path, "' has no parent group");
      parent = found->second;
      name = info.path.substr(space + 1);
    }
    CommandSlot slot;
    slot.app = parent->add_subcommand(name, info.description);
    slot.path = info.path;
    if (info.make) {
      slot.command = info.make();
      slot.command->Configure(*slot.app);
      cfplan::app::AddCommonOptions(*slot.app, &common);
      slot.app->footer(kExitCodeHelp);
    } else {
      slot.app->require_subcommand(1);
    }
    apps_by_path[info.path] = slot.app;
    slots.push_back(std::move(slot));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "cfplan: error: " << e.what() << "\nRun 'cfplan --help' for usage.\n";
    return kExitBadInput;
  }

  for (CommandSlot& slot : slots) {
    if (!slot.command || !slot.app->parsed()) continue;
    try {
      cfplan::app::ApplyCommonOptions(common, slot.path);
      return slot.command->Run(common);
    } catch (const cfplan::InputError& e) {
      std::cerr << "cfplan: error: " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::bad_alloc&) {
      WriteToStderr(kOutOfMemory);
      return cfplan::app::kExitNoSolution;
    } catch (const std::exception& e) {
      std::cerr << "cfplan: internal error: " << e.what() << "\n";
      return kExitInternalError;
    }
  }
  std::cerr << "cfplan: error: no command given\nRun 'cfplan --help' for usage.\n";
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  std::set_terminate(OnTerminate);
  cfplan::RemoveOutputTemporariesOnSignals();
  try {
    return Main(argc, argv);
  } catch (const std::bad_alloc&) {
    WriteToStderr(kOutOfMemory);
    return cfplan::app::kExitNoSolution;
  } catch (const std::exception& e) {
    std::cerr << "cfplan: internal error: " << e.what() << "\n";
    return cfplan::app::kExitInternalError;
  }
}
