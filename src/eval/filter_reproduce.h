#pragma once
// `tele3d reproduce filter`: the thesis' chapter-3 experiments from data alone (synthetic captures
// generated on the fly, the real frames of the shared data folder), written as JSON/CSV/PNG per
// case, Tables 3.1 and 3.2 and a summary.md with the target checks.
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "io/sequence_reader.h"

namespace t3d::eval {

struct ReproduceFilterOptions {
  std::filesystem::path out = "results/thesis-ch3";
  std::filesystem::path data_dir;     // shared data (default: $TELE3D_DATA or ../shared/data)
  std::filesystem::path gpu_results;  // folder of GPU timing JSONs (default: <out>/../gpu)
  bool quick = false;  // fewer frames and methods (a smoke run)
  bool force = true;   // replace an existing output folder
};

// Runs everything; returns the summary JSON (also written to <out>/summary.json).
nlohmann::json reproduce_filter(const ReproduceFilterOptions& options);

// A SequenceReader over a synthetic preset rendered on the fly (ground truth included).
std::unique_ptr<io::SequenceReader> synthetic_sequence(const std::string& preset, int frames,
                                                       const std::map<std::string, std::string>& params = {},
                                                       std::uint64_t seed = 1);

// GPU timings from another machine, read from every *.json of `dir`: Google Benchmark JSON
// (tele3d_bench --benchmark_format=json; entries whose name has "/cuda", times in ms) or a
// timing.json written by this command on a CUDA machine. {"files", "entries", ["timing", "device"]}.
nlohmann::json load_gpu_results(const std::filesystem::path& dir);
// The time (ms) of benchmark `bench_name` (depth/bench_names.h) on CUDA in load_gpu_results()'
// output, or null.
nlohmann::json gpu_entry(const nlohmann::json& gpu, const std::string& bench_name);

}  // namespace t3d::eval
