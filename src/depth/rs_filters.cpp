#include "depth/rs_filters.h"

#include <cmath>

namespace t3d::depth {

std::vector<OptionSpec> RsDisparity::specs() {
  return {{"focal_px", 580, 100, 5000, "focal length (px) of the disparity conversion"},
          {"baseline_m", 0.075, 0.01, 1, "baseline (m) of the disparity conversion"}};
}

void RsDisparity::to_disparity(const Image<std::uint16_t>& depth, float scale,
                               std::vector<float>& d) const {
  const double k = 32.0 * focal_px * baseline_m * scale;  // d = k / z_units
  d.resize(depth.size());
  for (std::size_t i = 0; i < depth.size(); ++i)
    d[i] = depth.data()[i] ? float(k / depth.data()[i]) : 0.f;
}

void RsDisparity::to_depth(const std::vector<float>& d, float scale,
                           Image<std::uint16_t>& depth) const {
  const double k = 32.0 * focal_px * baseline_m * scale;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const double z = d[i] > 0.f ? std::nearbyint(k / d[i]) : 0.0;
    depth.data()[i] = std::uint16_t(z > 65535.0 ? 65535.0 : z);
  }
}

namespace {
std::vector<OptionSpec> with_disparity(std::vector<OptionSpec> s) {
  for (auto& o : RsDisparity::specs()) s.push_back(o);
  return s;
}
// One recursive pass along a line of n samples with stride `step`: a valid sample close to the
// previous (already filtered) valid one moves towards it: v = alpha*v + (1-alpha)*prev.
void pass(float* p, int n, std::ptrdiff_t step, float alpha, float delta) {
  float prev = p[0];
  for (int i = 1; i < n; ++i) {
    float& v = p[i * step];
    if (v > 0.f && prev > 0.f && std::fabs(v - prev) < delta) v = alpha * v + (1.f - alpha) * prev;
    prev = v;
  }
}
}  // namespace

std::vector<OptionSpec> RsSpatialOptions::specs() {
  return with_disparity({
      {"alpha", 0.5, 0.25, 1, "weight of the current sample in the recursive average (RealSense: 0.5)"},
      {"delta", 20, 1, 50, "edge threshold in disparity units of 1/32 px (RealSense: 20)"},
      {"iterations", 2, 1, 5, "number of left/right/up/down pass sets (RealSense: 2)", true},
  });
}

RsSpatialOptions RsSpatialOptions::from(const ParamMap& params) {
  const OptionValues v("rs-spatial", specs(), params);
  RsSpatialOptions o;
  o.alpha = float(v["alpha"]);
  o.delta = float(v["delta"]);
  o.iterations = v.integer("iterations");
  o.disparity.focal_px = float(v["focal_px"]);
  o.disparity.baseline_m = float(v["baseline_m"]);
  return o;
}

void rs_spatial_disparity(std::vector<float>& d, int w, int h, float alpha, float delta,
                          int iterations) {
  for (int it = 0; it < iterations; ++it) {
    for (int y = 0; y < h; ++y) {
      pass(d.data() + std::size_t(y) * w, w, 1, alpha, delta);
      pass(d.data() + std::size_t(y) * w + (w - 1), w, -1, alpha, delta);
    }
    for (int x = 0; x < w; ++x) {
      pass(d.data() + x, h, w, alpha, delta);
      pass(d.data() + std::size_t(h - 1) * w + x, h, -std::ptrdiff_t(w), alpha, delta);
    }
  }
}

RsSpatialFilter::RsSpatialFilter(const RsSpatialOptions& o, Device)
    : DepthFilter(Device::CPU), opt_(o) {}

void RsSpatialFilter::filter(const Frame& in, Image<std::uint16_t>& out) {
  opt_.disparity.to_disparity(in.depth, in.depth_scale, disp_);
  rs_spatial_disparity(disp_, in.depth.width(), in.depth.height(), opt_.alpha, opt_.delta,
                       opt_.iterations);
  opt_.disparity.to_depth(disp_, in.depth_scale, out);
}

std::vector<OptionSpec> RsTemporalOptions::specs() {
  return with_disparity({
      {"alpha", 0.4, 0, 1, "weight of the current frame in the recursive average (RealSense: 0.4)"},
      {"delta", 20, 1, 100, "change threshold in disparity units of 1/32 px (RealSense: 20)"},
      {"persistence", 3, 0, 3, "0 off; 3: keep the last value of a hole valid in 2 of the last 3 frames", true},
  });
}

RsTemporalOptions RsTemporalOptions::from(const ParamMap& params) {
  const OptionValues v("rs-temporal", specs(), params);
  RsTemporalOptions o;
  o.alpha = float(v["alpha"]);
  o.delta = float(v["delta"]);
  o.persistence = v.integer("persistence");
  o.disparity.focal_px = float(v["focal_px"]);
  o.disparity.baseline_m = float(v["baseline_m"]);
  return o;
}

RsTemporalFilter::RsTemporalFilter(const RsTemporalOptions& o, Device)
    : DepthFilter(Device::CPU), opt_(o) {}

void RsTemporalFilter::on_reset() {
  last_.clear();
  history_.clear();
}

void RsTemporalFilter::filter(const Frame& in, Image<std::uint16_t>& out) {
  opt_.disparity.to_disparity(in.depth, in.depth_scale, cur_);
  if (last_.size() != cur_.size()) {  // first frame after reset: passes through
    last_ = cur_;
    history_.assign(cur_.size(), 0);
    for (std::size_t i = 0; i < cur_.size(); ++i) history_[i] = cur_[i] > 0.f ? 1 : 0;
    opt_.disparity.to_depth(cur_, in.depth_scale, out);
    return;
  }
  for (std::size_t i = 0; i < cur_.size(); ++i) {
    const float c = cur_[i], p = last_[i];
    const std::uint8_t hist = history_[i];  // bits: valid 1, 2, 3 frames ago
    float o = c;
    if (c > 0.f && p > 0.f && std::fabs(c - p) < opt_.delta) {
      o = opt_.alpha * c + (1.f - opt_.alpha) * p;
    } else if (c <= 0.f && p > 0.f && opt_.persistence == 3) {
      const int valid = (hist & 1) + ((hist >> 1) & 1) + ((hist >> 2) & 1);
      if (valid >= 2) o = p;
    }
    history_[i] = std::uint8_t(((hist << 1) | (c > 0.f ? 1 : 0)) & 7);
    cur_[i] = o;
    if (o > 0.f) last_[i] = o;
    else last_[i] = 0.f;
  }
  opt_.disparity.to_depth(cur_, in.depth_scale, out);
}

}  // namespace t3d::depth
