// tele3d eval matte: alpha matting methods (temporal, closed-form, bgsub, freecam, info-flow) on
// the trimaps of stages 1-3 of a sequence with ground-truth alpha; MAD, MSE, gradient,
// connectivity, unknown-band SAD/MSE, dtSSD, MESSDdt, binary F per method and ms per frame.
#include <sstream>
#include <string>
#include <vector>

#include "command_registry.h"
#include "core/errors.h"
#include "eval/matte_eval.h"
#include "eval/matte_methods.h"
#include "io/cli_options.h"
#include "io/output_dir.h"
#include "eval/report.h"
#include "io/sequence_reader.h"
#include "progress.h"

namespace {
using namespace t3d;

struct EvalMatteArgs {
  std::string in, methods, json, backend = "cpu", windows;
  int frames = 0, background_frames = -1, warmup = 2;
  bool force = false, warmup_given = false;
};

// "A-B,C-D" -> {{A, B}, {C, D}}; order and range are checked by evaluate_matte.
std::vector<std::pair<int, int>> parse_windows(const std::string& text) {
  std::vector<std::pair<int, int>> w;
  for (const std::string& item : io::split_list(text)) {
    std::istringstream in(item);
    int a = -1, b = -1;
    char dash = 0;
    if (!(in >> a >> dash >> b) || dash != '-' || !in.eof())
      throw UsageError("--windows: '" + item + "' is not FIRST-LAST");
    w.push_back({a, b});
  }
  return w;
}

void run_eval_matte(const EvalMatteArgs& a) {
  eval::MatteEvalOptions o;
  o.methods = io::split_unique_list(a.methods, "--methods");
  for (const auto& m : o.methods) eval::make_matte_method(m, Device::CPU);  // UsageError early
  o.foreground.device = device_from_string(a.backend);
  if (a.frames < 0) throw UsageError("--frames must be >= 0");
  o.max_frames = a.frames;
  if (a.background_frames < -1) throw UsageError("--background-frames must be >= 0");
  o.foreground.background_frames = a.background_frames;
  o.windows = parse_windows(a.windows);
  if (a.warmup < 0) throw UsageError("--warmup must be >= 0");
  if (a.warmup_given && o.windows.empty()) throw UsageError("--warmup needs --windows (without it every frame is matted)");
  o.warmup = a.warmup;
  auto reader = io::open_sequence(a.in);
  io::check_output_path(a.json, a.force);  // before the work, not only when writing
  const int n = a.frames > 0 ? std::min(a.frames, reader->info().frames) : reader->info().frames;
  tools::Progress progress("eval matte", n);
  nlohmann::json result = eval::evaluate_matte(*reader, o, [&](int i) { progress.update(i); });
  progress.finish();
  result["options"] = {{"methods", a.methods.empty() ? "all" : a.methods},
                       {"backend", a.backend},
                       {"frames", a.frames},
                       {"windows", o.windows},
                       {"warmup", o.warmup}};
  eval::write_result_json(a.json, result, a.force);
  tools::info("eval matte: wrote " + a.json);
}

void setup_eval_matte(CLI::App& sub) {
  auto a = std::make_shared<EvalMatteArgs>();
  sub.add_option("--in", a->in, "sequence with ground-truth alpha")->required();
  sub.add_option("--methods", a->methods,
                 "comma-separated methods (temporal,closed-form,bgsub,freecam,info-flow; default all)");
  sub.add_option("--json", a->json, "result file")->required();
  sub.add_option("--backend", a->backend, "cpu | cuda (stages 1-3, closed-form, temporal)");
  sub.add_option("--frames", a->frames, "evaluate only the first N frames (0: all)");
  sub.add_option("--background-frames", a->background_frames,
                 "background-only leading frames (default: the sequence's; composites have none)");
  sub.add_option("--windows", a->windows,
                 "score only these frame ranges, FIRST-LAST,...; the methods start afresh --warmup frames "
                 "before each (default: every frame after the background frames)");
  sub.add_option("--warmup", a->warmup, "with --windows: frames each method runs before a window (default 2)")
      ->each([a](const std::string&) { a->warmup_given = true; });
  sub.add_flag("--force", a->force, "replace an existing result file");
  sub.callback([a] { run_eval_matte(*a); });
}

T3D_REGISTER_SUBCOMMAND(eval, matte, "alpha matting methods against ground-truth alpha (Table 4.1 "
                        "quality, flicker)", setup_eval_matte);
}  // namespace
