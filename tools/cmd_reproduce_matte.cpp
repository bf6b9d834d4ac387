// `tele3d reproduce matte`: thesis chapter 4 (metric table over the actor and composite videos,
// Table 4.1, Figs. 4.7-4.9, summary.md with the targets) from generated data alone.
#include "command_registry.h"
#include "core/errors.h"
#include "eval/matte_methods.h"
#include "eval/matte_reproduce.h"
#include "io/cli_options.h"
#include "progress.h"

namespace {

void setup(CLI::App& app) {
  auto o = std::make_shared<t3d::eval::ReproduceMatteOptions>();
  auto d = std::make_shared<std::string>(), g = std::make_shared<std::string>();
  app.add_option("--out", o->out, "output folder (replaced when it exists)")->required();
  app.add_option("--data", *d, "shared data folder (default: $TELE3D_DATA or ../shared/data)");
  app.add_option("--gpu-results", *g, "folder of Google Benchmark JSONs from a CUDA machine (default: <out>/../gpu)");
  app.add_option("--scored-frames", o->scored_frames, "person frames per video (default: windows 24, entry 12; --quick 8)");
  app.add_option("--protocol", o->protocol,
                 "windows (default: the presets as they are, windows over the whole sequence) | entry (the "
                 "person's entry at twice the preset's speed, the fastest motion)")
      ->check(CLI::IsMember({"windows", "entry"}));
  app.add_flag("--quick", o->quick, "actor-1 and one composite only");
  auto m = std::make_shared<std::string>();
  app.add_option("--methods", *m, "metric table's methods, comma-separated (default: all; both closed-form baselines always)");
  app.add_flag("--metrics-only", o->metrics_only,
               "metric table only (no Table 4.1 / figures); summary.md: ratios to the exact and the block closed-form");
  app.callback([o, d, g, m] {
    o->methods = t3d::io::split_unique_list(*m, "--methods");
    for (const auto& name : o->methods) t3d::eval::make_matte_method(name, t3d::Device::CPU);  // UsageError early
    if (o->scored_frames < 0) throw t3d::UsageError("--scored-frames must be >= 0");
    o->data_dir = *d;
    o->gpu_results = *g;
    const auto s = t3d::eval::reproduce_matte(*o);
    int pass = 0;
    if (o->metrics_only) {
      t3d::tools::info("wrote " + o->out.string() + "/summary.md");
      return;
    }
    for (const auto& c : s["checks"]) pass += c["pass"].get<bool>();
    t3d::tools::info("wrote " + o->out.string() + "/summary.md (" + std::to_string(pass) + " of " +
                     std::to_string(s["checks"].size()) + " targets pass)");
  });
}

}  // namespace

T3D_REGISTER_SUBCOMMAND(reproduce, matte, "thesis ch. 4: matting metrics, Table 4.1, Figs. 4.7-4.9", setup);
