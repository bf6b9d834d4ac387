// The still alpha after temporal matting's solve (StillAlpha, still_alpha.h): against a reference
// of the rule (the running mean of an unknown pixel's alpha while its 3x3 window's colour stays
// and it stays unknown; a restart otherwise), CPU/CUDA parity, and its effect on temporal matting:
// less flicker on a static noisy scene, no lag on a moving edge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "device_test.h"
#include "matting/still_alpha.h"
#include "matting/temporal_matting.h"
#include "static_disk_flicker.h"
#include "synthetic_matte.h"

using namespace t3d;

namespace {

struct Sequence {
  std::vector<Image<Rgb8>> color;
  std::vector<Image<std::uint8_t>> trimap;
  std::vector<Image<float>> alpha;  // the "solved" alpha of each frame
};

// A random static colour (no noise: it never moves by itself), one pixel that jumps by 80 levels
// at frame `jump_frame`, trimaps with a random 20 % of known pixels per frame, random alpha.
Sequence random_sequence(int w, int h, int n, int jump_frame, int jx, int jy, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(40, 160);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  Image<Rgb8> base(w, h);
  for (std::size_t k = 0; k < base.size(); ++k)
    base.data()[k] = {std::uint8_t(level(rng)), std::uint8_t(level(rng)), std::uint8_t(level(rng))};
  Sequence s;
  for (int f = 0; f < n; ++f) {
    Image<Rgb8> c = base.clone();
    if (f >= jump_frame) c(jx, jy).g = std::uint8_t(c(jx, jy).g + 80);
    Image<std::uint8_t> t(w, h);
    Image<float> a(w, h);
    for (std::size_t k = 0; k < t.size(); ++k) {
      const float u = unit(rng);
      t.data()[k] = u < 0.1f ? 0 : u < 0.2f ? 255 : 128;
      a.data()[k] = t.data()[k] == 128 ? unit(rng) : t.data()[k] / 255.f;
    }
    s.color.push_back(std::move(c));
    s.trimap.push_back(std::move(t));
    s.alpha.push_back(std::move(a));
  }
  return s;
}

}  // namespace

class StillAlphaTest : public test::DeviceTest {};

TEST_P(StillAlphaTest, FollowsTheRunningMeanAndRestartsWhereTheWindowMovedOrTheLabelChanged) {
  const int w = 24, h = 16, n = 14, max_frames = 5, jump = 7, jx = 10, jy = 8;
  const Sequence s = random_sequence(w, h, n, jump, jx, jy, 3);
  StillAlpha still(max_frames, 6);
  std::vector<double> mean(std::size_t(w) * h, 0);
  std::vector<int> count(std::size_t(w) * h, 0);
  int averaged = 0, restarted_by_colour = 0;
  for (int f = 0; f < n; ++f) {
    Image<float> a = on_device(s.alpha[f]);
    const Image<std::uint8_t> t = on_device(s.trimap[f]);
    still.apply(on_device(s.color[f]), t.cview(), a, device());
    const Image<float> got = a.to(Device::CPU);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const bool unknown = s.trimap[f](x, y) == 128;
        // The colour of every pixel is still after frame 0, except the 3x3 window around the jump
        // at its frame.
        const bool window_moved = f == 0 || (f == jump && std::abs(x - jx) <= 1 && std::abs(y - jy) <= 1);
        const bool run_goes_on = unknown && count[i] > 0 && !window_moved;
        count[i] = run_goes_on ? std::min(count[i] + 1, max_frames) : unknown ? 1 : 0;
        const double a_in = s.alpha[f](x, y);
        mean[i] = run_goes_on ? mean[i] + (a_in - mean[i]) / count[i] : a_in;
        ASSERT_NEAR(got(x, y), mean[i], 1e-5) << "frame " << f << " pixel " << x << "," << y;
        averaged += run_goes_on && count[i] > 2;
        restarted_by_colour += unknown && f == jump && window_moved && !run_goes_on;
      }
  }
  EXPECT_GT(averaged, w * h);          // long runs were averaged...
  EXPECT_GE(restarted_by_colour, 5);   // ...and the jump's window restarted
  // reset(): the next frame is its own alpha everywhere.
  still.reset();
  Image<float> a = on_device(s.alpha[3]);
  still.apply(on_device(s.color[3]), on_device(s.trimap[3]).cview(), a, device());
  const Image<float> got = a.to(Device::CPU);
  for (std::size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got.data()[k], s.alpha[3].data()[k]);
}

// Both backends give the same floats (no fused multiply-add in either).
TEST_P(StillAlphaTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "the CPU is the reference";
  const Sequence s = random_sequence(37, 23, 12, 6, 5, 5, 9);
  StillAlpha on_cpu(8, 6), on_dev(8, 6);
  for (int f = 0; f < 12; ++f) {
    Image<float> a = s.alpha[f].clone(), b = on_device(s.alpha[f]);
    on_cpu.apply(s.color[f], s.trimap[f].cview(), a, Device::CPU);
    const Image<std::uint8_t> t = on_device(s.trimap[f]);
    on_dev.apply(on_device(s.color[f]), t.cview(), b, device());
    const Image<float> bh = b.to(Device::CPU);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a.data()[k], bh.data()[k]) << "frame " << f << " " << k;
  }
}

// On the static textured disk with noise sigma 3 per frame (a 12-level stillness window), the
// still alpha removes most of the flicker the noise leaves in temporal matting, denoised input or
// not, and the unknown band's MAD does not rise.
TEST_P(StillAlphaTest, LowersTemporalMattingsFlickerOnAStaticNoisyScene) {
  for (const int denoise : {0, 8}) {
    TemporalMattingOptions with;
    with.denoise_frames = denoise;
    with.denoise_levels = 12;
    with.alpha_frames = 8;
    TemporalMattingOptions without = with;
    without.alpha_frames = 0;
    const test::FlickerMeasures off = test::static_disk_flicker(without, 3.0, device());
    const test::FlickerMeasures on = test::static_disk_flicker(with, 3.0, device());
    std::printf("denoise_frames %d: dtSSD %.4f -> %.4f, band MAD %.5f -> %.5f\n", denoise, off.dtssd, on.dtssd,
                off.band_mad, on.band_mad);
    EXPECT_LT(on.dtssd, 0.6 * off.dtssd) << "denoise_frames " << denoise;
    EXPECT_LE(on.band_mad, off.band_mad * 1.05 + 1e-5) << "denoise_frames " << denoise;
  }
}

// A soft disk moving 2 px per frame (noise sigma 1.5): the pixels its edge crosses see their
// colour move, so they restart, and the matte does not lag the edge: MAD against each frame's
// ground truth as low as without the still alpha.
TEST_P(StillAlphaTest, DoesNotLagAMovingEdge) {
  const int n = 8, w = 96, h = 72;
  TemporalMattingOptions with, without;
  without.alpha_frames = 0;
  TemporalMatting tm_with(with), tm_without(without);
  std::vector<test::SyntheticMatte> s;
  std::vector<Image<Rgb8>> c_with, c_without;
  std::vector<Image<std::uint8_t>> t;
  for (int f = 0; f < n; ++f) {
    s.push_back(test::soft_disk(w, h, 20.f, 3.f, 4.f, 1.5f, 100 + f, 2.f * f - 7.f));
    c_with.push_back(tm_with.input_colour(s[f].color, device()));
    c_without.push_back(tm_without.input_colour(s[f].color, device()));
    t.push_back(on_device(s[f].trimap));
  }
  double mad_with = 0, mad_without = 0, moved = 0;
  for (int i = 0; i < n; ++i) {
    auto frame = [&](std::vector<Image<Rgb8>>& c, int k) {
      return k >= 0 && k < n ? MatteFrame{&c[k], &t[k]} : MatteFrame{};
    };
    const Image<float> a = tm_with.process(frame(c_with, i - 1), frame(c_with, i), frame(c_with, i + 1), device())
                               .to(Device::CPU);
    const Image<float> b =
        tm_without.process(frame(c_without, i - 1), frame(c_without, i), frame(c_without, i + 1), device())
            .to(Device::CPU);
    if (i < 2) continue;
    for (std::size_t k = 0; k < a.size(); ++k) {
      mad_with += std::abs(a.data()[k] - s[i].alpha.data()[k]);
      mad_without += std::abs(b.data()[k] - s[i].alpha.data()[k]);
      moved += std::abs(s[i].alpha.data()[k] - s[i - 1].alpha.data()[k]);
    }
  }
  std::printf("moving disk: MAD sum %.2f with, %.2f without (ground truth changed by %.1f)\n", mad_with, mad_without,
              moved);
  ASSERT_GT(moved, 100.0);  // the edge moved
  EXPECT_LE(mad_with, mad_without * 1.02 + 1e-3);
}

T3D_INSTANTIATE_DEVICE_TEST(StillAlphaTest);
