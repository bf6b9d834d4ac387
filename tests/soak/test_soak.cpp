// The soak summary (src/matting/soak.h) on hand-made windows with known answers.
#include <gtest/gtest.h>

#include "matting/soak.h"

using namespace t3d;

TEST(Soak, ReplayGoesBackAndForthWithoutACut) {
  const int expect[] = {0, 1, 2, 3, 2, 1, 0, 1, 2, 3, 2};
  for (int i = 0; i < 11; ++i) EXPECT_EQ(replay_source(i, 4), expect[i]) << i;
  EXPECT_THROW(replay_source(0, 1), std::invalid_argument);
}

TEST(Soak, SlopeDriftAndGrowthOfLinearWindows) {
  // 10 windows of 100 frames; time 10 + 0.001 * end_frame ms; RSS 100 MiB then +1 MiB per window.
  std::vector<SoakWindow> w;
  for (int k = 1; k <= 10; ++k) w.push_back({100 * k, 10.0 + 0.001 * (100 * k), 100.0 + (k - 1)});
  const SoakSummary s = summarize_soak(w, 0.2, 0);  // warm-up 200 frames: windows 1-2 dropped
  EXPECT_EQ(s.warmup_frames, 200);
  EXPECT_NEAR(s.slope_ms_per_frame, 0.001, 1e-12);
  // Windows 3..10 (end frames 300..1000): mean 10 + 0.001 * 650 = 10.65, span 700 frames.
  EXPECT_NEAR(s.ms_per_frame_mean, 10.65, 1e-9);
  EXPECT_NEAR(s.drift, 0.001 * 700 / 10.65, 1e-9);
  EXPECT_DOUBLE_EQ(s.rss_warm, 102.0);
  EXPECT_DOUBLE_EQ(s.rss_end, 109.0);
  EXPECT_NEAR(s.rss_growth, 7.0 / 102.0, 1e-12);
  // Halves of windows 3..10: peaks 105 (windows 3-6) and 109 (7-10).
  EXPECT_NEAR(s.rss_peak_growth, 4.0 / 105.0, 1e-12);
  const nlohmann::json j = soak_json(s, w, 1000, 1000);
  EXPECT_FALSE(j["checks"]["rss_growth_below_5_percent"].get<bool>());
  EXPECT_FALSE(j["checks"]["time_drift_below_5_percent"].get<bool>());
  EXPECT_TRUE(j["checks"]["every_frame_matted"].get<bool>());
}

TEST(Soak, FlatRunPassesTheChecks) {
  std::vector<SoakWindow> w;
  for (int k = 1; k <= 8; ++k) w.push_back({50 * k, k % 2 ? 3.0 : 3.1, 200.0 + (k % 2)});
  const SoakSummary s = summarize_soak(w, 0.1, 60);  // background frames dominate the warm-up
  EXPECT_EQ(s.warmup_frames, 60);
  const nlohmann::json j = soak_json(s, w, 400, 399);
  EXPECT_TRUE(j["checks"]["rss_growth_below_5_percent"].get<bool>());
  EXPECT_TRUE(j["checks"]["time_drift_below_5_percent"].get<bool>());
  EXPECT_FALSE(j["checks"]["every_frame_matted"].get<bool>());
}

TEST(Soak, ShortLastWindowOfTheFlushIsNotCounted) {
  // Five full windows of 100 frames at 5 ms, RSS 100 MiB; the flush window (20 frames) reads
  // 30 ms and 60 MiB (buffers freed).
  std::vector<SoakWindow> w;
  for (int k = 1; k <= 5; ++k) w.push_back({100 * k, 5.0, 100.0});
  w.push_back({520, 30.0, 60.0});
  const SoakSummary s = summarize_soak(w, 0.0, 0);
  EXPECT_DOUBLE_EQ(s.ms_per_frame_mean, 5.0);
  EXPECT_DOUBLE_EQ(s.drift, 0.0);
  EXPECT_DOUBLE_EQ(s.rss_end, 100.0);
  EXPECT_DOUBLE_EQ(s.rss_growth, 0.0);
}
