// Temporal colour denoising of temporal matting's input (ColourDenoiser): still pixels take the
// running mean of their colour (against a double-precision reference of the rule), moved pixels
// restart from their own colour, both backends give the same bytes, and on a static noisy scene
// the matting flickers less with it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "device_test.h"
#include "matting/colour_denoiser.h"
#include "matting/temporal_matting.h"
#include "static_disk_flicker.h"
#include "synthetic_matte.h"

using namespace t3d;

namespace {

// Frames of a static random texture plus independent Gaussian noise (sigma levels) per frame;
// the right third of the image jumps by `jump` levels at frame `jump_frame`.
std::vector<Image<Rgb8>> noisy_frames(int w, int h, int n, double sigma, int jump, int jump_frame,
                                      std::vector<std::vector<double>>* base_out = nullptr) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> level(40, 200);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<double> base(std::size_t(w) * h * 3);
  for (double& b : base) b = level(rng);
  std::vector<Image<Rgb8>> out;
  for (int f = 0; f < n; ++f) {
    Image<Rgb8> im(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        std::uint8_t c[3];
        for (int k = 0; k < 3; ++k) {
          double v = base[(std::size_t(y) * w + x) * 3 + k] + noise(rng);
          if (x >= 2 * w / 3 && f >= jump_frame) v += jump;
          c[k] = std::uint8_t(std::lround(std::fmin(255, std::fmax(0, v))));
        }
        im(x, y) = {c[0], c[1], c[2]};
      }
    out.push_back(std::move(im));
  }
  if (base_out) base_out->assign(1, base);
  return out;
}

std::uint8_t channel(const Rgb8& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

}  // namespace

class ColourDenoise : public test::DeviceTest {};

// The rule in double precision (the kernel's fixed point may differ by one level): still while
// every channel is within `levels` of the mean, the mean over at most max_frames frames.
TEST_P(ColourDenoise, FollowsTheRunningMeanAndRestartsWhereThePixelMoved) {
  const int w = 40, h = 30, n = 20, max_frames = 8, levels = 6;
  const auto frames = noisy_frames(w, h, n, 1.5, 60, 12);
  ColourDenoiser dn(max_frames, levels);
  std::vector<double> mean(std::size_t(w) * h * 3);
  std::vector<int> count(std::size_t(w) * h, 0);
  int off_by_one = 0, restarts_checked = 0;
  for (int f = 0; f < n; ++f) {
    const Image<Rgb8> out = dn.apply(on_device(frames[f]), device()).to(Device::CPU);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * w + x;
        const Rgb8 c = frames[f](x, y);
        bool still = count[i] > 0;
        for (int k = 0; k < 3 && still; ++k) still = std::fabs(channel(c, k) - mean[i * 3 + k]) < levels;
        count[i] = still ? std::min(count[i] + 1, max_frames) : 1;
        for (int k = 0; k < 3; ++k) {
          mean[i * 3 + k] = still ? mean[i * 3 + k] + (channel(c, k) - mean[i * 3 + k]) / count[i]
                                  : channel(c, k);
          const int got = channel(out(x, y), k), want = int(std::lround(mean[i * 3 + k]));
          ASSERT_LE(std::abs(got - want), 1) << "frame " << f << " pixel " << x << "," << y;
          off_by_one += got != want;
          if (!still) {
            EXPECT_EQ(got, channel(c, k)) << "a moved pixel restarts from its own colour";
            ++restarts_checked;
          }
        }
      }
  }
  EXPECT_GT(restarts_checked, w * h * 3 / 3);  // frame 0 and the jump at frame 12
  EXPECT_LT(off_by_one, w * h * 3 * n / 20);   // fixed point: rounding differences only
}

TEST_P(ColourDenoise, ReducesTheNoiseOfStillPixelsAndResetStartsAfresh) {
  const int w = 64, h = 48, n = 16;
  std::vector<std::vector<double>> base;
  const auto frames = noisy_frames(w, h, n, 2.0, 0, n, &base);
  ColourDenoiser dn(8, 8);
  Image<Rgb8> last;
  for (int f = 0; f < n; ++f) last = dn.apply(on_device(frames[f]), device()).to(Device::CPU);
  auto noise_sd = [&](const Image<Rgb8>& im) {
    double s = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          const double d = channel(im(x, y), k) - base[0][(std::size_t(y) * w + x) * 3 + k];
          s += d * d;
        }
    return std::sqrt(s / (w * h * 3));
  };
  // Averaging 8 frames divides the noise by sqrt(8) = 2.8 (plus the 8-bit rounding's 0.29);
  // a pixel whose noise leaves the 8-level window restarts, so allow a little more.
  EXPECT_LT(noise_sd(last), 0.5 * noise_sd(frames[n - 1]));
  dn.reset();
  const Image<Rgb8> first = dn.apply(on_device(frames[0]), device()).to(Device::CPU);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_EQ(first.data()[i].r, frames[0].data()[i].r);
    ASSERT_EQ(first.data()[i].g, frames[0].data()[i].g);
    ASSERT_EQ(first.data()[i].b, frames[0].data()[i].b);
  }
}

// Both backends give the same bytes (fixed point, integer division): CUDA against the CPU.
TEST_P(ColourDenoise, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "the CPU is the reference";
  const auto frames = noisy_frames(37, 23, 12, 3.0, 20, 6);
  ColourDenoiser on_cpu(8, 6), on_dev(8, 6);
  for (const auto& f : frames) {
    const Image<Rgb8> a = on_cpu.apply(f, Device::CPU);
    const Image<Rgb8> b = on_dev.apply(on_device(f), device()).to(Device::CPU);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.data()[i].r, b.data()[i].r) << i;
      ASSERT_EQ(a.data()[i].g, b.data()[i].g) << i;
      ASSERT_EQ(a.data()[i].b, b.data()[i].b) << i;
    }
  }
}

// The static textured soft disk with noise sigma 3 per frame (static_disk_flicker.h): the
// thesis' method flickers with the noise, on the denoised input (a 12-level window) much less,
// and its unknown-band MAD does not rise. The still alpha is off in both, so that the denoising
// is measured alone.
TEST_P(ColourDenoise, LowersTemporalMattingsFlickerOnAStaticNoisyScene) {
  TemporalMattingOptions with;
  with.denoise_frames = 8;
  with.denoise_levels = 12;
  with.alpha_frames = 0;
  TemporalMattingOptions without = with;
  without.denoise_frames = 0;
  const test::FlickerMeasures raw = test::static_disk_flicker(without, 3.0, device());
  const test::FlickerMeasures den = test::static_disk_flicker(with, 3.0, device());
  std::printf("frames 4-7: dtSSD raw %.4f denoised %.4f; MAD %.5f %.5f\n", raw.dtssd, den.dtssd, raw.band_mad,
              den.band_mad);
  EXPECT_LT(den.dtssd, 0.6 * raw.dtssd);
  EXPECT_LE(den.band_mad, raw.band_mad * 1.05 + 1e-5);
}

T3D_INSTANTIATE_DEVICE_TEST(ColourDenoise);
