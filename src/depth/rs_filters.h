#pragma once
// rs-spatial and rs-temporal: edge-preserving filters written from the RealSense SDK's
// documentation of its post-processing blocks (spatial: 1-D domain-transform recursive passes
// left/right/up/down, alpha 0.5, delta 20, 2 iterations; temporal: recursive exponential
// average alpha 0.4, delta 20, with "valid in 2 of the last 3 frames" persistence). Both work in
// the disparity domain, d = 32 * f * b / z (1/32 px of the Kinect-v1 geometry: one quantization
// step of 1/8 px is 4 units; delta is in these units). CPU only: the recursion is sequential
// along rows (spatial) and across frames (temporal).
#include <cstdint>
#include <vector>

#include "depth/depth_filter.h"
#include "depth/options.h"

namespace t3d::depth {

struct RsDisparity {
  float focal_px = 580.f, baseline_m = 0.075f;
  static std::vector<OptionSpec> specs();
  void to_disparity(const Image<std::uint16_t>& depth, float depth_scale, std::vector<float>& d) const;
  void to_depth(const std::vector<float>& d, float depth_scale, Image<std::uint16_t>& depth) const;
};

struct RsSpatialOptions {
  float alpha = 0.5f;   // smoothing weight of the current sample (1 = no filtering)
  float delta = 20.f;   // edge threshold in disparity units (1/32 px)
  int iterations = 2;
  RsDisparity disparity;
  static std::vector<OptionSpec> specs();
  static RsSpatialOptions from(const ParamMap& params);
};

// One pass set (left->right, right->left, top->bottom, bottom->top) per iteration on a
// disparity image (0 = invalid, never written). Exposed for tests.
void rs_spatial_disparity(std::vector<float>& d, int width, int height, float alpha, float delta,
                          int iterations);

class RsSpatialFilter : public DepthFilter {
 public:
  RsSpatialFilter(const RsSpatialOptions& o, Device backend);
  std::string name() const override { return "rs-spatial"; }

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override;

 private:
  RsSpatialOptions opt_;
  std::vector<float> disp_;
};

struct RsTemporalOptions {
  float alpha = 0.4f;
  float delta = 20.f;
  int persistence = 3;  // 0 off; 3 = fill a hole if the pixel was valid in 2 of the last 3 frames
  RsDisparity disparity;
  static std::vector<OptionSpec> specs();
  static RsTemporalOptions from(const ParamMap& params);
};

class RsTemporalFilter : public DepthFilter {
 public:
  RsTemporalFilter(const RsTemporalOptions& o, Device backend);
  std::string name() const override { return "rs-temporal"; }

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override;
  void on_reset() override;

 private:
  RsTemporalOptions opt_;
  std::vector<float> cur_, last_;
  std::vector<std::uint8_t> history_;  // bit i: valid i+1 frames ago (bits 0..2)
};

}  // namespace t3d::depth
