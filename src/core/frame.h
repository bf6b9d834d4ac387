#pragma once
// One RGB-D frame: registered colour and depth.
#include <cstdint>

#include "core/image.h"
#include "core/intrinsics.h"

namespace t3d {

struct Frame {
  Image<Rgb8> color;           // 8-bit RGB
  Image<std::uint16_t> depth;  // depth_scale units per metre, 0 = no measurement
  float depth_scale = 1000.f;  // units per metre
  double timestamp = 0.0;      // seconds
  int index = 0;               // position in the sequence

  int width() const { return depth.width(); }
  int height() const { return depth.height(); }
  bool valid(int x, int y) const { return depth(x, y) != 0; }  // CPU frames
  float depth_m(int x, int y) const { return depth(x, y) / depth_scale; }
  // Fraction of pixels with a depth measurement (CPU frames).
  double valid_fraction() const;
  Frame clone() const;
};

}  // namespace t3d
