#include "eval/gpu_results.h"

#include <algorithm>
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

}  // namespace t3d::eval
