// Stage 3: boundary map, fusion, morphology and trimap on every device, against geometric
// properties of rectangles and brute-force references written here, and the CPU backend.
#include <algorithm>
#include <cstdlib>
#include <random>
#include <utility>

#include "device_test.h"
#include "kernels/foreground/foreground.h"
#include "matting/trimap.h"

using namespace t3d;
using matting::TrimapGenerator;
using matting::TrimapOptions;

namespace {

Image<std::uint8_t> rect(int w, int h, int x0, int y0, int x1, int y1) {  // [x0,x1] x [y0,y1]
  Image<std::uint8_t> m(w, h, std::uint8_t(0));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) m(x, y) = 255;
  return m;
}

// L1 distance from (x, y) to the nearest pixel with value `v` (brute force; large if none).
int l1_to(const Image<std::uint8_t>& m, int x, int y, bool v) {
  int best = 1 << 20;
  for (int yy = 0; yy < m.height(); ++yy)
    for (int xx = 0; xx < m.width(); ++xx)
      if ((m(xx, yy) != 0) == v) best = std::min(best, std::abs(xx - x) + std::abs(yy - y));
  return best;
}

// Reference for the depth interior (radius 1): (x, y) and its 3x3-cross neighbours are depth-mask
// pixels with measured depth; pixels on the image border are left out (the masks here stay off it).
bool measured_interior(const Image<std::uint8_t>& d, const Image<std::uint8_t>& nmd, int x, int y) {
  auto measured = [&](int xx, int yy) { return d(xx, yy) != 0 && nmd(xx, yy) == kClassValid; };
  return x > 0 && y > 0 && x + 1 < d.width() && y + 1 < d.height() && measured(x, y) &&
         measured(x - 1, y) && measured(x + 1, y) && measured(x, y - 1) && measured(x, y + 1);
}

// Reference for the adaptive fusion's "near a boundary" given the boundary map: a boundary pixel
// within the 7x7 window at distance < 5.
bool near_boundary(const Image<std::uint8_t>& b, int x, int y) {
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx >= 0 && yy >= 0 && xx < b.width() && yy < b.height() && b(xx, yy) && dx * dx + dy * dy < 25)
        return true;
    }
  return false;
}

// Reference for the adaptive fusion's "near a boundary" on a depth mask that is the rectangle
// [x0,x1] x [y0,y1]: an outline pixel of it within the 7x7 window at distance < 5.
bool near_rect_outline(const Image<std::uint8_t>& d, int x0, int y0, int x1, int y1, int x, int y) {
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= d.width() || yy >= d.height() || !d(xx, yy)) continue;
      if ((xx == x0 || xx == x1 || yy == y0 || yy == y1) && dx * dx + dy * dy < 25) return true;
    }
  return false;
}

}  // namespace

class TrimapTest : public test::DeviceTest {};

TEST_P(TrimapTest, BoundaryOfARectangleIsItsOutline) {
  const auto m = rect(40, 30, 8, 6, 30, 22);
  Image<std::uint8_t> b(40, 30, device());
  const auto dm = on_device(m);
  mask_boundary(dm.view(), b.view(), 4, BoundaryKernel::Symmetric, device());
  const auto hb = b.to(Device::CPU);
  const int wts[5] = {-1, -1, 6, -1, -1};
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      // Reference: the definition, by explicit 5-vectors (the rectangle is far from the border).
      bool ref = false;
      for (auto& dir : dirs) {
        int dot = 0;
        for (int i = -2; i <= 2; ++i) dot += wts[i + 2] * (m(x + i * dir[0], y + i * dir[1]) ? 1 : 0);
        ref = ref || dot == 4;
      }
      ASSERT_EQ(hb(x, y) != 0, ref) << x << "," << y;
      // Geometry: away from the corners the boundary is exactly the 1-px outline.
      const bool near_corner = (std::abs(x - 8) < 3 || std::abs(x - 30) < 3) &&
                               (std::abs(y - 6) < 3 || std::abs(y - 22) < 3);
      if (!near_corner) {
        const bool outline = m(x, y) && (x == 8 || x == 30 || y == 6 || y == 22);
        ASSERT_EQ(hb(x, y) != 0, outline) << x << "," << y;
      }
    }
}

TEST_P(TrimapTest, ThesisKernelMarksTheEndsOfRunsAfterTwoBackgroundPixels) {
  // The thesis' reading ([1,1,6,-1,-1] in {4, 8}): boundary exactly where some direction's
  // 5-vector is [B,B,F,F,F] or [F,F,F,B,B] (the thesis' two patterns, matched literally here),
  // on random masks; and still the 1-px outline of a rectangle away from its corners.
  std::mt19937 rng(5);
  std::bernoulli_distribution on(0.55);
  Image<std::uint8_t> m(45, 33, std::uint8_t(0));
  for (int y = 3; y < 30; ++y)
    for (int x = 3; x < 42; ++x) m(x, y) = on(rng) ? 255 : 0;
  const auto r = rect(45, 33, 6, 5, 38, 27);
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  const Image<std::uint8_t>* masks[] = {&m, &r};
  for (const Image<std::uint8_t>* mm : masks) {
    Image<std::uint8_t> b(45, 33, device());
    const auto dm = on_device(*mm);
    mask_boundary(dm.view(), b.view(), 4, BoundaryKernel::Thesis, device());
    const auto hb = b.to(Device::CPU);
    int marked = 0;
    for (int y = 0; y < 33; ++y)
      for (int x = 0; x < 45; ++x) {
        bool ref = false;
        for (auto& dir : dirs) {
          bool v[5];
          for (int i = -2; i <= 2; ++i) {  // clamped to the image, as the kernel reads it
            const int xx = std::clamp(x + i * dir[0], 0, 44), yy = std::clamp(y + i * dir[1], 0, 32);
            v[i + 2] = (*mm)(xx, yy) != 0;
          }
          ref = ref || (!v[0] && !v[1] && v[2] && v[3] && v[4]) || (v[0] && v[1] && v[2] && !v[3] && !v[4]);
        }
        ASSERT_EQ(hb(x, y) != 0, ref) << x << "," << y;
        marked += ref;
        if (mm == &r) {
          const bool near_corner = (std::abs(x - 6) < 3 || std::abs(x - 38) < 3) &&
                                   (std::abs(y - 5) < 3 || std::abs(y - 27) < 3);
          if (!near_corner) {
            ASSERT_EQ(hb(x, y) != 0, r(x, y) && (x == 6 || x == 38 || y == 5 || y == 27)) << x << "," << y;
          }
        }
      }
    EXPECT_GT(marked, 50);  // the random mask has many such run ends
  }
}

TEST_P(TrimapTest, ThinKernelAddsRunsOfOneOrTwoPixelsToTheSymmetricOnes) {
  // Thin ([-1,-1,6,-1,-1] >= 4): boundary exactly where, in some direction, the centre is
  // foreground and at least two of the four others are background (clamped reads), on random
  // masks; it contains the symmetric kernel's boundary; isolated pixels and lines 1-2 px wide
  // are boundary throughout, the inside of a wider region is not.
  std::mt19937 rng(7);
  std::bernoulli_distribution on(0.6);
  const int W = 47, H = 35;
  Image<std::uint8_t> m(W, H, std::uint8_t(0));
  for (int y = 3; y < 20; ++y)
    for (int x = 3; x < 44; ++x) m(x, y) = on(rng) ? 255 : 0;
  m(6, 27) = 255;                                              // isolated pixel
  for (int x = 12; x < 24; ++x) m(x, 26) = 255;                // 1-px line
  for (int y = 22; y < 33; ++y) m(30, y) = m(31, y) = 255;     // 2-px line
  for (int y = 22; y < 33; ++y)
    for (int x = 36; x < 44; ++x) m(x, y) = 255;               // 8x11 block
  const auto dm = on_device(m);
  Image<std::uint8_t> thin(W, H, device()), sym(W, H, device());
  mask_boundary(dm.view(), thin.view(), 4, BoundaryKernel::Thin, device());
  mask_boundary(dm.view(), sym.view(), 4, BoundaryKernel::Symmetric, device());
  const auto ht = thin.to(Device::CPU), hs = sym.to(Device::CPU);
  const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  int only_thin = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      bool ref = false;
      for (auto& dir : dirs) {
        int background = 0;
        for (int i : {-2, -1, 1, 2}) {
          const int xx = std::clamp(x + i * dir[0], 0, W - 1), yy = std::clamp(y + i * dir[1], 0, H - 1);
          background += m(xx, yy) == 0;
        }
        ref = ref || (m(x, y) != 0 && background >= 2);
      }
      ASSERT_EQ(ht(x, y) != 0, ref) << x << "," << y;
      if (hs(x, y)) { ASSERT_TRUE(ht(x, y)) << x << "," << y; }
      only_thin += ht(x, y) && !hs(x, y);
    }
  EXPECT_GT(only_thin, 20);
  EXPECT_TRUE(ht(6, 27) && !hs(6, 27));
  for (int x = 12; x < 24; ++x) ASSERT_TRUE(ht(x, 26)) << x;
  for (int y = 22; y < 33; ++y) ASSERT_TRUE(ht(30, y) && ht(31, y)) << y;
  for (int y = 25; y < 30; ++y)
    for (int x = 39; x < 41; ++x) ASSERT_FALSE(ht(x, y)) << x << "," << y;  // 3 px inside the block
}

TEST_P(TrimapTest, ThinKernelLetsTheColourMaskRejectDepthSpeckle) {
  // Depth: a person (rectangle) plus speckle far from it, as at a background depth edge: single
  // pixels, a 1-px and a 2-px line; colour: the person only. With the default (thin) kernel the
  // speckle takes the colour mask and the fused mask is the person; the symmetric kernel keeps most
  // of it.
  const int W = 64, H = 48;
  const auto c = rect(W, H, 10, 8, 30, 40);
  auto d = c.clone();
  for (auto [x, y] : {std::pair<int, int>{45, 6}, {52, 20}, {40, 44}}) d(x, y) = 255;
  for (int y = 10; y < 30; ++y) d(58, y) = 255;
  for (int x = 38; x < 60; ++x) d(x, 32) = d(x, 33) = 255;
  Image<std::uint8_t> ahead(W, H, std::uint8_t(0)), nmd(W, H, std::uint8_t(kClassValid));
  const auto da = on_device(ahead), dn = on_device(nmd);
  for (auto kernel : {BoundaryKernel::Thin, BoundaryKernel::Symmetric}) {
    TrimapOptions o;
    o.boundary_kernel = kernel;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    gen.process(on_device(c), on_device(d), mask, trimap, {&da, &dn});
    const auto hm = mask.to(Device::CPU);
    int speckle = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (x > 34) speckle += hm(x, y) != 0;
        else if (kernel == BoundaryKernel::Thin) { ASSERT_EQ(hm(x, y), c(x, y)) << x << "," << y; }
      }
    if (kernel == BoundaryKernel::Thin) { EXPECT_EQ(speckle, 0); }
    else {  // only the lines' ends are symmetric boundaries ([F,F,F,B,B]); the rest is kept
      EXPECT_TRUE(hm(45, 6) && hm(52, 20) && hm(40, 44));
      EXPECT_GT(speckle, (3 + 20 + 44) / 2);
    }
  }
}

TEST_P(TrimapTest, AdaptiveFusionTakesColourNearTheDepthBoundaryOnly) {
  // Depth: a rectangle; colour: the same rectangle shifted, plus a far blob (a colour shadow).
  const auto d = rect(50, 40, 10, 10, 35, 30);
  auto c = rect(50, 40, 12, 9, 37, 31);
  for (int y = 2; y < 5; ++y)
    for (int x = 44; x < 48; ++x) c(x, y) = 255;
  for (int y = 18; y < 22; ++y)  // a colour hole deep inside (camouflage)
    for (int x = 20; x < 24; ++x) c(x, y) = 0;
  TrimapOptions o;
  o.depth_interior_radius = 0;  // the thesis' rule (the colour rescue needs an ahead mask)
  TrimapGenerator gen(o);
  Image<std::uint8_t> mask, trimap;
  gen.process(on_device(c), on_device(d), mask, trimap);
  const auto hm = mask.to(Device::CPU);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 50; ++x) {
      const bool near = near_rect_outline(d, 10, 10, 35, 30, x, y);
      ASSERT_EQ(hm(x, y), near ? c(x, y) : d(x, y)) << x << "," << y;
    }
  // Intersection and union are what they say.
  for (auto f : {Fusion::Intersection, Fusion::Union}) {
    o.fusion = f;
    TrimapGenerator g2(o);
    g2.process(on_device(c), on_device(d), mask, trimap);
    const auto h2 = mask.to(Device::CPU);
    for (std::size_t i = 0; i < h2.size(); ++i) {
      const bool a = c.data()[i] != 0, b = d.data()[i] != 0;
      ASSERT_EQ(h2.data()[i] != 0, f == Fusion::Intersection ? (a && b) : (a || b));
    }
  }
}

TEST_P(TrimapTest, InteriorAndRescueExtendTheAdaptiveRule) {
  // Depth: a rectangle; colour: the rectangle shifted by one pixel with a camouflage gap across
  // its left edge (colour background over 6 columns), plus two colour blobs far from the depth
  // edge on the background: a hand whose depth is ahead of the background and a cast shadow
  // whose depth is not. Reference: the rule of FuseMasks' comment, with the interior (3x3-cross
  // erosion, clamped borders) and the near zone computed by brute force here.
  const int W = 60, H = 44;
  const auto d = rect(W, H, 12, 10, 40, 34);
  auto c = rect(W, H, 13, 10, 41, 34);
  for (int y = 16; y < 24; ++y)
    for (int x = 9; x < 15; ++x) c(x, y) = 0;  // camouflage at the depth edge
  Image<std::uint8_t> ahead(W, H, std::uint8_t(0));
  for (int y = 2; y < 7; ++y)
    for (int x = 48; x < 54; ++x) c(x, y) = ahead(x, y) = 255;  // hand on the wall
  for (int y = 38; y < 42; ++y)
    for (int x = 2; x < 8; ++x) c(x, y) = 255;  // cast shadow: colour only
  ahead(30, 20) = 255;                          // ahead inside the person: changes nothing
  // Hole-filled depth (class noise) inside the gap's lower rows: not measured, so no interior
  // there when the classes are given.
  Image<std::uint8_t> nmd(W, H, std::uint8_t(kClassValid));
  for (int y = 20; y < 24; ++y)
    for (int x = 12; x < 16; ++x) nmd(x, y) = kClassNoise;
  bool with_nmd = false;
  auto inside = [&](int x, int y) {
    const int xx = std::clamp(x, 0, W - 1), yy = std::clamp(y, 0, H - 1);
    return d(xx, yy) != 0 && (!with_nmd || nmd(xx, yy) == kClassValid);
  };
  auto near_edge = [&](int x, int y) { return near_rect_outline(d, 12, 10, 40, 34, x, y); };
  struct Case {
    int radius;
    bool rescue, nmd;
  };
  for (const auto& [radius, rescue, use_nmd] : {Case{1, true, false}, Case{1, false, false},
                                                Case{0, true, false}, Case{1, true, true}}) {
    with_nmd = use_nmd;
    TrimapOptions o;
    o.depth_interior_radius = radius;
    o.color_rescue = rescue;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    const auto da = on_device(ahead), dn = on_device(nmd);
    gen.process(on_device(c), on_device(d), mask, trimap, {&da, use_nmd ? &dn : nullptr});
    const auto hm = mask.to(Device::CPU);
    int gap_kept = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool interior = radius > 0 && inside(x, y) && inside(x - 1, y) && inside(x + 1, y) &&
                              inside(x, y - 1) && inside(x, y + 1);
        const bool cc = c(x, y) != 0, dd = d(x, y) != 0, aa = ahead(x, y) != 0;
        const bool want = near_edge(x, y) ? (cc || interior) : (dd || (rescue && cc && aa));
        ASSERT_EQ(hm(x, y) != 0, want) << x << "," << y << " radius " << radius << " rescue " << rescue
                                       << " nmd " << use_nmd;
        if (y >= 16 && y < 24 && x >= 13 && x < 15) gap_kept += hm(x, y) != 0;
      }
    // The properties the rule is for: the hand is kept only with the rescue, the shadow never,
    // the camouflaged pixels 1-2 px inside the depth edge only with the interior.
    EXPECT_EQ(hm(50, 4) != 0, rescue);
    EXPECT_EQ(hm(4, 40), 0);
    // 2 columns x 8 rows; with the classes the filled rows 20-23 and row 19 above them drop out.
    EXPECT_EQ(gap_kept, radius == 0 ? 0 : (use_nmd ? 6 : 16));
  }
  // Without an ahead mask the rescue adds nothing.
  TrimapGenerator gen{TrimapOptions{}};
  Image<std::uint8_t> mask, trimap;
  gen.process(on_device(c), on_device(d), mask, trimap);
  EXPECT_EQ(mask.to(Device::CPU)(50, 4), 0);
}

TEST_P(TrimapTest, NoiseDepthGivesTheNoiseFilledRimToTheDepthMask) {
  // Depth: a rectangle; colour: the rectangle grown by 2 px (a blended rim that deviates from the
  // background). Rows 14-21 of the colour-only rim right of it (x 41-42) are noise-filled depth
  // (the person's grazing pixels, filled with the wall's depth), as is one pixel inside the depth
  // mask and a colour-only blob far from the edge. Reference: FuseMasks' rule by brute force.
  const int W = 60, H = 44;
  const auto d = rect(W, H, 12, 10, 40, 34);
  const auto c = rect(W, H, 10, 8, 42, 36);
  Image<std::uint8_t> nmd(W, H, std::uint8_t(kClassValid));
  for (int y = 14; y < 22; ++y)
    for (int x = 41; x < 43; ++x) nmd(x, y) = kClassNoise;
  nmd(39, 20) = kClassNoise;  // inside the depth mask: stays foreground
  auto c2 = rect(W, H, 10, 8, 42, 36);
  for (int y = 2; y < 5; ++y)
    for (int x = 50; x < 54; ++x) c2(x, y) = 255, nmd(x, y) = kClassNoise;  // far: depth anyway
  Image<std::uint8_t> trimap_off;
  for (const bool on : {false, true}) {
    TrimapOptions o;
    o.noise_depth = on;
    o.camouflage_contrast = 0;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    const auto dn = on_device(nmd);
    gen.process(on_device(c2), on_device(d), mask, trimap, {nullptr, &dn});
    const auto hm = mask.to(Device::CPU);
    int rim = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool cc = c2(x, y) != 0, dd = d(x, y) != 0;
        const bool noise = nmd(x, y) == kClassNoise;
        const bool interior = measured_interior(d, nmd, x, y);
        const bool want = near_rect_outline(d, 12, 10, 40, 34, x, y)
                              ? (cc && !(on && noise && !dd)) || interior
                              : dd;
        ASSERT_EQ(hm(x, y) != 0, want) << x << "," << y << " noise_depth " << on;
        if (x >= 41 && x < 43 && y >= 14 && y < 22) rim += hm(x, y) != 0;
      }
    EXPECT_EQ(rim, on ? 0 : 16);          // the noise-filled rim: depth's background with the rule
    EXPECT_NE(hm(39, 20), 0);             // noise-filled but in the depth mask: foreground
    EXPECT_NE(hm(41, 24), 0);             // measured rim pixel: the colour mask decides
    EXPECT_EQ(hm(51, 3), 0);              // far from the edge: the depth mask, either way
    // The band still reaches 2 diamond dilations (4 px) beyond the rim, and the whole trimap is
    // the one without the rule: it is built from the mask without it.
    const auto ht = trimap.to(Device::CPU);
    for (int y = 14; y < 22; ++y)
      for (int x = 41; x <= 46; ++x) ASSERT_EQ(ht(x, y), 128) << x << "," << y << " noise_depth " << on;
    EXPECT_EQ(ht(47, 18), 0);
    if (!on) {
      trimap_off = trimap.to(Device::CPU);
    } else {
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) ASSERT_EQ(ht(x, y), trimap_off(x, y)) << x << "," << y;
    }
  }
}

TEST_P(TrimapTest, HoleRuleGivesTheBackgroundsDepthHolesToTheColourMask) {
  // An occluder (colour and measured depth: the rectangle x 10-25) beside a hole of the
  // background's depth (x 26-49, rows 8-35: missing in 9 of 10 learning frames), which stage 2
  // filled with the occluder's depth (noise class): the depth mask is the rectangle and the hole.
  // Rows 8-15 of the hole had depth in 5 learning frames only (no majority), and rows 28-35 are
  // measured now (something in front of the hole). Reference: FuseMasks' rule by brute force.
  const int W = 64, H = 44;
  const auto c = rect(W, H, 10, 8, 25, 35);
  const auto d = rect(W, H, 10, 8, 49, 35);
  Image<std::uint8_t> nmd(W, H, std::uint8_t(kClassValid)), votes(W, H, std::uint8_t(0));
  for (int y = 8; y <= 35; ++y)
    for (int x = 26; x <= 49; ++x) {
      votes(x, y) = y < 16 ? 5 : 9;
      if (y < 28) nmd(x, y) = kClassNoise;
    }
  const auto dc = on_device(c), dd = on_device(d), dn = on_device(nmd), dv = on_device(votes);
  for (const bool on : {false, true}) {
    TrimapOptions o;
    o.hole_color = on;
    o.camouflage_contrast = 0;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    gen.process(dc, dd, mask, trimap, {nullptr, &dn, nullptr, &dv, 10});
    const auto hm = mask.to(Device::CPU), ht = trimap.to(Device::CPU);
    const auto hb = gen.boundary().to(Device::CPU);  // (the rectangle's outline and its corners' diagonals)
    int hole_fg = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool cc = c(x, y) != 0, dd_ = d(x, y) != 0, noise = nmd(x, y) == kClassNoise;
        const bool interior = measured_interior(d, nmd, x, y);
        bool want = near_boundary(hb, x, y) ? (cc && !(noise && !dd_)) || interior : dd_;
        if (on && votes(x, y) >= 6 && noise) want = cc;  // 6: a majority of 10 frames
        ASSERT_EQ(hm(x, y) != 0, want) << x << "," << y << " hole_color " << on;
        if (x >= 26 && y >= 16 && y < 28) hole_fg += hm(x, y) != 0;
      }
    // The hole's noise fill: colour's background with the rule; without it the depth mask's
    // foreground wherever no depth boundary is near.
    if (on) EXPECT_EQ(hole_fg, 0);
    else EXPECT_GT(hole_fg, 24 * 12 / 2);
    EXPECT_NE(hm(40, 13), 0);              // no majority of missing frames: the depth mask
    EXPECT_NE(hm(40, 30), 0);              // measured now: the usual rule (here the depth mask)
    // The trimap follows the mask: the hole's middle is known background with the rule.
    EXPECT_EQ(ht(40, 20), on ? 0 : 255);
    EXPECT_EQ(ht(18, 20), 255);            // the occluder stays known foreground
  }
  // Without hole votes (or with no frames counted) the rule is off.
  TrimapGenerator gen{TrimapOptions{}};
  Image<std::uint8_t> mask, trimap;
  gen.process(dc, dd, mask, trimap, {nullptr, &dn, nullptr, &dv, 0});
  EXPECT_NE(mask.to(Device::CPU)(40, 20), 0);
}

TEST_P(TrimapTest, CamouflageTakesTheDepthRimWhereColourCannotDecide) {
  // Depth: a rectangle; colour: the same rectangle 2 px narrower on each side (the colour mask
  // misses the person's rim). The person's colour deviates from the background model by 10
  // levels on its left half (camouflage) and by 100 on its right half. Reference: FuseMasks'
  // rule, with the camouflage interior (4 erosions by the 3x3 cross, clamped borders = every
  // pixel within L1 distance 4 in the depth mask) and the window mean computed by brute force.
  const int W = 64, H = 44;
  const auto d = rect(W, H, 12, 10, 50, 34);
  const auto c = rect(W, H, 14, 12, 48, 32);
  Image<std::uint8_t> dev(W, H, std::uint8_t(0));
  for (int y = 10; y <= 34; ++y)
    for (int x = 12; x <= 50; ++x) dev(x, y) = x < 31 ? 10 : 100;
  auto in_d = [&](int x, int y) { return d(std::clamp(x, 0, W - 1), std::clamp(y, 0, H - 1)) != 0; };
  auto interior = [&](int x, int y) {
    for (int dy = -4; dy <= 4; ++dy)
      for (int dx = -4 + std::abs(dy); dx <= 4 - std::abs(dy); ++dx)
        if (!in_d(x + dx, y + dy)) return false;
    return true;
  };
  auto camouflaged = [&](int x, int y, int contrast) {
    int n = 0, sum = 0;
    for (int yy = std::max(0, y - 7); yy <= std::min(H - 1, y + 7); ++yy)
      for (int xx = std::max(0, x - 7); xx <= std::min(W - 1, x + 7); ++xx)
        if (interior(xx, yy)) ++n, sum += dev(xx, yy);
    return n > 0 && sum < contrast * n;
  };
  auto near_edge = [&](int x, int y) { return near_rect_outline(d, 12, 10, 50, 34, x, y); };
  const auto dd = on_device(dev);
  for (int contrast : {45, 0}) {
    TrimapOptions o;
    o.depth_interior_radius = 0;  // isolate the camouflage rule
    o.detail_margin = 0;
    o.camouflage_contrast = contrast;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    gen.process(on_device(c), on_device(d), mask, trimap, {nullptr, nullptr, &dd});
    const auto hm = mask.to(Device::CPU);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool cc = c(x, y) != 0, dm = d(x, y) != 0;
        const bool want = near_edge(x, y) ? (cc || (contrast > 0 && dm && camouflaged(x, y, contrast))) : dm;
        ASSERT_EQ(hm(x, y) != 0, want) << x << "," << y << " contrast " << contrast;
      }
    // The properties: the camouflaged left rim comes from the depth mask, the right rim, where
    // the colour stands out, stays the colour mask's; with the rule off neither.
    EXPECT_EQ(hm(12, 22) != 0, contrast > 0);
    EXPECT_EQ(hm(13, 22) != 0, contrast > 0);
    EXPECT_EQ(hm(50, 22), 0);
    EXPECT_EQ(hm(49, 22), 0);
  }
  // Without the colour deviation the rule is off.
  TrimapGenerator gen{[] { TrimapOptions o; o.depth_interior_radius = 0; return o; }()};
  Image<std::uint8_t> mask, trimap;
  gen.process(on_device(c), on_device(d), mask, trimap);
  EXPECT_EQ(mask.to(Device::CPU)(12, 22), 0);
}

TEST_P(TrimapTest, TwoDiamondStepsAreOneDiamondOfTwiceTheRadius) {
  // Random blobs away from the border; erosion/dilation by the 5x5 diamond twice equals the
  // L1 ball of radius 4 (Minkowski sum of diamonds), computed by brute force.
  std::mt19937 rng(2);
  std::bernoulli_distribution on(0.5);
  Image<std::uint8_t> m(36, 28, std::uint8_t(0));
  for (int y = 6; y < 22; ++y)
    for (int x = 6; x < 30; ++x) m(x, y) = on(rng) || (x > 10 && x < 24 && y > 9 && y < 19) ? 255 : 0;
  // The thesis' 2 + 2 and an asymmetric band (erosions and dilations counted separately).
  for (const auto& it : {std::pair<int, int>{2, 2}, std::pair<int, int>{1, 3}}) {
    TrimapOptions o;  // fusion irrelevant: colour = depth = m, so every mode gives m
    o.erode_iterations = it.first;
    o.dilate_iterations = it.second;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    gen.process(on_device(m), on_device(m), mask, trimap);
    const auto ht = trimap.to(Device::CPU);
    const auto hm = mask.to(Device::CPU);
    for (int y = 0; y < 28; ++y)
      for (int x = 0; x < 36; ++x) {
        ASSERT_EQ(hm(x, y), m(x, y));
        const bool eroded = l1_to(m, x, y, false) > 2 * it.first;
        const bool dilated = l1_to(m, x, y, true) <= 2 * it.second;
        const int expected = eroded ? 255 : (dilated ? 128 : 0);
        ASSERT_EQ(ht(x, y), expected) << x << "," << y << " iterations " << it.first << "/" << it.second;
      }
  }
}

namespace {
// The detail band's definition (TrimapDetailBand, TrimapGapLines), written out again: a
// known-background pixel becomes unknown when its deviation exceeds both pixels 2 px away in one
// of the four directions by more than `contrast` (clamped coordinates) and an unknown pixel of
// the input lies within L1 distance `margin`; a known-foreground pixel when a gap pixel (its
// deviation more than `gap_contrast` below both pixels k px away in one direction, for some k in
// 2..gap_reach; none with gap_contrast 0) lies within L1 distance `gap_grow`.
Image<std::uint8_t> detail_band_reference(const Image<std::uint8_t>& t, const Image<std::uint8_t>& dev,
                                          int contrast, int margin, int gap_contrast, int gap_reach,
                                          int gap_grow) {
  const int w = t.width(), h = t.height();
  auto at = [&](int x, int y) { return int(dev(std::clamp(x, 0, w - 1), std::clamp(y, 0, h - 1))); };
  const std::pair<int, int> dirs[] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  Image<std::uint8_t> gap(w, h, std::uint8_t(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 2; k <= gap_reach; ++k)
        for (auto [ux, uy] : dirs)
          if (gap_contrast > 0 && t(x, y) == 255 &&
              std::min(at(x - k * ux, y - k * uy), at(x + k * ux, y + k * uy)) - at(x, y) > gap_contrast)
            gap(x, y) = 1;
  Image<std::uint8_t> out = t.clone();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (t(x, y) == 255)
        for (int yy = 0; yy < h; ++yy)
          for (int xx = 0; xx < w; ++xx)
            if (gap(xx, yy) && std::abs(xx - x) + std::abs(yy - y) <= gap_grow) out(x, y) = 128;
      if (t(x, y) != 0) continue;
      bool thin = false;
      for (auto [ux, uy] : {std::pair{2, 0}, std::pair{0, 2}, std::pair{2, 2}, std::pair{2, -2}})
        thin = thin || at(x, y) - std::max(at(x - ux, y - uy), at(x + ux, y + uy)) > contrast;
      bool near = false;
      for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx)
          near = near || (t(xx, yy) == 128 && std::abs(xx - x) + std::abs(yy - y) <= margin);
      if (thin && near) out(x, y) = 128;
    }
  return out;
}
// The trimaps of mask m (as both masks) with the colour deviation dev under options `on` and
// `off`, on the test's device, back on the host.
std::pair<Image<std::uint8_t>, Image<std::uint8_t>> trimaps_on_off(const Image<std::uint8_t>& dm,
                                                                   const Image<std::uint8_t>& ddev,
                                                                   const TrimapOptions& on,
                                                                   const TrimapOptions& off) {
  TrimapGenerator a(on), b(off);
  Image<std::uint8_t> mask, t_on, t_off;
  a.process(dm, dm, mask, t_on, {nullptr, nullptr, &ddev});
  b.process(dm, dm, mask, t_off, {nullptr, nullptr, &ddev});
  return {t_on.to(Device::CPU), t_off.to(Device::CPU)};
}
}  // namespace

TEST_P(TrimapTest, DetailBandAddsThinDeviatingLinesNearTheBandOnly) {
  // A person (rectangle, both masks) on a wall whose colour deviation holds: a 1-px strand
  // leaving the silhouette to the right (deviation 40), a 4-px-wide bar, a 12x12 blob (a cast
  // shadow), a smooth ramp (dimming) and a faint strand (deviation 5). Only the strand's pixels
  // within 6 px (L1) of the unknown band become unknown.
  const int W = 90, H = 70;
  const auto m = rect(W, H, 20, 15, 45, 55);  // band: L1 <= 4 around the silhouette
  Image<std::uint8_t> dev(W, H, std::uint8_t(0));
  for (int x = 46; x < 70; ++x) dev(x, 25) = 40;                                   // strand
  for (int y = 30; y < 34; ++y) for (int x = 46; x < 70; ++x) dev(x, y) = 40;     // 4-px bar
  for (int y = 40; y < 52; ++y) for (int x = 48; x < 60; ++x) dev(x, y) = 40;     // blob
  for (int y = 56; y < 66; ++y) for (int x = 0; x < W; ++x) dev(x, y) = std::uint8_t(x);  // ramp
  for (int x = 46; x < 70; ++x) dev(x, 20) = 5;                                    // faint strand
  const auto dm = on_device(m), ddev = on_device(dev);
  TrimapOptions no_detail;
  no_detail.detail_margin = 0;
  const auto [on, off] = trimaps_on_off(dm, ddev, TrimapOptions{}, no_detail);
  int added = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool strand = y == 25 && x >= 46 && off(x, y) == 0 && l1_to(m, x, y, true) <= 4 + 6;
      ASSERT_EQ(on(x, y), strand ? 128 : off(x, y)) << x << "," << y;
      added += strand;
    }
  EXPECT_EQ(added, 6);  // x = 50..55: 5..10 px from the silhouette, the band reaches 4
  // Without the deviation the detail band is off.
  TrimapGenerator with{TrimapOptions{}};
  Image<std::uint8_t> mask, t_none;
  with.process(dm, dm, mask, t_none, {});
  const auto none = t_none.to(Device::CPU);
  for (std::size_t i = 0; i < none.size(); ++i) ASSERT_EQ(none.data()[i], off.data()[i]);
}

TEST_P(TrimapTest, DetailBandOpensGapLinesInsideTheForeground) {
  // A person (both masks) whose colour deviates from the wall by 100 levels, with background
  // showing through a 9-px gap between the legs (deviation 0, columns 38-46, rows 40-58) and a
  // shirt with stripes 6 px wide at 70 levels (rows 18-30): the gap's known-foreground pixels
  // become unknown, and some within 2 px (L1) of it; the stripes (30 levels below their sides,
  // under the 40 of the default) do not.
  const int W = 84, H = 72;
  const auto m = rect(W, H, 20, 10, 62, 60);
  Image<std::uint8_t> dev(W, H, std::uint8_t(0));
  for (int y = 10; y <= 60; ++y)
    for (int x = 20; x <= 62; ++x) {
      const bool gap = x >= 38 && x <= 46 && y >= 40 && y <= 58;
      const bool stripe = y >= 18 && y <= 30 && (x / 6) % 2 == 0;
      dev(x, y) = gap ? 0 : (stripe ? 70 : 100);
    }
  const auto dm = on_device(m), ddev = on_device(dev);
  TrimapOptions no_gaps;
  no_gaps.gap_contrast = 0;
  const auto [on, off] = trimaps_on_off(dm, ddev, TrimapOptions{}, no_gaps);
  int opened = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int d = 1 << 20;  // L1 distance to the gap
      for (int yy = 40; yy <= 58; ++yy)
        for (int xx = 38; xx <= 46; ++xx) d = std::min(d, std::abs(xx - x) + std::abs(yy - y));
      // The gap's known pixels open; nothing beyond 2 px of it changes; in between, the pixels
      // within 2 px of a detected gap pixel (exact rule: the random-input test's reference).
      if (off(x, y) == 255 && d == 0) { ASSERT_EQ(on(x, y), 128) << x << "," << y; }
      if (d > 2) { ASSERT_EQ(on(x, y), off(x, y)) << x << "," << y; }
      if (on(x, y) != off(x, y)) { ASSERT_EQ(on(x, y), 128) << x << "," << y; }
      opened += on(x, y) != off(x, y);
    }
  EXPECT_GE(opened, 17 * 11);  // rows 40-56 (the band takes the last 4), each 9 + 1 + 1 px wide
  // A reach of 4 sees lines up to 7 px only: of this gap just the ends (its corners are short
  // diagonal lines), grown by 2 px; the middle stays known foreground.
  TrimapOptions short_reach;
  short_reach.gap_reach = 4;
  const auto sh = trimaps_on_off(dm, ddev, short_reach, no_gaps).first;
  int opened_short = 0;
  for (std::size_t i = 0; i < sh.size(); ++i) opened_short += sh.data()[i] != off.data()[i];
  EXPECT_LT(opened_short, opened);
  for (int y = 46; y <= 52; ++y) EXPECT_EQ(sh(42, y), 255) << y;
}

TEST_P(TrimapTest, DetailBandMatchesItsDefinitionOnRandomInputs) {
  std::mt19937 rng(5);
  std::bernoulli_distribution on(0.5);
  const int W = 41, H = 33;
  Image<std::uint8_t> m(W, H, std::uint8_t(0)), dev(W, H, Device::CPU);
  for (int y = 8; y < 25; ++y)
    for (int x = 8; x < 30; ++x) m(x, y) = on(rng) || (x > 12 && x < 24 && y > 11 && y < 21) ? 255 : 0;
  for (std::size_t i = 0; i < dev.size(); ++i) dev.data()[i] = std::uint8_t(rng() % 40);
  for (int y = 10; y < 22; ++y) dev(18, y) = 0, dev(19, y) = 1;  // a gap line through the blob
  const auto dm = on_device(m), ddev = on_device(dev);
  struct Case {
    int contrast, margin, gap_contrast, gap_reach, gap_grow;
  };
  for (auto [contrast, margin, gap_contrast, gap_reach, gap_grow] :
       {Case{6, 6, 40, 8, 2}, Case{0, 3, 10, 4, 2}, Case{20, 16, 15, 2, 0}, Case{6, 6, 0, 8, 2}}) {
    TrimapOptions o;
    o.detail_contrast = contrast;
    o.detail_margin = margin;
    o.gap_contrast = gap_contrast;
    o.gap_reach = gap_reach;
    o.gap_grow = gap_grow;
    TrimapGenerator gen(o);
    o.detail_margin = 0;
    TrimapGenerator plain(o);
    Image<std::uint8_t> mask, t, t0;
    gen.process(dm, dm, mask, t, {nullptr, nullptr, &ddev});
    plain.process(dm, dm, mask, t0, {nullptr, nullptr, &ddev});
    const auto h0 = t0.to(Device::CPU), ht = t.to(Device::CPU);
    const auto ref = detail_band_reference(h0, dev, contrast, margin, gap_contrast, gap_reach, gap_grow);
    int added = 0;
    for (std::size_t i = 0; i < ht.size(); ++i) {
      ASSERT_EQ(ht.data()[i], ref.data()[i]) << "contrast " << contrast << " margin " << margin << " at " << i;
      added += ht.data()[i] != h0.data()[i];
    }
    EXPECT_GT(added, 0) << "contrast " << contrast;  // the case is not vacuous
    int opened = 0;
    for (std::size_t i = 0; i < ht.size(); ++i) opened += h0.data()[i] == 255 && ht.data()[i] == 128;
    if (gap_contrast == 10 || gap_contrast == 15) { EXPECT_GT(opened, 0) << "gap contrast " << gap_contrast; }
    if (gap_contrast == 0 || gap_contrast == 40) { EXPECT_EQ(opened, 0) << "gap contrast " << gap_contrast; }
  }
}

TEST_P(TrimapTest, SilhouetteRefinementGrowsByChromaThenShrinksByPlate) {
  // Colour and depth masks both a rectangle (so every fusion gives the rectangle), random chroma
  // and deviation maps. Reference: the refinement's definition by brute force, steps in order,
  // with clamped 4-neighbours: grow adds a background pixel with a 4-neighbour in the mask and
  // chroma set; shrink removes a mask pixel with a 4-neighbour outside it and deviation < plate.
  const int W = 48, H = 40;
  const auto r = rect(W, H, 0, 10, 30, 29);  // touches the left image border
  std::mt19937 rng(5);
  Image<std::uint8_t> chroma(W, H, Device::CPU), dev(W, H, Device::CPU);
  for (std::size_t i = 0; i < chroma.size(); ++i) {
    chroma.data()[i] = rng() % 2 ? 255 : 0;
    dev.data()[i] = std::uint8_t(rng() % 10);
  }
  auto at = [](const Image<std::uint8_t>& m, int x, int y) {
    return m(std::clamp(x, 0, m.width() - 1), std::clamp(y, 0, m.height() - 1)) != 0;
  };
  auto reference = [&](int grow, int shrink, int plate) {
    Image<std::uint8_t> m = r.clone();
    for (int k = 0; k < grow + shrink; ++k) {
      Image<std::uint8_t> next = m.clone();
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const int n = at(m, x - 1, y) + at(m, x + 1, y) + at(m, x, y - 1) + at(m, x, y + 1);
          if (k < grow && !m(x, y) && n > 0 && chroma(x, y)) next(x, y) = 255;
          if (k >= grow && m(x, y) && n < 4 && dev(x, y) < plate) next(x, y) = 0;
        }
      m = std::move(next);
    }
    return m;
  };
  const auto dr = on_device(r), dc = on_device(chroma), dd = on_device(dev);
  TrimapOptions off;
  off.silhouette_grow = off.silhouette_shrink = 0;
  Image<std::uint8_t> m0, t0;
  TrimapGenerator{off}.process(dr, dr, m0, t0, {nullptr, nullptr, &dd, nullptr, 0, &dc});
  const auto ht0 = t0.to(Device::CPU);
  for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(m0.to(Device::CPU).data()[i], r.data()[i]);
  struct Case { int grow, shrink, plate; };
  for (const Case cs : {Case{3, 2, 5}, Case{1, 0, 5}, Case{0, 1, 5}, Case{2, 3, 8}}) {
    TrimapOptions o;
    o.silhouette_grow = cs.grow;
    o.silhouette_shrink = cs.shrink;
    o.silhouette_plate = cs.plate;
    TrimapGenerator gen(o);
    Image<std::uint8_t> mask, trimap;
    gen.process(dr, dr, mask, trimap, {nullptr, nullptr, &dd, nullptr, 0, &dc});
    const auto hm = mask.to(Device::CPU), ht = trimap.to(Device::CPU);
    const auto want = reference(cs.grow, cs.shrink, cs.plate);
    int changed = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        ASSERT_EQ(hm(x, y) != 0, want(x, y) != 0) << x << "," << y << " grow " << cs.grow;
        ASSERT_EQ(ht(x, y), ht0(x, y)) << "the trimap does not change";
        // Nothing moves farther from the rectangle's edge than the steps reach.
        if ((hm(x, y) != 0) != (r(x, y) != 0)) {
          ++changed;
          ASSERT_LE(l1_to(r, x, y, r(x, y) == 0), std::max(cs.grow, cs.shrink));
        }
      }
    EXPECT_GT(changed, 0) << "grow " << cs.grow;
    // The image border is no edge: column 0 inside the rectangle stays unless a real
    // 4-neighbour is background.
    EXPECT_NE(hm(0, 20), 0);
  }
  // Intersection and union are not refined; nor is anything without its evidence.
  for (const Fusion f : {Fusion::Intersection, Fusion::Union}) {
    TrimapOptions o;
    o.fusion = f;
    Image<std::uint8_t> mask, trimap;
    TrimapGenerator{o}.process(dr, dr, mask, trimap, {nullptr, nullptr, &dd, nullptr, 0, &dc});
    const auto hm = mask.to(Device::CPU);
    for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(hm.data()[i], r.data()[i]);
  }
  Image<std::uint8_t> mask, trimap;
  TrimapGenerator{TrimapOptions{}}.process(dr, dr, mask, trimap);
  const auto hm = mask.to(Device::CPU);
  for (std::size_t i = 0; i < r.size(); ++i) ASSERT_EQ(hm.data()[i], r.data()[i]);
}

TEST_P(TrimapTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  std::mt19937 rng(9);
  std::bernoulli_distribution on(0.4);
  Image<std::uint8_t> c(83, 61, Device::CPU), d(83, 61, Device::CPU);
  for (std::size_t i = 0; i < c.size(); ++i) {
    c.data()[i] = on(rng) ? 255 : 0;
    d.data()[i] = (i / 83) % 20 > 5 && (i % 83) % 30 > 4 ? 255 : (on(rng) ? 255 : 0);
  }
  Image<std::uint8_t> ahead(83, 61, Device::CPU), nmd(83, 61, Device::CPU);
  for (std::size_t i = 0; i < c.size(); ++i) {
    ahead.data()[i] = on(rng) ? 255 : 0;
    nmd.data()[i] = std::uint8_t(rng() % 3);
  }
  // Colour deviation with thin lines and random levels, so the detail band adds pixels.
  Image<std::uint8_t> dev_img(83, 61, Device::CPU);
  for (int y = 0; y < 61; ++y)
    for (int x = 0; x < 83; ++x) dev_img(x, y) = x % 9 == 0 ? 60 : std::uint8_t(rng() % 12);
  const auto dahead = on_device(ahead), dnmd = on_device(nmd), ddev = on_device(dev_img);
  // Hole votes of 8 learning frames (a background hole where they exceed 4).
  Image<std::uint8_t> holes(83, 61, Device::CPU);
  for (std::size_t i = 0; i < c.size(); ++i) holes.data()[i] = std::uint8_t(rng() % 9);
  const auto dholes = on_device(holes);
  Image<std::uint8_t> chroma(83, 61, Device::CPU);  // the silhouette grow's evidence
  for (std::size_t i = 0; i < c.size(); ++i) chroma.data()[i] = on(rng) ? 255 : 0;
  const auto dchroma = on_device(chroma);
  struct Mode {
    Fusion f;
    BoundaryKernel kernel;
    int interior, camouflage;  // camouflage contrast: the deviation's window means straddle 12
    bool noise_depth, hole_color;
  };
  const Mode modes[] = {{Fusion::Intersection, BoundaryKernel::Symmetric, 1, 45, true, true},
                        {Fusion::Union, BoundaryKernel::Symmetric, 1, 45, true, true},
                        {Fusion::Adaptive, BoundaryKernel::Symmetric, 1, 45, true, true},
                        {Fusion::Adaptive, BoundaryKernel::Symmetric, 2, 12, false, true},
                        {Fusion::Adaptive, BoundaryKernel::Symmetric, 0, 0, true, false},
                        {Fusion::Adaptive, BoundaryKernel::Thesis, 1, 12, false, false},
                        {Fusion::Adaptive, BoundaryKernel::Thin, 1, 12, true, true},
                        {Fusion::Adaptive, BoundaryKernel::Thin, 0, 45, false, true}};
  for (const auto& [f, kernel, interior, camouflage, noise_depth, hole_color] : modes) {
    TrimapOptions o;
    o.noise_depth = noise_depth;
    o.hole_color = hole_color;
    o.fusion = f;
    o.boundary_kernel = kernel;
    o.depth_interior_radius = interior;
    o.camouflage_contrast = camouflage;
    o.camouflage_interior = 1;  // the random depth mask has few pixels 4 px inside
    TrimapGenerator ref(o), dev(o);
    Image<std::uint8_t> rm, rt, dm, dt;
    ref.process(c, d, rm, rt, {&ahead, &nmd, &dev_img, &holes, 8, &chroma});
    dev.process(on_device(c), on_device(d), dm, dt, {&dahead, &dnmd, &ddev, &dholes, 8, &dchroma});
    const auto hm = dm.to(Device::CPU), ht = dt.to(Device::CPU);
    const auto hb = dev.boundary().to(Device::CPU);
    for (std::size_t i = 0; i < c.size(); ++i) {
      ASSERT_EQ(hm.data()[i], rm.data()[i]);
      ASSERT_EQ(ht.data()[i], rt.data()[i]);
      ASSERT_EQ(hb.data()[i], ref.boundary().data()[i]);
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(TrimapTest);
