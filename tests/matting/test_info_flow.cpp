// Information-flow baseline (OpenCV alphamat): alpha in [0, 1], known trimap pixels kept, and
// close to the analytic alpha of a noise-free two-colour soft disk (an independent oracle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "baselines/matting_info_flow.h"
#include "synthetic_matte.h"

using namespace t3d;

TEST(InfoFlow, AlphaInRangeKnownPixelsKeptAndCloseToTheTruth) {
  const test::SyntheticMatte s = test::soft_disk(64, 48, 14.f, 4.f, 4.f);
  const Image<float> a = baselines::info_flow_matte(s.color, s.trimap);
  ASSERT_EQ(a.width(), 64);
  ASSERT_EQ(a.height(), 48);
  double err = 0, fade_err = 0;
  int unknown = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const float v = a(x, y);
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_GE(v, 0.f);
      ASSERT_LE(v, 1.f);
      const std::uint8_t t = s.trimap(x, y);
      if (t == 0) {
        ASSERT_EQ(v, 0.f) << x << "," << y;
      } else if (t == 255) {
        ASSERT_EQ(v, 1.f) << x << "," << y;
      }
      if (t != 0 && t != 255) {
        err += std::fabs(v - s.alpha(x, y));
        // A colour-blind matte that fades linearly across the band (0 at its outer edge, 1 at
        // its inner one): what the trimap alone tells.
        const double d = 14.0 - std::hypot(x + 0.5 - 32.0, y + 0.5 - 24.0);
        fade_err += std::fabs(std::clamp((d + 4.0) / 8.0, 0.0, 1.0) - s.alpha(x, y));
        ++unknown;
      }
    }
  ASSERT_GT(unknown, 100);
  // The blend is noise-free and two-coloured, so the colours determine alpha exactly: a matting
  // method must do far better than the trimap alone (the fade's mean error is about 0.12 here).
  EXPECT_GT(fade_err / unknown, 0.1);
  EXPECT_LT(err / unknown, 0.4 * fade_err / unknown);
}

TEST(InfoFlow, TrimapWithoutUnknownsIsReturnedAndSizeMismatchThrows) {
  test::SyntheticMatte s = test::soft_disk(32, 24, 8.f, 2.f, 0.f);
  const Image<float> a = baselines::info_flow_matte(s.color, s.trimap);
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_EQ(a(x, y), s.trimap(x, y) == 255 ? 1.f : 0.f);
  Image<std::uint8_t> small(16, 16, Device::CPU);
  EXPECT_THROW(baselines::info_flow_matte(s.color, small), std::invalid_argument);
}
