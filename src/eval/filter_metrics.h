#pragma once
// Accuracy metrics of a filtered depth map (issue 4): deviation statistics in millimetres and in
// units of the local Kinect-v1 quantization step, histograms, and edge preservation against
// ground-truth depth (RMSE in a band around depth edges, flying pixels).
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace t3d::eval {

// Depth step between two neighbouring disparity levels at depth z (metres): z^2 / (s f b) with
// disparity quantized to 1/s pixel (s = 8), focal length f = fx (pixels), baseline b = 0.075 m.
double quantization_step_m(double z_m, double fx, double baseline_m = 0.075,
                           double subpixel = 8.0);

struct DeviationStats {
  std::size_t count = 0;        // deviations used
  double rmse_mm = 0, mae_mm = 0, p95_mm = 0;  // p95 of |deviation|
  double rmse_steps = 0;        // RMSE of deviation / local step
  double within_half_step = 0;  // fraction with |deviation| <= step / 2
};

// `dev_m`: signed deviations (metres); `step_m`: the local quantization step of each (metres).
// Empty input gives count 0 and zeros. The 95th percentile is the nearest-rank percentile:
// the ceil(0.95 n)-th smallest |deviation|.
DeviationStats deviation_stats(const std::vector<double>& dev_m, const std::vector<double>& step_m);

// Fixed-range histogram: bin i holds lo + i w <= v < lo + (i+1) w (w = (hi - lo) / bins); values
// outside [lo, hi) are counted in `below` / `above`, not in any bin.
struct Histogram {
  double lo = 0, hi = 0;
  std::vector<long> counts;
  long below = 0, above = 0;
  double bin_width() const { return counts.empty() ? 0 : (hi - lo) / double(counts.size()); }
};
Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins);

// Edge preservation on scenes with depth discontinuities (ground-truth depth available).
struct EdgeOptions {
  int band_px = 3;           // band half-width around ground-truth depth edges
  double jump_steps = 8;     // a GT depth edge: neighbouring GT depths differ by more than
  double jump_min_m = 0.02;  //   max(jump_steps * step(z_near), jump_min_m)
  double flying_steps = 3;   // flying pixel: farther than this many steps from both edge sides
};

// A GT depth edge lies between 4-neighbours p, q (both with GT depth > 0) whose GT depths differ
// by more than the jump threshold. The band is every pixel within `band_px` (Chebyshev distance)
// of a pixel touching such an edge. For a band pixel, the edge's two sides are the nearest and
// farthest GT depth in its (2 band_px + 1)^2 window, z_near and z_far. A filtered pixel of the
// band with a measurement is *flying* when z_near + k step(z_near) < d < z_far - k step(z_far)
// (k = flying_steps): it sits in the empty space between the two surfaces, belonging to neither.
struct EdgeStats {
  long band_pixels = 0;     // band pixels with GT depth > 0
  long compared = 0;        // of those, with a filtered measurement
  double edge_rmse_mm = 0;  // RMSE of (filtered - GT depth) over `compared`
  long flying = 0;          // flying pixels (see above)
  double flying_fraction = 0;  // flying / compared
};

// Band mask (255 = in the band) of GT depth `gt` (metres, 0 = none).
Image<std::uint8_t> edge_band(const Image<float>& gt, double fx, const EdgeOptions& o = {});

// `depth`: filtered depth in `scale` units per metre (0 = no measurement), same size as `gt`.
// With `support` (e.g. the raw input), only pixels where support != 0 are compared, so methods
// that fill holes and methods that drop pixels are judged on the same pixels.
EdgeStats edge_stats(const Image<float>& gt, const Image<std::uint16_t>& depth, float scale,
                     double fx, const EdgeOptions& o = {},
                     const Image<std::uint16_t>* support = nullptr);

}  // namespace t3d::eval
