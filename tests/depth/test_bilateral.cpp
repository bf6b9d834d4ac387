// bilateral-kinfu against a direct implementation of PCL KinectFusion's bilateralKernel formula
// written here: weight = exp(-(space2 * 0.5/ss^2 + color2 * 0.5/sc^2)) in double, the window
// [max(x-6,0), min(x+7, cols-1)) and zero neighbours included, round half to even.
#include <cmath>
#include <random>

#include "depth/bilateral.h"
#include "device_test.h"

using namespace t3d;

namespace {
std::uint16_t pcl_reference(const Image<std::uint16_t>& src, int x, int y, int R, double ss,
                            double sc) {
  const int D = 2 * R + 1, value = src(x, y);
  const int tx = std::min(x - D / 2 + D, src.width() - 1), ty = std::min(y - D / 2 + D, src.height() - 1);
  double s1 = 0, s2 = 0;
  for (int cy = std::max(y - D / 2, 0); cy < ty; ++cy)
    for (int cx = std::max(x - D / 2, 0); cx < tx; ++cx) {
      const int tmp = src(cx, cy);
      const double space2 = double((x - cx) * (x - cx) + (y - cy) * (y - cy));
      const double color2 = double(value - tmp) * double(value - tmp);
      const double w = std::exp(-(space2 * 0.5 / (ss * ss) + color2 * 0.5 / (sc * sc)));
      s1 += tmp * w;
      s2 += w;
    }
  if (!(s2 > 0)) return 0;
  return std::uint16_t(std::max(0.0, std::min(65535.0, std::nearbyint(s1 / s2))));
}
}  // namespace

class BilateralKinfu : public test::DeviceTest {};

TEST_P(BilateralKinfu, MatchesPclFormula) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(-25, 25);
  std::bernoulli_distribution hole(0.05);
  Image<std::uint16_t> src(83, 61, Device::CPU);
  for (int y = 0; y < src.height(); ++y)
    for (int x = 0; x < src.width(); ++x)
      src(x, y) = hole(rng) ? 0 : std::uint16_t((x < 40 ? 1200 : 1500) + noise(rng));
  for (int R : {6, 5}) {
    depth::BilateralOptions o;
    o.radius = R;
    depth::BilateralKinfuFilter f("b", o, device());
    Frame in, out;
    in.depth = src.clone();
    in.depth_scale = 1000.f;
    f.process(in, out);
    int exact = 0, n = 0;
    for (int y = 0; y < src.height(); ++y)
      for (int x = 0; x < src.width(); ++x) {
        const int ref = pcl_reference(src, x, y, R, 4.5, 30.0);
        ASSERT_LE(std::abs(int(out.depth(x, y)) - ref), 1) << x << "," << y << " R=" << R;
        exact += out.depth(x, y) == ref;
        ++n;
      }
    EXPECT_GT(exact, n * 99 / 100);  // only float-vs-double rounding ties may differ by one
  }
}

TEST_P(BilateralKinfu, SigmaColorFollowsDepthScale) {
  // The same scene in 5000 units per metre must give the same result (within rounding).
  Image<std::uint16_t> mm(40, 30, Device::CPU), tum(40, 30, Device::CPU);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      mm(x, y) = std::uint16_t(1000 + 7 * ((x * 3 + y * 5) % 9));
      tum(x, y) = std::uint16_t(mm(x, y) * 5);
    }
  depth::BilateralKinfuFilter f("b", {}, device());
  Frame a, b, oa, ob;
  a.depth = mm.clone();
  a.depth_scale = 1000.f;
  b.depth = tum.clone();
  b.depth_scale = 5000.f;
  f.process(a, oa);
  f.process(b, ob);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) EXPECT_NEAR(ob.depth(x, y) / 5.0, oa.depth(x, y), 0.6);
}

T3D_INSTANTIATE_DEVICE_TEST(BilateralKinfu);
