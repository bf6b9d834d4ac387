// `tele3d reproduce filter --quick` end to end (one frame per case, four methods; about 30 s):
// every table is written, the targets table's verdicts on the synthetic cases follow from the
// per-case figures it writes beside them, and the fitted surface of a synthetic wall is the wall
// the generator placed (2.0 m straight ahead). Needs ../shared/data for the real cases; skips
// without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

bool check_passes(const nlohmann::json& summary, const std::string& target) {
  for (const auto& c : summary.at("checks"))
    if (c.at("target") == target) return c.at("pass").get<bool>();
  throw std::runtime_error("no target row '" + target + "'");
}

}  // namespace

TEST(CliReproduceFilter, QuickRunWritesEveryTableAndItsVerdictsFollowFromItsCases) {
  const char* bin = std::getenv("TELE3D_BIN");
  if (!bin) GTEST_SKIP() << "TELE3D_BIN not set (run through ctest)";
  const char* d = std::getenv("TELE3D_DATA");
  const std::string data = d ? d : "../shared/data";
  if (!fs::exists(data + "/real/tum_office")) GTEST_SKIP() << "no shared data at " << data;
  const fs::path out = fs::temp_directory_path() / ("t3d_reproduce_filter_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(bin) + " -q reproduce filter --quick --data " + data + " --out " +
                          out.string() + " --gpu-results " + out.string() + "_no_gpu > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  for (const char* f : {"summary.md", "table_3_1.md", "table_3_2.md", "ablation.md", "timing.json"})
    EXPECT_GT(fs::file_size(out / f), 100u) << f;

  // The synthetic cases (the thesis' walls and cylinders, slants, distances) as the cases/ files
  // give them; msda against the KinectFusion bilateral, fit RMSE.
  int cases = 0;
  bool every = true;
  double ratio_sum = 0;
  for (const auto& e : fs::directory_iterator(out / "cases")) {
    if (e.path().extension() != ".json") continue;
    const nlohmann::json c = read_json(e.path());
    const std::string group = c.at("group");
    if (group != "thesis" && group != "slant" && group != "distance") continue;
    const double msda = c.at("methods").at("msda").at("rmse_mm"),
                 bilateral = c.at("methods").at("bilateral-kinfu").at("rmse_mm");
    every = every && msda < bilateral;
    ratio_sum += msda / bilateral;
    ++cases;
  }
  ASSERT_EQ(cases, 10);
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(check_passes(summary, "synthetic: msda fit RMSE < bilateral-kinfu in every case"), every);
  EXPECT_EQ(check_passes(summary, "synthetic: mean RMSE ratio msda/bilateral-kinfu <= 0.75"),
            ratio_sum / cases <= 0.75);

  // The generator's wall-2.0m is a fronto-parallel plane 2.0 m away: the fit of the unfiltered
  // depth must find it (Kinect quantization at 2 m is 11.5 mm per step; the fit averages 300k points).
  const nlohmann::json wall = read_json(out / "cases" / "wall-2.0m.json");
  const auto& fit = wall.at("methods").at("none").at("fit");
  EXPECT_NEAR(std::fabs(fit.at("offset_m").get<double>()), 2.0, 0.005);
  EXPECT_NEAR(std::fabs(fit.at("normal").at(2).get<double>()), 1.0, 1e-4);
  fs::remove_all(out);
}
