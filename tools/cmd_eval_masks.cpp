// tele3d eval masks: stages 1-3 of foreground extraction against ground truth (changedetection.net
// measures of the colour, depth and fused masks; trimap quality; shadow detection; hole filling)
// on one or more synthetic sequences; figures averaged over the videos.
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.h"
#include "io/cli_options.h"
#include "io/output_dir.h"
#include "core/errors.h"
#include "eval/masks_eval.h"
#include "eval/report.h"
#include "io/sequence_reader.h"
#include "matting/trimap.h"
#include "foreground_cli.h"
#include "progress.h"

namespace {
using namespace t3d;

struct EvalMasksArgs {
  std::vector<std::string> in;
  std::string fusion = "adaptive,intersection,union", json, backend = "cpu";
  int frames = 0;
  matting::ForegroundOptions stage_opts;  // the stage options of foreground_cli.h
  bool force = false;
};

void run_eval_masks(const EvalMasksArgs& a) {
  eval::MasksEvalOptions o;
  tools::validate_stage_options(a.stage_opts);
  o.foreground = a.stage_opts;
  o.fusions.clear();
  for (const auto& f : io::split_unique_list(a.fusion, "--fusion")) o.fusions.push_back(matting::fusion_from_string(f));
  o.foreground.device = device_from_string(a.backend);
  if (a.frames < 0) throw UsageError("--frames must be >= 0");
  o.max_frames = a.frames;
  std::vector<nlohmann::json> videos;
  io::require_unique(a.in, "--in");  // a video counted twice would weigh twice in the means
  for (const auto& path : a.in) {
    auto reader = io::open_sequence(path);
    io::check_output_path(a.json, a.force);  // before the work, not only when writing
    const int n = a.frames > 0 ? std::min(a.frames, reader->info().frames) : reader->info().frames;
    tools::Progress progress("eval masks " + path, n);
    videos.push_back(eval::evaluate_masks(*reader, o, [&](int i) { progress.update(i); }));
    progress.finish();
  }
  nlohmann::json result = eval::summarize_masks(videos);
  result["options"] = tools::stage_options_json(a.stage_opts);
  result["options"].update({{"fusion", a.fusion}, {"backend", a.backend}, {"frames", a.frames}});
  eval::write_result_json(a.json, result, a.force);
  tools::info("eval masks: wrote " + a.json);
}

void setup_eval_masks(CLI::App& sub) {
  auto a = std::make_shared<EvalMasksArgs>();
  sub.add_option("--in", a->in, "sequence(s) with ground truth (repeat for several)")->required();
  sub.add_option("--fusion", a->fusion, "comma-separated fusion modes (adaptive,intersection,union)");
  sub.add_option("--json", a->json, "result file")->required();
  sub.add_option("--backend", a->backend, "cpu | cuda");
  sub.add_option("--frames", a->frames, "evaluate only the first N frames (0: all)");
  tools::add_stage_options(sub, a->stage_opts);
  sub.add_flag("--force", a->force, "replace an existing result file");
  sub.callback([a] { run_eval_masks(*a); });
}

T3D_REGISTER_SUBCOMMAND(eval, masks, "foreground masks, trimap, shadow detection and hole filling "
                        "against ground truth", setup_eval_masks);
}  // namespace
