// TUM association against a brute-force transcription of associate.py: every rgb/depth pair
// closer than 0.02 s, taken greedily in increasing difference, each timestamp used once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "io/sequence_reader.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

TEST(TumAssociation, MatchesAssociatePy) {
  test::TempDir tmp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  std::vector<double> rgb, depth;
  for (int i = 0; i < 40; ++i) {
    rgb.push_back(1000.0 + i / 30.0);
    if (i % 9 != 4) depth.push_back(1000.0 + i / 30.0 + jitter(rng));  // some depth frames dropped
  }
  depth.push_back(1000.0 + 0.5 / 30.0);  // an extra depth frame between two colour frames
  std::sort(depth.begin(), depth.end());
  fs::create_directories(tmp / "rgb");
  fs::create_directories(tmp / "depth");
  std::string rl = "# timestamp filename\n", dl = "# timestamp filename\n";
  char name[64];
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    std::snprintf(name, sizeof name, "rgb/%.6f.png", rgb[i]);
    rl += std::string(name + 4, std::strlen(name) - 8) + " " + name + "\n";
    cv::imwrite((tmp / name).string(), cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, double(i))));
  }
  for (std::size_t i = 0; i < depth.size(); ++i) {
    std::snprintf(name, sizeof name, "depth/%.6f.png", depth[i]);
    dl += std::string(name + 6, std::strlen(name) - 10) + " " + name + "\n";
    cv::imwrite((tmp / name).string(), cv::Mat(2, 2, CV_16UC1, cv::Scalar(double(100 + i))));
  }
  test::write_bytes(tmp / "rgb.txt", rl);
  test::write_bytes(tmp / "depth.txt", dl);
  // Reparse the timestamps as written (6 decimals), as associate.py would.
  for (auto& t : rgb) t = std::round(t * 1e6) / 1e6;
  for (auto& t : depth) t = std::round(t * 1e6) / 1e6;

  struct M {
    double diff;
    std::size_t a, b;
  };
  std::vector<M> all;
  for (std::size_t a = 0; a < rgb.size(); ++a)
    for (std::size_t b = 0; b < depth.size(); ++b)
      if (std::abs(rgb[a] - depth[b]) < 0.02) all.push_back({std::abs(rgb[a] - depth[b]), a, b});
  std::sort(all.begin(), all.end(), [](const M& x, const M& y) { return std::tie(x.diff, x.a, x.b) < std::tie(y.diff, y.a, y.b); });
  std::vector<bool> ua(rgb.size()), ub(depth.size());
  std::vector<std::pair<std::size_t, std::size_t>> want;
  for (const M& m : all)
    if (!ua[m.a] && !ub[m.b]) ua[m.a] = ub[m.b] = true, want.push_back({m.a, m.b});
  std::sort(want.begin(), want.end());
  ASSERT_GT(want.size(), 20u);
  ASSERT_LT(want.size(), rgb.size());

  auto r = io::open_sequence(tmp.path.string());
  EXPECT_EQ(r->info().format, "tum");
  ASSERT_EQ(r->size(), int(want.size()));
  for (int i = 0; i < r->size(); ++i) {
    const Frame f = r->read(i);
    EXPECT_EQ(f.color(0, 0).r, want[i].first) << i;  // colour index encoded in red (BGR scalar)
    EXPECT_EQ(f.depth(0, 0), 100 + want[i].second) << i;
    EXPECT_NEAR(f.timestamp, rgb[want[i].first], 1e-6);
  }
}
