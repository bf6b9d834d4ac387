#pragma once
// The JSON files of recorded GPU runs (results/gpu: Google Benchmark output stamped by
// scripts/record_gpu_run.py), oldest first by the run's date (context.date), then file name, so
// that a reader taking every file in order lets the newest run's figures win.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace t3d::eval {

std::vector<std::filesystem::path> gpu_result_files(const std::filesystem::path& dir);

// A Google Benchmark entry's real time in ms when it is a CUDA case (its name holds "/cuda") and,
// with repetitions, the median (not the mean, stddev or cv aggregates); nullopt otherwise. NaN
// where the entry has no numeric real_time.
std::optional<double> cuda_median_ms(const nlohmann::json& entry);

// The CUDA entries (".../cuda", Google Benchmark medians) of those runs: {"files": [...],
// "context": newest run's, "ms": {entry without "/cuda": ms}, "commit": {entry: "<card>, commit
// <c>"}}. The newest run holding an entry wins, except that the `together` entries all come from
// the newest run that holds every one of them (where one does): figures that are added up must
// be of one card and commit.
nlohmann::json gpu_cuda_entries(const std::filesystem::path& dir, const std::vector<std::string>& together = {});

}  // namespace t3d::eval
