// `tele3d reproduce matte --quick` end to end (actor-1 and composite-gt01, 2 windows of 4 frames;
// about 3 minutes on 2 cores): every table and figure is written, the metric table's mean rows are
// the means of its per-video rows, and the targets table's verdicts on MAD, MSE and dtSSD follow
// from those means as the issue states them. Needs ../shared/data (the composite's still and
// background); skips without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace fs = std::filesystem;

namespace {

int run(const std::string& args) {
  const char* bin = std::getenv("TELE3D_BIN");
  const int rc = std::system((std::string(bin) + " -q " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

// The targets table's row whose text starts with `prefix`.
const nlohmann::json& check(const nlohmann::json& summary, const std::string& prefix) {
  for (const auto& c : summary.at("checks"))
    if (c.at("target").get<std::string>().rfind(prefix, 0) == 0) return c;
  throw std::runtime_error("no target row starting with '" + prefix + "'");
}

}  // namespace

TEST(CliReproduceMatte, QuickRunWritesEveryTableAndFigureConsistently) {
  if (!std::getenv("TELE3D_BIN")) GTEST_SKIP() << "TELE3D_BIN not set (run through ctest)";
  const char* d = std::getenv("TELE3D_DATA");
  const std::string data = d ? d : "../shared/data";
  if (!fs::exists(data + "/matting/alphamatting_lowres/input/GT01.png") || !fs::exists(data + "/real/tum_office"))
    GTEST_SKIP() << "no shared data at " << data;
  const fs::path out = fs::temp_directory_path() / ("t3d_reproduce_quick_" + std::to_string(::getpid()));
  fs::remove_all(out);
  // No GPU results (a folder that does not exist): the GPU targets must not be claimed.
  ASSERT_EQ(run("reproduce matte --quick --data " + data + " --out " + out.string() + " --gpu-results " +
                out.string() + "_no_gpu"),
            0);

  for (const char* f : {"fig_4_7.png", "fig_4_8.png", "fig_4_9.png"}) {
    const cv::Mat img = cv::imread((out / f).string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(img.empty()) << f;
    EXPECT_GE(img.cols, 640) << f;
  }
  for (const char* f : {"metrics.csv", "metrics.md", "summary.md", "table_4_1.md", "table_4_1.json"})
    EXPECT_GT(fs::file_size(out / f), 100u) << f;

  const nlohmann::json metrics = read_json(out / "metrics.json"), summary = read_json(out / "summary.json");
  const auto& seqs = metrics.at("sequences");
  ASSERT_EQ(seqs.size(), 2u);
  ASSERT_TRUE(seqs.contains("actor-1") && seqs.contains("composite-gt01"));
  const char* methods[] = {"temporal", "closed-form", "closed-form:solver=global", "bgsub", "freecam", "info-flow"};
  for (const char* m : methods) {
    for (const char* k : {"mad", "mse", "dtssd", "grad"}) {
      double sum = 0;
      for (const auto& [name, s] : seqs.items()) {
        const double v = s.at("methods").at(m).at(k).get<double>();
        ASSERT_TRUE(std::isfinite(v)) << name << " " << m << " " << k;
        sum += v;
      }
      EXPECT_NEAR(metrics.at("mean").at(m).at(k).get<double>(), sum / 2, 1e-9) << m << " " << k;
    }
    for (const auto& [name, s] : seqs.items())  // |e| <= 1, so MSE <= MAD (both x 1e3)
      EXPECT_LE(s.at("methods").at(m).at("mse").get<double>(), s.at("methods").at(m).at("mad").get<double>());
  }
  // A binary segmentation cannot give hair its fractional alpha: freecam is far worse.
  for (const auto& [name, s] : seqs.items())
    EXPECT_GT(s.at("methods").at("freecam").at("mad").get<double>(),
              1.5 * s.at("methods").at("temporal").at("mad").get<double>())
        << name;

  const auto& mean = metrics.at("mean");
  const auto& t = mean.at("temporal");
  const auto& exact = mean.at("closed-form:solver=global");
  EXPECT_EQ(check(summary, "temporal MAD <= exact closed-form").at("pass").get<bool>(),
            t.at("mad").get<double>() <= exact.at("mad").get<double>());
  EXPECT_EQ(check(summary, "temporal MSE <= exact closed-form").at("pass").get<bool>(),
            t.at("mse").get<double>() <= exact.at("mse").get<double>());
  const double ratio = t.at("dtssd").get<double>() / exact.at("dtssd").get<double>();
  const auto& dt = check(summary, "temporal dtSSD <= 0.7 x exact closed-form");
  EXPECT_EQ(dt.at("pass").get<bool>(), ratio <= 0.7);
  EXPECT_NEAR(std::stod(dt.at("value").get<std::string>()), ratio, 0.0051);  // printed as "0.731x"
  // No GPU results were given and this test runs no GPU benchmark.
  EXPECT_FALSE(check(summary, "online pipeline (stages 2-4) >= 300 fps on the GPU, actor-1").at("pass").get<bool>());
  fs::remove_all(out);
}
