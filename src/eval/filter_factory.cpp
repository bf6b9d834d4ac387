// The evaluation's view of the filter registry: FilterMethod adapters over depth::DepthFilter
// made by baselines::make_filter, plus the identity "none" (the raw input).
#include <algorithm>
#include <memory>

#include "core/errors.h"
#include "eval/filter_eval.h"

#if __has_include("baselines/filter_methods.h")
#include "baselines/filter_methods.h"
#define T3D_HAVE_FILTER_REGISTRY 1
#endif

namespace t3d::eval {

namespace {
// The methods of issue 4 in the order of the comparison tables.
const std::vector<std::string> kAllMethods = {"none",           "bilateral-kinfu", "bilateral-11",
                                              "msda",           "joint-bilateral", "guided",
                                              "rs-spatial",     "rs-temporal",     "depth-cleaner"};

FilterMethod identity() {
  FilterMethod m;
  m.name = "none";
  m.process = [](const Frame& in, Frame& out) { out = in.clone(); };
  m.reset = [] {};
  return m;
}
}  // namespace

std::vector<std::string> available_methods() {
#ifdef T3D_HAVE_FILTER_REGISTRY
  std::vector<std::string> names = baselines::filter_method_names();
  if (std::find(names.begin(), names.end(), "none") == names.end()) names.insert(names.begin(), "none");
  return names;
#else
  (void)kAllMethods;
  return {"none"};
#endif
}

MethodFactory default_method_factory() {
  return [](const std::string& name, Device device) -> FilterMethod {
    if (name == "none") return identity();
#ifdef T3D_HAVE_FILTER_REGISTRY
    std::shared_ptr<depth::DepthFilter> f(baselines::make_filter(name, {}, device));
    FilterMethod m;
    m.name = name;
    m.process = [f](const Frame& in, Frame& out) { f->process(in, out); };
    m.reset = [f] { f->reset(); };
    return m;
#else
    (void)device;
    throw UsageError("unknown filter method '" + name +
                     "' (this build has no filter registry; known: none)");
#endif
  };
}

}  // namespace t3d::eval
