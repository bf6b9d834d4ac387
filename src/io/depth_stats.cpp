#include "io/depth_stats.h"

#include <stdexcept>

namespace t3d::io {

void DepthHistogram::add(const Frame& frame) {
  if (scale_ != 0 && frame.depth_scale != scale_) throw std::invalid_argument("DepthHistogram: mixed depth scales");
  scale_ = frame.depth_scale;
  const std::uint16_t* d = frame.depth.data();
  for (std::size_t i = 0; i < frame.depth.size(); ++i) ++counts_[d[i]];
  pixels_ += frame.depth.size();
}

DepthStats DepthHistogram::stats() const {
  DepthStats s;
  s.pixels = pixels_;
  s.valid = pixels_ - counts_[0];
  if (s.valid == 0) return s;
  int lo = 1, hi = 65535;
  while (!counts_[lo]) ++lo;
  while (!counts_[hi]) --hi;
  // The values at ranks (valid-1)/2 and valid/2 (0-based) among the valid pixels.
  const std::uint64_t r1 = (s.valid - 1) / 2, r2 = s.valid / 2;
  std::uint64_t seen = 0;
  int v1 = -1, v2 = -1;
  for (int v = 1; v < 65536 && v2 < 0; ++v) {
    seen += counts_[v];
    if (v1 < 0 && seen > r1) v1 = v;
    if (seen > r2) v2 = v;
  }
  s.min_m = lo / double(scale_);
  s.max_m = hi / double(scale_);
  s.median_m = 0.5 * (v1 + v2) / double(scale_);
  return s;
}

}  // namespace t3d::io
