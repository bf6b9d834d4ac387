#pragma once
// Stage 2 (thesis 4.3): shadow detection of no-measured-depth (NMD) pixels after Yu et al. and
// adaptive temporal hole filling. Output: depth without NMD pixels (where any support exists)
// and the class of every pixel (nmd_class: 0 valid, 1 shadow, 2 noise).
// Frame t needs frame t+1, so the stage has one frame of latency (ForegroundPipeline buffers it).
#include <cstdint>

#include "core/frame.h"
#include "core/image.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d::matting {

struct PreprocessOptions {
  float shadow_threshold_px = 7.f;   // [0, inf) |run length - theoretical width| below: shadow
  float min_shadow_width_px = 1.f;   // [0, inf) a shadow needs an occluder this wide (px)
  int fill_pixels = 8;               // [3, 16] N valid pixels right of a shadow (trimmed mean)
  // [0, 8] px: z_left / z_right of the shadow test are the nearest / farthest valid depth within
  // this many px left / right of the run (0 = Yu's neighbours). 2 = the edge jitter of a
  // Kinect-v1 (lateral noise + misregistration); see nmd_impl.h and src/matting/NOTES-foreground.md.
  int edge_search_px = 2;
  // Ours: the NMD runs of the rows above and below vote on a run's class (see nmd_impl.h,
  // row_vote); false = Yu's per-scanline decision.
  bool vertical_vote = true;
  // Ours: >= 0: of a shadow run only the rightmost round(width + margin) px are shadow, the
  // rest (the occluder's own edge NMD) noise; -1 = off (the whole run has one class).
  int split_margin_px = -1;
  // Ours: [0, 16] px, 0 = off. With stage 1's depth model (DepthBackground), a run of at least
  // this many px that Yu's test calls noise is a shadow on the background when it is no longer
  // than the shadow its left occluder casts on the background's depth (+1 px): the background
  // seen through a gap that lies wholly in shadow (nmd_impl.h run_class). It takes the
  // background's depth.
  int background_shadow_min_px = 3;
  float temporal_sigma = 1.f;        // > 0 frames; Gaussian over frames t-1, t, t+1
  // Ours: [0, 64] disparity steps, 0 = off (the thesis' average of all three frames). A shadow
  // run's trimmed mean of frame t-1 or t+1 joins the Gaussian average only when it lies within
  // this many disparity quantization steps of frame t's: where the occluder moved, the pixels
  // right of the run in the neighbouring frame can be the occluder itself (or another surface),
  // and averaging them pulls the shadow's depth towards the person (nmd_impl.h NmdRuns).
  float temporal_range_steps = 2.f;
  bool temporal = true;              // false: frame t alone (no latency, no temporal average)
  int bilateral_radius = 3;          // [0, 4] spatial radius of the noise joint bilateral
  float bilateral_sigma_space = 2.f;  // > 0 px (and frames) of the 3-D distance weight
  float bilateral_sigma_color = 20.f;  // > 0 RGB levels of the range weight
  void validate() const;             // throws UsageError
};

// Sensor geometry of the theoretical shadow width f b (1/z_left - 1/z_right).
struct ShadowGeometry {
  float fx = 580.f;            // px
  float baseline_m = 0.075f;   // projector-camera baseline
  float depth_scale = 1000.f;  // raw units per metre
  float disparity_subpixel = 8.f;  // disparity quantization steps per px (Kinect v1: 1/8 px)
  // Raw depth to disparity steps: c / raw with c = fx b subpixel depth_scale (in double, then
  // rounded once). Stage 1's depth model is kept in these units, so the one constant serves the
  // model, the shadow test's background rule and the fill's temporal range test.
  DepthToDisparity disparity() const {
    return {float(double(fx) * baseline_m * disparity_subpixel * depth_scale)};
  }
};

// Stage 1's depth mixture for the background rule of the shadow test: the model (nullptr: no
// rule; on the frames' device) and its Gaussians per pixel, in the disparity units of the
// geometry passed beside it (ShadowGeometry::disparity). The pipeline passes the model as it
// stands before the current frame's update.
struct DepthBackground {
  const Image<Gauss1>* model = nullptr;
  int nmixtures = 0;
};

class Preprocessor {
 public:
  explicit Preprocessor(PreprocessOptions options = {});
  const PreprocessOptions& options() const { return opt_; }

  // Frame `cur` with its neighbours (nullptr at the sequence's ends, or when !temporal), all on
  // one device; writes filled and nmd_class (resized on that device).
  void process(const Frame* prev, const Frame& cur, const Frame* next,
               const ShadowGeometry& geometry, Image<std::uint16_t>& filled,
               Image<std::uint8_t>& nmd_class, const DepthBackground& background = {}) const;

  // The host tables (built once in the constructor).
  const BilateralTables& bilateral_tables() const { return tables_; }
  ShadowParams shadow_params(const ShadowGeometry& g) const;

 private:
  PreprocessOptions opt_;
  BilateralTables tables_{};
  float temporal_w_[3] = {0, 1, 0};
};

}  // namespace t3d::matting
