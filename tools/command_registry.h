#pragma once
// Subcommands of `tele3d` register themselves here (one file per subcommand, cmd_<name>.cpp):
//   T3D_REGISTER_COMMAND(info, "describe a sequence", setup_info);
// where setup_info(CLI::App& sub) adds the options and sets sub.callback(...).
// Subcommands of a group (`tele3d eval filter`) use T3D_REGISTER_SUBCOMMAND(eval, filter, ...).
// Callbacks throw t3d::UsageError (exit 2) or t3d::InputError (exit 3) on bad input.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace t3d::tools {

struct CommandSpec {
  std::string parent;  // "" for a top-level command, else e.g. "eval" for `tele3d eval filter`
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

#define T3D_REGISTER_COMMAND(name, description, setup) \
  static const bool t3d_registered_command_##name =   \
      ::t3d::tools::register_command({"", #name, description, setup})

// A subcommand of a command group: `tele3d <parent> <name>` (groups: eval, reproduce, bench).
#define T3D_REGISTER_SUBCOMMAND(parent, name, description, setup) \
  static const bool t3d_registered_command_##parent##_##name =    \
      ::t3d::tools::register_command({#parent, #name, description, setup})
