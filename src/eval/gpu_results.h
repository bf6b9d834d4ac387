#pragma once
// The JSON files of recorded GPU runs (results/gpu: Google Benchmark output stamped by
// scripts/record_gpu_run.py), oldest first by the run's date (context.date), then file name, so
// that a reader taking every file in order lets the newest run's figures win.
#include <filesystem>
#include <vector>

namespace t3d::eval {

std::vector<std::filesystem::path> gpu_result_files(const std::filesystem::path& dir);

}  // namespace t3d::eval
