#pragma once
// Synthetic matting cases with known alpha for the matting tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/image.h"

namespace t3d::test {

struct SyntheticMatte {
  Image<Rgb8> color;
  Image<std::uint8_t> trimap;
  Image<float> alpha;  // ground truth
};

inline Rgb8 blend(Rgb8 f, Rgb8 b, float a, float noise = 0) {
  auto ch = [&](int fv, int bv) {
    const float v = a * fv + (1 - a) * bv + noise;
    return std::uint8_t(std::lround(std::fmin(255.f, std::fmax(0.f, v))));
  };
  return {ch(f.r, b.r), ch(f.g, b.g), ch(f.b, b.b)};
}

// Two constant colours blended by a soft disk: alpha = clamp((R - r) / ramp + 0.5), unknown
// where the distance to the edge is below `band` px. Optional per-pixel Gaussian colour noise.
inline SyntheticMatte soft_disk(int w, int h, float radius, float ramp, float band,
                                float noise_sigma = 0, unsigned seed = 1, float cx_shift = 0) {
  SyntheticMatte s{Image<Rgb8>(w, h, Device::CPU), Image<std::uint8_t>(w, h, Device::CPU),
                   Image<float>(w, h, Device::CPU)};
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.f, noise_sigma > 0 ? noise_sigma : 1.f);
  const Rgb8 F{210, 70, 40}, B{30, 100, 200};
  const float cx = w / 2.f + cx_shift, cy = h / 2.f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float r = std::hypot(x + 0.5f - cx, y + 0.5f - cy);
      const float a = std::fmin(1.f, std::fmax(0.f, (radius - r) / ramp + 0.5f));
      s.alpha(x, y) = a;
      s.color(x, y) = blend(F, B, a, noise_sigma > 0 ? n(rng) : 0.f);
      const float d = radius - r;
      s.trimap(x, y) = std::fabs(d) < band ? 128 : (d > 0 ? 255 : 0);
    }
  return s;
}

// Linear ramp in x between two colours: alpha 0 for x < x0, 1 for x >= x1, linear between;
// unknown on [x0 - 2, x1 + 2).
inline SyntheticMatte linear_ramp(int w, int h, int x0, int x1) {
  SyntheticMatte s{Image<Rgb8>(w, h, Device::CPU), Image<std::uint8_t>(w, h, Device::CPU),
                   Image<float>(w, h, Device::CPU)};
  const Rgb8 F{200, 60, 30}, B{20, 90, 220};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = x < x0 ? 0.f : (x >= x1 ? 1.f : float(x - x0) / float(x1 - x0));
      s.alpha(x, y) = a;
      s.color(x, y) = blend(F, B, a);
      s.trimap(x, y) = (x >= x0 - 2 && x < x1 + 2) ? 128 : (x < x0 ? 0 : 255);
    }
  return s;
}

inline float max_abs_diff_unknown(const Image<float>& a, const Image<float>& b,
                                  const Image<std::uint8_t>& tri) {
  float m = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (tri.data()[i] == 128) m = std::fmax(m, std::fabs(a.data()[i] - b.data()[i]));
  return m;
}

}  // namespace t3d::test
