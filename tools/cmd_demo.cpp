// `tele3d demo`: the main job on the built-in default input (see eval/demo_report.h).
#include "command_registry.h"
#include "core/device.h"
#include "eval/demo_report.h"
#include "io/cli_options.h"
#include "progress.h"

namespace {
using namespace t3d;

struct DemoArgs {
  eval::DemoOptions options;
  std::string backend = "cpu";
  std::string out = "results/demo";
  std::vector<std::string> params;
};

void setup_demo(CLI::App& sub) {
  auto a = std::make_shared<DemoArgs>();
  sub.add_option("--in", a->options.input, "input sequence (default: a synthetic actor-1 run)");
  sub.add_option("--scene", a->options.scene, "synthetic scene of the default input");
  sub.add_option("--frames", a->options.frames, "frames of the default input (>= 62)")
      ->check(CLI::Range(62, 100000));
  sub.add_option("--seed", a->options.seed, "seed of the default input");
  sub.add_option("--param", a->params, "scene parameter k=v of the default input (repeatable; "
                                       "replaces the default speed=2)");
  sub.add_option("--out", a->out, "report folder");
  sub.add_option("--backend", a->backend, "cpu | cuda");
  sub.add_flag("--force", a->options.force, "replace an existing report folder");
  sub.callback([a] {
    a->options.device = device_from_string(a->backend);
    require_device(a->options.device);
    a->options.out = a->out;
    if (!a->params.empty()) a->options.params = io::parse_params(a->params);
    eval::run_demo(a->options);
    tools::info("demo: report written to " + (a->options.out / "report.md").string());
  });
}

T3D_REGISTER_COMMAND(demo, "run every stage on the built-in default input and write a report",
                     setup_demo);
}  // namespace
