#include "baselines/filter_methods.h"

#include "baselines/filter_opencv.h"
#include <algorithm>

#include "core/errors.h"

namespace t3d::baselines {

namespace {
const std::vector<depth::FilterMethod>& all_methods() {
  static const std::vector<depth::FilterMethod> all = [] {
    std::vector<depth::FilterMethod> m = depth::depth_methods();
    for (auto& o : opencv_filter_methods()) m.push_back(std::move(o));
    return m;
  }();
  return all;
}
}  // namespace

std::vector<std::string> filter_method_names() {
  std::vector<std::string> names;
  for (const auto& m : all_methods()) names.push_back(m.name);
  return names;
}

const depth::FilterMethod& filter_method(const std::string& name) {
  for (const auto& m : all_methods())
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : all_methods()) known += (known.empty() ? "" : ", ") + m.name;
  throw UsageError("unknown filter method '" + name + "' (known: " + known + ")");
}

std::string split_method_alias(const std::string& name, ParamMap* params) {
  const auto colon = name.find(':');
  if (colon == std::string::npos) return name;
  std::size_t pos = colon + 1;
  while (pos <= name.size()) {
    const auto next = std::min(name.find(':', pos), name.size());
    const std::string kv = name.substr(pos, next - pos);
    if (kv.empty() || kv.find('=') == std::string::npos || kv.front() == '=')
      throw UsageError("method alias '" + name + "': expected method:key=value[:key=value...]");
    if (params) depth::add_param(*params, kv);
    pos = next + 1;
  }
  return name.substr(0, colon);
}

std::unique_ptr<DepthFilter> make_filter(const std::string& name, const ParamMap& params,
                                         Device backend) {
  ParamMap merged;
  const std::string base = split_method_alias(name, &merged);
  for (const auto& [k, v] : params) merged[k] = v;
  const auto& m = filter_method(base);
  if (backend == Device::CUDA && m.has_cuda) require_device(backend);
  return m.make(merged, m.has_cuda ? backend : Device::CPU);
}

}  // namespace t3d::baselines
