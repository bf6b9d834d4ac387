#include "eval/gpu_results.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace t3d::eval {

std::vector<std::filesystem::path> gpu_result_files(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, fs::path>> dated;
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return {};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".json") continue;
    std::ifstream f(e.path());
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
    std::string date;
    if (!j.is_discarded() && j.contains("context") && j["context"].is_object())
      date = j["context"].value("date", std::string());
    dated.emplace_back(date, e.path());
  }
  std::sort(dated.begin(), dated.end());
  std::vector<fs::path> out;
  for (auto& d : dated) out.push_back(std::move(d.second));
  return out;
}

std::optional<double> cuda_median_ms(const nlohmann::json& b) {
  if (!b.is_object() || b.value("name", "").find("/cuda") == std::string::npos) return std::nullopt;
  const std::string agg = b.value("aggregate_name", "");
  if (!agg.empty() && agg != "median") return std::nullopt;
  // A case run with non-default temporal matting options (T3D_BENCH_TEMPORAL, labelled with its
  // spec) is a variant study, not the method's figure.
  if (b.value("label", "").rfind("temporal:", 0) == 0) return std::nullopt;
  if (!b.contains("real_time") || !b["real_time"].is_number()) return std::numeric_limits<double>::quiet_NaN();
  const std::string unit = b.value("time_unit", "ns");
  return b["real_time"].get<double>() * (unit == "ms" ? 1.0 : unit == "us" ? 1e-3 : unit == "s" ? 1e3 : 1e-6);
}

nlohmann::json gpu_cuda_entries(const std::filesystem::path& dir, const std::vector<std::string>& together) {
  using nlohmann::json;
  json found = {{"files", json::array()}, {"ms", json::object()}, {"commit", json::object()}};
  json complete;  // the newest run that holds every `together` entry: {"ms": ..., "run": ...}
  for (const std::filesystem::path& path : gpu_result_files(dir)) {  // oldest first
    std::ifstream f(path);
    const json j = json::parse(f, nullptr, false);
    if (j.is_discarded() || !j.contains("benchmarks") || !j["benchmarks"].is_array()) continue;
    found["files"].push_back(path.filename().string());
    if (j.contains("context")) found["context"] = j["context"];
    const std::string run = j.contains("context") && j["context"].is_object()
                                ? j["context"].value("gpu", std::string("?")) + ", commit " +
                                      j["context"].value("tele3d_commit", std::string("?"))
                                : path.filename().string();
    json ms = json::object();
    for (const auto& b : j["benchmarks"]) {
      const std::optional<double> t = cuda_median_ms(b);
      if (!t || !std::isfinite(*t)) continue;
      const std::string name = b.value("name", "");
      const std::string key = name.substr(0, name.find("/cuda"));
      ms[key] = *t;
      found["ms"][key] = *t;
      found["commit"][key] = run;
    }
    bool all = !together.empty();
    for (const std::string& k : together) all = all && ms.contains(k);
    if (all) complete = {{"ms", ms}, {"run", run}};
  }
  if (!complete.is_null())
    for (const std::string& k : together) {
      found["ms"][k] = complete["ms"][k];
      found["commit"][k] = complete["run"];
    }
  return found;
}

}  // namespace t3d::eval
