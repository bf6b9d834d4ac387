#pragma once
// Small analytic RGB-D scenes for the foreground tests: a box in front of a wall, with the
// occlusion shadow (no measured depth) a structured-light sensor leaves to the box's right.
#include <cmath>
#include <cstdint>
#include <random>

#include "core/frame.h"
#include "core/sequence_info.h"

namespace t3d::test {

struct BoxScene {
  int width = 160, height = 120;
  float fx = 580.f, baseline = 0.075f, depth_scale = 1000.f;
  float z_wall = 3.0f, z_box = 1.5f;
  int box_x0 = 40, box_x1 = 80, box_y0 = 30, box_y1 = 90;  // [x0, x1) x [y0, y1)
  Rgb8 wall{200, 200, 190}, box{40, 60, 160};
  bool shadow = true;
  int noise_sigma = 2;  // colour noise (levels)

  // Theoretical shadow width in pixels (the model the detector uses).
  double shadow_width() const { return fx * baseline * (1.0 / z_box - 1.0 / z_wall); }
  int shadow_px() const { return int(std::lround(shadow_width())); }

  SequenceInfo info(int frames, int background_frames) const {
    SequenceInfo s;
    s.width = width;
    s.height = height;
    s.depth_scale = depth_scale;
    s.intrinsics = {fx, fx, width / 2.f - 0.5f, height / 2.f - 0.5f};
    s.frames = frames;
    s.background_frames = background_frames;
    s.baseline_m = baseline;
    return s;
  }

  // Frame with the box shifted by `dx` (no box when `with_box` is false).
  Frame frame(int index, bool with_box, int dx = 0, unsigned seed = 1) const {
    std::mt19937 rng(seed * 7919u + unsigned(index));
    std::normal_distribution<float> n(0.f, float(noise_sigma));
    Frame f;
    f.index = index;
    f.depth_scale = depth_scale;
    f.color = Image<Rgb8>(width, height, Device::CPU);
    f.depth = Image<std::uint16_t>(width, height, Device::CPU);
    const int sw = shadow_px();
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const bool in_box = with_box && y >= box_y0 && y < box_y1 && x >= box_x0 + dx &&
                            x < box_x1 + dx;
        const bool in_shadow = with_box && shadow && y >= box_y0 && y < box_y1 &&
                               x >= box_x1 + dx && x < box_x1 + dx + sw;
        const Rgb8 c = in_box ? box : wall;
        auto noisy = [&](std::uint8_t v) {
          const float q = float(v) + (noise_sigma > 0 ? n(rng) : 0.f);
          return std::uint8_t(q < 0 ? 0 : (q > 255 ? 255 : std::lround(q)));
        };
        f.color(x, y) = {noisy(c.r), noisy(c.g), noisy(c.b)};
        f.depth(x, y) = in_shadow ? 0 : std::uint16_t(std::lround((in_box ? z_box : z_wall) * depth_scale));
      }
    return f;
  }
};

}  // namespace t3d::test
