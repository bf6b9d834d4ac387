#pragma once
// Subcommands of `tele3d` register themselves here (one file per subcommand, cmd_<name>.cpp):
//   T3D_REGISTER_COMMAND(info, "describe a sequence", setup_info);
// where setup_info(CLI::App& sub) adds the options and sets sub.callback(...).
// Callbacks throw t3d::UsageError (exit 2) or t3d::InputError (exit 3) on bad input.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace t3d::tools {

struct CommandSpec {
  std::string name;
  std::string description;
  std::function<void(CLI::App&)> setup;
};

std::vector<CommandSpec>& command_registry();
bool register_command(CommandSpec spec);

// Global flags shared by all subcommands.
struct GlobalOptions {
  bool quiet = false;
};
GlobalOptions& global_options();

}  // namespace t3d::tools

#define T3D_REGISTER_COMMAND(name, description, setup)   \
  static const bool t3d_registered_command_##name =     \
      ::t3d::tools::register_command({#name, description, setup})
