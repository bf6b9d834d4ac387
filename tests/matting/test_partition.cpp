// Trimap partitioning rules (thesis 4.5.2).
#include <gtest/gtest.h>

#include "core/image.h"
#include "device_test.h"
#include "kernels/matting/block_matting.h"
#include "matting/trimap_blocks.h"
#include "matting/trimap_blocks_plan.h"

#include <random>

using namespace t3d;

TEST(Partition, FullyUnknownSplitsTo8x6Blocks) {
  // 32x24 = 768 unknowns > 100 -> 16x12 = 192 > 100 -> 8x6 = 48 <= 100.
  Image<std::uint8_t> tri(640, 480, std::uint8_t(128));
  const auto blocks = partition_trimap(tri.view());
  ASSERT_EQ(blocks.size(), std::size_t(400 * 16));
  Image<int> cover(640, 480, 0);
  for (const auto& b : blocks) {
    EXPECT_EQ(b.w, 8);
    EXPECT_EQ(b.h, 6);
    for (int y = b.y; y < b.y + b.h; ++y)
      for (int x = b.x; x < b.x + b.w; ++x) cover(x, y)++;
  }
  for (std::size_t i = 0; i < cover.size(); ++i) ASSERT_EQ(cover.data()[i], 1);
}

TEST(Partition, NoUnknownsNoBlocks) {
  Image<std::uint8_t> tri(640, 480, std::uint8_t(0));
  for (int x = 0; x < 640; ++x) tri(x, 300) = 255;
  EXPECT_TRUE(partition_trimap(tri.view()).empty());
}

TEST(Partition, SplitsOnlyAboveThreshold) {
  Image<std::uint8_t> tri(640, 480, std::uint8_t(0));
  // Block (0,0): exactly 100 unknowns -> kept whole. Block (32,0): 101 -> four children, of
  // which only those holding unknowns are kept.
  int n = 0;
  for (int y = 0; y < 24 && n < 100; ++y)
    for (int x = 0; x < 32 && n < 100; ++x, ++n) tri(x, y) = 128;
  n = 0;
  for (int y = 0; y < 24 && n < 101; ++y)
    for (int x = 32; x < 64 && n < 101; ++x, ++n) tri(x, y) = 128;
  const auto blocks = partition_trimap(tri.view());
  ASSERT_GE(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].x, 0);
  EXPECT_EQ(blocks[0].w, 32);
  EXPECT_EQ(blocks[0].h, 24);
  // 101 unknowns fill rows 0..2 (96) and 5 of row 3: all in the top half (rows 0..11), so the
  // top-left and top-right 16x12 children hold 53 and 48; the bottom children are dropped.
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[1].x, 32);
  EXPECT_EQ(blocks[1].w, 16);
  EXPECT_EQ(blocks[1].h, 12);
  EXPECT_EQ(blocks[2].x, 48);
  EXPECT_EQ(blocks[2].y, 0);
}

// The context of each block grows in 2 px steps from `margin` until the current frame's known
// foreground and background both lie inside, up to max_margin: checked against a direct scan of
// each candidate rectangle on random trimaps with sparse labels, where every stopping case
// occurs (found at the first step, later, never; rectangles cut by the image border).
TEST(Partition, BlockContextIsTheFirstMarginHoldingBothLabels) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int W = 96 + trial * 7, H = 72 + trial * 5;
    Image<std::uint8_t> tri(W, H, std::uint8_t(128));
    std::uniform_int_distribution<int> px(0, W * H - 1);
    const int labels = 4 + trial * 3;
    for (int i = 0; i < labels; ++i) tri.data()[px(rng)] = i % 2 ? 255 : 0;
    const ImageView<const std::uint8_t> tv[3] = {tri.cview(), tri.cview(), tri.cview()};
    PlanOptions po;
    po.margin = 2 + trial % 5;
    po.max_margin = 16;
    po.host_windows = false;
    const auto rects = partition_trimap(tri.cview());
    const BlockPlan plan = build_block_plan(rects, tv, 3, po);
    ASSERT_EQ(plan.blocks.size(), rects.size());
    for (std::size_t i = 0; i < rects.size(); ++i) {
      const BlockRect& r = rects[i];
      int want = po.margin;  // the reference: scan every candidate rectangle in full
      for (;; want += 2) {
        if (want >= po.max_margin) break;
        bool fg = false, bg = false;
        for (int y = std::max(0, r.y - want); y < std::min(H, r.y + r.h + want); ++y)
          for (int x = std::max(0, r.x - want); x < std::min(W, r.x + r.w + want); ++x)
            fg |= tri(x, y) == 255, bg |= tri(x, y) == 0;
        if (fg && bg) break;
      }
      const auto& b = plan.blocks[i];
      ASSERT_EQ(b.ex, std::max(0, r.x - want)) << trial << " " << i;
      ASSERT_EQ(b.ey, std::max(0, r.y - want)) << trial << " " << i;
      ASSERT_EQ(b.ew, std::min(W, r.x + r.w + want) - b.ex) << trial << " " << i;
      ASSERT_EQ(b.eh, std::min(H, r.y + r.h + want) - b.ey) << trial << " " << i;
    }
  }
}

TEST(Partition, BlockSizeScalesWithResolution) {
  int bw, bh;
  scaled_block_size(1280, 960, {}, bw, bh);
  EXPECT_EQ(bw, 64);
  EXPECT_EQ(bh, 48);
  scaled_block_size(320, 240, {}, bw, bh);
  EXPECT_EQ(bw, 16);
  EXPECT_EQ(bh, 12);
  // Image sizes that are not multiples: edge blocks are clipped and everything is covered.
  Image<std::uint8_t> tri(100, 70, std::uint8_t(128));
  const auto blocks = partition_trimap(tri.view());
  long area = 0;
  for (const auto& b : blocks) {
    EXPECT_LE(b.x + b.w, 100);
    EXPECT_LE(b.y + b.h, 70);
    area += long(b.w) * b.h;
  }
  EXPECT_EQ(area, 100L * 70L);
}

// The band union (temporal matting's band_union): unknown wherever any frame is unknown; the
// frame's own known label elsewhere (checked pixel by pixel against the definition), on each
// device.
class BandUnionTest : public test::DeviceTest {};

TEST_P(BandUnionTest, ContainsEveryFramesBandAndKeepsKnownLabels) {
  const int W = 40, H = 30;
  Image<std::uint8_t> own(W, H), a(W, H), b(W, H), out;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      own(x, y) = x < 15 ? 0 : x < 18 ? 128 : 255;
      a(x, y) = x < 12 ? 0 : x < 16 ? 128 : 255;            // band moved left
      b(x, y) = (x + y) % 7 == 0 ? 200 : (x < 20 ? 0 : 255);  // scattered unknowns, other labels
    }
  const Image<std::uint8_t> own_d = on_device(own), a_d = on_device(a), b_d = on_device(b);
  Image<std::uint8_t> out_d(W, H, device());
  const ImageView<const std::uint8_t> others[2] = {a_d.cview(), b_d.cview()};
  band_union(own_d.cview(), others, 2, out_d.view(), device());
  out = out_d.to(Device::CPU);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool unk = own(x, y) == 128 || a(x, y) == 128 || b(x, y) == 200;
      if (unk) {
        EXPECT_TRUE(out(x, y) != 0 && out(x, y) != 255) << x << "," << y;
      } else {
        EXPECT_EQ(out(x, y), own(x, y)) << x << "," << y;
      }
      if (own(x, y) == 128) {
        EXPECT_EQ(out(x, y), 128);  // own unknown values unchanged
      }
    }
  Image<std::uint8_t> small(W - 1, H, device());
  const ImageView<const std::uint8_t> bad[1] = {small.cview()};
  EXPECT_THROW(band_union(own_d.cview(), bad, 1, out_d.view(), device()), std::invalid_argument);
}

T3D_INSTANTIATE_DEVICE_TEST(BandUnionTest);
