// Optional cast-shadow test on the colour mask (Horprasert-style): analytic patches of a wall
// learned by the mixture, each with a known answer from the brightness ratio and chromaticity
// (computed here in double precision), on every device; off by default (the thesis' mask).
#include <cmath>
#include <stdexcept>

#include "device_test.h"
#include "matting/background_model.h"
#include "scenes.h"

using namespace t3d;
using t3d::matting::BackgroundModel;
using t3d::matting::BackgroundModelOptions;

namespace {

// Patches in row bands of the test frame: (colour, expected shadow under the default options).
struct Patch {
  Rgb8 c;
  int y0, y1;
};

// Reference rule in double precision against the wall colour (the learned background mean up to
// the colour noise, which the patches stay far from the decision boundaries of).
bool is_shadow(Rgb8 c, Rgb8 bg, double lo, double hi, double chroma) {
  const double I[3] = {double(c.r), double(c.g), double(c.b)}, m[3] = {double(bg.r), double(bg.g), double(bg.b)};
  double im = 0, mm = 0;
  for (int k = 0; k < 3; ++k) im += I[k] * m[k], mm += m[k] * m[k];
  const double b = im / mm;
  double cd = 0;
  for (int k = 0; k < 3; ++k) cd += (I[k] - b * m[k]) * (I[k] - b * m[k]);
  return b >= lo && b <= hi && std::sqrt(cd) <= chroma * b * std::sqrt(mm);
}

}  // namespace

class ColorShadowTest : public test::DeviceTest {};

TEST_P(ColorShadowTest, DarkerSameChromaIsShadowOtherColoursStayForeground) {
  test::BoxScene s;
  s.noise_sigma = 1;
  const Rgb8 wall = s.wall;  // {200, 200, 190}
  const Patch patches[] = {
      {{140, 140, 133}, 0, 20},    // x0.70, same chroma: shadow
      {{100, 100, 95}, 20, 40},    // x0.50: shadow
      {{40, 40, 38}, 40, 60},      // x0.20: darker than beta_lo, foreground
      {{40, 60, 160}, 60, 80},     // the box's blue: foreground
      {{150, 110, 100}, 80, 100},  // darker but reddish (chroma distortion): foreground
      {{196, 196, 186}, 100, 120},  // x0.98 would be background already (matches the wall)
  };
  for (bool enabled : {false, true}) {
    BackgroundModelOptions o;
    o.color_shadow.enabled = enabled;
    o.color_shadow.depth_gate = false;  // the Horprasert rule alone (the gate: next test)
    o.color_shadow.beta_lo = 0.4f;      // so that one patch is darker than the lower bound
    BackgroundModel model(o);
    Image<std::uint8_t> mc, md;
    for (int t = 0; t < 60; ++t) {
      const Frame f = s.frame(t, false);
      model.process(on_device(f.color), on_device(f.depth), {s.fx * s.baseline * 8.f * 1000.f}, mc, md);
    }
    Frame f = s.frame(60, false);
    for (const Patch& p : patches)
      for (int y = p.y0; y < p.y1; ++y)
        for (int x = 20; x < 140; ++x) f.color(x, y) = p.c;
    model.process(on_device(f.color), on_device(f.depth), {s.fx * s.baseline * 8.f * 1000.f}, mc, md);
    const auto c = mc.to(Device::CPU);
    for (const Patch& p : patches) {
      const bool gmm_fg = p.y0 < 100;  // all but the last differ from the wall by > 2.5 sigma
      const bool expect_fg = gmm_fg && !(enabled && is_shadow(p.c, wall, o.color_shadow.beta_lo,
                                                               o.color_shadow.beta_hi,
                                                               o.color_shadow.chroma));
      for (int y = p.y0; y < p.y1; ++y)
        for (int x = 20; x < 140; ++x)
          ASSERT_EQ(c(x, y), expect_fg ? 255 : 0)
              << "enabled " << enabled << " patch rows " << p.y0 << " at " << x << "," << y;
    }
    // The reference agrees that the first two are shadows and the others are not (the cases
    // must exercise both outcomes).
    EXPECT_TRUE(is_shadow(patches[0].c, wall, 0.4, 0.95, 0.1));
    EXPECT_TRUE(is_shadow(patches[1].c, wall, 0.4, 0.95, 0.1));
    EXPECT_FALSE(is_shadow(patches[2].c, wall, 0.4, 0.95, 0.1));
    EXPECT_FALSE(is_shadow(patches[3].c, wall, 0.4, 0.95, 0.1));
    EXPECT_FALSE(is_shadow(patches[4].c, wall, 0.4, 0.95, 0.1));
  }
}

// The depth gate: the same shadow-coloured patch over the whole test band; the depth is the
// wall's (measured), nearer than the wall (depth foreground), or the wall's with NMD classes
// shadow (filled) or noise. Only the first and the shadow-filled columns may become background.
TEST_P(ColorShadowTest, DepthGateKeepsPixelsWithForegroundOrUnreliableDepth) {
  test::BoxScene s;
  s.noise_sigma = 1;
  const Rgb8 dark{140, 140, 133};  // x0.70 of the wall, same chroma
  ASSERT_TRUE(is_shadow(dark, s.wall, 0.4, 0.95, 0.1));
  // Column bands of rows 20..60: [20,50) wall depth valid, [50,80) depth 1.5 m (foreground),
  // [80,110) wall depth class shadow, [110,140) wall depth class noise.
  BackgroundModelOptions o;
  o.color_shadow.enabled = true;
  BackgroundModel model(o);
  Image<std::uint8_t> mc, md;
  Image<std::uint8_t> cls(s.width, s.height, Device::CPU);
  cls.set_zero();
  const auto cls_dev = on_device(cls);
  const DepthToDisparity to_disp{s.fx * s.baseline * 8.f * 1000.f};
  for (int t = 0; t < 60; ++t) {
    const Frame f = s.frame(t, false);
    model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, &cls_dev);
  }
  Frame f = s.frame(60, false);
  for (int y = 20; y < 60; ++y)
    for (int x = 20; x < 140; ++x) {
      f.color(x, y) = dark;
      if (x >= 50 && x < 80) f.depth(x, y) = 1500;
      if (x >= 80 && x < 110) cls(x, y) = kClassShadow;
      if (x >= 110 && x < 140) cls(x, y) = kClassNoise;
    }
  const auto cls2 = on_device(cls);
  model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md, &cls2);
  const auto c = mc.to(Device::CPU), d = md.to(Device::CPU);
  for (int y = 20; y < 60; ++y)
    for (int x = 20; x < 140; ++x) {
      const bool depth_fg = x >= 50 && x < 80;
      ASSERT_EQ(d(x, y), depth_fg ? 255 : 0) << x << "," << y;
      const bool suppressed = !depth_fg && x < 110;
      ASSERT_EQ(c(x, y), suppressed ? 0 : 255) << x << "," << y;
    }
  // Without nmd_class the gated test cannot run.
  EXPECT_THROW(model.process(on_device(f.color), on_device(f.depth), to_disp, mc, md),
               std::invalid_argument);
}

TEST_P(ColorShadowTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  test::BoxScene s;
  s.noise_sigma = 25;  // many pixels near every decision boundary
  for (bool gate : {false, true}) {
    BackgroundModelOptions o;
    o.color_shadow.enabled = true;
    o.color_shadow.depth_gate = gate;
    BackgroundModel cpu(o), dev(o);
    Image<std::uint8_t> mc, md, gc, gd;
    Image<std::uint8_t> cls(s.width, s.height, Device::CPU);
    for (int t = 0; t < 70; ++t) {
      const Frame f = s.frame(t, t >= 60, t - 60);
      for (int y = 0; y < s.height; ++y)  // classes as the preprocessing writes them, varied
        for (int x = 0; x < s.width; ++x)
          cls(x, y) = f.depth(x, y) == 0 ? kClassShadow : ((x * 7 + y * 3 + t) % 5 == 0 ? kClassNoise : kClassValid);
      const auto cls_dev = on_device(cls);
      cpu.process(f.color, f.depth, {s.fx * s.baseline * 8.f * 1000.f}, mc, md, &cls);
      dev.process(on_device(f.color), on_device(f.depth), {s.fx * s.baseline * 8.f * 1000.f}, gc, gd,
                  &cls_dev);
      const auto g = gc.to(Device::CPU);
      for (std::size_t i = 0; i < mc.size(); ++i)
        ASSERT_EQ(g.data()[i], mc.data()[i]) << "gate " << gate << " " << t << " " << i;
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ColorShadowTest);
