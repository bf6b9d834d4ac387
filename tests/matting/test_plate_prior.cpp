// The plate prior of temporal matting (TemporalMattingOptions::plate_weight) and stage 1's
// clean-plate likeness it reads (kernel PlateLikeness): the likeness against a double-precision
// reference of its formula, byte-exact on every device; and on an analytic "legs" scene, whose
// shadowed background gap the unknown band covers whole, the prior takes the gap's alpha to 0
// where plain matting leaves it near the legs' alpha, without moving the opaque pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "device_test.h"
#include "kernels/foreground/foreground.h"
#include "matting/temporal_matting.h"

using namespace t3d;

namespace {

constexpr float kWall[3] = {180.f, 190.f, 195.f};
const PlateParams kPlate{1, 0.05f, 1.05f, 0.08f * 0.08f, 16.f * 16.f * 3.f};  // BackgroundModel's

// One-Gaussian colour model of the wall everywhere (weight 1).
Image<GaussRgb> wall_model(int w, int h) {
  Image<GaussRgb> m(w, h);
  for (std::size_t k = 0; k < m.size(); ++k) m.data()[k] = {1.f, 1.f, {kWall[0], kWall[1], kWall[2]}, {4.f, 4.f, 4.f}};
  return m;
}

// The likeness by its definition, in double precision.
int reference_likeness(const Rgb8& c, const float mu[3], bool ahead) {
  if (ahead) return 0;
  const double I[3] = {double(c.r), double(c.g), double(c.b)};
  double mu2 = 0, dot = 0;
  for (int k = 0; k < 3; ++k) {
    mu2 += double(mu[k]) * mu[k];
    dot += I[k] * mu[k];
  }
  if (mu2 < kPlate.min_mu2) return 0;
  const double s = dot / mu2;
  if (s < kPlate.s_lo || s > kPlate.s_hi) return 0;
  double e2 = 0;
  for (int k = 0; k < 3; ++k) e2 += (I[k] - s * mu[k]) * (I[k] - s * mu[k]);
  const double cd2 = e2 / (s * s * mu2);
  return cd2 < kPlate.cd2_max ? int(255.0 * (1.0 - cd2 / kPlate.cd2_max)) : 0;
}

Rgb8 scaled_wall(double s, double dr = 0, double dg = 0) {
  return {std::uint8_t(std::lround(s * kWall[0] + dr)), std::uint8_t(std::lround(s * kWall[1] + dg)),
          std::uint8_t(std::lround(s * kWall[2]))};
}

// The legs scene: a dark "Π" (a hip bar and two legs) on a lit wall, the 6 px gap between the
// legs in the person's cast shadow (0.45 of the wall). The unknown band is 4 px either side of
// every edge, so it covers the gap whole: no known background touches it.
struct Legs {
  static constexpr int W = 72, H = 56, kTop = 8, kHip = 18, kL0 = 20, kL1 = 33, kR0 = 39, kR1 = 52;
  Image<Rgb8> color{W, H};
  Image<std::uint8_t> trimap{W, H};
  Image<float> truth{W, H};
  Legs() {
    const Rgb8 leg{40, 30, 35}, shadow = scaled_wall(0.45);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool fg = y >= kTop && x >= kL0 && x < kR1 && (y < kHip || x < kL1 || x >= kR0);
        const bool gap = y >= kHip && x >= kL1 && x < kR0;
        // A fixed +-2 level texture, as a sensor's noise would give.
        const int n = int((x * 7 + y * 13) % 5) - 2;
        Rgb8 c = fg ? leg : gap ? shadow : scaled_wall(1.0);
        c.r = std::uint8_t(std::clamp(int(c.r) + n, 0, 255));
        c.g = std::uint8_t(std::clamp(int(c.g) - n, 0, 255));
        color(x, y) = c;
        truth(x, y) = fg ? 1.f : 0.f;
      }
    // Distance to the nearest pixel of the other label (brute force; the scene is small).
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool near_edge = false;
        for (int dy = -4; dy <= 4 && !near_edge; ++dy)
          for (int dx = -4; dx <= 4 && !near_edge; ++dx) {
            const int u = std::clamp(x + dx, 0, W - 1), v = std::clamp(y + dy, 0, H - 1);
            near_edge = truth(u, v) != truth(x, y);
          }
        trimap(x, y) = near_edge ? 128 : truth(x, y) > 0.5f ? 255 : 0;
      }
  }
};

struct GapResult {
  double gap_mean = 0;      // mean alpha over the gap (true alpha 0)
  double opaque_worst = 0;  // largest |alpha - 1| over the band's leg pixels (true alpha 1)
};

GapResult matte_legs(const Legs& s, double plate_weight, Device d, Image<float>* alpha_out = nullptr) {
  Image<std::uint8_t> likeness(Legs::W, Legs::H, d);
  plate_likeness(s.color.to(d).cview(), wall_model(Legs::W, Legs::H).to(d).cview(), {}, likeness.view(), kPlate, d);
  TemporalMattingOptions o;
  o.plate_weight = plate_weight;
  TemporalMatting tm(o);
  const Image<Rgb8> c = s.color.to(d);
  const Image<std::uint8_t> t = s.trimap.to(d);
  const Image<float> a = tm.process({}, {&c, &t, &likeness}, {}, d).to(Device::CPU);
  GapResult r;
  int n = 0;
  for (int y = Legs::kHip; y < Legs::H; ++y)
    for (int x = Legs::kL1; x < Legs::kR0; ++x, ++n) r.gap_mean += a(x, y);
  r.gap_mean /= n;
  for (int y = 0; y < Legs::H; ++y)
    for (int x = 0; x < Legs::W; ++x)
      if (s.trimap(x, y) == 128 && s.truth(x, y) == 1.f) r.opaque_worst = std::max(r.opaque_worst, std::fabs(a(x, y) - 1.0));
  if (alpha_out) *alpha_out = a.clone();
  return r;
}

}  // namespace

class PlatePriorTest : public test::DeviceTest {};

TEST_P(PlatePriorTest, LikenessMatchesItsDefinitionByteForByte) {
  const std::vector<Rgb8> colours = {
      scaled_wall(1.0),             // the wall as learnt: 255
      scaled_wall(0.45),            // in a cast shadow: 255 up to rounding
      scaled_wall(1.04),            // a little brighter: still the plate
      scaled_wall(1.2),             // brighter than s_hi: 0
      scaled_wall(0.03),            // darker than s_lo: 0
      scaled_wall(0.5, 4, -4),      // a small colour distortion: partly
      scaled_wall(0.5, 10, -10),    // a larger one: 0
      {40, 30, 35},                 // dark clothing: 0
      {200, 60, 60},                // a red shirt: 0
      scaled_wall(0.8, 2, 1)};
  const int w = int(colours.size()), h = 2;
  Image<Rgb8> c(w, h);
  Image<std::uint8_t> ahead(w, h);
  for (int x = 0; x < w; ++x) {
    c(x, 0) = c(x, 1) = colours[x];
    ahead(x, 0) = 0;
    ahead(x, 1) = 255;  // measured depth in front of the background: never the plate
  }
  Image<GaussRgb> model = wall_model(w, h);
  model(3, 1).weight = 0.f;  // an empty model gives 0
  Image<std::uint8_t> got(w, h, device());
  plate_likeness(on_device(c).cview(), on_device(model).cview(), on_device(ahead).cview(), got.view(), kPlate,
                 device());
  const Image<std::uint8_t> g = got.to(Device::CPU);
  int partial = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int want = model(x, y).weight > 0.f ? reference_likeness(c(x, y), kWall, ahead(x, y) != 0) : 0;
      // float against double: a truncation at an integer boundary may differ by one level
      EXPECT_NEAR(int(g(x, y)), want, 1) << x << "," << y;
      partial += want > 0 && want < 250;
    }
  EXPECT_GE(int(g(0, 0)), 254);
  EXPECT_GE(int(g(1, 0)), 250);
  EXPECT_EQ(int(g(3, 0)), 0);
  EXPECT_EQ(int(g(4, 0)), 0);
  EXPECT_EQ(int(g(7, 0)), 0);
  EXPECT_EQ(int(g(0, 1)), 0);
  EXPECT_GE(partial, 1);  // the distortion ramp is exercised, not only 0 and 255
  if (device() != Device::CPU) {  // byte-exact with the CPU backend
    Image<std::uint8_t> cpu(w, h);
    plate_likeness(c.cview(), model.cview(), ahead.cview(), cpu.view(), kPlate, Device::CPU);
    for (std::size_t k = 0; k < cpu.size(); ++k) EXPECT_EQ(cpu.data()[k], g.data()[k]) << k;
  }
}

TEST_P(PlatePriorTest, TakesAShadowedGapInsideTheBandToBackgroundAndLeavesTheLegsOpaque) {
  const Legs s;
  const GapResult plain = matte_legs(s, 0.0, device());
  const GapResult prior = matte_legs(s, 0.01, device());
  // Without the prior the colour lines leave the enclosed gap near the legs' alpha.
  EXPECT_GT(plain.gap_mean, 0.3);
  EXPECT_LT(prior.gap_mean, 0.05);
  EXPECT_LT(prior.opaque_worst, 0.05);
  EXPECT_LT(prior.opaque_worst, plain.opaque_worst + 0.02);
}

TEST_P(PlatePriorTest, MatchesTheCpuBackend) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity of a device with the CPU";
  const Legs s;
  Image<float> ref, got;
  matte_legs(s, 0.01, Device::CPU, &ref);
  matte_legs(s, 0.01, device(), &got);
  double worst = 0;
  for (std::size_t k = 0; k < ref.size(); ++k) worst = std::max(worst, double(std::fabs(ref.data()[k] - got.data()[k])));
  EXPECT_LE(worst, 1e-4);  // the block solver's CPU/CUDA tolerance (block_matting.h)
}

T3D_INSTANTIATE_DEVICE_TEST(PlatePriorTest);
