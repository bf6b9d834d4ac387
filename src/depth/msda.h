#pragma once
// msda: the thesis' multi-scale direction-aware depth filter (ch. 3, sec. 3.4), three stages:
//   1. multi-scale analysis  -> scale map S, labels (noise / boundary / region / hole / filled)
//   2. direction-aware analysis -> structure-tensor eigenvector map E over each pixel's window
//   3. filtering D'(p) = sum D(q) f_d f_e / W over the window from S, holes inside surfaces filled
// Every choice where the thesis is ambiguous is an option below; README.md gives the reasons.
#include <string>
#include <vector>

#include "depth/depth_filter.h"
#include "depth/options.h"
#include "kernels/depth_filter/depth_filter_impl.h"

namespace t3d::depth {

struct MsdaOptions {
  // Candidate window sides (odd, ascending), thesis: "a set of discrete scales".
  std::vector<int> scales{3, 5, 9, 13, 17, 21, 25};
  float t_con = 3.0f;        // conformity: |D-mu_i| <= t_con * sqrt(Sigma_i + step^2/12)
  float t_cov = 1.0f;        // covariance: sqrt(Sigma_i) <= t_cov * step (step = z^2/(8fb))
  float min_support = 0.5f;  // fraction of a window that must be measured to use that scale
  float fill_balance = 0.1f;  // holes filled only if their support's centroid is within this * r
  float sigma_d = 9.f;       // thesis: 9; mm at depth sigma_d_ref_m, scaled with the step
  float sigma_d_ref_m = 1.f; // depth (m) where sigma_d holds in mm; 0 = fixed mm at all depths
  float sigma_e = 30.f;      // thesis: 30; degrees of angular deviation
  int direction = kernels::kDirCross;  // 0 off (f_e = 1), 1 cross (thesis' min), 2 gradient, 3 tangent
  bool multiscale = true;    // false: every pixel uses the largest scale (ablation)
  float dog_sigma = 1.f;     // derivative-of-Gaussian sigma (px) of the gradients
  float coherence_min = 0.3f;  // below: no predominant direction, f_e = 1
  int taps = 7;              // max samples per window axis (jittered large windows); 0 = all
  int min_window = 5;        // filtering window side at least this (f_d guards edges)
  bool slope = true;         // f_d and the average relative to the local plane of stage 1
  float focal_px = 580.f;    // Kinect v1 IR focal length (step model)
  float baseline_m = 0.075f; // Kinect v1 baseline (step model)
  float subpixel = 8.f;      // disparity quantized to 1/subpixel px

  static std::vector<OptionSpec> specs();
  static MsdaOptions from(const ParamMap& params);  // UsageError on bad values
};

// The three stages on device-resident data; MsdaFilter wraps it as a DepthFilter. Public so the
// benchmark can time each stage.
class MsdaPipeline {
 public:
  MsdaPipeline(const MsdaOptions& options, Device device);
  // Stage 1: fills scale(), labels(), center() for `depth` (on device()).
  void multiscale(ImageView<const std::uint16_t> depth, float depth_scale);
  // Stage 2: fills e1() (needs stage 1).
  void direction(ImageView<const std::uint16_t> depth);
  // Stage 3: writes the filtered depth (needs stages 1 and 2).
  void filter(ImageView<const std::uint16_t> depth, ImageView<std::uint16_t> out,
              float depth_scale);
  void run(ImageView<const std::uint16_t> depth, ImageView<std::uint16_t> out, float depth_scale);

  const Image<std::uint8_t>& scale() const { return scale_; }
  const Image<std::uint8_t>& labels() const { return labels_; }
  const Image<float>& center() const { return center_; }
  const Image<Vec2f>& e1() const { return e1_; }
  const Image<Vec2f>& gradient() const { return grad_; }
  const MsdaOptions& options() const { return opt_; }
  Device device() const { return device_; }

 private:
  void ensure(int w, int h);
  MsdaOptions opt_;
  Device device_;
  int gr_ = 2;
  Image<float> gauss_, g_, dg_;
  Image<kernels::Tap> taps_;
  Image<float> fe_;  // f_e per tap and e1 bin (make_direction_tables)
  kernels::MsdaFilterParams fp_{};
  Image<kernels::Moments> moments_;
  Image<kernels::Tensor3> tensor_, tensor_ii_;
  Image<std::uint8_t> scale_, labels_;
  Image<float> center_;
  Image<Vec2f> grad_;
  Image<Vec2f> e1_;
};

class MsdaFilter : public DepthFilter {
 public:
  MsdaFilter(const MsdaOptions& options, Device backend);
  std::string name() const override { return "msda"; }
  const DebugMaps* debug_maps() const override { return debug() ? &maps_ : nullptr; }
  MsdaPipeline& pipeline() { return pipe_; }

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override;

 private:
  MsdaPipeline pipe_;
  DebugMaps maps_;
};

}  // namespace t3d::depth
