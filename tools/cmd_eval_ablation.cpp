// `tele3d eval ablation`: msda ablation (which part earns its place) over several sequences, as
// one JSON and one Markdown table. Variants are method aliases of the filter registry
// ("msda:direction=0", see baselines/filter_methods.h), each evaluated by eval::evaluate_filters
// exactly as `tele3d eval filter` does (surface RMSE in the GT region, edge RMSE near GT edges).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "baselines/filter_methods.h"
#include "command_registry.h"
#include "io/cli_options.h"
#include "io/output_dir.h"
#include "core/errors.h"
#include "eval/filter_ablation.h"
#include "eval/filter_eval.h"
#include "eval/report.h"
#include "io/sequence_reader.h"
#include "progress.h"

namespace {

struct AblationArgs {
  std::vector<std::string> in;
  std::string variants = "none,bilateral-kinfu,msda,msda:direction=0,msda:direction=2,msda:multiscale=0";
  std::string json, md, backend = "cpu", roi;
  int frames = 2;
  int plane_rank = 0;
  int first_frame = 0;
  bool force = false;
};

void run(const AblationArgs& a) {
  using namespace t3d;
  const auto variants = io::split_unique_list(a.variants, "--variants");
  if (variants.empty()) throw UsageError("--variants: empty list");
  for (const auto& v : variants) eval::check_method_name(v);  // UsageError if bad
  if (a.frames < 0) throw UsageError("--frames must be >= 0");
  if (a.first_frame < 0) throw UsageError("--first-frame must be >= 0");
  if (a.plane_rank < 0) throw UsageError("--plane-rank must be >= 0");
  const Device device = a.backend == "cuda" ? Device::CUDA : Device::CPU;
  if (device == Device::CUDA) require_device(device);
  nlohmann::json result = {{"task", "msda-ablation"}, {"variants", variants}, {"frames", a.frames}};
  nlohmann::json seqs = nlohmann::json::object();
  if (a.json == a.md) throw UsageError("--json and --md name the same file");
  io::require_unique(a.in, "--in");  // the JSON is keyed by sequence: a repeat would be lost
  for (const auto& in : a.in) {
    tools::info("ablation: " + in);
    auto seq = io::open_sequence(in, io::ReaderOptions{});
    for (const std::string& f : {a.json, a.md})  // before the work, not only when writing
      if (!f.empty()) io::check_output_path(f, a.force);
    eval::FilterEvalOptions o;
    o.methods = variants;
    o.frames = a.frames;
    o.roi = a.roi;
    o.first_frame = a.first_frame;
    o.plane_rank = a.plane_rank;
    o.device = device;
    o.write_meshes = false;
    o.figure_methods.clear();
    seqs[in] = eval::evaluate_filters(*seq, eval::default_method_factory(), o);
  }
  result["sequences"] = seqs;

  // Markdown: per sequence and variant "rmse_mm (ratio to bilateral-kinfu)" and the edge RMSE;
  // last row the mean ratio over the sequences with a surface RMSE.
  std::vector<std::pair<std::string, nlohmann::json>> rows;
  for (const auto& in : a.in) rows.emplace_back(in.substr(in.find_last_of('/') + 1), seqs[in]);
  std::ostringstream md;
  md << eval::ablation_markdown(rows, variants);
  result["markdown"] = md.str();
  eval::write_result_json(a.json, result, a.force);
  if (!a.md.empty()) {  // atomic, like the JSON
    io::OutputFile out(a.md, a.force);
    std::ofstream f(out.path());
    f << md.str();
    f.close();
    if (!f) throw InputError(a.md, "cannot write");
    out.commit();
  }
  std::cout << md.str();
}

void setup(CLI::App& app) {
  auto a = std::make_shared<AblationArgs>();
  app.add_option("--in", a->in, "input sequences (repeatable)")->required();
  app.add_option("--variants", a->variants,
                 "comma-separated methods or aliases method:k=v[:k=v] (bilateral-kinfu = ratio base)");
  app.add_option("--frames", a->frames, "frames per sequence (0 = all)");
  app.add_option("--first-frame", a->first_frame, "first frame evaluated in every --in");
  app.add_option("--roi", a->roi,
                 "region for every --in (as `tele3d eval filter --roi`); default: GT object / largest plane");
  app.add_option("--plane-rank", a->plane_rank,
                 "real data without --roi: evaluate the n-th largest automatic plane (0 = largest)");
  app.add_option("--backend", a->backend, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda"}));
  app.add_option("--json", a->json, "result JSON file")->required();
  app.add_option("--md", a->md, "Markdown table file");
  app.add_flag("--force", a->force, "replace an existing JSON file");
  app.callback([a] { run(*a); });
}

}  // namespace

T3D_REGISTER_SUBCOMMAND(eval, ablation, "msda ablation table over sequences (method aliases)", setup);
