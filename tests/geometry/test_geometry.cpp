// Geometry kernels on every device against naive references written independently here
// (straight loops with double-precision where it matters, no shared code with the kernels).
#include <cmath>
#include <random>

#include "device_test.h"
#include "kernels/geometry/geometry.h"

using namespace t3d;

namespace {

Image<std::uint16_t> random_depth(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> d(0, 9000);
  std::bernoulli_distribution hole(0.1);
  Image<std::uint16_t> img(w, h, Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img(x, y) = hole(rng) ? 0 : std::uint16_t(400 + d(rng));
  return img;
}

const Intrinsics kK{580.f, 581.f, 319.5f, 239.5f};

}  // namespace

class GeometryKernels : public test::DeviceTest {};

TEST_P(GeometryKernels, DepthToMetresIsExactDivision) {
  const auto raw = random_depth(97, 61, 1);
  const auto m = depth_to_metres(on_device(raw), 5000.f).to(Device::CPU);
  for (int y = 0; y < raw.height(); ++y)
    for (int x = 0; x < raw.width(); ++x) {
      const float expected = raw(x, y) == 0 ? 0.f : float(raw(x, y)) / 5000.f;
      ASSERT_EQ(m(x, y), expected) << x << "," << y;  // byte-exact on every backend
    }
}

TEST_P(GeometryKernels, BackProjectionInvertsProjection) {
  const auto raw = random_depth(80, 50, 2);
  Image<float> m(raw.width(), raw.height(), Device::CPU);
  for (int y = 0; y < raw.height(); ++y)
    for (int x = 0; x < raw.width(); ++x) m(x, y) = raw(x, y) / 1000.f;
  const auto pts = backproject(on_device(m), kK).to(Device::CPU);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      const auto p = pts(x, y);
      if (m(x, y) == 0.f) {
        EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
        continue;
      }
      // Independent reference in double precision: the pinhole model.
      const double z = m(x, y);
      EXPECT_NEAR(p.x, (x - 319.5) * z / 580.0, 1e-6);
      EXPECT_NEAR(p.y, (y - 239.5) * z / 581.0, 1e-6);
      EXPECT_EQ(p.z, m(x, y));
      // Projecting back lands on the pixel centre.
      EXPECT_NEAR(580.0 * p.x / p.z + 319.5, x, 1e-3);
      EXPECT_NEAR(581.0 * p.y / p.z + 239.5, y, 1e-3);
    }
}

TEST_P(GeometryKernels, NormalsOfAnAnalyticPlane) {
  // Plane n.X = d with n = normalize(0.3, -0.2, -1): every interior normal must equal n.
  const int w = 64, h = 48;
  const double nx = 0.3, ny = -0.2, nz = -1.0, len = std::sqrt(nx * nx + ny * ny + nz * nz);
  const double n[3] = {nx / len, ny / len, nz / len}, d = -1.5;
  Image<float> depth(w, h, Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Ray through pixel (x, y): X = z * r, r = ((x-cx)/fx, (y-cy)/fy, 1); n.X = d.
      const double rx = (x - kK.cx) / kK.fx, ry = (y - kK.cy) / kK.fy;
      depth(x, y) = float(d / (n[0] * rx + n[1] * ry + n[2]));
    }
  const auto pts = backproject(on_device(depth), kK);
  const auto normals = point_normals(pts).to(Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto v = normals(x, y);
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
        EXPECT_TRUE(std::isnan(v.x)) << "border pixels have no normal";
        continue;
      }
      // Oriented towards the camera: n . X < 0 for the plane's points (d < 0 here means n faces us).
      EXPECT_NEAR(v.x, n[0], 2e-3);
      EXPECT_NEAR(v.y, n[1], 2e-3);
      EXPECT_NEAR(v.z, n[2], 2e-3);
    }
}

TEST_P(GeometryKernels, NormalsNeedAllFourNeighbours) {
  Image<float> depth(9, 9, 1.0f);
  depth(4, 3) = 0.f;  // hole above (4,4)
  const auto normals = point_normals(backproject(on_device(depth), kK)).to(Device::CPU);
  EXPECT_TRUE(std::isnan(normals(4, 4).x));
  EXPECT_TRUE(std::isnan(normals(4, 3).x));
  EXPECT_FALSE(std::isnan(normals(5, 5).x));
}

TEST_P(GeometryKernels, BackendsAgreeBitForBit) {
  // One comparison, CPU against CUDA: the CUDA instance runs it, the CPU one would repeat it.
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  const auto raw = random_depth(640, 480, 3);
  const auto cpu = point_normals(backproject(depth_to_metres(raw, 1000.f), kK));
  const auto gpu = point_normals(backproject(depth_to_metres(raw.to(Device::CUDA), 1000.f), kK))
                       .to(Device::CPU);
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    const auto a = cpu.data()[i], b = gpu.data()[i];
    if (std::isnan(a.x)) {
      ASSERT_TRUE(std::isnan(b.x)) << i;
      continue;
    }
    ASSERT_EQ(a.x, b.x) << i;
    ASSERT_EQ(a.y, b.y) << i;
    ASSERT_EQ(a.z, b.z) << i;
  }
}

T3D_INSTANTIATE_DEVICE_TEST(GeometryKernels);
