// `tele3d reproduce filter`: thesis chapter 3 (Tables 3.1, 3.2, Figs. 3.5-3.7) from data alone.
#include "command_registry.h"
#include "eval/filter_reproduce.h"
#include "progress.h"

namespace {

void setup(CLI::App& app) {
  auto o = std::make_shared<t3d::eval::ReproduceFilterOptions>();
  std::string data, gpu;
  auto d = std::make_shared<std::string>(), g = std::make_shared<std::string>();
  app.add_option("--out", o->out, "output folder (replaced when it exists)")->required();
  app.add_option("--data", *d, "shared data folder (default: $TELE3D_DATA or ../shared/data)");
  app.add_option("--gpu-results", *g,
                 "folder of GPU timing JSONs from a CUDA machine (default: <out>/../gpu)");
  app.add_flag("--quick", o->quick, "one frame per case and four methods (a smoke run)");
  app.callback([o, d, g] {
    o->data_dir = *d;
    o->gpu_results = *g;
    const auto s = t3d::eval::reproduce_filter(*o);
    int pass = 0;
    for (const auto& c : s["checks"]) pass += c["pass"].get<bool>();
    t3d::tools::info("wrote " + o->out.string() + "/summary.md (" + std::to_string(pass) + " of " +
                     std::to_string(s["checks"].size()) + " targets pass)");
  });
}

}  // namespace

T3D_REGISTER_SUBCOMMAND(reproduce, filter, "thesis ch. 3: filter accuracy, timing tables, figures",
                        setup);
