#pragma once
// Table 4.1 of the thesis (ms and fps per stage of the foreground pipeline, CPU and CUDA), built
// from this run's CPU stage times and the recorded GPU runs (gpu_results.h). Used by
// `tele3d reproduce matte`; on its own so that its sums and its "not measured" cells are tested.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace t3d::eval {

// CPU side, measured in the reproduction run (ms per frame; NaN where a stage was not timed).
struct Table41Cpu {
  std::string sequence;     // the sequence the CPU rows were measured on
  std::string cpu;          // the CPU's name
  int frames = 0;           // frames through stages 1-3
  int matted = 0;           // frames matted
  double background_ms = 0, preprocess_ms = 0, trimap_ms = 0;  // stages 1-3 (preprocess incl. upload)
  double temporal_ms = 0;   // stage 4, temporal matting
  double closed_form_ms = 0;
};

// The benchmark cases (names before "/cuda") whose CUDA figures are summed into the online
// totals; gpu_cuda_entries(dir, table_4_1_summed_benches()) takes them all from one run.
std::vector<std::string> table_4_1_summed_benches();

struct Table41 {
  nlohmann::json json;   // stages[] {stage, cpu_ms, cuda_ms, cuda_run}, online and pipeline totals
  std::string markdown;  // the table, then where each CUDA figure comes from
};

// `gpu`: gpu_cuda_entries' result ({"ms": {bench: ms}, "commit": {bench: run}, "files": [...]}).
// Online total = stages 2-4 (the 300 fps target counts these); the rows with 4' take
// stage 4 on the synthetic ellipse band; the whole-pipeline row is its own benchmark (stages 1-4
// in one loop, transfers included) on CUDA and the sum of stages 1-4 on the CPU.
Table41 make_table_4_1(const Table41Cpu& cpu, const nlohmann::json& gpu);

// v with `prec` significant digits; "-" when not finite.
std::string format_significant(double v, int prec = 3);

}  // namespace t3d::eval
