// Recorded GPU runs are read oldest first by their run date, not by file name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
