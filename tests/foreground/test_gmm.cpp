// Stage 1: the per-pixel mixtures on every device, against the analytic box scene and against
// the CPU backend (byte-exact masks and identical mixtures).
#include <algorithm>
#include <cstring>
#include <random>

#include "device_test.h"
#include "kernels/foreground/foreground.h"
#include "matting/background_model.h"
#include "scenes.h"

using namespace t3d;
using t3d::matting::BackgroundModel;
using t3d::matting::BackgroundModelOptions;

namespace {

DepthToDisparity disparity(const test::BoxScene& s) {
  return {s.fx * s.baseline * 8.f * s.depth_scale};
}

int count_diff(const Image<std::uint8_t>& a, const Image<std::uint8_t>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a.data()[i] != b.data()[i];
  return n;
}

}  // namespace

class BackgroundModelTest : public test::DeviceTest {};

TEST_P(BackgroundModelTest, LearnsTheWallAndFindsTheBox) {
  const test::BoxScene s;
  BackgroundModelOptions thesis;
  thesis.color_shadow.enabled = false;  // the thesis' mixtures alone (colour shadow: own tests)
  BackgroundModel model(thesis);
  Image<std::uint8_t> mc, md;
  for (int t = 0; t < 60; ++t) {
    const Frame f = s.frame(t, false);
    model.process(on_device(f.color), on_device(f.depth), disparity(s), mc, md);
    if (t > 0) {  // the first frame creates the model and is all background
      const auto c = mc.to(Device::CPU), d = md.to(Device::CPU);
      for (std::size_t i = 0; i < c.size(); ++i) {
        ASSERT_EQ(c.data()[i], 0) << "frame " << t;
        ASSERT_EQ(d.data()[i], 0) << "frame " << t;
      }
    }
  }
  const Frame f = s.frame(60, true);
  model.process(on_device(f.color), on_device(f.depth), disparity(s), mc, md);
  const auto c = mc.to(Device::CPU), d = md.to(Device::CPU);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool box = x >= s.box_x0 && x < s.box_x1 && y >= s.box_y0 && y < s.box_y1;
      ASSERT_EQ(c(x, y), box ? 255 : 0) << x << "," << y;
      // Shadow pixels have no depth: background in the depth mask.
      ASSERT_EQ(d(x, y), box ? 255 : 0) << x << "," << y;
    }
}

TEST_P(BackgroundModelTest, FrozenModelKeepsAStillObjectForeground) {
  const test::BoxScene s;
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;  // the thesis' mixtures alone
  o.update_online = false;
  o.learn_frames = 20;
  o.history = 20;
  BackgroundModel frozen(o);
  o.update_online = true;
  BackgroundModel online(o);
  Image<std::uint8_t> mc, md, mc2, md2;
  for (int t = 0; t < 20; ++t) {
    const Frame f = s.frame(t, false);
    frozen.process(on_device(f.color), on_device(f.depth), disparity(s), mc, md);
    online.process(on_device(f.color), on_device(f.depth), disparity(s), mc2, md2);
  }
  EXPECT_EQ(frozen.next_learning_rate(), 0.f);
  // The box stays in place for 100 frames: the online model (rate 1/20) absorbs it into the
  // background, the frozen one never does.
  for (int t = 20; t < 120; ++t) {
    const Frame f = s.frame(t, true);
    frozen.process(on_device(f.color), on_device(f.depth), disparity(s), mc, md);
    online.process(on_device(f.color), on_device(f.depth), disparity(s), mc2, md2);
  }
  const auto c = mc.to(Device::CPU), c2 = mc2.to(Device::CPU), d = md.to(Device::CPU);
  const int cx = (s.box_x0 + s.box_x1) / 2, cy = (s.box_y0 + s.box_y1) / 2;
  EXPECT_EQ(c(cx, cy), 255);
  EXPECT_EQ(d(cx, cy), 255);
  EXPECT_EQ(c2(cx, cy), 0);
}

// Selective update: a box that stands still for 100 frames after the learning phase, with the
// previous frame's colour mask as the hold mask (what the pipeline passes, up to the band).
// Analytic expectation: held pixels are never learned, so the box stays foreground at scale 0;
// at scale 1 the hold changes nothing and the model absorbs the box (rate 1/20, as the online
// model of FrozenModelKeepsAStillObjectForeground); pixels outside the hold keep learning.
TEST_P(BackgroundModelTest, HoldMaskKeepsAStillObjectForeground) {
  const test::BoxScene s;
  auto run = [&](float scale, Image<std::uint8_t>& mc, Image<std::uint8_t>& md) {
    BackgroundModelOptions o;
    o.color_shadow.enabled = false;
    o.learn_frames = 20;
    o.history = 20;
    o.foreground_rate_scale = scale;
    BackgroundModel model(o);
    Image<std::uint8_t> hold;
    for (int t = 0; t < 120; ++t) {
      const Frame f = s.frame(t, t >= 20);
      model.process(on_device(f.color), on_device(f.depth), disparity(s), mc, md, nullptr, nullptr,
                    nullptr, &hold);
      hold = mc.clone();
    }
  };
  Image<std::uint8_t> held_c, held_d, plain_c, plain_d;
  run(0.f, held_c, held_d);
  run(1.f, plain_c, plain_d);
  const auto c = held_c.to(Device::CPU), d = held_d.to(Device::CPU), c1 = plain_c.to(Device::CPU);
  const int cx = (s.box_x0 + s.box_x1) / 2, cy = (s.box_y0 + s.box_y1) / 2;
  EXPECT_EQ(c(cx, cy), 255);
  EXPECT_EQ(d(cx, cy), 255);  // the depth model is held by the colour mask too
  EXPECT_EQ(c1(cx, cy), 0);   // scale 1: absorbed, as without a hold mask
  EXPECT_EQ(c(1, 1), 0);      // the wall outside stays background
}

// Parity with a random hold mask and a held rate between 0 and the online rate.
TEST_P(BackgroundModelTest, HeldPixelsMatchTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> jump(0, 5), level(0, 255), coin(0, 1);
  const int w = 53, h = 37;
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;
  o.learn_frames = 5;
  o.history = 10;
  o.foreground_rate_scale = 0.25f;
  BackgroundModel ref(o), dev(o);
  const DepthToDisparity to_disp{580.f * 0.075f * 8.f * 1000.f};
  Image<std::uint8_t> rc, rd, dc, dd;
  for (int t = 0; t < 40; ++t) {
    Image<Rgb8> c(w, h, Device::CPU);
    Image<std::uint16_t> z(w, h, Device::CPU);
    Image<std::uint8_t> hold(w, h, Device::CPU);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const bool j = jump(rng) == 0;
      const auto v = std::uint8_t(j ? level(rng) : 100 + jump(rng));
      c.data()[i] = {v, std::uint8_t(255 - v), v};
      z.data()[i] = std::uint16_t(j ? 900 + 10 * level(rng) : 2000 + jump(rng));
      hold.data()[i] = std::uint8_t(coin(rng) ? 128 : 0);
    }
    ref.process(c, z, to_disp, rc, rd, nullptr, nullptr, nullptr, &hold);
    const Image<std::uint8_t> dhold = on_device(hold);
    dev.process(on_device(c), on_device(z), to_disp, dc, dd, nullptr, nullptr, nullptr, &dhold);
    ASSERT_EQ(count_diff(rc, dc.to(Device::CPU)), 0) << "colour mask, frame " << t;
    ASSERT_EQ(count_diff(rd, dd.to(Device::CPU)), 0) << "depth mask, frame " << t;
  }
}

TEST_P(BackgroundModelTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  // Random colours and depths with occasional jumps: many matches, replacements and reorders.
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> jump(0, 9), level(0, 255), depth(600, 4000);
  std::normal_distribution<float> noise(0.f, 3.f);
  const int w = 67, h = 41;
  BackgroundModelOptions o;
  o.color_shadow.enabled = false;  // parity of the mixtures (colour shadow: test_color_shadow)
  o.history = 30;
  BackgroundModel ref(o), dev(o);
  Image<Rgb8> base(w, h, Device::CPU);
  Image<std::uint16_t> zbase(w, h, Device::CPU);
  for (std::size_t i = 0; i < base.size(); ++i) {
    base.data()[i] = {std::uint8_t(level(rng)), std::uint8_t(level(rng)), std::uint8_t(level(rng))};
    zbase.data()[i] = std::uint16_t(depth(rng));
  }
  const DepthToDisparity to_disp{580.f * 0.075f * 8.f * 1000.f};
  Image<std::uint8_t> rc, rd, dc, dd;
  for (int t = 0; t < 80; ++t) {
    Image<Rgb8> c(w, h, Device::CPU);
    Image<std::uint16_t> z(w, h, Device::CPU);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const bool j = jump(rng) == 0;
      auto ch = [&](std::uint8_t b) {
        const float v = j ? float(level(rng)) : float(b) + noise(rng);
        return std::uint8_t(v < 0 ? 0 : v > 255 ? 255 : int(v));
      };
      c.data()[i] = {ch(base.data()[i].r), ch(base.data()[i].g), ch(base.data()[i].b)};
      z.data()[i] = jump(rng) == 0 ? std::uint16_t(jump(rng) < 3 ? 0 : depth(rng))
                                   : std::uint16_t(zbase.data()[i] + int(noise(rng) * 4));
    }
    ref.process(c, z, to_disp, rc, rd);
    dev.process(on_device(c), on_device(z), to_disp, dc, dd);
    ASSERT_EQ(count_diff(rc, dc.to(Device::CPU)), 0) << "colour mask, frame " << t;
    ASSERT_EQ(count_diff(rd, dd.to(Device::CPU)), 0) << "depth mask, frame " << t;
  }
}

TEST_P(BackgroundModelTest, CountsDepthHolesInTheLearningFramesOnly) {
  // 4 learning frames, then 3 online ones. Pixel class pattern per frame t: x % 3 == 0 always
  // missing (noise), x % 3 == 1 missing in frames t < 2 (shadow), x % 3 == 2 never; the online
  // frames mark every pixel missing, which must not count.
  const int w = 9, h = 3;
  BackgroundModelOptions o;
  o.learn_frames = 4;
  o.color_shadow.enabled = false;
  BackgroundModel m(o);
  const DepthToDisparity to_disp{580.f * 0.075f * 8.f * 1000.f};
  Image<Rgb8> c(w, h, Rgb8{90, 90, 90});
  Image<std::uint16_t> z(w, h, std::uint16_t(2000));
  const auto dc = on_device(c);
  const auto dz = on_device(z);
  Image<std::uint8_t> mc, md;
  for (int t = 0; t < 7; ++t) {
    Image<std::uint8_t> nmd(w, h, std::uint8_t(kClassValid));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (t >= 4 || x % 3 == 0) nmd(x, y) = kClassNoise;
        else if (x % 3 == 1 && t < 2) nmd(x, y) = kClassShadow;
      }
    const auto dn = on_device(nmd);
    m.process(dc, dz, to_disp, mc, md, &dn);
    EXPECT_EQ(m.hole_vote_frames(), std::min(t + 1, 4));
  }
  const auto votes = m.hole_votes().to(Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ASSERT_EQ(votes(x, y), x % 3 == 0 ? 4 : x % 3 == 1 ? 2 : 0) << x << "," << y;
  m.reset();
  EXPECT_EQ(m.hole_vote_frames(), 0);
  EXPECT_TRUE(m.hole_votes().empty());
  // The kernel saturates at 255.
  Image<std::uint8_t> nmd(w, h, std::uint8_t(kClassNoise)), v(w, h, std::uint8_t(250));
  const auto dn = on_device(nmd);
  auto dv = on_device(v);
  for (int i = 0; i < 10; ++i) depth_hole_votes(dn.cview(), dv.view(), device());
  EXPECT_EQ(dv.to(Device::CPU)(4, 1), 255);
}

TEST_P(BackgroundModelTest, KernelRejectsAModelOfTheWrongWidth) {
  Image<Rgb8> c(8, 4, Device::CPU);
  Image<GaussRgb> m(8 * 4, 4, Device::CPU);  // 4 mixtures' worth
  Image<std::uint8_t> mask(8, 4, Device::CPU);
  GmmParams p = BackgroundModel::params(matting::GmmOptions{}, 3, 1.f);  // 5 mixtures
  auto dc = on_device(c);
  auto dm = on_device(m);
  auto dmask = on_device(mask);
  EXPECT_THROW(gmm_rgb_update(dc.view(), dm.view(), dmask.view(), p, device()),
               std::invalid_argument);
}

T3D_INSTANTIATE_DEVICE_TEST(BackgroundModelTest);
