// `tele3d reproduce filter` reads GPU timings from Google Benchmark JSON by the names that
// benchmarks/bench_depth.cpp registers (depth/bench_names.h): a fake JSON in the format Google
// Benchmark writes (registered name + "/<device>" + "/real_time", units per entry).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "depth/bench_names.h"
#include "eval/filter_reproduce.h"

namespace fs = std::filesystem;
namespace n = t3d::depth::bench_names;
using nlohmann::json;

TEST(GpuResults, ReadsBenchmarkJsonByRegisteredNames) {
  const fs::path dir = fs::temp_directory_path() / ("t3d_gpu_results_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto entry = [](std::string name, double t, const char* unit) {
    return json{{"name", name}, {"real_time", t}, {"cpu_time", t}, {"time_unit", unit},
                {"iterations", 100}, {"run_type", "iteration"}};
  };
  json bench = {{"context", {{"host_name", "gpu-box"}, {"num_cpus", 16}}},
                {"benchmarks", json::array()}};
  auto& b = bench["benchmarks"];
  // CPU entries first, with other times: they must never be taken for the GPU's.
  for (const char* name : {n::kMsdaMultiscale, n::kMsdaDirection, n::kMsdaFilter, n::kMsdaStages,
                           n::kMsdaTransfers, n::kBilateralTransfers})
    b.push_back(entry(std::string(name) + "/cpu/real_time", 999.0, "ms"));
  b.push_back(entry(std::string(n::kMsdaMultiscale) + "/cuda/real_time", 0.21, "ms"));
  b.push_back(entry(std::string(n::kMsdaDirection) + "/cuda/real_time", 90.0, "us"));
  b.push_back(entry(std::string(n::kMsdaFilter) + "/cuda/real_time", 300000.0, "ns"));
  b.push_back(entry(std::string(n::kMsdaStages) + "/cuda/real_time", 0.6, "ms"));
  b.push_back(entry(std::string(n::kMsdaTransfers) + "/cuda/real_time", 0.00085, "s"));
  b.push_back(entry(std::string(n::kBilateralTransfers) + "/cuda/real_time", 0.4, "ms"));
  std::ofstream(dir / "bench.json") << bench.dump(2);
  std::ofstream(dir / "notes.txt") << "not json";
  std::ofstream(dir / "broken.json") << "{";

  const json g = t3d::eval::load_gpu_results(dir);
  fs::remove_all(dir);
  ASSERT_EQ(g["files"].size(), 1u);
  EXPECT_EQ(g["entries"].size(), 6u);  // the /cuda ones only
  auto ms = [&](const char* name) {
    const json e = t3d::eval::gpu_entry(g, name);
    return e.is_number() ? e.get<double>() : -1.0;
  };
  EXPECT_DOUBLE_EQ(ms(n::kMsdaMultiscale), 0.21);
  EXPECT_DOUBLE_EQ(ms(n::kMsdaDirection), 0.09);
  EXPECT_DOUBLE_EQ(ms(n::kMsdaFilter), 0.3);
  EXPECT_DOUBLE_EQ(ms(n::kMsdaStages), 0.6);
  EXPECT_DOUBLE_EQ(ms(n::kMsdaTransfers), 0.85);
  EXPECT_DOUBLE_EQ(ms(n::kBilateralTransfers), 0.4);
  EXPECT_TRUE(t3d::eval::gpu_entry(g, "depth/msda").is_null());  // a prefix is not a name
}

TEST(GpuResults, MissingFolderGivesNoEntries) {
  const json g = t3d::eval::load_gpu_results("/nonexistent/gpu");
  EXPECT_TRUE(g["entries"].empty());
  EXPECT_TRUE(t3d::eval::gpu_entry(g, n::kMsdaFilter).is_null());
}
