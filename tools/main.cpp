// tele3d: the command-line front end. Each subcommand lives in its own cmd_<name>.cpp and
// registers itself; this file parses, dispatches and maps errors to the exit codes of DESIGN.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <map>
#include <tuple>

#include "command_registry.h"
#include "io/output_dir.h"
#include "core/build_info.h"
#include "core/errors.h"

int main(int argc, char** argv) {
  using namespace t3d;
  io::enable_input_protection();  // no output of this run may replace or write into an input
  CLI::App app{"tele3d: 3D telepresence toolkit for commodity RGB-D cameras (filter, matte, "
               "replace, eval, bench, reproduce)"};
  app.set_version_flag("--version", build_summary());
  app.add_flag("-q,--quiet", tools::global_options().quiet, "no progress or info output on stderr");
  app.require_subcommand(1);
  app.fallthrough();

  // Command groups hold subcommands registered with T3D_REGISTER_SUBCOMMAND.
  const std::map<std::string, std::string> groups = {
      {"eval", "evaluate methods against ground truth or fitted surfaces (JSON, CSV, PNG)"},
      {"reproduce", "regenerate the thesis' tables and figures from data alone"},
      {"bench", "benchmarks of the whole pipeline (soak runs, timing tables)"}};
  auto commands = tools::command_registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) {
    return std::tie(a.parent, a.name) < std::tie(b.parent, b.name);
  });
  std::map<std::string, CLI::App*> parents;
  for (const auto& c : commands) {
    CLI::App* owner = &app;
    if (!c.parent.empty()) {
      auto it = parents.find(c.parent);
      if (it == parents.end()) {
        const auto g = groups.find(c.parent);
        CLI::App* group = app.add_subcommand(c.parent, g != groups.end() ? g->second : "");
        group->require_subcommand(1);
        it = parents.emplace(c.parent, group).first;
      }
      owner = it->second;
    }
    c.setup(*owner->add_subcommand(c.name, c.description));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "tele3d: usage error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const BackendUnavailableError& e) {  // --backend cuda where it cannot run
    std::cerr << "tele3d: usage error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "tele3d: bad input: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "tele3d: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitOk;
}
