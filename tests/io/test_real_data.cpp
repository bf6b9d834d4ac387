// Every sequence of the shared data folder (real/ and synthetic/) read through open_sequence() and
// checked against the facts of data/README.md and an independent decode of the files (OpenCV, or
// the raw bytes for NYU). Skips when TELE3D_DATA is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "io/depth_stats.h"
#include "io/sequence_reader.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

// Independent depth statistics: nth_element over the valid values.
struct Stats {
  double min_m, max_m, median_m, valid;
};
Stats stats_of(const Frame& f) {
  std::vector<std::uint16_t> v;
  for (std::size_t i = 0; i < f.depth.size(); ++i)
    if (f.depth.data()[i]) v.push_back(f.depth.data()[i]);
  if (v.empty()) return {0, 0, 0, 0};
  std::sort(v.begin(), v.end());
  const double med = 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
  const double scale = f.depth_scale;
  return {v.front() / scale, v.back() / scale, med / scale,
          double(v.size()) / double(f.depth.size())};
}

void expect_indoor_kinect(const Frame& f, const std::string& what, double max_m = 10.0) {
  const Stats s = stats_of(f);
  EXPECT_GE(s.min_m, 0.3) << what;
  EXPECT_LE(s.max_m, max_m) << what;
  EXPECT_GT(s.valid, 0.5) << what;
  EXPECT_EQ(f.color.width(), f.depth.width()) << what;
  EXPECT_EQ(f.color.height(), f.depth.height()) << what;
  // DepthHistogram (used by `tele3d info`) agrees with the sort-based oracle.
  io::DepthHistogram h;
  h.add(f);
  const io::DepthStats d = h.stats();
  EXPECT_DOUBLE_EQ(d.min_m, s.min_m) << what;
  EXPECT_DOUBLE_EQ(d.max_m, s.max_m) << what;
  EXPECT_DOUBLE_EQ(d.median_m, s.median_m) << what;
  EXPECT_DOUBLE_EQ(d.valid_fraction(), s.valid) << what;
  std::printf("[ data     ] %s: %dx%d depth %.3f..%.3f m, median %.3f m, valid %.3f\n", what.c_str(),
              f.width(), f.height(), s.min_m, s.max_m, s.median_m, s.valid);
}

cv::Mat cv_depth(const fs::path& p) { return cv::imread(p.string(), cv::IMREAD_UNCHANGED); }

// `saturation_invalid`: the TUM reader turns 65535 (saturation) into 0 = no measurement.
void expect_same_as_cv(const Frame& f, const cv::Mat& m, const std::string& what, bool saturation_invalid = false) {
  ASSERT_EQ(m.type(), CV_16UC1) << what;
  ASSERT_EQ(m.cols, f.width());
  ASSERT_EQ(m.rows, f.height());
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const std::uint16_t v = m.at<std::uint16_t>(y, x);
      ASSERT_EQ(f.depth(x, y), saturation_invalid && v == 65535 ? 0 : v) << what << " " << x << "," << y;
    }
}

void expect_intrinsics(const Intrinsics& k, float fx, float fy, float cx, float cy) {
  EXPECT_FLOAT_EQ(k.fx, fx);
  EXPECT_FLOAT_EQ(k.fy, fy);
  EXPECT_FLOAT_EQ(k.cx, cx);
  EXPECT_FLOAT_EQ(k.cy, cy);
}

}  // namespace

TEST(RealData, TumOffice) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "real/tum_office";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "tum");
  EXPECT_EQ(r->size(), 1);
  EXPECT_EQ(r->info().depth_scale, 5000.f);
  expect_intrinsics(r->info().intrinsics, 517.3f, 516.5f, 318.6f, 255.3f);
  const Frame f = r->read(0);
  EXPECT_EQ(f.width(), 640);
  EXPECT_EQ(f.height(), 480);
  expect_same_as_cv(f, cv_depth(dir / "TUM_depth.png"), "tum");
  expect_indoor_kinect(f, "real/tum_office");
  // Colour: RGB order (OpenCV decodes BGR).
  const cv::Mat bgr = cv::imread((dir / "TUM_color.png").string(), cv::IMREAD_COLOR);
  const cv::Vec3b px = bgr.at<cv::Vec3b>(100, 200);
  EXPECT_EQ(f.color(200, 100).r, px[2]);
  EXPECT_EQ(f.color(200, 100).b, px[0]);
}

TEST(RealData, NyuRawDisparity) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "real/nyu_raw";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "nyu");
  ASSERT_EQ(r->size(), 1);
  EXPECT_EQ(r->info().depth_scale, 1000.f);
  expect_intrinsics(r->info().intrinsics, 582.6f, 582.7f, 313.0f, 238.4f);
  const Frame f = r->read(0);
  expect_indoor_kinect(f, "real/nyu_raw");
  // The formula on raw values read straight from the file's bytes (little-endian as the NYU
  // toolbox's swapbytes expects; the header is "P5 640 480 65535\n").
  const std::string bytes = test::read_bytes(dir / "NYU_depth.pgm");
  const std::size_t off = bytes.size() - 640 * 480 * 2;
  int checked = 0, invalid = 0;
  for (int y = 0; y < 480; y += 7)
    for (int x = 0; x < 640; x += 11) {
      const std::size_t i = off + 2 * (std::size_t(y) * 640 + x);
      const unsigned d = (unsigned char)bytes[i] | ((unsigned char)bytes[i + 1] << 8);
      ASSERT_LE(d, 2047u);
      if (d >= 2047) {
        EXPECT_EQ(f.depth(x, y), 0) << x << "," << y;
        ++invalid;
        continue;
      }
      const double z = 351.3 / (1092.5 - d);
      EXPECT_NEAR(f.depth(x, y) / 1000.0, z, 0.0005) << "raw " << d << " at " << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(invalid, 0);  // the frame has holes (2047)
  // Kinect disparity quantization: neighbouring raw levels d, d+1 differ by about z^2/348 m... per
  // 1/8 px; here per raw unit: dz/dd = 351.3/(1092.5-d)^2 = z^2/351.3.
  std::printf("[ data     ] nyu: %d raw values checked against 351.3/(1092.5-d)\n", checked);
}

TEST(RealData, SunRgbdRotatedBits) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "real/sun_rgbd";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "sun");
  ASSERT_EQ(r->size(), 1);
  expect_intrinsics(r->info().intrinsics, 518.9f, 519.5f, 325.6f, 253.7f);
  const Frame f = r->read(0);
  const cv::Mat m = cv_depth(dir / "SUN_depth.png");
  ASSERT_EQ(m.type(), CV_16UC1);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const unsigned d = m.at<std::uint16_t>(y, x);
      const unsigned mm = ((d >> 3) | (d << 13)) & 0xffffu;
      ASSERT_EQ(f.depth(x, y), mm) << x << "," << y;
    }
  expect_indoor_kinect(f, "real/sun_rgbd");
}

TEST(RealData, WallsSeqTumStyle) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "real/walls_seq";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "tum");
  // rgb.txt + depth.txt list 999 frames of a longer recording; the folder holds 18 colour and 18
  // depth files, of which 17 pairs are within 0.02 s (rgb 1628069034.423709 and depth
  // 1628069034.390328 are 0.033 s apart): the same 17 pairs as the folder's associations.txt.
  EXPECT_EQ(r->size(), 17);
  EXPECT_FALSE(r->notes().empty());
  expect_intrinsics(r->info().intrinsics, 525.f, 525.f, 319.5f, 239.5f);  // unknown sensor
  EXPECT_EQ(r->info().depth_scale, 5000.f);
  double prev_t = -1;
  for (int i = 0; i < r->size(); ++i) {
    const Frame f = r->read(i);
    EXPECT_GT(f.timestamp, prev_t);
    prev_t = f.timestamp;
    EXPECT_EQ(f.color.width(), f.depth.width());
    if (i == 0) {
      const cv::Mat m = cv_depth(dir / "depth/1628069033.660061.png");
      expect_same_as_cv(f, m, "walls frame 0", true);
      EXPECT_GT(cv::countNonZero(m == 65535), 1000);  // README: values saturate at 65535
    }
    if (i == 0 || i == r->size() - 1) {
      // README: walls and a corner at about 1.4 m (the first frame). The sensor is unknown and
      // has implausible near values (a few % below 0.3 m): check the quartiles, not the extremes.
      const Stats s = stats_of(f);
      if (i == 0) {
        EXPECT_NEAR(s.median_m, 1.4, 0.2);
      }
      EXPECT_GT(s.valid, 0.5) << "frame " << i;
      std::vector<std::uint16_t> v;
      for (std::size_t k = 0; k < f.depth.size(); ++k)
        if (f.depth.data()[k]) v.push_back(f.depth.data()[k]);
      std::sort(v.begin(), v.end());
      const double q1 = v[v.size() / 4] / 5000.0, q3 = v[v.size() * 3 / 4] / 5000.0;
      EXPECT_GE(q1, 0.3) << "frame " << i;
      EXPECT_LE(q3, 10.0) << "frame " << i;
      std::printf("[ data     ] real/walls_seq frame %d: depth %.3f..%.3f m, quartiles %.3f %.3f, median %.3f m, valid %.3f\n",
                  i, s.min_m, s.max_m, q1, q3, s.median_m, s.valid);
    }
  }
  // associations.txt read on its own: 17 of its rows have files (it skips 1628069034.423709).
  auto a = io::open_sequence((dir / "associations.txt").string());
  EXPECT_EQ(a->size(), 17);
}

TEST(RealData, PrimesensePclTiff) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "real/primesense_pcl";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "pcl");
  ASSERT_EQ(r->size(), 3);
  EXPECT_EQ(r->info().depth_scale, 1000.f);
  expect_intrinsics(r->info().intrinsics, 525.f, 525.f, 320.f, 240.f);
  const char* stems[] = {"frame_20121214T142255.814212", "frame_20121214T142256.068683",
                         "frame_20121214T142256.332395"};
  for (int i = 0; i < 3; ++i) {
    const Frame f = r->read(i);
    expect_same_as_cv(f, cv_depth(dir / (std::string(stems[i]) + "_depth.tiff")), stems[i]);
    expect_indoor_kinect(f, std::string("real/primesense_pcl/") + stems[i]);
  }
  // Timestamps from the grabber's file names, 0.25 s apart.
  EXPECT_NEAR(r->read(1).timestamp - r->read(0).timestamp, 0.254471, 1e-6);
}

TEST(SyntheticData, IclLivingRoom) {
  T3D_REQUIRE_DATA(data);
  const fs::path dir = data / "synthetic/icl_livingroom";
  auto r = io::open_sequence(dir.string());
  EXPECT_EQ(r->info().format, "icl");
  std::size_t files = 0;
  for (auto& e : fs::directory_iterator(dir / "depth")) files += e.is_regular_file();
  EXPECT_EQ(r->size(), int(files));
  EXPECT_EQ(r->size(), 211);
  EXPECT_EQ(r->info().depth_scale, 1000.f);
  expect_intrinsics(r->info().intrinsics, 481.2f, 480.0f, 319.5f, 239.5f);
  for (int i : {0, 105, 210}) {
    const Frame f = r->read(i);
    char name[16];
    std::snprintf(name, sizeof name, "%05d.png", i);
    expect_same_as_cv(f, cv_depth(dir / "depth" / name), name);
    // A living room rendered noise-free: metric depth within a few metres.
    expect_indoor_kinect(f, "synthetic/icl_livingroom/" + std::string(name), 8.0);
  }
  // Planarity of the walls with these intrinsics is checked by a later issue (scene fitting).
}
