#include "command_registry.h"

#include <algorithm>

namespace t3d::tools {

std::vector<CommandSpec>& command_registry() {
  static std::vector<CommandSpec> commands;
  return commands;
}

bool register_command(CommandSpec spec) {
  command_registry().push_back(std::move(spec));
  return true;
}

GlobalOptions& global_options() {
  static GlobalOptions options;
  return options;
}

}  // namespace t3d::tools
