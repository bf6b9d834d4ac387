// tele3d eval masks: stages 1-3 of foreground extraction against ground truth (changedetection.net
// measures of the colour, depth and fused masks; trimap quality; shadow detection; hole filling)
// on one or more synthetic sequences; figures averaged over the videos.
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.h"
#include "io/cli_options.h"
#include "core/errors.h"
#include "eval/masks_eval.h"
#include "eval/report.h"
#include "io/sequence_reader.h"
#include "matting/trimap.h"
#include "progress.h"

namespace {
using namespace t3d;

struct EvalMasksArgs {
  std::vector<std::string> in;
  std::string fusion = "adaptive,intersection,union", json, backend = "cpu";
  int frames = 0;
  // Variants of the thesis' defaults for the measurements in src/matting/README.md.
  int edge_search_px = matting::PreprocessOptions{}.edge_search_px;
  bool vertical_vote = matting::PreprocessOptions{}.vertical_vote;
  int split_margin_px = matting::PreprocessOptions{}.split_margin_px;
  int erode_iterations = matting::TrimapOptions{}.erode_iterations;
  int dilate_iterations = matting::TrimapOptions{}.dilate_iterations;
  bool color_shadow = matting::ColorShadowOptions{}.enabled;
  bool color_shadow_gate = matting::ColorShadowOptions{}.depth_gate;
  float color_shadow_beta_lo = matting::ColorShadowOptions{}.beta_lo;
  bool force = false;
};

void run_eval_masks(const EvalMasksArgs& a) {
  eval::MasksEvalOptions o;
  o.fusions.clear();
  for (const auto& f : io::split_list(a.fusion)) o.fusions.push_back(matting::fusion_from_string(f));
  o.foreground.device = device_from_string(a.backend);
  if (a.frames < 0) throw UsageError("--frames must be >= 0");
  o.max_frames = a.frames;
  o.foreground.preprocess.edge_search_px = a.edge_search_px;
  o.foreground.preprocess.vertical_vote = a.vertical_vote;
  o.foreground.preprocess.split_margin_px = a.split_margin_px;
  o.foreground.trimap.erode_iterations = a.erode_iterations;
  o.foreground.trimap.dilate_iterations = a.dilate_iterations;
  o.foreground.background.color_shadow.enabled = a.color_shadow;
  o.foreground.background.color_shadow.depth_gate = a.color_shadow_gate;
  o.foreground.background.color_shadow.beta_lo = a.color_shadow_beta_lo;
  o.foreground.background.color_shadow.validate();
  o.foreground.preprocess.validate();
  o.foreground.trimap.validate();
  std::vector<nlohmann::json> videos;
  for (const auto& path : a.in) {
    auto reader = io::open_sequence(path);
    const int n = a.frames > 0 ? std::min(a.frames, reader->info().frames) : reader->info().frames;
    tools::Progress progress("eval masks " + path, n);
    videos.push_back(eval::evaluate_masks(*reader, o, [&](int i) { progress.update(i); }));
    progress.finish();
  }
  nlohmann::json result = eval::summarize_masks(videos);
  result["options"] = {{"fusion", a.fusion}, {"backend", a.backend}, {"frames", a.frames},
                       {"edge_search_px", a.edge_search_px}, {"vertical_vote", a.vertical_vote}, {"split_margin_px", a.split_margin_px},
                       {"erode_iterations", a.erode_iterations},
                       {"dilate_iterations", a.dilate_iterations},
                       {"color_shadow", a.color_shadow}, {"color_shadow_gate", a.color_shadow_gate}, {"color_shadow_beta_lo", a.color_shadow_beta_lo}};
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
  sub.add_option("--edge-search-px", a->edge_search_px,
                 "shadow test: z_left/z_right searched this far beyond the run (0 = Yu's neighbours)");
  sub.add_option("--split-margin-px", a->split_margin_px,
                 "shadow runs: only the rightmost round(width + margin) px are shadow (-1: off)");
  sub.add_flag("--vertical-vote,!--no-vertical-vote", a->vertical_vote,
               "shadow test: the rows above and below vote on a run's class (--no-vertical-vote: Yu's)");
  sub.add_option("--erode-iterations", a->erode_iterations, "trimap: 5x5-diamond erosions (thesis: 2)");
  sub.add_option("--dilate-iterations", a->dilate_iterations, "trimap: 5x5-diamond dilations (thesis: 2)");
  sub.add_flag("--color-shadow,!--no-color-shadow", a->color_shadow,
               "colour mask: cast-shadow test (brightness ratio 0.4-0.95, same chromaticity); "
               "--no-color-shadow: the thesis' colour mask");
  sub.add_option("--color-shadow-beta-lo", a->color_shadow_beta_lo,
                 "colour shadow test: darkest brightness ratio taken as shadow");
  sub.add_flag("--color-shadow-gate,!--no-color-shadow-gate", a->color_shadow_gate,
               "colour shadow test only where the depth mask says background with measured or "
               "shadow-filled depth (--no-color-shadow-gate: everywhere)");
  sub.add_flag("--force", a->force, "replace an existing result file");
  sub.callback([a] { run_eval_masks(*a); });
}

T3D_REGISTER_SUBCOMMAND(eval, masks, "foreground masks, trimap, shadow detection and hole filling "
                        "against ground truth", setup_eval_masks);
}  // namespace
