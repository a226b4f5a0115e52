#include "command_registry.h"

#include <algorithm>
#include <utility>

namespace cfplan::app {
namespace {
// Function-local so that registration from other files' static initialisers is safe.
std::vector<CommandInfo>& Registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}
}  // namespace

bool RegisterCommand(CommandInfo info) {
  Registry().push_back(std::move(info));
  return true;
}

std::vector<CommandInfo> RegisteredCommands() {
  std::vector<CommandInfo> commands = Registry();
  std::sort(commands.begin(), commands.end(),
            [](const CommandInfo& a, const CommandInfo& b) { return a.path < b.path; });
  return commands;
}

}  // namespace cfplan::app
