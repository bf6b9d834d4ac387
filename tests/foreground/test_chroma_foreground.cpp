// The chromatic-foreground map of the background model (ours, for the adaptive fusion's
// silhouette grow): 255 where the colour leaves the line through the learned mean by more than
// an absolute and a relative distance. Against the definition evaluated in double precision on a
// noise-free wall (whose learned mean is the wall's colour exactly), on every device, and
// byte-exact against the CPU backend on a noisy scene.
#include <cmath>

#include "device_test.h"
#include "matting/background_model.h"
#include "scenes.h"

using namespace t3d;
using t3d::matting::BackgroundModel;
using t3d::matting::BackgroundModelOptions;

namespace {

// The definition, in double precision: distance of c from the line through mu, absolute and
// relative to the shaded mean b mu.
bool chromatic(Rgb8 c, const double mu[3], double min_levels, double min_relative) {
  const double I[3] = {double(c.r), double(c.g), double(c.b)};
  const double mu2 = mu[0] * mu[0] + mu[1] * mu[1] + mu[2] * mu[2];
  const double b = (I[0] * mu[0] + I[1] * mu[1] + I[2] * mu[2]) / mu2;
  double e2 = 0;
  for (int ch = 0; ch < 3; ++ch) e2 += (I[ch] - b * mu[ch]) * (I[ch] - b * mu[ch]);
  return std::sqrt(e2) > min_levels && std::sqrt(e2) > min_relative * b * std::sqrt(mu2);
}

}  // namespace

class ChromaForegroundTest : public test::DeviceTest {};

TEST_P(ChromaForegroundTest, IsTheColourDistortionFromTheLearnedWall) {
  test::BoxScene s;
  s.noise_sigma = 0;  // every frame equals the first: each mixture's top mean is the wall colour
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;
  o.update_online = false;
  BackgroundModel model{o};
  Image<std::uint8_t> mc, md, chroma;
  for (int t = 0; t < 60; ++t) {
    const Frame f = s.frame(t, false);
    model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md);
  }
  // Row bands around the wall's (200, 200, 190), |mu| = 341: the wall itself; a cast shadow and a
  // brighter light (the wall scaled: on the line); 5 levels off the line; 20 levels off (over 5 %
  // of |mu|); a blend of 40 % of a blue shirt; 12.7 levels off (over 6, under 5 % of |mu|); black.
  const Rgb8 bands[] = {{200, 200, 190}, {100, 100, 95},  {240, 240, 228}, {204, 197, 190},
                        {214, 186, 190}, {136, 144, 178}, {209, 191, 190}, {0, 0, 0}};
  const int n = int(sizeof(bands) / sizeof(bands[0]));
  Frame f = s.frame(60, false);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) f.color(x, y) = bands[(y / 10) % n];
  const Image<Rgb8> color = on_device(f.color);
  model.process(color, on_device(f.depth), to_disp, mc, md);
  model.chroma_foreground(color, 6.f, 0.05f, chroma);
  const auto c = chroma.to(Device::CPU);
  const double mu[3] = {200, 200, 190};
  int set = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const Rgb8 v = f.color(x, y);
      ASSERT_EQ(c(x, y) != 0, chromatic(v, mu, 6, 0.05)) << x << "," << y;
      set += c(x, y) != 0;
    }
  // The bands the definition sets: 20 levels off and the blend; not the shadow, the light, 5 or
  // 12.7 levels off, or black.
  EXPECT_TRUE(chromatic(bands[4], mu, 6, 0.05) && chromatic(bands[5], mu, 6, 0.05));
  EXPECT_FALSE(chromatic(bands[1], mu, 6, 0.05) || chromatic(bands[2], mu, 6, 0.05) ||
               chromatic(bands[3], mu, 6, 0.05) || chromatic(bands[6], mu, 6, 0.05));
  EXPECT_GT(set, 0);
  // The absolute test alone: 12.7 levels off counts too.
  model.chroma_foreground(color, 6.f, 0.f, chroma);
  const auto a = chroma.to(Device::CPU);
  EXPECT_NE(a(0, 60), 0);   // row 60: band 6
  EXPECT_EQ(c(0, 60), 0);
}

TEST_P(ChromaForegroundTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  test::BoxScene s;
  s.noise_sigma = 25;  // fractional means, many pixels near the thresholds
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;
  BackgroundModel cpu{o}, gpu{o};
  Image<std::uint8_t> mc, md, gc, gd, cc, gch;
  for (int t = 0; t < 66; ++t) {
    const Frame f = s.frame(t, t >= 60, t - 60);
    cpu.process(f.color, f.depth, to_disp, mc, md);
    const Image<Rgb8> dcol = on_device(f.color);
    gpu.process(dcol, on_device(f.depth), to_disp, gc, gd);
    cpu.chroma_foreground(f.color, 6.f, 0.05f, cc);
    gpu.chroma_foreground(dcol, 6.f, 0.05f, gch);
    const auto g = gch.to(Device::CPU);
    int on = 0;
    for (std::size_t i = 0; i < cc.size(); ++i) {
      ASSERT_EQ(g.data()[i], cc.data()[i]) << t << " " << i;
      on += cc.data()[i] != 0;
    }
    if (t >= 60) {  // the box: another colour; and noise of 25 levels leaves the line often
      EXPECT_GT(on, 1000) << t;
      EXPECT_LT(on, int(cc.size())) << t;
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ChromaForegroundTest);
