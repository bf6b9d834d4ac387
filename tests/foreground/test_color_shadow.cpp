// Optional cast-shadow test on the colour mask (Horprasert-style): analytic patches of a wall
// learned by the mixture, each with a known answer from the brightness ratio and chromaticity
// (computed here in double precision), on every device; off by default (the thesis' mask).
#include <cmath>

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

TEST_P(ColorShadowTest, MatchesTheCpuBackendExactly) {
  test::BoxScene s;
  s.noise_sigma = 25;  // many pixels near every decision boundary
  BackgroundModelOptions o;
  o.color_shadow.enabled = true;
  BackgroundModel cpu(o), dev(o);
  Image<std::uint8_t> mc, md, gc, gd;
  for (int t = 0; t < 70; ++t) {
    const Frame f = s.frame(t, t >= 60, t - 60);
    cpu.process(f.color, f.depth, {s.fx * s.baseline * 8.f * 1000.f}, mc, md);
    dev.process(on_device(f.color), on_device(f.depth), {s.fx * s.baseline * 8.f * 1000.f}, gc, gd);
    const auto g = gc.to(Device::CPU);
    for (std::size_t i = 0; i < mc.size(); ++i) ASSERT_EQ(g.data()[i], mc.data()[i]) << t << " " << i;
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ColorShadowTest);
