// FreeCam-style graph cut on constructed scenes whose true foreground is known exactly.
#include <gtest/gtest.h>

#include <random>

#include "baselines/matting_freecam.h"
#include "core/errors.h"

using namespace t3d;

namespace {

// A textured wall at 2 m; the foreground (if any) is the rectangle [x0,x1)x[y0,y1) at 1 m with
// its own colour. depth_shift moves the depth boundary right of the colour boundary (the
// misregistration of real Kinect data).
Frame make_frame(bool with_fg, int depth_shift, unsigned seed) {
  const int w = 96, h = 72;
  Frame f;
  f.color = Image<Rgb8>(w, h, Device::CPU);
  f.depth = Image<std::uint16_t>(w, h, Device::CPU);
  f.depth_scale = 1000.f;
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.f, 2.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool fg_c = with_fg && x >= 30 && x < 60 && y >= 20 && y < 60;
      const bool fg_d = with_fg && x >= 30 + depth_shift && x < 60 + depth_shift && y >= 20 && y < 60;
      const float base = ((x / 8 + y / 8) % 2) ? 120.f : 140.f;  // checker texture
      auto px = [&](float v) { return std::uint8_t(std::clamp(v + noise(rng), 0.f, 255.f)); };
      f.color(x, y) = fg_c ? Rgb8{px(200), px(60), px(50)} : Rgb8{px(base), px(base), px(base + 10)};
      f.depth(x, y) = fg_d ? 1000 : 2000;
    }
  return f;
}

double mask_error(const Image<std::uint8_t>& m) {
  int wrong = 0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const bool truth = x >= 30 && x < 60 && y >= 20 && y < 60;
      wrong += (m(x, y) == 255) != truth;
    }
  return double(wrong) / double(m.size());
}

}  // namespace

TEST(FreeCam, RecoversAForegroundInFrontOfTheBackground) {
  baselines::FreeCamSegmenter seg;
  for (int i = 0; i < 5; ++i) seg.learn(make_frame(false, 0, 10 + i));
  const Frame f = make_frame(true, 0, 99);
  const auto m = seg.segment(f.color, f.depth, f.depth_scale);
  EXPECT_LT(mask_error(m), 0.005);
}

TEST(FreeCam, BoundarySnapsToTheColourEdgeUnderMisregistration) {
  baselines::FreeCamSegmenter seg;
  for (int i = 0; i < 5; ++i) seg.learn(make_frame(false, 0, 20 + i));
  const Frame f = make_frame(true, 2, 7);  // depth boundary 2 px right of the colour boundary
  const auto cut = seg.segment(f.color, f.depth, f.depth_scale);
  // Depth alone would be wrong on two 40-px columns on each side: 160 of 6912 pixels (2.3 %).
  double depth_only_error = 160.0 / (96.0 * 72.0);
  EXPECT_LT(mask_error(cut), 0.5 * depth_only_error);
}

TEST(FreeCam, RejectsBadOptionsAndMissingBackground) {
  baselines::FreeCamOptions o;
  o.smoothness = -1;
  EXPECT_THROW(baselines::FreeCamSegmenter{o}, UsageError);
  baselines::FreeCamSegmenter seg;
  const Frame f = make_frame(true, 0, 1);
  EXPECT_THROW(seg.segment(f.color, f.depth, f.depth_scale), UsageError);
}
