#pragma once
// FreeCam-style binary foreground segmentation (after Kuster et al., "FreeCam: A hybrid camera
// system for interactive free-viewpoint video", VMV 2011): a graph cut over the pixel grid whose
// data term combines the depth difference to a background model with colour likelihoods, and
// whose smoothness term is weighted by colour and depth contrast, so that the boundary snaps to
// dominant colour and depth edges. The paper's exact energy was not available to us; the energy
// implemented here is documented in matting_freecam.cpp and in src/matting/README.md.
// CPU only (Boost.Graph max-flow): it is a baseline, not one of the thesis' GPU stages.
#include <cstdint>

#include "core/frame.h"
#include "core/image.h"

namespace t3d::baselines {

struct FreeCamOptions {
  float depth_margin_m = 0.04f;   // > 0 min. depth in front of the background to count as fg (tau)
  float depth_margin_steps = 3.f;  // >= 0 tau is at least this many quantization steps at z_bg
  float color_weight = 1.f;       // >= 0 weight of the colour log-likelihoods against depth
  float depth_confidence = 0.9f;  // (0.5, 1) P_d is clipped to [1 - c, c]: depth edges are
                                  // misregistered by up to 2 px, so depth alone never decides
  float min_color_sigma = 8.f;    // > 0 floor of the per-pixel background colour std dev (levels)
  float smoothness = 10.f;        // >= 0 lambda of the contrast-weighted Potts term
  float depth_contrast_m = 0.02f;  // > 0 Gaussian sigma of the depth contrast weight (m)
  int band_px = 20;               // >= 1 only pixels this close to the depth-only boundary are cut
  float fx = 580.f, baseline_m = 0.075f, disparity_subpixel = 8.f;  // quantization step model
  void validate() const;          // throws UsageError
};

class FreeCamSegmenter {
 public:
  explicit FreeCamSegmenter(FreeCamOptions options = {});
  // Background-only frames (colour and depth); call before segment().
  void learn(const Frame& background);
  // Binary mask (0/255) of the foreground of `frame` (depth hole-filled or raw).
  Image<std::uint8_t> segment(const Image<Rgb8>& color, const Image<std::uint16_t>& depth,
                              float depth_scale) const;
  void reset();
  int learned_frames() const { return frames_; }

 private:
  void finalize() const;
  FreeCamOptions opt_;
  int frames_ = 0;
  // Running sums of the background frames (per pixel): colour mean/variance, depth samples.
  Image<float> sum_c_, sum_c2_;  // 3 floats per pixel stored as width*3
  Image<float> depth_sum_;
  Image<std::uint16_t> depth_count_;
  mutable bool finalized_ = false;
  mutable Image<float> mean_c_, sigma_c_, depth_bg_;
  float depth_scale_ = 1000.f;
};

}  // namespace t3d::baselines
