// The depth-ahead mask of the background model (ours, for the adaptive fusion's colour rescue):
// measured depth at least depth_ahead_steps disparity steps in front of the learned background,
// against the definition computed here in double precision on a flat wall, on every device,
// and byte-exact against the CPU backend on a noisy scene.
#include <cmath>
#include <random>
#include <stdexcept>

#include "device_test.h"
#include "matting/background_model.h"
#include "scenes.h"

using namespace t3d;
using t3d::matting::BackgroundModel;
using t3d::matting::BackgroundModelOptions;

class DepthAheadTest : public test::DeviceTest {};

TEST_P(DepthAheadTest, MarksMeasuredDepthInFrontOfTheLearnedWall) {
  test::BoxScene s;  // wall at 3 m, noise-free depth: the learned mean is the wall's disparity
  const double c = double(s.fx) * s.baseline * 8.0 * 1000.0;  // disparity = c / raw (1/8 px)
  const DepthToDisparity to_disp{float(c)};
  BackgroundModel model{BackgroundModelOptions{}};
  Image<std::uint8_t> mc, md, ahead;
  Image<std::uint8_t> cls(s.width, s.height, std::uint8_t(kClassValid));
  for (int t = 0; t < 60; ++t) {
    const Frame f = s.frame(t, false);
    const auto cls_dev = on_device(cls);
    model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, &cls_dev, &ahead);
  }
  // Column bands (rows 20..60) of depths around the wall's 3000 mm; one disparity step there is
  // about 26 mm. The last band is in front by 2.4 steps, but its class is noise-filled.
  const int raw[] = {2960, 2940, 2800, 3100, 0, 2940};
  Frame f = s.frame(60, false);
  for (int y = 20; y < 60; ++y)
    for (int x = 20; x < 140; ++x) {
      const int band = (x - 20) / 20;
      f.depth(x, y) = std::uint16_t(raw[band]);
      cls(x, y) = band == 5 ? kClassNoise : (raw[band] == 0 ? kClassShadow : kClassValid);
    }
  const auto cls_dev = on_device(cls);
  model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, &cls_dev, &ahead);
  const auto a = ahead.to(Device::CPU), d = md.to(Device::CPU);
  int marked = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int r = f.depth(x, y);
      const bool want = r != 0 && cls(x, y) == kClassValid && c / r - c / 3000.0 >= 2.0;
      ASSERT_EQ(a(x, y) != 0, want) << x << "," << y;
      marked += want;
    }
  EXPECT_EQ(marked, 2 * 20 * 40);  // 2940 (2.4 steps) and 2800 (8.3 steps)
  // 2940 mm is inside the mixture's match band (2.5 sigma, sigma floor 2 steps): background in
  // the depth mask, ahead here; 2800 mm is foreground in both.
  EXPECT_EQ(d(45, 30), 0);
  EXPECT_EQ(d(65, 30), 255);
  EXPECT_THROW(model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, nullptr, &ahead),
               std::invalid_argument);
}

TEST_P(DepthAheadTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  test::BoxScene s;
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> jitter(-90, 90);  // mm: many pixels near the 2-step line
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  BackgroundModel cpu{BackgroundModelOptions{}}, dev{BackgroundModelOptions{}};
  Image<std::uint8_t> mc, md, ah, gc, gd, gh;
  Image<std::uint8_t> cls(s.width, s.height, Device::CPU);
  for (int t = 0; t < 70; ++t) {
    Frame f = s.frame(t, t >= 60, t - 60);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (f.depth(x, y) != 0) f.depth(x, y) = std::uint16_t(f.depth(x, y) + jitter(rng));
        cls(x, y) = f.depth(x, y) == 0 ? kClassShadow : ((x + 3 * y + t) % 7 == 0 ? kClassNoise : kClassValid);
      }
    const auto cls_dev = on_device(cls);
    cpu.process(f.color, f.depth, to_disp, mc, md, &cls, &ah);
    dev.process(on_device(f.color), on_device(f.depth), to_disp, gc, gd, &cls_dev, &gh);
    const auto g = gh.to(Device::CPU);
    int marked = 0;
    for (std::size_t i = 0; i < ah.size(); ++i) {
      ASSERT_EQ(g.data()[i], ah.data()[i]) << t << " " << i;
      marked += ah.data()[i] != 0;
    }
    if (t >= 60) {
      EXPECT_GT(marked, 1000) << t;  // the box, 1.5 m in front of the wall
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(DepthAheadTest);
