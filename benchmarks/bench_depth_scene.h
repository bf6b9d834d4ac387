#pragma once
// A 640x480 Kinect-like test frame for the depth-filter benchmarks: a slanted wall at ~2 m with
// a box in front, disparity quantized to 1/8 px, deterministic pseudo-noise.
#include <cmath>
#include <cstdint>

#include "core/image.h"

namespace t3d::bench {

inline Image<std::uint16_t> depth_scene_640x480() {
  Image<std::uint16_t> d(640, 480, Device::CPU);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      double z = 2.0 + 0.0015 * x + 0.0006 * y;
      if (x > 200 && x < 420 && y > 150 && y < 360) z -= 0.6;
      const unsigned h = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u;
      z += 0.004 * ((h % 1000) / 500.0 - 1.0);
      const double disp = 580.0 * 0.075 / z;
      const double zq = 580.0 * 0.075 / (std::nearbyint(disp * 8.0) / 8.0);
      d(x, y) = (x < 8) ? 0 : std::uint16_t(std::nearbyint(zq * 1000.0));
    }
  return d;
}

}  // namespace t3d::bench
