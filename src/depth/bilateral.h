#pragma once
// bilateral-kinfu / bilateral-11: the bilateral filter of PCL KinectFusion (gpu/kinfu
// bilateral_pyrdown.cu): window (2R+1)^2 with R = 6 (13x13), sigma_space 4.5 px, sigma_color
// 30 mm; bilateral-11 is the same with R = 5 (the thesis' "11x11"). Both backends, one kernel.
#include <vector>

#include "depth/depth_filter.h"
#include "depth/options.h"

namespace t3d::depth {

struct BilateralOptions {
  int radius = 6;             // window (2R+1)^2; PCL: R = 6
  float sigma_space = 4.5f;   // px; PCL: 4.5
  float sigma_color = 30.f;   // mm (converted to depth units with the frame's depth scale)
  static std::vector<OptionSpec> specs(int default_radius);
  static BilateralOptions from(const std::string& method, const ParamMap& params,
                               int default_radius);
};

class BilateralKinfuFilter : public DepthFilter {
 public:
  BilateralKinfuFilter(std::string name, const BilateralOptions& options, Device backend);
  std::string name() const override { return name_; }
  const BilateralOptions& options() const { return opt_; }
  // Filters device-resident depth (on device()) with `depth_scale` units per metre.
  void run(ImageView<const std::uint16_t> in, ImageView<std::uint16_t> out, float depth_scale);

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override;

 private:
  void build_tables(float depth_scale);
  std::string name_;
  BilateralOptions opt_;
  float table_scale_ = 0.f;
  Image<float> space_w_, color_w_;
};

}  // namespace t3d::depth
