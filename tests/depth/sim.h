#pragma once
// Analytic test scenes with Kinect-v1 quantization, written independently of the filters:
// depth = 8 f b / round(8 f b / z) (disparity quantized to 1/8 px, f = 580, b = 0.075), in mm.
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

#include "core/image.h"

namespace t3d::test {

inline double quantize_mm(double z_mm) {
  const double fb = 580.0 * 0.075;
  const double d = fb / (z_mm / 1000.0);
  const double dq = std::nearbyint(d * 8.0) / 8.0;
  return fb / dq * 1000.0;
}
inline double step_mm(double z_mm) { return (z_mm / 1000.0) * (z_mm / 1000.0) / (8 * 580 * 0.075) * 1000.0; }

// A depth image from a true-depth function (mm), quantized, with optional Gaussian noise (mm,
// before quantization).
inline Image<std::uint16_t> render(int w, int h, const std::function<double(int, int)>& z,
                                   double noise_mm = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Image<std::uint16_t> img(w, h, Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img(x, y) = std::uint16_t(std::nearbyint(quantize_mm(z(x, y) + noise_mm * g(rng))));
  return img;
}

}  // namespace t3d::test
