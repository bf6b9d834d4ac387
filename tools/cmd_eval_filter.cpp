// `tele3d eval filter`: depth filters against fitted / ground-truth surfaces and depth edges.
#include <sstream>

#include "command_registry.h"
#include "io/cli_options.h"
#include "core/errors.h"
#include "eval/filter_ablation.h"
#include "eval/filter_eval.h"
#include "eval/report.h"
#include "io/output_dir.h"
#include "progress.h"

namespace {

struct EvalFilterArgs {
  std::string in, methods, roi, surface = "auto", backend = "cpu", json, out, format = "auto";
  int frames = 0, first = 0, plane_rank = 0, profile_row = -1;
  bool force = false, no_meshes = false;
};

void run(const EvalFilterArgs& a) {
  using namespace t3d;
  const Device device = a.backend == "cuda" ? Device::CUDA : Device::CPU;
  eval::FilterEvalOptions o;
  o.methods = a.methods.empty() ? eval::available_methods() : io::split_unique_list(a.methods, "--methods");
  if (o.methods.empty()) throw UsageError("--methods: empty list");
  for (const auto& m : o.methods) {
    try {
      eval::check_method_name(m);  // a known method or an alias "method:k=v[:k=v]"
    } catch (const UsageError& e) {
      throw UsageError(std::string("--methods: ") + e.what());
    }
  }
  if (a.frames < 0) throw UsageError("--frames must be >= 0");
  if (a.plane_rank < 0) throw UsageError("--plane-rank must be >= 0");
  o.surface = a.surface;
  o.roi = a.roi;
  o.frames = a.frames;
  o.first_frame = a.first;
  o.plane_rank = a.plane_rank;
  o.profile_row = a.profile_row;
  o.device = device;
  o.write_meshes = !a.no_meshes;
  if (device == Device::CUDA) require_device(Device::CUDA);
  io::ReaderOptions ro;
  ro.format = a.format;
  auto seq = io::open_sequence(a.in, ro);  // InputError (exit 3) for a missing or bad input
  io::check_output_path(a.json, a.force);     // before the work, not only when writing
  nlohmann::json result;
  if (!a.out.empty()) {
    io::OutputDir out(a.out, a.force);
    result = eval::evaluate_filters(*seq, eval::default_method_factory(), o, out.path());
    out.commit();
  } else {
    result = eval::evaluate_filters(*seq, eval::default_method_factory(), o);
  }
  eval::write_result_json(a.json, result, a.force);
  for (const auto& f : result.value("figures_skipped", nlohmann::json::array()))
    tools::info("skipped figure " + f.get<std::string>() + " (no Python with matplotlib)");
  tools::info("wrote " + a.json);
}

void setup(CLI::App& app) {
  auto a = std::make_shared<EvalFilterArgs>();
  app.add_option("--in", a->in, "input sequence (native folder, TUM folder, image pairs, ...)")
      ->required();
  app.add_option("--format", a->format, "input format (auto, tele3d, tum, nyu, sun, pcl, pairs)");
  app.add_option("--methods", a->methods, "comma-separated filter methods or aliases method:k=v[:k=v] (default: all)");
  app.add_option("--roi", a->roi,
                 "region: polygon \"x1,y1;x2,y2;...\" or a mask image (default: ground-truth "
                 "object, else the largest plane)");
  app.add_option("--plane-rank", a->plane_rank,
                 "automatic region: 0 = largest plane, 1 = second largest, ...");
  app.add_option("--surface", a->surface, "surface to fit: auto, plane, cylinder")
      ->check(CLI::IsMember({"auto", "plane", "cylinder"}));
  app.add_option("--backend", a->backend, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  app.add_option("--frames", a->frames, "number of frames (0 = all)");
  app.add_option("--first", a->first, "first frame");
  app.add_option("--profile-row", a->profile_row, "scanline of the depth profile (-1 = auto)");
  app.add_option("--json", a->json, "result JSON file")->required();
  app.add_option("--out", a->out, "folder for CSV and PNG figures");
  app.add_flag("--no-meshes", a->no_meshes, "skip the shaded-mesh figure");
  app.add_flag("--force", a->force, "replace existing outputs");
  app.callback([a] { run(*a); });
}

}  // namespace

T3D_REGISTER_SUBCOMMAND(eval, filter, "depth filters against fitted surfaces and GT edges", setup);
