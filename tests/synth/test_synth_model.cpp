// Properties of the Kinect-v1 sensor model and the ground truth, measured on generated output
// against their definitions (issue 3). CPU only: the generator is data generation.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <vector>

#include "core/errors.h"
#include "datasets/generator.h"

namespace {
using namespace t3d;
using namespace t3d::synth;

SynthFrame render_one(const std::string& scene, std::map<std::string, std::string> params,
                      int w, int h, int index = 0, std::uint64_t seed = 1,
                      RenderOptions opt = {true, false, true}, int frames = 1) {
  GenOptions o;
  o.width = w;
  o.height = h;
  o.seed = seed;
  o.frames = std::max(frames, index + 1);
  o.params = std::move(params);
  auto g = make_generator(scene, o);
  SynthFrame f;
  g->render(index, f, opt);
  return f;
}

// Independent statement of the Nguyen-Izadi-Lovell axial model at normal incidence.
double sigma_z_reference(double z) { return 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4); }
constexpr double kF = 580, kB = 0.075;

class WallDistance : public ::testing::TestWithParam<double> {};

TEST_P(WallDistance, DepthLevelSpacingIsZSquaredOver8fb) {
  const double z = GetParam();
  const auto f = render_one("wall", {{"distance", std::to_string(z)}, {"focal", "580"}}, 160, 120);
  std::set<float> levels;
  for (std::size_t i = 0; i < f.debug.quantized_m.size(); ++i)
    if (f.debug.quantized_m.data()[i] > 0) levels.insert(f.debug.quantized_m.data()[i]);
  ASSERT_GE(levels.size(), 3u) << "too few depth levels to measure their spacing";
  std::vector<double> gaps;
  for (auto it = std::next(levels.begin()); it != levels.end(); ++it)
    gaps.push_back(double(*it) - double(*std::prev(it)));
  std::sort(gaps.begin(), gaps.end());
  const double median = gaps[gaps.size() / 2];
  const double expected = z * z / (8 * kF * kB);
  EXPECT_NEAR(median, expected, 0.10 * expected) << "z = " << z << " m, " << levels.size() << " levels";
  // The uint16 output is that measurement in millimetres.
  for (std::size_t i = 0; i < f.frame.depth.size(); ++i) {
    const float q = f.debug.quantized_m.data()[i];
    ASSERT_EQ(f.frame.depth.data()[i], q > 0 ? std::uint16_t(std::lround(q * 1000)) : 0);
  }
}

TEST_P(WallDistance, AxialNoiseStdMatchesNguyenModel) {
  const double z = GetParam();
  const auto f = render_one("wall", {{"distance", std::to_string(z)}, {"focal", "580"}}, 320, 240);
  double s = 0, s2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < f.gt.depth.size(); ++i) {
    const double d = double(f.debug.noisy_m.data()[i]) - f.gt.depth.data()[i];
    s += d;
    s2 += d * d;
    ++n;
  }
  const double mean = s / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(sd, sigma_z_reference(z), 0.15 * sigma_z_reference(z)) << "z = " << z;
  // Independent in time: the next frame's noise is uncorrelated with this one's (measured with
  // the spatial correlation off, so that the pixels are independent samples).
  GenOptions o;
  o.width = 320;
  o.height = 240;
  o.frames = 2;
  o.params = {{"distance", std::to_string(z)}, {"focal", "580"}, {"noise_correlation", "0"}};
  auto g = make_generator("wall", o);
  SynthFrame a, b;
  g->render(0, a, {false, false, true});
  g->render(1, b, {false, false, true});
  double c = 0, va = 0, vb = 0;
  for (std::size_t i = 0; i < a.debug.noisy_m.size(); ++i) {
    const double x = a.debug.noisy_m.data()[i] - z, y = b.debug.noisy_m.data()[i] - z;
    c += x * y, va += x * x, vb += y * y;
  }
  EXPECT_LT(std::fabs(c / std::sqrt(va * vb)), 0.02);  // 5 standard errors
}

INSTANTIATE_TEST_SUITE_P(Metres, WallDistance, ::testing::Values(1.0, 2.0, 3.0));

// Level changes between horizontal and between vertical neighbours.
std::pair<int, int> level_changes(const Image<std::uint16_t>& d) {
  int h = 0, v = 0;
  for (int y = 1; y < d.height(); ++y)
    for (int x = 1; x < d.width(); ++x) {
      if (!d(x, y) || !d(x - 1, y) || !d(x, y - 1)) continue;
      h += d(x, y) != d(x - 1, y);
      v += d(x, y) != d(x, y - 1);
    }
  return {h, v};
}

TEST(SlantedWall, EqualDepthStripesRunPerpendicularToTheSlant) {
  // Turned about the vertical axis, depth changes along x: stripes are vertical, so levels
  // change mostly between horizontal neighbours; turned about the horizontal axis, the reverse.
  const auto yawed = render_one("wall", {{"distance", "1.5"}, {"yaw", "45"}, {"focal", "580"}}, 320, 240);
  const auto pitched = render_one("wall", {{"distance", "1.5"}, {"pitch", "45"}, {"focal", "580"}}, 320, 240);
  const auto [h1, v1] = level_changes(yawed.frame.depth);
  const auto [h2, v2] = level_changes(pitched.frame.depth);
  EXPECT_GT(h1, 3 * v1) << "yaw: horizontal " << h1 << ", vertical " << v1;
  EXPECT_GT(v2, 3 * h2) << "pitch: horizontal " << h2 << ", vertical " << v2;
  // The noise is spatially correlated: the stripes are patches, not salt and pepper: most
  // pixels share their level with both horizontal neighbours.
  const auto front = render_one("wall", {{"distance", "2"}, {"focal", "580"}}, 320, 240);
  const auto [h3, v3] = level_changes(front.frame.depth);
  EXPECT_LT(h3 + v3, 0.3 * 2 * 319 * 239) << "level changes on a fronto-parallel wall";
}

TEST(ProjectorShadow, RunRightOfABoxHasTheWidthOfTheModel) {
  const int W = 320, H = 240;
  const auto f = render_one("box", {{"distance", "1"}, {"wall_distance", "2"}, {"size", "0.3"},
                                    {"focal", "580"}}, W, H);
  const double expected = kF * kB * (1.0 / 1.0 - 1.0 / 2.0);  // 21.75 px
  std::vector<int> runs, left_runs;
  int shadow_px = 0, labelled = 0;
  for (int y = H / 2 - 60; y <= H / 2 + 60; ++y) {
    int edge = -1, ledge = -1;
    for (int x = 0; x < W; ++x)
      if (std::fabs(f.gt.depth(x, y) - 1.f) < 0.01f) {
        if (ledge < 0) ledge = x;
        edge = x;
      }
    ASSERT_GE(edge, 0);
    // Measured image: the last valid box pixel, then the run of NMD pixels.
    int x = edge - 3;
    while (x + 1 < W && f.frame.depth(x + 1, y) != 0 && f.frame.depth(x + 1, y) < 1500) ++x;
    int run = 0;
    while (x + 1 + run < W && f.frame.depth(x + 1 + run, y) == 0) {
      ++shadow_px;
      labelled += f.gt.nmd_label(x + 1 + run, y) == kNmdShadow;
      ++run;
    }
    runs.push_back(run);
    int lr = 0;
    while (ledge - 1 - lr >= 0 && f.gt.nmd_label(ledge - 1 - lr, y) == kNmdShadow) ++lr;
    left_runs.push_back(lr);
  }
  std::sort(runs.begin(), runs.end());
  const double median = runs[runs.size() / 2];
  EXPECT_NEAR(median, expected, 1.0);
  EXPECT_GE(labelled, 0.95 * shadow_px) << "shadow pixels labelled shadow";
  EXPECT_EQ(*std::max_element(left_runs.begin(), left_runs.end()), 0) << "no shadow on the left";
}

// A frame of actor-7 (close, long hair), standing and facing the camera.
SynthFrame actor_frame(RenderOptions opt, std::map<std::string, std::string> extra = {}) {
  extra["background_frames"] = "0";
  return render_one("actor-7", extra, 320, 240, 130, 3, opt, 131);
}

TEST(GroundTruthAlpha, FractionalOnlyOnHairAndEdges) {
  const auto f = actor_frame({true, false, false});
  const int W = f.gt.alpha.width(), H = f.gt.alpha.height();
  ASSERT_TRUE(f.pose["present"].get<bool>());
  // Hair region: around the projected head (radius: head + hair length, generous).
  const auto hc = f.pose["joints_camera"]["head"];
  const double hx = hc[0], hy = hc[1], hz = hc[2];
  const double fpx = 580.0 * W / 640;
  const double u = fpx * hx / hz + (W - 1) / 2.0, v = fpx * hy / hz + (H - 1) / 2.0;
  const double rad = (0.13 + 0.14 * 1.5) * fpx / hz + 2;
  auto fgc = [&](int x, int y) { return f.gt.object_id(x, y) >= 100; };
  int hair_frac = 0, edge_frac = 0, stray = 0, fg = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = f.gt.alpha(x, y);
      fg += a == 1.f;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = std::clamp(x + dx, 0, W - 1), yy = std::clamp(y + dy, 0, H - 1);
          edge |= fgc(xx, yy) != fgc(x, y);
        }
      const bool hair = std::hypot(x - u, y - v) <= rad;
      const bool frac = a > 0.f && a < 1.f;
      if (!frac) continue;
      if (hair) ++hair_frac;
      else if (edge) ++edge_frac;
      else ++stray;
    }
  EXPECT_GT(fg, 2000) << "the person covers the image";
  EXPECT_GT(hair_frac, 50) << "fractional alpha on hair";
  EXPECT_GT(edge_frac, 50) << "fractional alpha on limb and body edges";
  EXPECT_EQ(stray, 0) << "fractional alpha away from hair and edges";
}

TEST(GroundTruthAlpha, CompositingEquationHoldsWithin1Over255) {
  const auto f = actor_frame({true, true, false}, {{"colour_noise", "0"}});
  const auto& I = f.clean;
  int checked = 0, worst = 0;
  for (int y = 0; y < I.height(); ++y)
    for (int x = 0; x < I.width(); ++x) {
      const float a = f.gt.alpha(x, y);
      const Rgb8 F = f.gt.foreground(x, y), B = f.background(x, y), i = I(x, y);
      const float c[3][3] = {{float(F.r), float(B.r), float(i.r)}, {float(F.g), float(B.g), float(i.g)},
                             {float(F.b), float(B.b), float(i.b)}};
      for (auto& ch : c) {
        const float e = std::fabs(a * ch[0] + (1 - a) * ch[1] - ch[2]);
        worst = std::max(worst, int(std::ceil(e - 1e-3f)));
        ASSERT_LE(e, 1.0f + 1e-3f) << "at (" << x << "," << y << ") alpha " << a;
      }
      ++checked;
    }
  EXPECT_EQ(checked, I.width() * I.height());
  // With colour noise off, the measured colour image is that noise-free I.
  EXPECT_EQ(std::memcmp(f.frame.color.data(), I.data(), I.bytes()), 0);
}

TEST(Composite, InMemoryImagesComposeAndCastShadowsRight) {
  const int W = 160, H = 120;
  CompositeInputs in;
  in.background.color = Image<Rgb8>(W, H, Rgb8{90, 120, 150});
  in.background.depth = Image<std::uint16_t>(W, H, std::uint16_t(2500));
  in.intrinsics = {145, 145, (W - 1) / 2.f, (H - 1) / 2.f};
  in.foreground = Image<Rgb8>(40, 40, Rgb8{240, 30, 20});
  in.alpha = Image<float>(40, 40, 0.f);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      in.alpha(x, y) = std::clamp(float(15.5 - std::hypot(x - 19.5, y - 19.5)), 0.f, 1.f);
  GenOptions o;
  o.frames = 3;
  // Noise and misregistration off: the shadow's width is then pure geometry.
  o.params = {{"depth", "1.25"}, {"relief", "0"}, {"colour_noise", "0"}, {"scale", "0.5"},
              {"noise", "0"}, {"misregistration", "0"}};
  auto g = make_composite(std::move(in), o);
  SynthFrame f;
  g->render(1, f, {true, true, false});
  int frac = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = f.gt.alpha(x, y);
      frac += a > 0 && a < 1;
      const Rgb8 F = f.gt.foreground(x, y), B = f.background(x, y), I = f.frame.color(x, y);
      EXPECT_LE(std::fabs(a * F.r + (1 - a) * B.r - I.r), 1.001f);
      EXPECT_LE(std::fabs(a * F.b + (1 - a) * B.b - I.b), 1.001f);
    }
  EXPECT_GT(frac, 20);
  // Shadow right of the relief: f b (1/1.25 - 1/2.5) = 145 * 0.075 * 0.4 = 4.35 px.
  const int y = int(f.pose["centre_px"][1].get<double>());
  int last = -1;
  for (int x = 0; x < W; ++x)
    if (f.gt.alpha(x, y) >= 0.5f) last = x;
  ASSERT_GT(last, 0);
  int run = 0;
  while (f.gt.nmd_label(last + 1 + run, y) == kNmdShadow) ++run;
  EXPECT_NEAR(run, 145 * 0.075 * (1 / 1.25 - 1 / 2.5), 1.0);
}

TEST(Determinism, SameSeedIsByteIdenticalAcrossThreadCounts) {
  GenOptions o;
  o.width = 160;
  o.height = 120;
  o.frames = 80;
  o.seed = 11;
  o.params = {{"background_frames", "10"}};
  auto render = [&](std::uint64_t seed, int threads) {
    omp_set_num_threads(threads);
    o.seed = seed;
    auto g = make_generator("actor-1", o);
    SynthFrame f;
    g->render(70, f);
    return f;
  };
  const int saved = omp_get_max_threads();
  const SynthFrame a = render(11, 1), b = render(11, 2), c = render(12, 2);
  omp_set_num_threads(saved);
  EXPECT_EQ(std::memcmp(a.frame.depth.data(), b.frame.depth.data(), a.frame.depth.bytes()), 0);
  EXPECT_EQ(std::memcmp(a.frame.color.data(), b.frame.color.data(), a.frame.color.bytes()), 0);
  EXPECT_EQ(std::memcmp(a.gt.alpha.data(), b.gt.alpha.data(), a.gt.alpha.bytes()), 0);
  EXPECT_EQ(std::memcmp(a.gt.nmd_label.data(), b.gt.nmd_label.data(), a.gt.nmd_label.bytes()), 0);
  EXPECT_NE(std::memcmp(a.frame.depth.data(), c.frame.depth.data(), a.frame.depth.bytes()), 0);
  EXPECT_NE(std::memcmp(a.frame.color.data(), c.frame.color.data(), a.frame.color.bytes()), 0);
}

TEST(Parameters, BadValuesAreUsageErrors) {
  GenOptions o;
  o.width = 64;
  o.height = 48;
  EXPECT_THROW(make_generator("no-such-scene", o), UsageError);
  o.params = {{"distance", "-1"}};
  EXPECT_THROW(make_generator("wall", o), UsageError);
  o.params = {{"no_such_param", "1"}};
  EXPECT_THROW(make_generator("wall", o), UsageError);
  o.params = {{"distance", "abc"}};
  EXPECT_THROW(make_generator("wall", o), UsageError);
  o.params = {};
  o.frames = -3;
  EXPECT_THROW(make_generator("wall", o), UsageError);
}

TEST(NmdLabels, RangeGrazingAndMaterial) {
  // A wall beyond 4.5 m is out of range; turned by 85 degrees it is grazing.
  const auto far = render_one("wall", {{"distance", "4.9"}}, 64, 48);
  for (std::size_t i = 0; i < far.gt.nmd_label.size(); ++i)
    ASSERT_EQ(far.gt.nmd_label.data()[i], kNmdOutOfRange);
  // Turned by 70 degrees, the incidence angle crosses 80 degrees inside the image: pixels are
  // labelled grazing exactly where the angle (computed here from the plane) exceeds 80.
  const int W = 160, H = 120;
  const auto graze = render_one("wall", {{"distance", "2"}, {"yaw", "70"}, {"noise", "0"},
                                         {"misregistration", "0"}}, W, H);
  const double fpx = 580.0 * W / 640, yaw = 70 * M_PI / 180;
  int g = 0, wrong = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double z = graze.gt.depth(x, y);
      if (z < 0.5 || z > 4.5) continue;
      const double dx = (x - (W - 1) / 2.0) / fpx, dy = (y - (H - 1) / 2.0) / fpx;
      const double c = std::fabs(std::sin(yaw) * dx - std::cos(yaw)) / std::sqrt(dx * dx + dy * dy + 1);
      const double theta = std::acos(c) * 180 / M_PI;
      if (std::fabs(theta - 80) < 0.3) continue;
      const bool grazing = graze.gt.nmd_label(x, y) == kNmdGrazing;
      g += grazing;
      wrong += grazing != (theta > 80);
    }
  EXPECT_GT(g, 100);
  EXPECT_EQ(wrong, 0);
  // The room's monitor is a no-depth material.
  const auto room = render_one("room", {}, 160, 120);
  int m = 0;
  for (std::size_t i = 0; i < room.gt.nmd_label.size(); ++i) m += room.gt.nmd_label.data()[i] == kNmdMaterial;
  EXPECT_GT(m, 20);
}

}  // namespace
