// Stage 2: shadow detection and hole filling on every device, against the analytic box scene,
// naive double-precision references written here, and the CPU backend (byte-exact).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "device_test.h"
#include "matting/preprocess.h"
#include "scenes.h"

using namespace t3d;
using matting::Preprocessor;
using matting::PreprocessOptions;
using matting::ShadowGeometry;

namespace {

ShadowGeometry geometry(const test::BoxScene& s) { return {s.fx, s.baseline, s.depth_scale}; }

struct Out {
  Image<std::uint16_t> filled;
  Image<std::uint8_t> cls;
};


// model (nullptr: none): a depth mixture of `nmixtures` Gaussians per pixel, uploaded to d.
Out run(const Preprocessor& p, const Frame* prev, const Frame& cur, const Frame* next,
        const ShadowGeometry& g, Device d, const Image<Gauss1>* model = nullptr, int nmixtures = 1) {
  auto up = [d](const Frame* f) {
    Frame o;
    if (!f) return o;
    o.color = f->color.to(d);
    o.depth = f->depth.to(d);
    return o;
  };
  Frame a = up(prev), b = up(&cur), c = up(next);
  Out o;
  const Image<Gauss1> m = model ? model->to(d) : Image<Gauss1>();
  const matting::DepthBackground bg{model ? &m : nullptr, nmixtures};
  p.process(prev ? &a : nullptr, b, next ? &c : nullptr, g, o.filled, o.cls, bg);
  o.filled = o.filled.to(Device::CPU);
  o.cls = o.cls.to(Device::CPU);
  return o;
}

}  // namespace

class PreprocessTest : public test::DeviceTest {};

TEST_P(PreprocessTest, BoxShadowIsShadowAndTakesTheWallDepth) {
  const test::BoxScene s;
  ASSERT_GT(s.shadow_width(), 10.0);  // the scene must exercise a real shadow
  const Frame prev = s.frame(0, true), cur = s.frame(1, true), next = s.frame(2, true);
  const auto o = run(Preprocessor{}, &prev, cur, &next, geometry(s), device());
  const auto wall = std::uint16_t(std::lround(s.z_wall * s.depth_scale));
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool sh = y >= s.box_y0 && y < s.box_y1 && x >= s.box_x1 && x < s.box_x1 + s.shadow_px();
      ASSERT_EQ(o.cls(x, y), sh ? kClassShadow : kClassValid) << x << "," << y;
      ASSERT_EQ(o.filled(x, y), sh ? wall : cur.depth(x, y)) << x << "," << y;
    }
}

TEST_P(PreprocessTest, RunsFarFromTheModelAndRunsWithoutAnEdgeAreNoise) {
  test::BoxScene s;
  s.shadow = false;
  Frame f = s.frame(0, true);
  const int w = int(s.shadow_width());
  const int y1 = 40, y2 = 50, y3 = 60;
  for (int x = s.box_x1; x < s.box_x1 + w + 8; ++x) f.depth(x, y1) = 0;  // 8 px too long
  for (int x = s.box_x1; x < s.box_x1 + w - 8; ++x) f.depth(x, y2) = 0;  // 8 px too short
  for (int x = s.box_x1; x < s.box_x1 + w + 6; ++x) f.depth(x, y3) = 0;  // 6 px long: shadow
  for (int x = 0; x < 5; ++x) f.depth(x, 20) = 0;                         // starts at column 0
  for (int x = 120; x < 123; ++x) f.depth(x, 100) = 0;                    // hole in the flat wall
  const auto o = run(Preprocessor{}, nullptr, f, nullptr, geometry(s), device());
  EXPECT_EQ(o.cls(s.box_x1, y1), kClassNoise);
  EXPECT_EQ(o.cls(s.box_x1, y2), kClassNoise);
  EXPECT_EQ(o.cls(s.box_x1, y3), kClassShadow);
  EXPECT_EQ(o.cls(0, 20), kClassNoise);
  // No occluder (theoretical width 0 < min_shadow_width_px): noise, not shadow.
  EXPECT_EQ(o.cls(121, 100), kClassNoise);
  // Every NMD pixel is filled: constant wall colour and depth around -> the wall's depth.
  const auto wall = std::uint16_t(std::lround(s.z_wall * s.depth_scale));
  EXPECT_EQ(o.filled(2, 20), wall);
  EXPECT_EQ(o.filled(121, 100), wall);
  for (std::size_t i = 0; i < o.filled.size(); ++i) ASSERT_NE(o.filled.data()[i], 0);
}

// Edge jitter (lateral noise, misregistration) moves single pixels into a shadow. The sensor
// geometry is the oracle: every NMD pixel right of the box within its theoretical shadow width
// is a shadow, whatever stray valid pixel splits or ends the run.
TEST_P(PreprocessTest, ShadowSplitOrEndedByAStrayPixelIsShadowWithEdgeSearch) {
  test::BoxScene s;
  s.z_box = 2.5f;  // a 2.9 px shadow, as a person 0.5-1 m before a wall leaves at 2.5 m
  ASSERT_EQ(s.shadow_px(), 3);
  Frame f = s.frame(0, true);
  const auto wall = std::uint16_t(std::lround(s.z_wall * s.depth_scale));
  const auto box = std::uint16_t(std::lround(s.z_box * s.depth_scale));
  const int x1 = s.box_x1, y_split = 40, y_end = 50;
  f.depth(x1 + 1, y_split) = wall;  // [box][0][wall][0][wall]: a wall pixel jittered in
  f.depth(x1 + 2, y_end) = box;     // [box][0][0][box][wall]: a box pixel jittered to its end
  for (int search : {0, 1, 2}) {
    PreprocessOptions opt;
    opt.edge_search_px = search;
    opt.vertical_vote = false;  // the scanline rule alone (the vote: next test)
    const auto o = run(Preprocessor{opt}, nullptr, f, nullptr, geometry(s), device());
    const char* msg = "edge_search_px ";
    // First part of the split shadow: Yu's neighbours are box and wall already.
    EXPECT_EQ(o.cls(x1, y_split), kClassShadow) << msg << search;
    // Second part: its left neighbour is the stray wall pixel (width 0); the box is 2 px
    // beyond it (one NMD pixel between), so it is found from a search of 2 px on.
    EXPECT_EQ(o.cls(x1 + 2, y_split), search >= 2 ? kClassShadow : kClassNoise) << msg << search;
    // The run ends at the stray box pixel (width 0); the wall is 1 px beyond it.
    for (int x : {x1, x1 + 1})
      EXPECT_EQ(o.cls(x, y_end), search >= 1 ? kClassShadow : kClassNoise) << msg << search;
    // Untouched rows: the plain shadow under every setting.
    for (int x = x1; x < x1 + 3; ++x) EXPECT_EQ(o.cls(x, 70), kClassShadow) << msg << search;
  }
}

// The vertical vote against the scene's construction: a run whose scanline test disagrees with
// the runs of both neighbouring rows takes their class; without neighbouring NMD it keeps its own.
TEST_P(PreprocessTest, VerticalVoteGivesAnIsolatedRunItsNeighboursClass) {
  test::BoxScene s;
  s.z_box = 2.5f;  // 2.9 px shadow
  Frame f = s.frame(0, true);
  const auto wall = std::uint16_t(std::lround(s.z_wall * s.depth_scale));
  const auto box = std::uint16_t(std::lround(s.z_box * s.depth_scale));
  const int x1 = s.box_x1, y_split = 40;
  f.depth(x1 + 1, y_split) = wall;  // split shadow: second part is noise for Yu (search 0)
  // A pole of box depth at x = 120, rows 100..104, with NMD runs right of it: 12 px (noise:
  // |12 - 2.9| > 7) in rows 100, 101, 103, 104, 3 px (shadow for Yu) in row 102.
  for (int y = 100; y <= 104; ++y) {
    f.depth(120, y) = box;
    const int len = y == 102 ? 3 : 12;
    for (int x = 121; x < 121 + len; ++x) f.depth(x, y) = 0;
  }
  // An isolated 2 px hole on the flat wall (noise: no occluder), no NMD above or below.
  f.depth(140, 20) = f.depth(141, 20) = 0;
  for (bool vote : {false, true}) {
    PreprocessOptions opt;
    opt.edge_search_px = 0;
    opt.vertical_vote = vote;
    const auto o = run(Preprocessor{opt}, nullptr, f, nullptr, geometry(s), device());
    EXPECT_EQ(o.cls(x1 + 2, y_split), vote ? kClassShadow : kClassNoise) << "vote " << vote;
    EXPECT_EQ(o.cls(x1, y_split), kClassShadow) << "vote " << vote;
    for (int x = 121; x < 124; ++x)
      EXPECT_EQ(o.cls(x, 102), vote ? kClassNoise : kClassShadow) << "vote " << vote << " x " << x;
    for (int y : {100, 101, 103, 104}) EXPECT_EQ(o.cls(125, y), kClassNoise) << "vote " << vote;
    EXPECT_EQ(o.cls(140, 20), kClassNoise) << "vote " << vote;
    for (int x = x1; x < x1 + 3; ++x) EXPECT_EQ(o.cls(x, 70), kClassShadow) << "vote " << vote;
  }
}

// Split option: of a shadow run longer than the model, only the rightmost round(width + margin)
// pixels stay shadow (the left ones: the occluder's own edge NMD, noise).
TEST_P(PreprocessTest, SplitMarginKeepsTheRightmostModelWidthAsShadow) {
  test::BoxScene s;
  s.z_box = 2.5f;  // 2.9 px shadow
  Frame f = s.frame(0, true);
  const int x1 = s.box_x1, y = 60;
  for (int x = x1 - 3; x < x1; ++x) f.depth(x, y) = 0;  // run of 3 + 3 px: |6 - 2.9| < 7
  for (int margin : {-1, 0, 1}) {
    PreprocessOptions opt;
    opt.split_margin_px = margin;
    opt.vertical_vote = false;
    const auto o = run(Preprocessor{opt}, nullptr, f, nullptr, geometry(s), device());
    const int keep = margin < 0 ? 6 : int(std::lround(s.shadow_width() + margin));
    for (int x = x1 - 3; x < x1 + 3; ++x)
      EXPECT_EQ(o.cls(x, y), x >= x1 + 3 - keep ? kClassShadow : kClassNoise)
          << "margin " << margin << " x " << x;
  }
}

TEST_P(PreprocessTest, EdgeSearchFindsNoOccluderOnAFlatWall) {
  test::BoxScene s;
  s.shadow = false;
  Frame f = s.frame(0, false);
  // Holes of 1..5 px separated by single valid pixels: no depth step anywhere, so noise.
  for (int x = 20, len = 1; x + len < s.width && len <= 5; x += len + 1, ++len)
    for (int i = 0; i < len; ++i) f.depth(x + i, 70) = 0;
  PreprocessOptions opt;
  opt.edge_search_px = 8;
  const auto o = run(Preprocessor{opt}, nullptr, f, nullptr, geometry(s), device());
  for (int x = 0; x < s.width; ++x)
    ASSERT_EQ(o.cls(x, 70), f.depth(x, 70) ? kClassValid : kClassNoise) << x;
}

TEST_P(PreprocessTest, ShadowFillIsTheTemporalGaussianOfTrimmedMeans) {
  test::BoxScene s;
  s.width = 120;
  // Three frames with different, known pixels right of the shadow on row 50.
  std::vector<Frame> f;
  const int vals[3][9] = {{2990, 3004, 2400, 3010, 2996, 3100, 3000, 2950, 3333},
                          {3000, 3006, 3002, 9000, 2998, 3001, 1000, 2997, 4444},
                          {3020, 3024, 3018, 3022, 3016, 3030, 3010, 3026, 5555}};
  for (int t = 0; t < 3; ++t) {
    f.push_back(s.frame(t, true));
    const int x0 = s.box_x1 + s.shadow_px();
    for (int i = 0; i < 9; ++i) f[t].depth(x0 + i, 50) = std::uint16_t(vals[t][i]);
  }
  const PreprocessOptions opt;
  const auto o = run(Preprocessor{opt}, &f[0], f[1], &f[2], geometry(s), device());
  // Reference: trimmed mean of the first 8 of each frame (9th ignored), Gaussian sigma 1 frame.
  double acc = 0, wsum = 0;
  for (int t = 0; t < 3; ++t) {
    std::vector<double> v(vals[t], vals[t] + 8);
    std::sort(v.begin(), v.end());
    double m = 0;
    for (int i = 1; i < 7; ++i) m += v[i];
    m /= 6;
    const double w = std::exp(-double((t - 1) * (t - 1)) / 2.0);
    acc += w * m;
    wsum += w;
  }
  const double expected = acc / wsum;
  for (int x = s.box_x1; x < s.box_x1 + s.shadow_px(); ++x) {
    ASSERT_EQ(o.cls(x, 50), kClassShadow);
    ASSERT_NEAR(o.filled(x, 50), expected, 0.5 + 1e-3) << x;
  }
}

// temporal_range_steps (ours): where the occluder moved into the pixels right of the shadow in
// frame t+1, that frame's trimmed mean (the occluder's depth, 1 m nearer) stays out of the
// average; with 0 (the thesis' rule) all three frames enter. References computed here.
TEST_P(PreprocessTest, ShadowFillLeavesOutANeighbourFrameOfAnotherSurface) {
  test::BoxScene s;
  s.width = 120;
  std::vector<Frame> f;
  const int wall[2][8] = {{2990, 3004, 2400, 3010, 2996, 3100, 3000, 2950},
                          {3000, 3006, 3002, 9000, 2998, 3001, 1000, 2997}};
  for (int t = 0; t < 3; ++t) {
    f.push_back(s.frame(t, true));
    const int x0 = s.box_x1 + s.shadow_px();
    for (int i = 0; i < 8; ++i) f[t].depth(x0 + i, 50) = std::uint16_t(t < 2 ? wall[t][i] : 2000 + i);
  }
  const auto trimmed = [](const std::vector<double>& in) {
    std::vector<double> v = in;
    std::sort(v.begin(), v.end());
    double m = 0;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) m += v[i];
    return m / double(v.size() - 2);
  };
  const double m0 = trimmed({wall[0], wall[0] + 8}), m1 = trimmed({wall[1], wall[1] + 8});
  const double m2 = trimmed({2000, 2001, 2002, 2003, 2004, 2005, 2006, 2007});
  const double w = std::exp(-0.5);  // sigma 1 frame, frames t-1 and t+1
  // Disparity of the three values in steps (1/8 px): frames t-1 and t agree, t+1 does not.
  const double c = s.fx * s.baseline * 8.0 * s.depth_scale;
  ASSERT_LT(std::abs(c / m0 - c / m1), 2.0);
  ASSERT_GT(std::abs(c / m2 - c / m1), 2.0);
  for (const float steps : {2.f, 0.f}) {
    PreprocessOptions opt;
    opt.temporal_range_steps = steps;
    const auto o = run(Preprocessor{opt}, &f[0], f[1], &f[2], geometry(s), device());
    const double expected = steps > 0 ? (w * m0 + m1) / (w + 1) : (w * m0 + m1 + w * m2) / (2 * w + 1);
    for (int x = s.box_x1; x < s.box_x1 + s.shadow_px(); ++x) {
      ASSERT_EQ(o.cls(x, 50), kClassShadow);
      ASSERT_NEAR(o.filled(x, 50), expected, 0.5 + 1e-3) << "steps " << steps << " x " << x;
    }
  }
}

TEST_P(PreprocessTest, NoiseFillIsTheJointBilateralOfThreeFrames) {
  // Random valid depths and colours, a 3x3 noise hole; reference in double precision.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> z(2000, 2600), c(0, 255);
  test::BoxScene s;
  s.width = 40;
  s.height = 30;
  std::vector<Frame> f;
  for (int t = 0; t < 3; ++t) {
    Frame fr = s.frame(t, false);
    for (std::size_t i = 0; i < fr.depth.size(); ++i) {
      fr.depth.data()[i] = std::uint16_t(z(rng));
      fr.color.data()[i] = {std::uint8_t(c(rng)), std::uint8_t(c(rng)), std::uint8_t(c(rng))};
    }
    f.push_back(std::move(fr));
  }
  for (int y = 14; y < 17; ++y) {
    for (int x = 19; x < 22; ++x) f[1].depth(x, y) = 0;
    // Left farther than right within the shadow test's edge search (2 px): no occluder, so
    // a noise run.
    for (int x = 16; x <= 18; ++x) f[1].depth(x, y) = 2600;
    for (int x = 22; x <= 24; ++x) f[1].depth(x, y) = 2000;
  }
  f[0].depth(20, 15) = 0;  // invalid pixels of the neighbours are skipped too
  PreprocessOptions opt;
  opt.bilateral_radius = 3;
  opt.bilateral_sigma_space = 2.f;
  opt.bilateral_sigma_color = 30.f;
  const auto o = run(Preprocessor{opt}, &f[0], f[1], &f[2], geometry(s), device());
  for (int y = 14; y < 17; ++y)
    for (int x = 19; x < 22; ++x) {
      ASSERT_EQ(o.cls(x, y), kClassNoise);
      const Rgb8 c0 = f[1].color(x, y);
      double acc = 0, wsum = 0;
      for (int t = 0; t < 3; ++t)
        for (int dy = -3; dy <= 3; ++dy)
          for (int dx = -3; dx <= 3; ++dx) {
            const std::uint16_t d = f[t].depth(x + dx, y + dy);
            if (d == 0) continue;
            const Rgb8 q = f[t].color(x + dx, y + dy);
            const double dr = q.r - c0.r, dg = q.g - c0.g, db = q.b - c0.b;
            const double w = std::exp(-(dx * dx + dy * dy + (t - 1) * (t - 1)) / 8.0) *
                             std::exp(-(dr * dr + dg * dg + db * db) / 1800.0);
            acc += w * d;
            wsum += w;
          }
      ASSERT_NEAR(o.filled(x, y), acc / wsum, 0.5 + 1e-2) << x << "," << y;
    }
}

// The background rule against the sensor geometry: the wall (3.6 m) seen through a gap between
// a torso and an arm (both 2.45 m) lies in the torso's shadow over fb (1/2.45 - 1/3.6) = 5.67
// px, so a gap of up to 6.67 px that measures nothing is that shadow, whatever the arm's depth
// right of it says (Yu's width from the arm: 0 px). Rows of 8 px, 2 px and a 6 px gap without a
// background model stay noise.
TEST_P(PreprocessTest, BackgroundRuleMakesAGapInShadowAShadowOnTheWall) {
  const ShadowGeometry g{580.f, 0.075f, 1000.f};
  const int W = 96, H = 32, x0 = 40;
  const auto near = std::uint16_t(2450), wall = std::uint16_t(3600);
  ASSERT_NEAR(g.fx * g.baseline_m * (1 / 2.45 - 1 / 3.6), 5.67, 0.01);
  Frame f;
  f.color = Image<Rgb8>(W, H, Device::CPU);
  f.depth = Image<std::uint16_t>(W, H, Device::CPU);
  Image<Gauss1> model(W, H, Device::CPU);
  const int gap[4] = {6, 8, 2, 6};  // rows 0-7, 8-15, 16-23, 24-31
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      f.color(x, y) = {90, 90, 90};
      f.depth(x, y) = x >= x0 && x < x0 + gap[y / 8] ? 0 : near;
      const bool known = y < 24;  // rows 24-31: no background Gaussian yet (weight 0)
      model(x, y) = Gauss1{1.f, known ? 1.f : 0.f, known ? g.disparity()(wall) : 0.f, 4.f};
    }
  PreprocessOptions opt;
  opt.vertical_vote = false;  // the scanline rule alone
  const auto o = run(Preprocessor{opt}, nullptr, f, nullptr, g, device(), &model);
  for (int y = 0; y < H; ++y) {
    const bool shadow = y < 8;
    for (int x = x0; x < x0 + gap[y / 8]; ++x) {
      ASSERT_EQ(o.cls(x, y), shadow ? kClassShadow : kClassNoise) << x << "," << y;
      if (shadow) {
        ASSERT_NEAR(o.filled(x, y), wall, 1) << x << "," << y;  // the wall's depth
      }
    }
  }
  // Yu's rule alone: without the model, or with the rule off, the gap is noise.
  opt.background_shadow_min_px = 0;
  const auto off = run(Preprocessor{opt}, nullptr, f, nullptr, g, device(), &model);
  const auto none = run(Preprocessor{}, nullptr, f, nullptr, g, device());
  for (int x = x0; x < x0 + 6; ++x) {
    EXPECT_EQ(off.cls(x, 3), kClassNoise);
    EXPECT_EQ(none.cls(x, 3), kClassNoise);
  }
}

TEST_P(PreprocessTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> z(500, 4500), c(0, 255), hole(0, 7), run_len(1, 25);
  test::BoxScene s;
  s.width = 97;
  s.height = 53;
  std::vector<Frame> f;
  for (int t = 0; t < 3; ++t) {
    Frame fr = s.frame(t, false);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        fr.depth(x, y) = std::uint16_t(z(rng));
        fr.color(x, y) = {std::uint8_t(c(rng)), std::uint8_t(c(rng)), std::uint8_t(c(rng))};
      }
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x)
        if (hole(rng) == 0)
          for (int k = run_len(rng); k > 0 && x < s.width; --k, ++x) fr.depth(x, y) = 0;
    f.push_back(std::move(fr));
  }
  // A random depth model of 2 Gaussians per pixel (some without weight) for the background rule.
  std::uniform_real_distribution<float> disp(10.f, 700.f);
  Image<Gauss1> model(2 * s.width, s.height, Device::CPU);
  for (std::size_t i = 0; i < model.size(); ++i)
    model.data()[i] = Gauss1{1.f, hole(rng) < 6 ? 0.5f : 0.f, disp(rng), 4.f};
  const Preprocessor p;
  const Image<Gauss1>* models[2] = {nullptr, &model};
  for (const Image<Gauss1>* m : models) {
    const auto ref = run(p, &f[0], f[1], &f[2], geometry(s), Device::CPU, m, 2);
    const auto got = run(p, &f[0], f[1], &f[2], geometry(s), device(), m, 2);
    int shadows = 0, noise = 0;
    for (std::size_t i = 0; i < ref.cls.size(); ++i) {
      ASSERT_EQ(got.cls.data()[i], ref.cls.data()[i]) << i;
      ASSERT_EQ(got.filled.data()[i], ref.filled.data()[i]) << i;
      shadows += ref.cls.data()[i] == kClassShadow;
      noise += ref.cls.data()[i] == kClassNoise;
    }
    EXPECT_GT(shadows, 0);
    EXPECT_GT(noise, 0);
  }
  // The rule must have changed some classes, or the second pass tested nothing new.
  const auto plain = run(p, &f[0], f[1], &f[2], geometry(s), Device::CPU);
  const auto with_model = run(p, &f[0], f[1], &f[2], geometry(s), Device::CPU, &model, 2);
  int changed = 0;
  for (std::size_t i = 0; i < plain.cls.size(); ++i) changed += plain.cls.data()[i] != with_model.cls.data()[i];
  EXPECT_GT(changed, 0);
}

T3D_INSTANTIATE_DEVICE_TEST(PreprocessTest);
