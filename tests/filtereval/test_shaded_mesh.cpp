// The software renderer: a plane gives a non-empty image whose brightness follows the angle
// between its normal and the light (Lambert term), and depth jumps cut the mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "eval/shaded_mesh.h"

using namespace t3d;
using namespace t3d::eval;

namespace {

const Intrinsics K{100.f, 100.f, 31.5f, 23.5f};

// Plane z = z0 + gx * X in camera space, sampled into a 64x48 depth map (mm).
Image<std::uint16_t> tilted_plane(double gx) {
  Image<std::uint16_t> d(64, 48, std::uint16_t(0));
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      // Ray (a, b, 1) hits z = z0 + gx * a z  ->  z = z0 / (1 - gx a).
      const double a = (x - K.cx) / K.fx;
      d(x, y) = std::uint16_t(std::lround(1000.0 * 1.0 / (1.0 - gx * a)));
    }
  return d;
}

double mean_grey(const cv::Mat& img, cv::Vec3b bg) {
  double s = 0;
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      if (img.at<cv::Vec3b>(y, x) != bg) {
        s += img.at<cv::Vec3b>(y, x)[1];
        ++n;
      }
  return n ? s / n : -1;
}

int covered(const cv::Mat& img, cv::Vec3b bg) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) != bg;
  return n;
}

}  // namespace

TEST(ShadedMesh, ShadingFollowsNormalDirection) {
  MeshRenderOptions o;
  o.light[0] = 0;
  o.light[1] = 0;
  o.light[2] = -1;  // light from the camera
  o.specular = 0;
  o.jump_min_m = 0.05;
  const cv::Mat facing = render_shaded_mesh(tilted_plane(0.0), 1000.f, K, o);
  const cv::Mat tilted = render_shaded_mesh(tilted_plane(1.0), 1000.f, K, o);  // 45 degrees
  ASSERT_EQ(facing.type(), CV_8UC3);
  EXPECT_GT(covered(facing, o.background), 0.9 * 64 * 48);
  const double g0 = mean_grey(facing, o.background), g1 = mean_grey(tilted, o.background);
  // Lambert: ambient + diffuse * cos(angle): 0.87 vs 0.12 + 0.75 * cos(45 deg) = 0.65.
  EXPECT_NEAR(g0, 255 * (o.ambient + o.diffuse), 6);
  EXPECT_NEAR(g1, 255 * (o.ambient + o.diffuse * std::cos(M_PI / 4)), 12);
}

TEST(ShadedMesh, DepthJumpsAreCut) {
  // Two flat halves 1 m apart: the triangles bridging the jump must not be drawn, so viewed from
  // the side (yaw) the gap stays background.
  Image<std::uint16_t> d(64, 48, std::uint16_t(1000));
  for (int y = 0; y < 48; ++y)
    for (int x = 32; x < 64; ++x) d(x, y) = 2000;
  MeshRenderOptions o;
  const cv::Mat img = render_shaded_mesh(d, 1000.f, K, o);
  // Vertices sit at pixel positions; pixel column 31 (centre 31.5) lies between the vertex columns
  // 31 (1 m) and 32 (2 m), so only a triangle bridging the jump can cover it.
  auto column_is_background = [](const cv::Mat& m, int x, cv::Vec3b bg) {
    for (int y = 5; y < 40; ++y)
      if (m.at<cv::Vec3b>(y, x) != bg) return false;
    return true;
  };
  EXPECT_TRUE(column_is_background(img, 31, o.background));
  EXPECT_FALSE(column_is_background(img, 30, o.background));
  EXPECT_FALSE(column_is_background(img, 32, o.background));
  MeshRenderOptions keep = o;
  keep.jump_min_m = 5.0;  // nothing cut: the bridge is drawn
  keep.jump_steps = 1e6;
  const cv::Mat bridged = render_shaded_mesh(d, 1000.f, K, keep);
  EXPECT_FALSE(column_is_background(bridged, 31, keep.background));
}

TEST(ShadedMesh, ZoomFillsOutput) {
  MeshRenderOptions o;
  o.zoom = cv::Rect(16, 12, 16, 12);
  o.width = 128;
  o.height = 96;
  const cv::Mat img = render_shaded_mesh(tilted_plane(0.0), 1000.f, K, o);
  EXPECT_EQ(img.cols, 128);
  EXPECT_GT(covered(img, o.background), 0.95 * 128 * 96);
}
