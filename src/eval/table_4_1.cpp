#include "eval/table_4_1.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace t3d::eval {

using nlohmann::json;

namespace {
const char* const kBackground = "foreground/background_640x480";
const char* const kPreprocess = "foreground/preprocess_640x480";
const char* const kTrimap = "foreground/trimap_640x480";
// Stage 4 on CUDA is timed on actor-1 frames (the CPU row's sequence) and, as a lighter case, on
// the synthetic ellipse band of matting/temporal_640x480 (a thin band; ~28 CG iterations against
// actor-1's ~100): the table gives both and an online total with each.
const char* const kTemporalActor = "matting/temporal_actor1_640x480";
const char* const kTemporalEllipse = "matting/temporal_640x480";
const char* const kPipeline = "pipeline/online_actor1_640x480";  // benchmarks/bench_pipeline.cpp

// "CUDA: <stage> from <card, commit>" lines (the runs may differ per stage).
std::string cuda_sources(const json& stages, const json& pipeline_run) {
  std::ostringstream s;
  s << "\nCUDA columns (recorded GPU runs in results/gpu, transfers counted as the thesis does):\n";
  for (const json& r : stages)
    s << "- " << r["stage"].get<std::string>() << ": "
      << (r["cuda_run"].is_string() ? r["cuda_run"].get<std::string>() : std::string("not measured")) << "\n";
  s << "- whole pipeline on actor-1 frames: "
    << (pipeline_run.is_string() ? pipeline_run.get<std::string>() : std::string("not measured")) << "\n";
  return s.str();
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
}  // namespace

std::string format_significant(double v, int prec) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(prec);
  s << v;
  return s.str();
}

std::vector<std::string> table_4_1_summed_benches() {
  return {kPreprocess, kTrimap, kTemporalActor, kTemporalEllipse};
}

Table41 make_table_4_1(const Table41Cpu& cpu, const json& gpu) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Row {
    std::string name;
    double cpu_ms;
    std::string bench;
  };
  const std::vector<Row> stages{{"1. background modeling", cpu.background_ms, kBackground},
                                {"2. preprocessing (incl. upload)", cpu.preprocess_ms, kPreprocess},
                                {"3. trimap generation", cpu.trimap_ms, kTrimap},
                                {"4. temporal matting, actor-1 frames", cpu.temporal_ms, kTemporalActor},
                                {"4'. temporal matting, synthetic ellipse band (CUDA only)", nan, kTemporalEllipse}};
  auto cuda_ms = [&](const std::string& bench) {
    return gpu.contains("ms") && gpu["ms"].contains(bench) ? gpu["ms"][bench].get<double>() : nan;
  };
  auto run_of = [&](const std::string& bench) {
    return gpu.contains("commit") && gpu["commit"].contains(bench) ? gpu["commit"][bench] : json(nullptr);
  };
  auto cells = [](double ms, const char* missing) {
    return std::isfinite(ms) ? format_significant(ms, 4) + " | " + format_significant(1000.0 / ms, 4)
                             : std::string(missing) + " | -";
  };
  const char* const unmeasured = "not measured on this machine";
  Table41 t;
  t.json = {{"stages", json::array()}, {"gpu_files", gpu.value("files", json::array())}, {"frames", cpu.frames},
            {"sequence", cpu.sequence}};
  std::ostringstream md;
  md << "CPU: measured in this run on " << cpu.sequence << " (" << cpu.frames << " frames through stages 1-3, "
     << cpu.matted << " matted), " << cpu.cpu << ".\n\n"
     << "| stage | CPU ms | CPU fps | CUDA ms | CUDA fps |\n|---|---|---|---|---|\n";
  for (const Row& r : stages) {
    const double g = cuda_ms(r.bench);
    t.json["stages"].push_back({{"stage", r.name}, {"cpu_ms", number_or_null(r.cpu_ms)},
                                {"cuda_ms", number_or_null(g)},
                                {"cuda_run", std::isfinite(g) ? run_of(r.bench) : json(nullptr)}});
    md << "| " << r.name << " | " << cells(r.cpu_ms, "-") << " | " << cells(g, unmeasured) << " |\n";
  }
  const double cpu_online = cpu.preprocess_ms + cpu.trimap_ms + cpu.temporal_ms;
  const double gpu_front = cuda_ms(kPreprocess) + cuda_ms(kTrimap);  // NaN if one is missing
  const double gpu_online = gpu_front + cuda_ms(kTemporalActor);
  const double gpu_online_ellipse = gpu_front + cuda_ms(kTemporalEllipse);
  md << "| online total (stages 2-4), actor-1 frames | " << cells(cpu_online, "-") << " | "
     << cells(gpu_online, unmeasured) << " |\n";
  md << "| online total (stages 2-4) with 4' | - | - | " << cells(gpu_online_ellipse, unmeasured) << " |\n";
  const double cpu_all = cpu_online + cpu.background_ms;
  const double g_all = cuda_ms(kPipeline);
  md << "| whole pipeline on actor-1 frames (stages 1-4, one loop, transfers) | " << cells(cpu_all, "-") << " | "
     << cells(g_all, unmeasured) << " |\n";
  t.json["pipeline_cpu_ms"] = cpu_all;
  t.json["pipeline_cuda_ms"] = number_or_null(g_all);
  t.json["pipeline_cuda_run"] = std::isfinite(g_all) ? run_of(kPipeline) : json(nullptr);
  t.json["online_cuda_ms"] = number_or_null(gpu_online);
  t.json["online_cuda_ms_ellipse"] = number_or_null(gpu_online_ellipse);
  t.json["online_cpu_ms"] = cpu_online;
  t.json["closed_form_cpu_ms"] = cpu.closed_form_ms;
  md << cuda_sources(t.json["stages"], t.json["pipeline_cuda_run"]);
  t.markdown = md.str();
  return t;
}

}  // namespace t3d::eval
