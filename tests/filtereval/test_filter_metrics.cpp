// Metrics on small hand-computed cases.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/filter_metrics.h"

using namespace t3d::eval;

TEST(QuantizationStep, MatchesKinectFormula) {
  // z^2 / (8 f b): f = 580 px, b = 0.075 m -> 1 / 348 m at 1 m.
  EXPECT_NEAR(quantization_step_m(1.0, 580.0), 1.0 / 348.0, 1e-12);
  EXPECT_NEAR(quantization_step_m(2.0, 580.0), 4.0 / 348.0, 1e-12);  // quadratic in z
  EXPECT_NEAR(quantization_step_m(1.0, 580.0, 0.075, 1.0), 8.0 / 348.0, 1e-12);
}

TEST(DeviationStats, HandComputed) {
  // Deviations 1, -2, 3, -4 mm with steps 2 mm: RMSE sqrt(30/4), MAE 2.5, p95 = 4 (rank 4 of 4),
  // steps RMSE sqrt(30/4)/2, within half step (<= 1 mm): 1 of 4.
  const std::vector<double> dev = {0.001, -0.002, 0.003, -0.004};
  const std::vector<double> step(4, 0.002);
  const DeviationStats s = deviation_stats(dev, step);
  EXPECT_EQ(s.count, 4u);
  EXPECT_NEAR(s.rmse_mm, std::sqrt(7.5), 1e-9);
  EXPECT_NEAR(s.mae_mm, 2.5, 1e-9);
  EXPECT_NEAR(s.p95_mm, 4.0, 1e-9);
  EXPECT_NEAR(s.rmse_steps, std::sqrt(7.5) / 2.0, 1e-9);
  EXPECT_NEAR(s.within_half_step, 0.25, 1e-12);
}

TEST(DeviationStats, PercentileIsNearestRank) {
  std::vector<double> dev, step;
  for (int i = 1; i <= 100; ++i) {
    dev.push_back(i * 1e-3);
    step.push_back(1.0);
  }
  EXPECT_NEAR(deviation_stats(dev, step).p95_mm, 95.0, 1e-9);
  EXPECT_EQ(deviation_stats({}, {}).count, 0u);
}

TEST(DeviationStats, StepUnitsUseEachPixelsOwnStep) {
  // The same 3 mm deviation is 1 step at a 3 mm step and 0.25 steps at a 12 mm step.
  const DeviationStats s = deviation_stats({0.003, 0.003}, {0.003, 0.012});
  EXPECT_NEAR(s.rmse_steps, std::sqrt((1.0 + 0.0625) / 2.0), 1e-9);
  EXPECT_NEAR(s.within_half_step, 0.5, 1e-12);
}

TEST(Histogram, CountsPerBinAndOutOfRange) {
  const Histogram h = histogram({-1.5, -0.5, -0.1, 0.0, 0.2, 0.99, 1.0, 3.0}, -1.0, 1.0, 4);
  ASSERT_EQ(h.counts.size(), 4u);
  EXPECT_EQ(h.counts[0], 0);  // [-1, -0.5)
  EXPECT_EQ(h.counts[1], 2);  // [-0.5, 0): -0.5, -0.1
  EXPECT_EQ(h.counts[2], 2);  // [0, 0.5): 0.0, 0.2
  EXPECT_EQ(h.counts[3], 1);  // [0.5, 1): 0.99
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 2);      // 1.0 (hi is exclusive), 3.0
  EXPECT_DOUBLE_EQ(h.bin_width(), 0.5);
}

// A vertical step edge: left half at 1.0 m, right half at 2.0 m (GT). The filtered map has two
// pixels of each of rows 0..9 smeared into the gap: one at 1.5 m (flying), one at 1.001 m (not).
TEST(EdgeStats, FlyingPixelsOnConstructedStepEdge) {
  const int w = 20, h = 10;
  t3d::Image<float> gt(w, h, 0.f);
  t3d::Image<std::uint16_t> d(w, h, std::uint16_t(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      gt(x, y) = x < 10 ? 1.0f : 2.0f;
      d(x, y) = x < 10 ? 1000 : 2000;
    }
  for (int y = 0; y < h; ++y) {
    d(10, y) = 1500;  // halfway: flying
    d(9, y) = 1001;   // 1 mm off the near side (step at 1 m ~ 2.9 mm): not flying
  }
  d(0, 0) = 0;  // outside the band: no effect
  EdgeOptions o;
  o.band_px = 3;
  const auto band = edge_band(gt, 580.0, o);
  // Edge between x = 9 and x = 10; band: x in [6, 13].
  EXPECT_EQ(band(6, 4), 255);
  EXPECT_EQ(band(13, 4), 255);
  EXPECT_EQ(band(5, 4), 0);
  EXPECT_EQ(band(14, 4), 0);
  const EdgeStats s = edge_stats(gt, d, 1000.f, 580.0, o);
  EXPECT_EQ(s.band_pixels, 8 * h);
  EXPECT_EQ(s.compared, 8 * h);
  EXPECT_EQ(s.flying, h);
  EXPECT_NEAR(s.flying_fraction, 1.0 / 8.0, 1e-12);
  // RMSE: per row one 0.5 m error and one 1 mm error among 8 pixels.
  EXPECT_NEAR(s.edge_rmse_mm, std::sqrt((500.0 * 500.0 + 1.0) / 8.0), 1e-6);
}

TEST(EdgeStats, SupportRestrictsComparedPixels) {
  // Same step edge; the support (raw input) lacks column 10, so the flying pixels there are not
  // compared: 7 pixels per row remain, only the 1 mm error among them.
  const int w = 20, h = 10;
  t3d::Image<float> gt(w, h, 0.f);
  t3d::Image<std::uint16_t> d(w, h, std::uint16_t(0)), support(w, h, std::uint16_t(1));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      gt(x, y) = x < 10 ? 1.0f : 2.0f;
      d(x, y) = x < 10 ? 1000 : 2000;
    }
  for (int y = 0; y < h; ++y) {
    d(10, y) = 1500;
    d(9, y) = 1001;
    support(10, y) = 0;
  }
  const EdgeStats s = edge_stats(gt, d, 1000.f, 580.0, {}, &support);
  EXPECT_EQ(s.compared, 7 * h);
  EXPECT_EQ(s.flying, 0);
  EXPECT_NEAR(s.edge_rmse_mm, std::sqrt(1.0 / 7.0), 1e-9);
}

TEST(EdgeStats, NoEdgeNoBand) {
  t3d::Image<float> gt(8, 8, 1.0f);
  for (int y = 0; y < 8; ++y) gt(7, y) = 1.001f;  // below the jump threshold
  t3d::Image<std::uint16_t> d(8, 8, std::uint16_t(1000));
  const EdgeStats s = edge_stats(gt, d, 1000.f, 580.0);
  EXPECT_EQ(s.band_pixels, 0);
  EXPECT_EQ(s.flying, 0);
}
