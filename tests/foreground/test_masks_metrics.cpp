// Measures of eval masks on small hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>

#include "core/ground_truth.h"
#include "eval/masks_metrics.h"

using namespace t3d;

namespace {
template <class T>
Image<T> img(int w, int h, std::initializer_list<T> v) {
  Image<T> out(w, h, Device::CPU);
  std::size_t i = 0;
  for (T x : v) out.data()[i++] = x;
  return out;
}
}  // namespace

TEST(MasksMetrics, ChangeDetectionMeasuresOfAKnownConfusion) {
  // 2x4: tp = 3, fp = 1, fn = 2, tn = 2.
  const auto mask = img<std::uint8_t>(4, 2, {255, 255, 255, 255, 0, 0, 0, 0});
  const auto alpha = img<float>(4, 2, {1.f, 0.9f, 0.6f, 0.2f, 1.f, 0.7f, 0.5f, 0.f});
  eval::BinaryCounts c;
  c.add(mask, alpha);
  EXPECT_EQ(c.tp, 3);
  EXPECT_EQ(c.fp, 1);
  EXPECT_EQ(c.fn, 2);
  EXPECT_EQ(c.tn, 2);
  const auto m = c.measures();
  EXPECT_DOUBLE_EQ(m["recall"].get<double>(), 3.0 / 5);
  EXPECT_DOUBLE_EQ(m["precision"].get<double>(), 3.0 / 4);
  EXPECT_DOUBLE_EQ(m["specificity"].get<double>(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(m["fpr"].get<double>(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(m["fnr"].get<double>(), 2.0 / 5);
  EXPECT_DOUBLE_EQ(m["pwc"].get<double>(), 100.0 * 3 / 8);
  EXPECT_NEAR(m["f_measure"].get<double>(), 2 * 0.75 * 0.6 / 1.35, 1e-12);
}

TEST(MasksMetrics, TrimapCoverageErrorsAndBandWidth) {
  // Row 0: alpha 0 0.3 0.8 1 ; row 1: 0 0 1 1.  Trimap row 0: 0 128 128 255; row 1: 0 255 0 255.
  const auto alpha = img<float>(4, 2, {0.f, 0.3f, 0.8f, 1.f, 0.f, 0.f, 1.f, 1.f});
  const auto tri = img<std::uint8_t>(4, 2, {0, 128, 128, 255, 0, 255, 0, 255});
  eval::TrimapCounts t;
  t.add(tri, alpha);
  const auto m = t.measures();
  EXPECT_DOUBLE_EQ(m["unknown_coverage"].get<double>(), 1.0);   // both fractional are unknown
  EXPECT_DOUBLE_EQ(m["known_fg_error"].get<double>(), 1.0 / 3);  // (1,1) alpha 0 marked fg
  EXPECT_DOUBLE_EQ(m["known_bg_error"].get<double>(), 1.0 / 3);  // (2,1) alpha 1 marked bg
  // Contour (alpha > 0.5 with a 4-neighbour <= 0.5): (2,0) and (2,1); unknown pixels 2.
  EXPECT_DOUBLE_EQ(m["unknown_width_px"].get<double>(), 1.0);
}

TEST(MasksMetrics, WhereTheUncoveredFractionalPixelsAre) {
  // Fractional alpha 0.05 (bg), 0.5 (unknown), 0.7 (fg), 0.05 (unknown), 0.9 (unknown).
  const auto alpha = img<float>(5, 1, {0.05f, 0.5f, 0.7f, 0.05f, 0.9f});
  const auto tri = img<std::uint8_t>(5, 1, {0, 128, 255, 128, 128});
  eval::TrimapCounts t;
  t.add(tri, alpha);
  const auto m = t.measures();
  EXPECT_DOUBLE_EQ(m["unknown_coverage"].get<double>(), 3.0 / 5);
  EXPECT_DOUBLE_EQ(m["fractional_in_bg"].get<double>(), 1.0 / 5);
  EXPECT_DOUBLE_EQ(m["fractional_in_fg"].get<double>(), 1.0 / 5);
  // alpha >= 0.1: 0.5, 0.7, 0.9, of which 0.5 and 0.9 are unknown.
  EXPECT_DOUBLE_EQ(m["unknown_coverage_alpha_ge_0.1"].get<double>(), 2.0 / 3);
}

TEST(MasksMetrics, ShadowPrecisionRecallAndHoleErrors) {
  const auto raw = img<std::uint16_t>(4, 1, {0, 0, 0, 2000});
  const auto cls = img<std::uint8_t>(4, 1, {1, 1, 2, 0});
  const auto lab = img<std::uint8_t>(4, 1, {kNmdShadow, kNmdMaterial, kNmdShadow, kNmdValid});
  eval::ShadowCounts s;
  s.add(cls, lab, raw);
  EXPECT_DOUBLE_EQ(s.precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.recall(), 0.5);

  const auto filled = img<std::uint16_t>(4, 1, {2010, 1990, 1970, 2000});
  const auto gt = img<float>(4, 1, {2.f, 2.f, 2.f, 2.f});
  eval::HoleErrors h;
  h.add(filled, raw, gt, lab, 1000.f, 580.f, 0.075f, 8.f);
  const auto m = h.measures();
  EXPECT_NEAR(m["shadow_mae_mm"].get<double>(), 20.0, 1e-3);  // 10 and 30 mm
  EXPECT_NEAR(m["noise_mae_mm"].get<double>(), 10.0, 1e-3);
  const double step_mm = 4.0 / (580.0 * 0.075 * 8.0) * 1000.0;  // z^2 / (f b s) at 2 m
  EXPECT_NEAR(m["shadow_median_steps"].get<double>(), 20.0 / step_mm, 1e-3);
  EXPECT_EQ(m["shadow_pixels"].get<int>(), 2);
}

TEST(MasksMetrics, AveragesNumbersPerKeyOverVideos) {
  const auto avg = eval::average_measures({{{"a", 1.0}, {"b", {{"c", 2.0}}}},
                                           {{"a", 3.0}, {"b", {{"c", 4.0}}}}});
  EXPECT_DOUBLE_EQ(avg["a"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(avg["b"]["c"].get<double>(), 3.0);
}
