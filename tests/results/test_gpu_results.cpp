// Recorded GPU runs are read oldest first by their run date, not by file name; the figures that
// are added up come from one run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "eval/gpu_results.h"

namespace fs = std::filesystem;

TEST(GpuResults, FilesComeOldestFirstByRunDate) {
  const fs::path dir = fs::temp_directory_path() / "t3d_gpu_results_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Name order (a < b < c) is the reverse of the date order.
  std::ofstream(dir / "bench-a.json") << R"({"context":{"date":"2026-12-12T17:00:00+00:00"},"benchmarks":[]})";
  std::ofstream(dir / "bench-b.json") << R"({"context":{"date":"2026-12-12T15:00:00+00:00"},"benchmarks":[]})";
  std::ofstream(dir / "bench-c.json") << R"({"context":{"date":"2026-12-11T09:00:00+00:00"},"benchmarks":[]})";
  std::ofstream(dir / "notes.txt") << "not a run";
  const auto files = t3d::eval::gpu_result_files(dir);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "bench-c.json");
  EXPECT_EQ(files[1].filename(), "bench-b.json");
  EXPECT_EQ(files[2].filename(), "bench-a.json");
  EXPECT_TRUE(t3d::eval::gpu_result_files(dir / "missing").empty());
  fs::remove_all(dir);
}

// The newest run wins per entry, but entries that are summed (Table 4.1's stages 2-4) all come
// from the newest run that holds every one of them, not from two cards.
TEST(GpuResults, SummedEntriesComeFromOneRun) {
  const fs::path dir = fs::temp_directory_path() / "t3d_gpu_results_test_together";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto bench = [](const char* name, double ms) {
    return std::string(R"({"name":")") + name + R"(/cuda/real_time_median","aggregate_name":"median","real_time":)" +
           std::to_string(ms) + R"(,"time_unit":"ms"})";
  };
  // Older full run on card A; newer partial run on card B (no "b"); a CPU entry to ignore.
  std::ofstream(dir / "bench-old.json") << R"({"context":{"date":"2026-12-12T10:00:00+00:00","gpu":"A","tele3d_commit":"c1"},"benchmarks":[)"
                                        << bench("a", 1.0) << "," << bench("b", 2.0) << "," << bench("c", 3.0)
                                        << R"(,{"name":"a/cpu","real_time":9.0,"time_unit":"ms"}]})";
  std::ofstream(dir / "bench-new.json") << R"({"context":{"date":"2026-12-13T10:00:00+00:00","gpu":"B","tele3d_commit":"c2"},"benchmarks":[)"
                                        << bench("a", 0.5) << "," << bench("c", 2.5) << "]}";
  const auto newest = t3d::eval::gpu_cuda_entries(dir);
  EXPECT_DOUBLE_EQ(newest["ms"]["a"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(newest["ms"]["b"].get<double>(), 2.0);
  EXPECT_EQ(newest["commit"]["a"], "B, commit c2");
  const auto together = t3d::eval::gpu_cuda_entries(dir, {"a", "b"});
  EXPECT_DOUBLE_EQ(together["ms"]["a"].get<double>(), 1.0);  // from the run that has both
  EXPECT_DOUBLE_EQ(together["ms"]["b"].get<double>(), 2.0);
  EXPECT_EQ(together["commit"]["a"], "A, commit c1");
  EXPECT_DOUBLE_EQ(together["ms"]["c"].get<double>(), 2.5);  // not in the group: newest
  EXPECT_EQ(together["files"].size(), 2u);
  // No run holds the group: every entry its newest.
  const auto none = t3d::eval::gpu_cuda_entries(dir, {"a", "missing"});
  EXPECT_DOUBLE_EQ(none["ms"]["a"].get<double>(), 0.5);
  fs::remove_all(dir);
}

// One reading of a benchmark entry for every reader: CUDA cases only, the median of repetitions,
// times converted from the entry's unit, default options only.
TEST(GpuResults, CudaMedianInMillisecondsOfEachUnit) {
  using nlohmann::json;
  using t3d::eval::cuda_median_ms;
  EXPECT_DOUBLE_EQ(*cuda_median_ms(json::parse(R"({"name":"x/cuda","real_time":2500,"time_unit":"us"})")), 2.5);
  EXPECT_DOUBLE_EQ(*cuda_median_ms(json::parse(R"({"name":"x/cuda","real_time":3e6})")), 3.0);  // ns default
  EXPECT_DOUBLE_EQ(*cuda_median_ms(json::parse(
                       R"({"name":"x/cuda/real_time_median","aggregate_name":"median","real_time":0.002,"time_unit":"s"})")),
                   2.0);
  EXPECT_FALSE(cuda_median_ms(json::parse(R"({"name":"x/cuda_mean","aggregate_name":"mean","real_time":1})")));
  EXPECT_FALSE(cuda_median_ms(json::parse(R"({"name":"x/cpu","real_time":1,"time_unit":"ms"})")));
  EXPECT_TRUE(std::isnan(*cuda_median_ms(json::parse(R"({"name":"x/cuda","real_time":null})"))));
  // Variant studies (labelled with their temporal matting spec) are not the method's figures.
  EXPECT_FALSE(cuda_median_ms(json::parse(R"({"name":"x/cuda","real_time":1,"label":"temporal:band_union=0"})")));
  EXPECT_DOUBLE_EQ(*cuda_median_ms(json::parse(R"({"name":"x/cuda","real_time":1e6,"label":"temporal"})")), 1.0);
}
