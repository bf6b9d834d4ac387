// OpenCV-backed baselines, the method registry and the CLI's exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "baselines/filter_methods.h"
#include "core/errors.h"
#include "sim.h"

using namespace t3d;

namespace {
Frame plane_frame() {
  Frame f;
  f.depth = test::render(96, 72, [](int x, int y) { return 1500.0 + 0.8 * x + 0.2 * y; }, 2.0, 4);
  f.depth(10, 10) = 0;
  f.color = Image<Rgb8>(96, 72, Rgb8{120, 120, 120});
  f.depth_scale = 1000.f;
  return f;
}
double rmse(const Image<std::uint16_t>& d) {
  double se = 0;
  int n = 0;
  for (int y = 12; y < 60; ++y)
    for (int x = 12; x < 84; ++x)
      if (d(x, y)) {
        se += std::pow(d(x, y) - (1500.0 + 0.8 * x + 0.2 * y), 2);
        ++n;
      }
  return std::sqrt(se / n);
}
}  // namespace

TEST(FilterMethods, EveryMethodRunsAndKeepsSize) {
  const Frame in = plane_frame();
  for (const auto& name : baselines::filter_method_names()) {
    auto f = baselines::make_filter(name, {}, Device::CPU);
    Frame out;
    f->process(in, out);
    ASSERT_EQ(out.depth.width(), 96) << name;
    EXPECT_EQ(out.depth_scale, 1000.f);
    if (name == "none") {  // the identity: every pixel as it came in
      for (std::size_t i = 0; i < in.depth.size(); ++i) ASSERT_EQ(out.depth.data()[i], in.depth.data()[i]) << i;
    } else if (name != "rs-temporal") {  // a temporal filter has nothing to average in one frame
      EXPECT_LT(rmse(out.depth), rmse(in.depth)) << name;
    }
  }
}

TEST(FilterMethods, GuidedFiltersKeepHoles) {
  const Frame in = plane_frame();
  for (const char* name : {"joint-bilateral", "guided", "depth-cleaner"}) {
    Frame out;
    baselines::make_filter(name, {}, Device::CPU)->process(in, out);
    EXPECT_EQ(out.depth(10, 10), 0) << name;
  }
}

TEST(FilterMethods, TemporalFilterAveragesStaticScene) {
  auto f = baselines::make_filter("rs-temporal", {}, Device::CPU);
  Frame out;
  Image<std::uint16_t> first_out;
  double first = 0, last = 0;
  auto frame = [](int i) {
    Frame in;
    in.depth = test::render(96, 72, [](int x, int y) { return 1500.0 + 0.8 * x + 0.2 * y; }, 2.0, 10 + i);
    in.depth_scale = 1000.f;
    return in;
  };
  for (int i = 0; i < 8; ++i) {
    f->process(frame(i), out);
    if (i == 0) first_out = out.depth.clone();
    (i == 0 ? first : last) = rmse(out.depth);
  }
  // An exponential average of weight alpha = 0.4 keeps sqrt(alpha / (2 - alpha)) = 0.5 of white
  // noise once converged (after 7 updates 0.6^7 = 3 % of the start is left); the output's
  // rounding to whole mm adds a little. A filter that does not average stays near 1.
  EXPECT_LT(last, 0.65 * first);
  EXPECT_GT(last, 0.4 * first);
  // reset() forgets the history: the first frame again gives the fresh filter's output.
  f->reset();
  f->process(frame(0), out);
  for (std::size_t i = 0; i < out.depth.size(); ++i)
    ASSERT_EQ(out.depth.data()[i], first_out.data()[i]) << i;
}

TEST(FilterMethods, BadOptionsAreUsageErrors) {
  EXPECT_THROW(baselines::make_filter("nope", {}, Device::CPU), UsageError);
  EXPECT_THROW(baselines::make_filter("msda", {{"sigma_d", "-1"}}, Device::CPU), UsageError);
  EXPECT_THROW(baselines::make_filter("msda", {{"sigma_e", "abc"}}, Device::CPU), UsageError);
  EXPECT_THROW(baselines::make_filter("msda", {{"scales", "3,4"}}, Device::CPU), UsageError);
  EXPECT_THROW(baselines::make_filter("bilateral-kinfu", {{"what", "1"}}, Device::CPU), UsageError);
  EXPECT_THROW(baselines::make_filter("guided", {{"eps", "-3"}}, Device::CPU), UsageError);
  EXPECT_NO_THROW(baselines::make_filter("msda", {{"scales", "3,9,17"}, {"t_cov", "2"}}, Device::CPU));
}

// CLI: bad method / negative sigma -> exit code 2 and no output folder. The input is a one-frame
// synthetic wall made with `tele3d synth`, so the test needs no shared data.
TEST(FilterCli, ExitCodes) {
  const char* bin = std::getenv("TELE3D_BIN");
  if (!bin || !std::filesystem::exists(bin)) GTEST_SKIP() << "TELE3D_BIN not set or not built";
  auto code = [](const std::string& cmd) { return WEXITSTATUS(std::system((cmd + " 2>/dev/null").c_str())); };
  const auto tmp = std::filesystem::temp_directory_path() / "t3d_depth_cli_test";
  std::filesystem::remove_all(tmp);
  const auto in = tmp / "in", out = tmp / "out";
  ASSERT_EQ(code(std::string(bin) + " -q synth --scene thesis-wall-1.0 --frames 1 --width 160 --height 120 --out " + in.string()), 0);
  const std::string base = std::string(bin) + " -q filter --in " + in.string() + " --out " + out.string();
  EXPECT_EQ(code(base + " --method nope"), 2);
  EXPECT_EQ(code(base + " --method msda --param sigma_d=-1"), 2);
  EXPECT_EQ(code(base + " --method msda --param t_cov"), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(code(base + " --method msda --debug"), 0);
  EXPECT_TRUE(std::filesystem::exists(out / "debug" / "labels" / "000000.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "depth" / "000000.png"));
  std::filesystem::remove_all(tmp);
}
