// msda stages on analytic scenes (sim.h, independent of the filter code) on every device, and
// CPU/CUDA parity.
#include <algorithm>
#include <cmath>
#include <vector>

#include "depth/msda.h"
#include "device_test.h"
#include "sim.h"

using namespace t3d;
using depth::MsdaOptions;
using depth::MsdaPipeline;

namespace {
constexpr int W = 120, H = 90;

Image<std::uint16_t> run_msda(const Image<std::uint16_t>& raw, Device d, const MsdaOptions& o,
                              MsdaPipeline* keep = nullptr) {
  MsdaPipeline local(o, d);
  MsdaPipeline& p = keep ? *keep : local;
  const auto in = raw.to(d);
  Image<std::uint16_t> out(raw.width(), raw.height(), d);
  p.run(in.view(), out.view(), 1000.f);
  return out.to(Device::CPU);
}
}  // namespace

class Msda : public test::DeviceTest {};

// A slanted plane at 1.5 m with Kinect quantization and noise: msda must bring the depth much
// closer to the true plane than the raw data (interior pixels).
TEST_P(Msda, ReducesErrorOnQuantizedPlane) {
  auto z = [](int x, int y) { return 1500.0 + 0.9 * x + 0.4 * y; };
  const auto raw = test::render(W, H, z, 2.0, 3);
  const auto out = run_msda(raw, device(), {});
  double se_raw = 0, se_out = 0;
  int n = 0;
  for (int y = 15; y < H - 15; ++y)
    for (int x = 15; x < W - 15; ++x) {
      ASSERT_GT(out(x, y), 0);
      se_raw += std::pow(raw(x, y) - z(x, y), 2);
      se_out += std::pow(out(x, y) - z(x, y), 2);
      ++n;
    }
  const double rmse_raw = std::sqrt(se_raw / n), rmse_out = std::sqrt(se_out / n);
  EXPECT_LT(rmse_out, 0.5 * rmse_raw) << "raw " << rmse_raw << " msda " << rmse_out;
}

// A step edge of 300 mm: no output pixel may fall between the two sides (no blur across), and
// pixels two or more columns away from the edge stay within one quantization step of their side.
TEST_P(Msda, DoesNotBlurStepEdge) {
  auto z = [](int x, int) { return x < W / 2 ? 1200.0 : 1500.0; };
  const auto raw = test::render(W, H, z, 0.0);
  MsdaPipeline pipe(MsdaOptions{}, device());
  const auto out = run_msda(raw, device(), {}, &pipe);
  const auto labels = pipe.labels().to(Device::CPU);
  const auto scale = pipe.scale().to(Device::CPU);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double v = out(x, y);
      ASSERT_TRUE(v < 1230 || v > 1470) << "blurred value " << v << " at " << x << "," << y;
      if (std::abs(x - W / 2) >= 2) {
        const double side = test::quantize_mm(z(x, y));
        EXPECT_LE(std::abs(v - side), test::step_mm(side)) << x << "," << y;
      }
    }
  // The analysis sees the edge: windows touching it are smaller than those far from it.
  EXPECT_LT(scale(W / 2, H / 2), scale(W / 4, H / 2));
  EXPECT_EQ(scale(W / 4, H / 2), 25);
  EXPECT_EQ(labels(W / 4, H / 2), depth::kLabelRegion);
}

// A single outlier 200 mm off a flat patch conforms to no scale: labelled noise and replaced
// by its neighbours.
TEST_P(Msda, ReplacesOutlier) {
  Image<std::uint16_t> raw(W, H, std::uint16_t(1500));
  raw(60, 45) = 1700;
  MsdaPipeline pipe(MsdaOptions{}, device());
  const auto out = run_msda(raw, device(), {}, &pipe);
  EXPECT_EQ(pipe.labels().to(Device::CPU)(60, 45), depth::kLabelNoise);
  EXPECT_EQ(out(60, 45), 1500);
}

// Holes inside a surface are filled from their neighbours; holes in empty space stay holes.
TEST_P(Msda, FillsHolesInsideSurfaces) {
  auto raw = test::render(W, H, [](int, int) { return 2000.0; });
  for (int y = 40; y < 43; ++y)
    for (int x = 50; x < 53; ++x) raw(x, y) = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < 20; ++x) raw(x, y) = 0;  // a large unmeasured area
  MsdaPipeline pipe(MsdaOptions{}, device());
  const auto out = run_msda(raw, device(), {}, &pipe);
  EXPECT_EQ(out(51, 41), raw(60, 60));
  EXPECT_EQ(pipe.labels().to(Device::CPU)(51, 41), depth::kLabelFilled);
  EXPECT_EQ(out(5, 45), 0);
}

// A step edge (foreground 1200 mm everywhere but the quadrant x >= W/2, y >= H/2, background
// 1500 mm there) with a 4-px hole band on the background side along both edges of the quadrant
// (the Kinect shadow; at its corner the foreground surrounds the hole on three sides) and a 4-px
// band inside the flat foreground. Holes inside a surface are filled with that surface; holes
// beside the discontinuity must neither take the foreground's depth (the truth there is the
// background) nor anything between the two sides: they stay holes or take the background.
TEST_P(Msda, FillsHoleBandOnlyInsideSurface) {
  auto fg_at = [](int x, int y) { return x < W / 2 || y < H / 2; };
  auto z = [&](int x, int y) { return fg_at(x, y) ? 1200.0 : 1500.0; };
  auto raw = test::render(W, H, z, 0.0);
  auto shadow = [&](int x, int y) {
    return !fg_at(x, y) && (x < W / 2 + 4 || y < H / 2 + 4);
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (shadow(x, y) || (x >= 20 && x < 24)) raw(x, y) = 0;
  MsdaPipeline pipe(MsdaOptions{}, device());
  const auto out = run_msda(raw, device(), {}, &pipe);
  const auto labels = pipe.labels().to(Device::CPU);
  const double fg = test::quantize_mm(1200.0), bg = test::quantize_mm(1500.0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double v = out(x, y);
      ASSERT_TRUE(v < 1230 || v > 1470) << "value between the sides " << v << " at " << x << "," << y;
      if (shadow(x, y)) {
        ASSERT_TRUE(v == 0 || std::abs(v - bg) <= test::step_mm(bg))
            << "shadow pixel filled with " << v << " at " << x << "," << y;
      }
    }
  for (int y = 15; y < H / 2 - 15; ++y)
    for (int x = 20; x < 24; ++x) {
      EXPECT_EQ(labels(x, y), depth::kLabelFilled) << x << "," << y;
      EXPECT_LE(std::abs(out(x, y) - fg), test::step_mm(fg)) << x << "," << y;
    }
}

// A quantized ramp along a known direction: the structure-tensor e1 must align with the
// analytic gradient direction (the stripes run perpendicular to it).
TEST_P(Msda, EigenvectorsFollowRampDirection) {
  for (double deg : {0.0, 30.0, 75.0, 120.0}) {
    const double a = deg * M_PI / 180.0, gx = std::cos(a), gy = std::sin(a);
    auto z = [&](int x, int y) { return 2000.0 + 2.5 * (gx * x + gy * y); };
    const auto raw = test::render(W, H, z, 0.0);
    MsdaPipeline pipe(MsdaOptions{}, device());
    run_msda(raw, device(), {}, &pipe);
    const auto e1 = pipe.e1().to(Device::CPU);
    std::vector<double> align;
    for (int y = 20; y < H - 20; y += 3)
      for (int x = 20; x < W - 20; x += 3) {
        const Vec2f e = e1(x, y);
        align.push_back(std::abs(e.x * gx + e.y * gy));
      }
    std::sort(align.begin(), align.end());
    EXPECT_GT(align[align.size() / 10], 0.97) << "ramp at " << deg << " deg";  // 90% within ~14 deg
  }
}

// Ablation switches change the result as documented.
TEST_P(Msda, AblationSwitches) {
  auto z = [](int x, int y) { return 2500.0 + 1.3 * x - 0.7 * y + (x > 80 ? 250.0 : 0.0); };
  const auto raw = test::render(W, H, z, 6.0, 5);
  MsdaOptions fixed;
  fixed.multiscale = false;
  MsdaPipeline pipe(fixed, device());
  run_msda(raw, device(), fixed, &pipe);
  const auto s = pipe.scale().to(Device::CPU);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) ASSERT_EQ(s(x, y), 25);
  MsdaOptions nodir;
  nodir.direction = 0;
  const auto a = run_msda(raw, device(), {}), b = run_msda(raw, device(), nodir);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a.data()[i] != b.data()[i];
  EXPECT_GT(differ, 0);
}

T3D_INSTANTIATE_DEVICE_TEST(Msda);

// CPU and CUDA give identical maps and output (integer moments, host tables, IEEE ops).
TEST(MsdaParity, CpuEqualsCuda) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  auto z = [](int x, int y) {
    return 1800.0 + 1.1 * x + 0.3 * y + ((x - 60) * (x - 60) + (y - 40) * (y - 40) < 400 ? -300 : 0);
  };
  auto raw = test::render(W, H, z, 5.0, 9);
  for (int i = 0; i < 40; ++i) raw((i * 37) % W, (i * 53) % H) = 0;
  for (int dir : {0, 1, 2, 3}) {
    MsdaOptions o;
    o.direction = dir;
    MsdaPipeline pc(o, Device::CPU), pg(o, Device::CUDA);
    const auto oc = run_msda(raw, Device::CPU, o, &pc), og = run_msda(raw, Device::CUDA, o, &pg);
    const auto sc = pc.scale().to(Device::CPU), sg = pg.scale().to(Device::CPU);
    const auto ec = pc.e1().to(Device::CPU), eg = pg.e1().to(Device::CPU);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        ASSERT_EQ(sc(x, y), sg(x, y)) << x << "," << y;
        ASSERT_EQ(ec(x, y).x, eg(x, y).x) << x << "," << y;
        ASSERT_EQ(ec(x, y).y, eg(x, y).y) << x << "," << y;
        ASSERT_EQ(oc(x, y), og(x, y)) << x << "," << y << " direction " << dir;
      }
  }
}

// Stage 3 against the thesis' formulas written directly (exp per tap, f_e from the exact e1
// instead of its 64 angle bins, f_d without a table), on the stage-1/2 maps of the pipeline,
// dense windows: the tabulated kernel may differ only by rounding (at most 1 mm, rarely).
TEST_P(Msda, FilterMatchesDirectFormula) {
  auto z = [](int x, int y) { return 1700.0 + 1.2 * x - 0.5 * y + (x > 70 ? 200.0 : 0.0); };
  auto raw = test::render(W, H, z, 3.0, 11);
  for (int i = 0; i < 30; ++i) raw((i * 41) % W, (i * 29) % H) = 0;
  // Every direction mode (0: no f_e), and the slope term off (D(q) as it is) once.
  for (const auto& [dir, slope] : {std::pair{0, true}, {1, true}, {2, true}, {3, true}, {1, false}}) {
    MsdaOptions o;
    o.taps = 0;
    o.direction = dir;
    o.slope = slope;
    MsdaPipeline pipe(o, device());
    const auto out = run_msda(raw, device(), o, &pipe);
    const auto S = pipe.scale().to(Device::CPU), L = pipe.labels().to(Device::CPU);
    const auto C = pipe.center().to(Device::CPU);
    const auto E = pipe.e1().to(Device::CPU), G = pipe.gradient().to(Device::CPU);
    const double sin_e = std::sin(30.0 * M_PI / 180.0);
    int exact = 0, total = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int lab = L(x, y);
        if (lab == 0 || S(x, y) == 0) {
          ASSERT_EQ(out(x, y), 0);
          continue;
        }
        const int r = std::max<int>(S(x, y), 5) / 2;
        const double c = C(x, y), sigma = 9.0 * (c / 1000.0) * (c / 1000.0);
        const Vec2f e = E(x, y), g = slope ? G(x, y) : Vec2f{0.f, 0.f};
        double sum = 0, ws = 0;
        for (int dy = -r; dy <= r; ++dy)
          for (int dx = -r; dx <= r; ++dx) {
            const int qx = x + dx, qy = y + dy;
            if (qx < 0 || qy < 0 || qx >= W || qy >= H || raw(qx, qy) == 0) continue;
            if (dx == 0 && dy == 0 && (lab == 1 || lab == 4)) continue;
            const double val = raw(qx, qy) - (g.x * dx + g.y * dy);
            double w = std::exp(-0.5 * std::pow((val - c) / sigma, 2));
            if (dir != 0 && (e.x != 0 || e.y != 0) && (dx != 0 || dy != 0)) {
              const double len = std::hypot(dx, dy), ux = dx / len, uy = dy / len;
              const double c1 = std::abs(ux * e.x + uy * e.y), c2 = std::abs(uy * e.x - ux * e.y);
              const double m = dir == 1 ? std::min(c1, c2) : dir == 2 ? c2 : c1;
              w *= std::exp(-0.5 * std::pow(m / sin_e, 2));
            }
            sum += val * w;
            ws += w;
          }
        const double ref = ws > 0 ? std::nearbyint(sum / ws) : (lab == 1 ? std::nearbyint(c) : 0);
        ASSERT_LE(std::abs(out(x, y) - ref), 1.0) << x << "," << y << " direction " << dir << " slope " << slope;
        exact += out(x, y) == ref;
        ++total;
      }
    EXPECT_GT(exact, 0.95 * total) << "direction " << dir << " slope " << slope;
  }
}
