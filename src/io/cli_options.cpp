#include "io/cli_options.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace t3d::io {

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, separator);)
    if (!item.empty()) out.push_back(item);
  return out;
}

void require_unique(const std::vector<std::string>& items, const std::string& option) {
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (items[i] == items[j]) throw UsageError(option + " lists '" + items[i] + "' twice");
}

std::vector<std::string> split_unique_list(const std::string& text, const std::string& option) {
  std::vector<std::string> out = split_list(text);
  require_unique(out, option);
  return out;
}

Intrinsics parse_intrinsics(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  float v[4];
  for (float& x : v)
    if (!(in >> x)) throw UsageError("--intrinsics \"" + text + "\": expected fx,fy,cx,cy");
  std::string rest;
  if (in >> rest) throw UsageError("--intrinsics \"" + text + "\": expected exactly 4 numbers fx,fy,cx,cy");
  const Intrinsics k{v[0], v[1], v[2], v[3]};
  for (float x : v)
    if (!std::isfinite(x)) throw UsageError("--intrinsics \"" + text + "\": values must be finite");
  if (k.fx <= 0 || k.fy <= 0) throw UsageError("--intrinsics \"" + text + "\": fx and fy must be positive");
  return k;
}

std::map<std::string, std::string> parse_params(const std::vector<std::string>& items) {
  std::map<std::string, std::string> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("parameter \"" + item + "\": expected key=value");
    const std::string key = item.substr(0, eq);
    if (!out.emplace(key, item.substr(eq + 1)).second) throw UsageError("parameter \"" + key + "\" given twice");
  }
  return out;
}

double param_number(const std::map<std::string, std::string>& params, const std::string& key, double fallback) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  try {
    std::size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used == it->second.size()) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("parameter " + key + "=" + it->second + ": not a number");
}

ReaderOptions InputOptions::reader() const {
  ReaderOptions o;
  o.format = format;
  if (depth_scale < 0 || !std::isfinite(depth_scale)) throw UsageError("--depth-scale must be positive");
  o.depth_scale = depth_scale;
  if (!intrinsics.empty()) o.intrinsics = parse_intrinsics(intrinsics);
  return o;
}

std::pair<int, int> InputOptions::range(int frames) const {
  if (first < 0) throw UsageError("--first must be >= 0");
  if (last >= 0 && last < first) throw UsageError("--last must be >= --first");
  const int end = last < 0 ? frames : std::min(frames, last + 1);
  if (first >= end)
    throw UsageError("frame range [" + std::to_string(first) + ", " + std::to_string(last) +
                     "] selects no frame of a sequence of " + std::to_string(frames));
  return {first, end};
}

void add_input_options(CLI::App& app, InputOptions& o, bool frame_range) {
  app.add_option("--format", o.format, "input format: auto, tele3d, tum, nyu, sun, pcl, icl, pairs")
      ->check(CLI::IsMember({"auto", "tele3d", "tum", "nyu", "sun", "pcl", "icl", "pairs"}))
      ->capture_default_str();
  app.add_option("--depth-scale", o.depth_scale,
                 "depth units per metre of the stored 16-bit values (tum 5000, pcl/icl/pairs 1000)");
  app.add_option("--intrinsics", o.intrinsics, "fx,fy,cx,cy overriding the format's default");
  if (frame_range) {
    app.add_option("--first", o.first, "first frame (0-based)")->capture_default_str();
    app.add_option("--last", o.last, "last frame, inclusive (default: the last)");
  }
}

}  // namespace t3d::io
