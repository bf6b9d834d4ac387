#include "baselines/filter_methods.h"

#include "baselines/filter_opencv.h"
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

std::unique_ptr<DepthFilter> make_filter(const std::string& name, const ParamMap& params,
                                         Device backend) {
  const auto& m = filter_method(name);
  if (backend == Device::CUDA && m.has_cuda) require_device(backend);
  return m.make(params, m.has_cuda ? backend : Device::CPU);
}

}  // namespace t3d::baselines
