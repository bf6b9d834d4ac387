// The colour deviation of the background model (ours, for the trimap's detail band): the largest
// per-channel |colour - mean of the top Gaussian| in levels, truncated, against the definition
// on a noise-free wall (whose learned mean is the wall's colour exactly), on every device, and
// byte-exact against the CPU backend on a noisy scene.
#include <algorithm>
#include <cstdlib>

#include "device_test.h"
#include "matting/background_model.h"
#include "scenes.h"

using namespace t3d;
using t3d::matting::BackgroundModel;
using t3d::matting::BackgroundModelOptions;

class ColorDeviationTest : public test::DeviceTest {};

TEST_P(ColorDeviationTest, IsTheLargestChannelDifferenceToTheLearnedWall) {
  test::BoxScene s;
  s.noise_sigma = 0;  // every frame equals the first, so each mixture's top mean is the wall colour
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;  // the mask is not under test; no NMD classes needed
  o.update_online = false;         // frame 60 must not move the means it is measured against
  BackgroundModel model{o};
  Image<std::uint8_t> mc, md, dev;
  for (int t = 0; t < 60; ++t) {
    const Frame f = s.frame(t, false);
    model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, nullptr, nullptr, &dev);
  }
  const auto learned = dev.to(Device::CPU);
  for (std::size_t i = 0; i < learned.size(); ++i) ASSERT_EQ(learned.data()[i], 0);
  // Row bands of colours around the wall's (200, 200, 190), among them channels darker and
  // brighter, one level off, and the extremes.
  const Rgb8 bands[] = {{200, 200, 190}, {201, 200, 190}, {150, 230, 190}, {0, 0, 0}, {255, 255, 255}, {40, 60, 160}};
  Frame f = s.frame(60, false);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) f.color(x, y) = bands[(y / 20) % 6];
  model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, nullptr, nullptr, &dev);
  const auto d = dev.to(Device::CPU);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const Rgb8 c = f.color(x, y);
      const int want = std::max({std::abs(c.r - 200), std::abs(c.g - 200), std::abs(c.b - 190)});
      ASSERT_EQ(d(x, y), want) << x << "," << y;
    }
}

TEST_P(ColorDeviationTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  test::BoxScene s;
  s.noise_sigma = 25;  // fractional means and many truncation boundaries
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;
  BackgroundModel cpu{o}, gpu{o};
  Image<std::uint8_t> mc, md, dc, gc, gd, gdev;
  for (int t = 0; t < 70; ++t) {
    const Frame f = s.frame(t, t >= 60, t - 60);
    cpu.process(f.color, f.depth, to_disp, mc, md, nullptr, nullptr, &dc);
    gpu.process(on_device(f.color), on_device(f.depth), to_disp, gc, gd, nullptr, nullptr, &gdev);
    const auto g = gdev.to(Device::CPU);
    int large = 0;
    for (std::size_t i = 0; i < dc.size(); ++i) {
      ASSERT_EQ(g.data()[i], dc.data()[i]) << t << " " << i;
      large += dc.data()[i] > 100;
    }
    if (t >= 60) {
      EXPECT_GT(large, 1000) << t;  // the box differs from the wall by > 100 levels
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ColorDeviationTest);
