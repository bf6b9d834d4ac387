// `tele3d eval matte` and `tele3d matte --stages all` from the command line on a small synthetic
// actor sequence (160x120): outputs present and well formed, exit 2 for bad options, 3 for bad
// input (missing sequence, no ground-truth alpha), nothing written on failure.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace fs = std::filesystem;

namespace {

std::string bin() {
  const char* b = std::getenv("TELE3D_BIN");
  return b ? b : "tele3d";
}

int run(const std::string& args, std::string* err = nullptr) {
  const fs::path log = fs::temp_directory_path() / ("t3d_matte_cli_" + std::to_string(::getpid()) + ".log");
  const int rc = std::system((bin() + " -q " + args + " 2> " + log.string() + " > /dev/null").c_str());
  if (err) {
    std::ifstream f(log);
    std::stringstream ss;
    ss << f.rdbuf();
    *err = ss.str();
  }
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class CliMatteAlpha : public ::testing::Test {
 protected:
  static fs::path seq_, seq_nogt_;
  static void SetUpTestSuite() {
    if (!std::getenv("TELE3D_BIN")) return;
    const std::string tag = std::to_string(::getpid());
    seq_ = fs::temp_directory_path() / ("t3d_matte_seq_" + tag);
    seq_nogt_ = fs::temp_directory_path() / ("t3d_matte_seq_nogt_" + tag);
    // The person enters at frame ~11 at speed 10 after 8 background frames.
    const std::string synth = "synth --scene actor-1 --width 160 --height 120 --frames 15 "
                              "--param background_frames=8 --param speed=10 --force --out ";
    ASSERT_EQ(run(synth + seq_.string()), 0);
    ASSERT_EQ(run(synth + seq_nogt_.string() + " --no-gt"), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(seq_);
    fs::remove_all(seq_nogt_);
  }
  void SetUp() override {
    if (!std::getenv("TELE3D_BIN")) GTEST_SKIP() << "TELE3D_BIN not set (run through ctest)";
  }
};
fs::path CliMatteAlpha::seq_, CliMatteAlpha::seq_nogt_;

}  // namespace

TEST_F(CliMatteAlpha, EvalMatteWritesEveryMetricOfEveryMethod) {
  const fs::path json = fs::temp_directory_path() / ("t3d_matte_eval_" + std::to_string(::getpid()) + ".json");
  fs::remove(json);
  std::string err;
  ASSERT_EQ(run("eval matte --in " + seq_.string() +
                    " --methods temporal,temporal:previous_alpha_weight=0,closed-form,bgsub --json " +
                    json.string(), &err), 0) << err;
  std::ifstream f(json);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j.at("task"), "matte");
  ASSERT_EQ(j.at("methods").size(), 4u);
  for (const auto& [name, m] : j.at("methods").items()) {
    for (const char* k : {"mad", "mse", "grad", "conn", "dtssd", "messddt", "sad_unknown",
                          "mse_unknown", "f_measure", "ms_per_frame"}) {
      ASSERT_TRUE(m.contains(k) && m.at(k).is_number()) << name << " " << k;  // the schema
    }
    EXPECT_LE(m.at("f_measure").get<double>(), 1.0) << name;
    EXPECT_GT(m.at("f_measure").get<double>(), 0.3) << name;  // the person is found at all
  }
  // The figures themselves are checked against alpha recomputed from the written mattes in
  // EvalMatteWarmupIsTheHistoryBeforeEachWindow and against hand-computed cases in
  // test_matte_metrics.cpp; here MSE <= MAD holds for any matte (|e| <= 1, both x 1e3).
  for (const auto& [name, m] : j.at("methods").items())
    EXPECT_LE(m.at("mse").get<double>(), m.at("mad").get<double>()) << name;
  EXPECT_TRUE(j.contains("env"));
  // The existing file is kept without --force.
  EXPECT_NE(run("eval matte --in " + seq_.string() + " --methods bgsub --json " + json.string()), 0);
  fs::remove(json);
}

// --windows scores only the windows' frames, and pairs frames for dtSSD only within a window:
// the result over two windows is the frame-weighted mean of the results of each window alone
// (per-frame methods, so the restarts between windows change no alpha).
TEST_F(CliMatteAlpha, EvalMatteWindowsScoreOnlyTheirFrames) {
  const std::string tag = std::to_string(::getpid());
  auto eval = [&](const std::string& windows) {
    const fs::path json = fs::temp_directory_path() / ("t3d_matte_win_" + tag + ".json");
    fs::remove(json);
    std::string err;
    EXPECT_EQ(run("eval matte --in " + seq_.string() + " --methods bgsub,closed-form --windows " + windows +
                      " --json " + json.string(), &err), 0) << err;
    std::ifstream f(json);
    nlohmann::json j = nlohmann::json::parse(f);
    fs::remove(json);
    return j;
  };
  const nlohmann::json both = eval("9-11,13-14"), first = eval("9-11"), second = eval("13-14");
  EXPECT_EQ(both.at("evaluated_frames"), 5);
  for (const char* m : {"bgsub", "closed-form"}) {
    const auto& b = both.at("methods").at(m);
    const auto& w1 = first.at("methods").at(m);
    const auto& w2 = second.at("methods").at(m);
    EXPECT_EQ(b.at("frames"), 5) << m;
    EXPECT_NEAR(b.at("mad").get<double>(), (3 * w1.at("mad").get<double>() + 2 * w2.at("mad").get<double>()) / 5,
                1e-9) << m;
    // dtSSD pairs: (9,10), (10,11) in the first window and (13,14) in the second, none across.
    EXPECT_NEAR(b.at("dtssd").get<double>(),
                (2 * w1.at("dtssd").get<double>() + w2.at("dtssd").get<double>()) / 3, 1e-9) << m;
  }
  const fs::path json = fs::temp_directory_path() / ("t3d_matte_win_bad_" + tag + ".json");
  // Malformed ranges, and ranges outside frames 8-14 (the background frames end at 7).
  for (const char* bad : {"5", "9-8", "9-11,10-12", "a-b", "5-9", "13-15"})
    EXPECT_EQ(run("eval matte --in " + seq_.string() + " --methods bgsub --windows " + bad + " --json " +
                  json.string()), 2) << bad;
  EXPECT_FALSE(fs::exists(json));
}

// --warmup: how many frames each method runs before a window. Per-frame methods do not depend on
// it. Temporal matting does (its colour denoising, still alpha and warm start keep state), and a
// warm-up that reaches back to the first frame after the background ones is a continuous run:
// the window's MAD is then the one of `tele3d matte`'s alpha over the same frames (16-bit PNG).
TEST_F(CliMatteAlpha, EvalMatteWarmupIsTheHistoryBeforeEachWindow) {
  const std::string tag = std::to_string(::getpid());
  auto eval = [&](const std::string& methods, int warmup) {
    const fs::path json = fs::temp_directory_path() / ("t3d_matte_warm_" + tag + ".json");
    fs::remove(json);
    std::string err;
    EXPECT_EQ(run("eval matte --in " + seq_.string() + " --methods " + methods + " --windows 12-14 --warmup " +
                      std::to_string(warmup) + " --json " + json.string(), &err), 0) << err;
    std::ifstream f(json);
    nlohmann::json j = nlohmann::json::parse(f);
    fs::remove(json);
    EXPECT_EQ(j.at("options").at("warmup"), warmup);
    return j.at("methods");
  };
  const nlohmann::json cold = eval("bgsub,closed-form", 0), warm = eval("bgsub,closed-form", 3);
  for (const char* m : {"bgsub", "closed-form"})
    for (const char* k : {"mad", "mse", "dtssd"})
      EXPECT_DOUBLE_EQ(cold.at(m).at(k).get<double>(), warm.at(m).at(k).get<double>()) << m << " " << k;

  const fs::path out = fs::temp_directory_path() / ("t3d_matte_warm_out_" + tag);
  fs::remove_all(out);
  std::string err;
  ASSERT_EQ(run("matte --stages all --method temporal --in " + seq_.string() + " --out " + out.string(), &err), 0)
      << err;
  double mad = 0;
  for (int t = 12; t <= 14; ++t) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", t);
    cv::Mat a = cv::imread((out / "alpha" / name).string(), cv::IMREAD_UNCHANGED);
    cv::Mat g = cv::imread((seq_ / "gt" / "alpha" / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(a.empty() || g.empty()) << name;
    ASSERT_EQ(a.depth(), CV_16U);
    a.convertTo(a, CV_64F, 1.0 / 65535);
    g.convertTo(g, CV_64F, g.depth() == CV_16U ? 1.0 / 65535 : 1.0 / 255);
    mad += cv::mean(cv::abs(a - g))[0] * 1e3 / 3;
  }
  fs::remove_all(out);
  // Frames 8-11 before the window: warm-up 4 is the continuous run.
  EXPECT_NEAR(eval("temporal", 4).at("temporal").at("mad").get<double>(), mad, 0.01);
  EXPECT_EQ(run("eval matte --in " + seq_.string() + " --methods bgsub --windows 12-14 --warmup -1 --json " +
                (out.string() + ".json")), 2);
  EXPECT_EQ(run("eval matte --in " + seq_.string() + " --methods bgsub --warmup 3 --json " + (out.string() + ".json")),
            2);  // no --windows: nothing to warm up for
  EXPECT_FALSE(fs::exists(out.string() + ".json"));
}

TEST_F(CliMatteAlpha, EvalMatteExitCodes) {
  const fs::path json = fs::temp_directory_path() / ("t3d_matte_bad_" + std::to_string(::getpid()) + ".json");
  fs::remove(json);
  const std::string in = " --in " + seq_.string() + " --json " + json.string();
  EXPECT_EQ(run("eval matte" + in + " --methods nonsense"), 2);
  EXPECT_EQ(run("eval matte" + in + " --methods temporal:bogus=1"), 2);
  EXPECT_EQ(run("eval matte" + in + " --methods temporal:tol=abc"), 2);
  EXPECT_EQ(run("eval matte" + in + " --methods closed-form:solver=exact"), 2);
  EXPECT_EQ(run("eval matte" + in + " --methods temporal:passes=3"), 2);
  EXPECT_EQ(run("eval matte" + in + " --methods bgsub,temporal,bgsub"), 2);  // listed twice
  EXPECT_EQ(run("eval matte" + in + " --frames -1"), 2);
  EXPECT_EQ(run("eval matte" + in + " --backend nonsense"), 2);
  EXPECT_EQ(run("eval matte --in " + seq_.string()), 2);  // --json missing
  std::string err;
  EXPECT_EQ(run("eval matte --in /nonexistent/seq --json " + json.string(), &err), 3);
  EXPECT_NE(err.find("/nonexistent/seq"), std::string::npos) << err;
  EXPECT_EQ(run("eval matte --in " + seq_nogt_.string() + " --methods bgsub --json " + json.string()), 3);
  EXPECT_FALSE(fs::exists(json));  // no partial output
}

TEST_F(CliMatteAlpha, MatteStagesAllWritesAlphaAndForegroundOfEveryFrame) {
  const fs::path out = fs::temp_directory_path() / ("t3d_matte_out_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::string err;
  ASSERT_EQ(run("matte --stages all --method temporal --in " + seq_.string() + " --out " + out.string(), &err), 0) << err;
  int soft = 0;
  for (int i = 0; i < 15; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    const cv::Mat a = cv::imread((out / "alpha" / name).string(), cv::IMREAD_UNCHANGED);
    const cv::Mat fg = cv::imread((out / "foreground" / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(a.empty()) << name;
    ASSERT_FALSE(fg.empty()) << name;
    EXPECT_EQ(a.depth(), CV_16U);
    EXPECT_EQ(a.cols, 160);
    EXPECT_EQ(fg.channels(), 3);
    for (int k = 0; k < int(a.total()); ++k) {
      const int v = a.ptr<std::uint16_t>()[k];
      soft += v > 0 && v < 65535;
    }
  }
  EXPECT_GT(soft, 0);  // fractional alpha somewhere once the person is in view
  EXPECT_EQ(run("matte --stages all --method nonsense --in " + seq_.string() + " --out " + out.string() + "_b"), 2);
  EXPECT_FALSE(fs::exists(out.string() + "_b"));
  EXPECT_EQ(run("matte --stages all --method temporal --in /nonexistent/seq --out " + out.string() + "_c"), 3);
  EXPECT_FALSE(fs::exists(out.string() + "_c"));
  fs::remove_all(out);
}

TEST_F(CliMatteAlpha, BenchSoakReportsEveryWindowAndExitCodes) {
  const fs::path json = fs::temp_directory_path() / ("t3d_soak_" + std::to_string(::getpid()) + ".json");
  const fs::path csv = fs::temp_directory_path() / ("t3d_soak_" + std::to_string(::getpid()) + ".csv");
  fs::remove(json);
  fs::remove(csv);
  std::string err;
  // 40 frames: the 15-frame sequence replayed back and forth (0..14, 13..1, 0..11).
  ASSERT_EQ(run("bench soak --in " + seq_.string() + " --frames 40 --every 10 --method bgsub --json " +
                    json.string() + " --csv " + csv.string(), &err), 0) << err;
  std::ifstream f(json);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j.at("frames"), 40);
  EXPECT_EQ(j.at("alphas"), 40);  // every frame matted once, none lost at the loop turns
  ASSERT_EQ(j.at("windows").at("rows").size(), 4u);
  // The report's memory figures agree with each other: the growth is (end - after warm-up) /
  // after warm-up, and the end lies within the range seen after warm-up.
  const double rss_warm = j.at("rss_mib_after_warmup"), rss_end = j.at("rss_mib_end");
  EXPECT_NEAR(j.at("rss_growth_after_warmup").get<double>(), (rss_end - rss_warm) / rss_warm, 1e-9);
  EXPECT_LE(j.at("rss_mib_min_max_after_warmup").at(0).get<double>(), rss_end);
  EXPECT_GE(j.at("rss_mib_min_max_after_warmup").at(1).get<double>(), rss_end);
  std::ifstream c(csv);
  int lines = 0;
  for (std::string l; std::getline(c, l);) ++lines;
  EXPECT_EQ(lines, 5);  // header + 4 windows
  const std::string base = "bench soak --in " + seq_.string() + " --json " + json.string() + " --force";
  EXPECT_EQ(run(base + " --frames 0"), 2);
  EXPECT_EQ(run(base + " --method nonsense"), 2);
  EXPECT_EQ(run(base + " --csv " + json.string()), 2);  // one file for both results
  EXPECT_EQ(run(base + " --warmup 1.5"), 2);
  EXPECT_EQ(run("bench soak --in /nonexistent/seq --frames 5 --json " + json.string() + " --force"), 3);
  fs::remove(json);
  fs::remove(csv);
}
