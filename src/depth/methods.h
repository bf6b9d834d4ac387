#pragma once
// The registry of the depth filters implemented in this library (no OpenCV): name ->
// description, options, backends, factory. src/baselines/filter_methods.h adds the
// OpenCV-backed baselines and is the one entry point for tools and the evaluation.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "depth/depth_filter.h"
#include "depth/options.h"

namespace t3d::depth {

struct FilterMethod {
  std::string name;
  std::string description;
  std::vector<OptionSpec> options;
  bool has_cuda;  // false: asked for CUDA, it runs on the CPU (device() says so)
  std::function<std::unique_ptr<DepthFilter>(const ParamMap&, Device)> make;
};

// none, msda, bilateral-kinfu, bilateral-11, rs-spatial, rs-temporal.
const std::vector<FilterMethod>& depth_methods();

// The identity filter (`none`).
class NoFilter : public DepthFilter {
 public:
  explicit NoFilter(Device d) : DepthFilter(d) {}
  std::string name() const override { return "none"; }

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override { out.copy_from(in.depth); }
};

}  // namespace t3d::depth
