#include "depth/bilateral.h"

#include <cmath>

#include "kernels/depth_filter/depth_filter.h"

namespace t3d::depth {

std::vector<OptionSpec> BilateralOptions::specs(int default_radius) {
  return {
      {"radius", double(default_radius), 1, 20, "window half size R, window (2R+1)^2 px", true},
      {"sigma_space", 4.5, 0.1, 100, "spatial Gaussian sigma in pixels (PCL: 4.5)"},
      {"sigma_color", 30, 0.1, 10000, "range Gaussian sigma in mm (PCL: 30)"},
  };
}

BilateralOptions BilateralOptions::from(const std::string& method, const ParamMap& params,
                                        int default_radius) {
  const OptionValues v(method, specs(default_radius), params);
  BilateralOptions o;
  o.radius = v.integer("radius");
  o.sigma_space = float(v["sigma_space"]);
  o.sigma_color = float(v["sigma_color"]);
  return o;
}

BilateralKinfuFilter::BilateralKinfuFilter(std::string name, const BilateralOptions& options,
                                           Device backend)
    : DepthFilter(backend), name_(std::move(name)), opt_(options) {}

void BilateralKinfuFilter::build_tables(float depth_scale) {
  if (table_scale_ == depth_scale && !space_w_.empty()) return;
  const int R = opt_.radius, D = 2 * R + 1;
  // PCL passes 0.5 / sigma^2 ("sigma_*2_inv_half") and evaluates exp(-(space2*a + color2*b)).
  const double ss_inv_half = 0.5 / (double(opt_.sigma_space) * opt_.sigma_space);
  const double sc_units = double(opt_.sigma_color) * depth_scale / 1000.0;
  const double sc_inv_half = 0.5 / (sc_units * sc_units);
  Image<float> space(D * D, 1, Device::CPU);
  for (int dy = -R; dy <= R; ++dy)
    for (int dx = -R; dx <= R; ++dx)
      space(( dy + R) * D + dx + R, 0) = float(std::exp(-(dx * dx + dy * dy) * ss_inv_half));
  // Range weights until they underflow float (exp(-87) ~ 1.6e-38); 0 beyond.
  const int n = int(std::ceil(std::sqrt(87.0 / sc_inv_half))) + 1;
  Image<float> color(n, 1, Device::CPU);
  for (int d = 0; d < n; ++d) color(d, 0) = float(std::exp(-double(d) * d * sc_inv_half));
  space_w_ = space.to(device());
  color_w_ = color.to(device());
  table_scale_ = depth_scale;
}

void BilateralKinfuFilter::run(ImageView<const std::uint16_t> in, ImageView<std::uint16_t> out,
                               float depth_scale) {
  build_tables(depth_scale);
  bilateral_kinfu(in, out, opt_.radius, space_w_.data(), color_w_.data(), color_w_.width(),
                  device());
}

void BilateralKinfuFilter::filter(const Frame& in, Image<std::uint16_t>& out) {
  run(in.depth.view(), out.view(), in.depth_scale);
}

}  // namespace t3d::depth
