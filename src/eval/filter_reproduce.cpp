#include "eval/filter_reproduce.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "baselines/filter_methods.h"
#include "core/errors.h"
#include "datasets/generator.h"
#include "depth/bench_names.h"
#include "depth/msda.h"
#include "eval/filter_ablation.h"
#include "eval/filter_eval.h"
#include "eval/gpu_results.h"
#include "eval/report.h"
#include "io/environment.h"
#include "io/output_dir.h"

namespace t3d::eval {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// SequenceReader over a synthetic generator; renders on demand and keeps the last frame's GT.
class SynthReader : public io::SequenceReader {
 public:
  SynthReader(std::unique_ptr<synth::SequenceGenerator> gen, std::string name)
      : gen_(std::move(gen)) {
    info_ = gen_->info();
    info_.path = name;
  }
  const SequenceInfo& info() const override { return info_; }
  Frame read(int index) override {
    render(index);
    return last_.frame.clone();
  }
  std::optional<GroundTruthFrame> ground_truth(int index) override {
    render(index);
    GroundTruthFrame g;
    g.depth = last_.gt.depth.clone();
    g.object_id = last_.gt.object_id.clone();
    g.nmd_label = last_.gt.nmd_label.clone();
    return g;
  }
  json meta() const override { return gen_->meta(); }

 private:
  void render(int index) {
    if (index == last_index_) return;
    gen_->render(index, last_);
    last_index_ = index;
  }
  std::unique_ptr<synth::SequenceGenerator> gen_;
  SequenceInfo info_;
  synth::SynthFrame last_;
  int last_index_ = -1;
};

struct Case {
  std::string name, group;  // group: thesis | distance | slant | edge | real
  std::function<std::unique_ptr<io::SequenceReader>()> open;
  FilterEvalOptions eval;
  std::string note;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string f2(const json& v, int prec = 2) {
  if (!v.is_number()) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v.get<double>();
  return s.str();
}

// Stage times of msda (Table 3.1) on `device`, median over `reps` runs, milliseconds.
json time_msda_stages(const Frame& f, Device device, int reps) {
  // The registry's msda (the options `tele3d filter --method msda` uses), stage by stage.
  auto flt = baselines::make_filter("msda", {}, device);
  auto* msda = dynamic_cast<depth::MsdaFilter*>(flt.get());
  if (!msda) return nullptr;
  depth::MsdaPipeline& pipe = msda->pipeline();
  const Image<std::uint16_t> in = f.depth.to(device);
  Image<std::uint16_t> out(f.width(), f.height(), device);
  std::vector<double> t1, t2, t3;
  using clk = std::chrono::steady_clock;
  auto ms = [](clk::time_point a, clk::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  for (int r = 0; r < reps + 1; ++r) {  // the first run warms up (allocation, caches)
    synchronize(device);
    const auto a = clk::now();
    pipe.multiscale(in.view(), f.depth_scale);
    synchronize(device);
    const auto b = clk::now();
    pipe.direction(in.view());
    synchronize(device);
    const auto c = clk::now();
    pipe.filter(in.view(), out.view(), f.depth_scale);
    synchronize(device);
    const auto d = clk::now();
    if (r == 0) continue;
    t1.push_back(ms(a, b));
    t2.push_back(ms(b, c));
    t3.push_back(ms(c, d));
  }
  return {{"multiscale_ms", median(t1)}, {"direction_ms", median(t2)}, {"filtering_ms", median(t3)},
          {"total_ms", median(t1) + median(t2) + median(t3)}, {"reps", reps},
          {"size", {f.width(), f.height()}}, {"device", to_string(device)}};
}

// Whole-filter time per frame (CPU frame in and out: uploads/downloads included on CUDA).
double time_filter(const std::string& method, const Frame& f, Device device, int reps) {
  auto flt = baselines::make_filter(method, {}, device);
  Frame out;
  std::vector<double> t;
  for (int r = 0; r < reps + 1; ++r) {
    const auto a = std::chrono::steady_clock::now();
    flt->process(f, out);
    const auto b = std::chrono::steady_clock::now();
    if (r) t.push_back(std::chrono::duration<double, std::milli>(b - a).count());
  }
  return median(t);
}

fs::path default_data_dir() {
  if (const char* e = std::getenv("TELE3D_DATA")) return e;
  return "../shared/data";
}

constexpr const char* kTumPartitionRoi = "355,15;565,15;565,95;460,95;460,140;355,140";

std::vector<Case> build_cases(const fs::path& data, bool quick) {
  const std::vector<std::string> methods =
      quick ? std::vector<std::string>{"none", "bilateral-kinfu", "bilateral-11", "msda"}
            : available_methods();
  const int nsyn = quick ? 1 : 2;  // frames per synthetic case (static scenes: new noise each frame)
  std::vector<Case> cases;
  auto synth_case = [&](std::string name, std::string group, std::string preset,
                        std::map<std::string, std::string> params, int first, std::string note) {
    Case c;
    c.name = name;
    c.group = group;
    c.note = note;
    c.open = [=] { return synthetic_sequence(preset, first + nsyn, params); };
    c.eval.methods = methods;
    c.eval.first_frame = first;
    c.eval.frames = nsyn;
    c.eval.write_meshes = group == "thesis" || group == "edge";  // Fig. 3.7 cases
    cases.push_back(std::move(c));
  };
  for (const char* p : {"thesis-wall-1.0", "thesis-wall-1.5", "thesis-cylinder-1.0", "thesis-cylinder-1.5"})
    synth_case(p, "thesis", p, {}, 0, "thesis Sec. 3.5.1 capture");
  for (const char* d : {"2.0", "2.5", "3.0"})
    synth_case(std::string("wall-") + d + "m", "distance", "wall", {{"distance", d}}, 0,
               std::string("wall at ") + d + " m, facing the camera");
  for (const char* y : {"0", "30", "60"})
    synth_case(std::string("wall-1.5m-slant-") + y, "slant", "wall", {{"distance", "1.5"}, {"yaw", y}},
               0, std::string("wall at 1.5 m turned ") + y + " degrees about the vertical");
  synth_case("room", "edge", "room", {}, 0, "depth discontinuities: furniture before walls");
  synth_case("actor-1", "edge", "actor-1", {}, 120, "depth discontinuities: person before a wall");

  auto real_case = [&](std::string name, fs::path path, std::string format, int frames,
                       int plane_rank, std::string note, std::string roi = "") {
    Case c;
    c.name = name;
    c.group = "real";
    c.note = note;
    c.open = [=] {
      io::ReaderOptions ro;
      ro.format = format;
      return io::open_sequence(path.string(), ro);
    };
    c.eval.methods = methods;
    c.eval.frames = frames;
    c.eval.plane_rank = plane_rank;
    c.eval.roi = roi;
    c.eval.write_meshes = name == "walls_seq" || name == "tum_office-plane0";
    cases.push_back(std::move(c));
  };
  const fs::path real = data / "real";
  real_case("walls_seq", real / "walls_seq", "auto", quick ? 1 : 3, 0,
            "largest plane found by RANSAC (intrinsics assumed 525/525/319.5/239.5)");
  real_case("tum_office-plane0", real / "tum_office", "auto", 1, 0,
            "largest plane found automatically");
  // The partition board of tum_office as a stated ROI (depth-image pixels): the automatic second
  // plane came out as two strips of the board (quantization bands). Chosen by eye on the depth and
  // colour images: the board right of the bottle hole (x ~330-345) and above the desk and bag, left
  // of the far background seen past the board's right end (x >= 575).
  real_case("tum_office-plane1", real / "tum_office", "auto", 1, 1,
            "partition board, stated ROI polygon " + std::string(kTumPartitionRoi), kTumPartitionRoi);
  real_case("primesense_pcl", real / "primesense_pcl", "auto", quick ? 1 : 3, 0, "largest plane");
  real_case("nyu_raw", real / "nyu_raw", "auto", 1, 0, "largest plane");
  return cases;
}

// Names the tum_office planes from their fitted normals: the floor's normal is near the image's
// vertical (|n_y| > 0.7 in camera space with the camera roughly upright), else "partition".
std::string tum_plane_role(const json& r) {
  const json& fit = r["methods"]["none"]["fit"];
  if (!fit.contains("normal")) return "unknown";
  return std::abs(fit["normal"][1].get<double>()) > 0.7 ? "floor" : "partition";
}

}  // namespace

// GPU benchmark results from another machine: Google Benchmark JSON (tele3d_bench
// --benchmark_format=json) or a timing.json written by this command on a CUDA machine.
json load_gpu_results(const fs::path& dir) {
  json found = {{"files", json::array()}, {"entries", json::array()}};
  for (const auto& p : gpu_result_files(dir)) {  // oldest first: the newest run's context wins
    std::ifstream f(p);
    json j = json::parse(f, nullptr, false);
    if (j.is_discarded()) continue;
    if (j.contains("timing") && j["timing"].contains("gpu") && j["timing"]["gpu"].is_object()) {
      found["files"].push_back(p.filename().string());
      found["timing"] = j["timing"]["gpu"];
      found["device"] = j.value("/env/gpu"_json_pointer, std::string());
    }
    if (j.contains("benchmarks") && j["benchmarks"].is_array()) {
      found["files"].push_back(p.filename().string());
      for (const auto& b : j["benchmarks"]) {
        const std::optional<double> t = cuda_median_ms(b);
        if (t) found["entries"].push_back({{"name", b.value("name", "")}, {"ms", *t}, {"file", p.filename().string()}});
      }
      if (j.contains("context")) found["context"] = j["context"];
    }
  }
  return found;
}

json gpu_entry(const json& gpu, const std::string& bench_name) {
  const std::string want = bench_name + "/cuda";
  const json& all = gpu["entries"];
  for (auto it = all.rbegin(); it != all.rend(); ++it) {  // the newest run's figure
    const json& e = *it;
    const std::string n = e["name"].get<std::string>();
    // "<name>/cuda", optionally followed by Google Benchmark's suffixes ("/real_time", ...)
    if (n == want || n.rfind(want + "/", 0) == 0) return e["ms"];
  }
  return nullptr;
}

std::unique_ptr<io::SequenceReader> synthetic_sequence(const std::string& preset, int frames,
                                                       const std::map<std::string, std::string>& params,
                                                       std::uint64_t seed) {
  synth::GenOptions g;
  g.frames = frames;
  g.seed = seed;
  g.params = params;
  std::string name = preset;
  for (const auto& [k, v] : params) name += "_" + k + "-" + v;
  return std::make_unique<SynthReader>(synth::make_generator(preset, g), name);
}

json reproduce_filter(const ReproduceFilterOptions& o) {
  const fs::path data = o.data_dir.empty() ? default_data_dir() : o.data_dir;
  io::OutputDir out(o.out, o.force);
  fs::create_directories(out / "cases");
  const auto cases = build_cases(data, o.quick);
  json results = json::object();
  json skipped_cases = json::array();
  std::vector<std::string> figures_skipped;
  Frame timing_frame;  // thesis-wall-1.0 frame for the timing tables
  for (const auto& c : cases) {
    std::unique_ptr<io::SequenceReader> seq;
    try {
      seq = c.open();
    } catch (const InputError& e) {  // real data absent: say so, go on
      skipped_cases.push_back({{"case", c.name}, {"reason", e.what()}});
      continue;
    }
    const fs::path dir = out / "cases" / c.name;
    fs::create_directories(dir);
    json r = evaluate_filters(*seq, default_method_factory(), c.eval, dir);
    r["case"] = c.name;
    r["group"] = c.group;
    r["note"] = c.note;
    if (c.name.rfind("tum_office", 0) == 0) r["role"] = tum_plane_role(r);
    for (const auto& f : r["figures_skipped"]) figures_skipped.push_back(c.name + "/" + f.get<std::string>());
    write_result_json(out / "cases" / (c.name + ".json"), r, false);
    if (c.name == "thesis-wall-1.0") timing_frame = seq->read(0);
    results[c.name] = r;
  }

  // ---- ablation (which part of msda earns its place), first frame of every case ---------------
  // Synthetic and real cases in separate tables (each with its own mean ratio): the synthetic
  // ones have ground truth and depth edges, the real ones only the plane-fit residual.
  const std::vector<std::string>& variants = default_ablation_variants();
  std::vector<std::pair<std::string, json>> ablation_rows, ablation_real_rows;
  json ablation_json = json::object();
  for (const auto& c : cases) {
    if (!results.contains(c.name)) continue;
    if (o.quick && c.name != "thesis-wall-1.0" && c.name != "room" && c.name != "walls_seq") continue;
    FilterEvalOptions ao = c.eval;
    ao.methods = variants;
    ao.frames = 1;
    ao.write_meshes = false;
    ao.figure_methods.clear();
    auto seq = c.open();
    json r = evaluate_filters(*seq, default_method_factory(), ao);
    (c.group == "real" ? ablation_real_rows : ablation_rows).emplace_back(c.name, r);
    ablation_json[c.name] = r["methods"];
  }
  std::ostringstream abl;
  abl << "## Ablation: msda with each part switched off\n\n"
      << "RMSE (mm) of the fit residual in the case's region, (ratio to bilateral-kinfu), and, "
         "where the scene has depth edges, the edge-band RMSE and the fraction of flying pixels "
         "in that band; first frame of each case, CPU. `msda:k=v` is msda with option k set to v "
         "(`direction=0`: f_e = 1; `multiscale=0`: the largest window everywhere; `slope=0`: the "
         "literal range kernel on D(q)). Direction-awareness: compare `msda` with "
         "`msda:direction=0` (next to the plane-slope term) and `msda:slope=0` with "
         "`msda:slope=0:direction=0` (the thesis' literal filter).\n\n"
      << "### Synthetic cases\n\n"
      << ablation_markdown(ablation_rows, variants);
  if (!ablation_real_rows.empty())
    abl << "\n### Real frames (regions as in summary.md)\n\n"
        << ablation_markdown(ablation_real_rows, variants);

  // ---- timing (Tables 3.1 and 3.2) ------------------------------------------------------------
  const int reps = o.quick ? 2 : 5;
  json timing = {{"cpu", json::object()}, {"gpu", nullptr}};
  const bool gpu_here = cuda_available();
  if (!timing_frame.depth.empty()) {
    timing["cpu"]["msda_stages"] = time_msda_stages(timing_frame, Device::CPU, reps);
    timing["cpu"]["bilateral-kinfu_ms"] = time_filter("bilateral-kinfu", timing_frame, Device::CPU, reps);
    timing["cpu"]["msda_ms"] = time_filter("msda", timing_frame, Device::CPU, reps);
    if (gpu_here) {
      json g;
      g["msda_stages"] = time_msda_stages(timing_frame, Device::CUDA, 20);
      g["bilateral-kinfu_ms"] = time_filter("bilateral-kinfu", timing_frame, Device::CUDA, 20);
      g["msda_ms"] = time_filter("msda", timing_frame, Device::CUDA, 20);
      g["device"] = cuda_device_name();
      timing["gpu"] = g;
    }
  }
  const fs::path gpu_dir = o.gpu_results.empty() ? o.out.parent_path() / "gpu" : o.gpu_results;
  const json gpu_file = load_gpu_results(gpu_dir);
  const json env = io::environment_json();
  {
    json t = {{"task", "filter-timing"}, {"timing", timing}};
    write_result_json(out / "timing.json", t, false);
  }

  // ---- tables ----------------------------------------------------------------------------------
  const std::string cpu_name = env.value("cpu", std::string("unknown CPU"));
  const std::string gpu_name = gpu_here ? cuda_device_name()
                               : gpu_file.contains("device") ? gpu_file["device"].get<std::string>()
                               // scripts/record_gpu_run.py stamps the card into the benchmark context
                               : gpu_file.contains("context") && gpu_file["context"].contains("gpu")
                                   ? gpu_file["context"]["gpu"].get<std::string>() + ", commit " +
                                         gpu_file["context"].value("tele3d_commit", std::string("?"))
                                   : std::string();
  auto gpu_cell = [&](const char* timing_key, const std::string& bench_name) -> std::string {
    if (timing["gpu"].is_object()) {
      const json& st = timing["gpu"]["msda_stages"];
      if (st.contains(timing_key)) return f2(st[timing_key], 3);
      if (timing["gpu"].contains(timing_key)) return f2(timing["gpu"][timing_key], 3);
    }
    if (gpu_file.contains("timing")) {
      const json& g = gpu_file["timing"];
      if (g.contains("msda_stages") && g["msda_stages"].contains(timing_key))
        return f2(g["msda_stages"][timing_key], 3);
      if (g.contains(timing_key)) return f2(g[timing_key], 3);
    }
    const json e = gpu_entry(gpu_file, bench_name);
    if (e.is_number()) return f2(e, 3);
    return "not measured on this machine";
  };
  std::ostringstream t31, t32;
  json cs = timing["cpu"].value("msda_stages", json::object());
  if (!cs.is_object()) cs = json::object();
  t31 << "## Table 3.1: msda time per stage, CPU vs GPU (640x480, thesis-wall-1.0)\n\n"
      << "CPU: " << cpu_name << " (" << env.value("cpu_threads", 0) << " threads, measured in this run)  \n"
      << "GPU: " << (gpu_name.empty() ? "none on this machine" : gpu_name)
      << (gpu_here ? " (measured in this run)" : gpu_file["files"].empty() ? "" : " (from " + gpu_dir.string() + ")")
      << "\n\n| stage | CPU (ms) | GPU (ms) | thesis CPU (ms) | thesis GPU, GTX 580 (ms) |\n|---|---|---|---|---|\n"
      << "| multi-scale analysis | " << f2(cs.value("multiscale_ms", json()), 2) << " | "
      << gpu_cell("multiscale_ms", depth::bench_names::kMsdaMultiscale) << " | 26968 | 3.3209 |\n"
      << "| direction-aware analysis | " << f2(cs.value("direction_ms", json()), 2) << " | "
      << gpu_cell("direction_ms", depth::bench_names::kMsdaDirection) << " | 16825 | 0.5780 |\n"
      << "| data filtering | " << f2(cs.value("filtering_ms", json()), 2) << " | "
      << gpu_cell("filtering_ms", depth::bench_names::kMsdaFilter) << " | 4121 | 5.1491 |\n"
      << "| total (device-resident) | " << f2(cs.value("total_ms", json()), 2) << " | "
      << gpu_cell("total_ms", depth::bench_names::kMsdaStages) << " | 47914 | 9.0480 |\n\n"
      << "Whole filter with upload and download: CPU msda " << f2(timing["cpu"].value("msda_ms", json()), 2)
      << " ms, CPU bilateral-kinfu " << f2(timing["cpu"].value("bilateral-kinfu_ms", json()), 2)
      << " ms; GPU msda " << [&] {
           const std::string c = gpu_cell("msda_ms", depth::bench_names::kMsdaTransfers);
           return c.find("not measured") == std::string::npos ? c + " ms" : c;
         }() << ".\n";
  t32 << "## Table 3.2: bilateral filter vs msda, time per frame (ms)\n\n"
      << "CPU columns: measured by `tele3d eval filter` in this run on " << cpu_name
      << ". GPU columns: " << (gpu_name.empty() ? "not measured on this machine" : gpu_name) << ".\n\n"
      << "| data set | bilateral-kinfu CPU | msda CPU | bilateral-kinfu GPU | msda GPU |\n|---|---|---|---|---|\n";
  for (const char* n : {"thesis-wall-1.0", "thesis-wall-1.5", "thesis-cylinder-1.0",
                        "thesis-cylinder-1.5", "room", "actor-1"}) {
    if (!results.contains(n)) continue;
    const json& m = results[n]["methods"];
    auto ms = [&](const char* k) { return m.contains(k) ? f2(m[k]["ms_per_frame"], 2) : "n/a"; };
    // Per-case GPU times only when measured here (same frame size for all cases: 640x480).
    t32 << "| " << n << " | " << ms("bilateral-kinfu") << " | " << ms("msda") << " | "
        << gpu_cell("bilateral-kinfu_ms", depth::bench_names::kBilateralTransfers) << " | "
        << gpu_cell("msda_ms", depth::bench_names::kMsdaTransfers) << " |\n";
  }
  t32 << "\nThesis (GTX 580, GPU): bilateral 2.9961-3.0634 ms, msda 8.6158-10.1719 ms.\n";

  // ---- comparison and target checks ---------------------------------------------------------
  std::ostringstream cmp, chk;
  std::vector<std::string> method_cols;
  for (const auto& [name, r] : results.items())
    for (const auto& [m, v] : r["methods"].items())
      if (std::find(method_cols.begin(), method_cols.end(), m) == method_cols.end())
        method_cols.push_back(m);
  cmp << "## Comparison: fit-residual RMSE in mm (RMSE against the exact ground-truth surface in "
         "brackets, synthetic cases; edge-band RMSE for edge scenes)\n\n| case | surface |";
  for (const auto& m : method_cols) cmp << " " << m << " |";
  cmp << "\n|---|---|";
  for (std::size_t i = 0; i < method_cols.size(); ++i) cmp << "---|";
  cmp << "\n";
  for (const auto& [name, r] : results.items()) {
    cmp << "| " << name << (r.contains("role") ? " (" + r["role"].get<std::string>() + ")" : "")
        << " | " << r["surface"].get<std::string>() << " |";
    for (const auto& m : method_cols) {
      if (!r["methods"].contains(m)) {
        cmp << " - |";
        continue;
      }
      const json& v = r["methods"][m];
      cmp << " " << f2(v["rmse_mm"]);
      if (r["group"] == "edge") cmp << " (edge " << f2(v["edge_rmse_mm"]) << ")";
      else if (v["gt_rmse_mm"].is_number()) cmp << " [" << f2(v["gt_rmse_mm"]) << "]";
      cmp << " |";
    }
    cmp << "\n";
  }
  json checks = json::array();
  auto metric = [&](const std::string& c, const std::string& m, const std::string& k) -> double {
    if (!results.contains(c) || !results[c]["methods"].contains(m)) return NAN;
    const json& v = results[c]["methods"][m][k];
    return v.is_number() ? v.get<double>() : NAN;
  };
  auto add_check = [&](const std::string& what, bool pass, const std::string& detail) {
    checks.push_back({{"target", what}, {"pass", pass}, {"detail", detail}});
  };
  std::vector<double> ratios, gt_ratios;
  bool every = true, every_gt = true, any = false;
  std::ostringstream det, det_gt;
  for (const auto& [name, r] : results.items()) {
    const std::string g = r["group"];
    if (g != "thesis" && g != "distance" && g != "slant") continue;
    const double a = metric(name, "msda", "rmse_mm"), b = metric(name, "bilateral-kinfu", "rmse_mm");
    const double ga = metric(name, "msda", "gt_rmse_mm"), gb = metric(name, "bilateral-kinfu", "gt_rmse_mm");
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    any = true;
    every &= a < b;
    ratios.push_back(a / b);
    det << name << " " << f2(a) << "/" << f2(b) << "; ";
    if (std::isfinite(ga) && std::isfinite(gb)) {
      every_gt &= ga < gb;
      gt_ratios.push_back(ga / gb);
      det_gt << name << " " << f2(ga) << "/" << f2(gb) << "; ";
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? NAN : s / v.size();
  };
  if (any) {
    add_check("synthetic: msda fit RMSE < bilateral-kinfu in every case", every,
              "msda/bilateral-kinfu mm: " + det.str());
    add_check("synthetic: mean RMSE ratio msda/bilateral-kinfu <= 0.75", mean(ratios) <= 0.75,
              "mean ratio " + f2(mean(ratios), 3));
    add_check("synthetic (vs exact GT surface): msda < bilateral-kinfu in every case", every_gt,
              det_gt.str());
    add_check("synthetic (vs exact GT surface): mean ratio <= 0.75", mean(gt_ratios) <= 0.75,
              "mean ratio " + f2(mean(gt_ratios), 3));
  }
  for (const char* c : {"room", "actor-1"}) {
    const double a = metric(c, "msda", "edge_rmse_mm"), b = metric(c, "bilateral-kinfu", "edge_rmse_mm");
    if (std::isfinite(a) && std::isfinite(b))
      add_check(std::string(c) + ": msda edge RMSE <= bilateral-kinfu", a <= b,
                f2(a) + " vs " + f2(b) + " mm (on the raw input's valid pixels: " +
                    f2(metric(c, "msda", "edge_rmse_common_mm")) + " vs " +
                    f2(metric(c, "bilateral-kinfu", "edge_rmse_common_mm")) +
                    " mm; band pixels measured " + f2(metric(c, "msda", "edge_valid_fraction"), 3) +
                    " vs " + f2(metric(c, "bilateral-kinfu", "edge_valid_fraction"), 3) +
                    "; flying " + f2(metric(c, "msda", "flying_fraction"), 4) + " vs " +
                    f2(metric(c, "bilateral-kinfu", "flying_fraction"), 4) + ")");
  }
  for (const char* c : {"walls_seq", "tum_office-plane0", "tum_office-plane1"}) {
    const double a = metric(c, "msda", "rmse_mm"), b = metric(c, "bilateral-kinfu", "rmse_mm");
    if (std::isfinite(a) && std::isfinite(b)) {
      std::string label = c;
      if (results[c].contains("role")) label += " (" + results[c]["role"].get<std::string>() + ")";
      add_check(label + ": msda plane-fit residual < bilateral-kinfu", a < b,
                f2(a) + " vs " + f2(b) + " mm");
    }
  }
  int passed = 0;
  chk << "## Targets of issue 4\n\n| target | result | detail |\n|---|---|---|\n";
  for (const auto& c : checks) {
    passed += c["pass"].get<bool>();
    chk << "| " << c["target"].get<std::string>() << " | " << (c["pass"].get<bool>() ? "PASS" : "FAIL")
        << " | " << c["detail"].get<std::string>() << " |\n";
  }

  std::ostringstream md;
  md << "# Thesis chapter 3: depth filtering, reproduced\n\n"
     << "Generated by `tele3d reproduce filter --out " << o.out.string() << (o.quick ? " --quick" : "")
     << "` (never edited by hand). Commit " << env.value("commit", std::string("?")) << ", build "
     << env.value("build_type", std::string("?")) << ", " << env.value("time_utc", std::string()) << ".  \n"
     << "Machine: " << cpu_name << "; GPU: " << (gpu_name.empty() ? "none" : gpu_name) << ".\n\n"
     << "Metrics: per method, the surface (plane by RANSAC + orthogonal least squares, cylinder by "
        "Ceres with a Huber loss) is fitted to that method's points of the region (ground-truth "
        "object on synthetic data, automatically found plane on real frames, except the partition of "
        "tum_office: a stated ROI, the polygon `" << kTumPartitionRoi << "` in depth pixels); `rmse_mm` is the RMS "
        "orthogonal residual over all region points. In brackets: RMS orthogonal distance to the "
        "exact ground-truth surface. Per-case JSON/CSV/PNG in `cases/`.\n\n"
     << chk.str() << "\n" << passed << " of " << checks.size() << " targets pass.\n\n"
     << cmp.str() << "\n" << abl.str() << "\n" << t31.str() << "\n" << t32.str() << "\n";
  if (!skipped_cases.empty()) {
    md << "## Cases skipped\n\n";
    for (const auto& s : skipped_cases)
      md << "- " << s["case"].get<std::string>() << ": " << s["reason"].get<std::string>() << "\n";
  }
  if (!figures_skipped.empty()) {
    md << "\n## Figures skipped (no Python with matplotlib found)\n\n";
    for (const auto& f : figures_skipped) md << "- " << f << "\n";
  }
  {
    std::ofstream f(out / "summary.md");
    f << md.str();
    std::ofstream a(out / "table_3_1.md");
    a << t31.str();
    std::ofstream b(out / "table_3_2.md");
    b << t32.str();
    std::ofstream ab(out / "ablation.md");
    ab << abl.str();
  }
  json summary = {{"task", "reproduce-filter"}, {"quick", o.quick}, {"checks", checks},
                  {"cases", json::array()}, {"skipped_cases", skipped_cases},
                  {"figures_skipped", figures_skipped}, {"timing", timing},
                  {"gpu_results", gpu_file}, {"ablation", {{"variants", variants}, {"cases", ablation_json}}}};
  for (const auto& [name, r] : results.items()) summary["cases"].push_back(name);
  write_result_json(out / "summary.json", summary, false);
  out.commit();
  return summary;
}

}  // namespace t3d::eval
