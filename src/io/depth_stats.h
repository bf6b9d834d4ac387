#pragma once
// Statistics of decoded depth over the valid pixels of one or more frames: an exact histogram of
// the uint16 values, so min, max and median are exact without keeping the frames.
#include <cstdint>
#include <vector>

#include "core/frame.h"

namespace t3d::io {

struct DepthStats {
  std::uint64_t pixels = 0, valid = 0;
  double min_m = 0, max_m = 0, median_m = 0;  // over valid pixels (0 when none)
  double valid_fraction() const { return pixels ? double(valid) / double(pixels) : 0.0; }
};

class DepthHistogram {
 public:
  DepthHistogram() : counts_(65536, 0) {}
  void add(const Frame& frame);  // CPU frame; all frames must share one depth scale
  // Median of an even count: the mean of the two middle values.
  DepthStats stats() const;

 private:
  std::vector<std::uint64_t> counts_;
  std::uint64_t pixels_ = 0;
  float scale_ = 0;
};

}  // namespace t3d::io
