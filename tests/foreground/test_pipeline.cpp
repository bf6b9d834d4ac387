// Stages 1-3 together on every device: latency, trimap of the box scene, the clean-plate
// likeness when asked for, CPU parity.
#include "device_test.h"
#include "matting/foreground_pipeline.h"
#include "scenes.h"

using namespace t3d;
using matting::ForegroundOptions;
using matting::ForegroundPipeline;
using matting::ForegroundResult;

namespace {
std::vector<ForegroundResult> run_all(const test::BoxScene& s, int frames, int bg, Device d,
                                      bool plate_likeness = false) {
  ForegroundOptions o;
  o.device = d;
  o.plate_likeness = plate_likeness;
  ForegroundPipeline p(s.info(frames, bg), o);
  std::vector<ForegroundResult> out;
  for (int t = 0; t < frames; ++t) {
    // The box walks right by 1 px per frame after the background frames.
    auto r = p.push(s.frame(t, t >= bg, t >= bg ? (t - bg) : 0));
    if (t == 0) {
      EXPECT_FALSE(r.has_value());  // one frame of latency
    }
    if (r) {
      EXPECT_EQ(r->index, t - 1);
      out.push_back(r->to(Device::CPU));
    }
  }
  auto last = p.flush();
  EXPECT_TRUE(last.has_value());
  if (last) out.push_back(last->to(Device::CPU));
  EXPECT_FALSE(p.flush().has_value());
  return out;
}
}  // namespace

class ForegroundPipelineTest : public test::DeviceTest {};

TEST_P(ForegroundPipelineTest, TrimapOfAWalkingBox) {
  const test::BoxScene s;
  const int bg = 30, frames = 40;
  const auto res = run_all(s, frames, bg, device());
  ASSERT_EQ(int(res.size()), frames);
  const auto& r = res.back();
  EXPECT_FALSE(r.background_frame);
  EXPECT_TRUE(res[bg - 1].background_frame);
  const int dx = frames - 1 - bg;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool box = x >= s.box_x0 + dx && x < s.box_x1 + dx && y >= s.box_y0 && y < s.box_y1;
      ASSERT_EQ(r.mask(x, y), box ? 255 : 0) << x << "," << y;
      // No NMD left; the shadow got the wall's depth, so the depth mask ignores it.
      ASSERT_NE(r.depth_filled(x, y), 0);
      // Known foreground 4 px (L1) inside the box, known background 4 px outside.
      const int in = std::min(std::min(x - (s.box_x0 + dx), s.box_x1 + dx - 1 - x),
                              std::min(y - s.box_y0, s.box_y1 - 1 - y));
      if (box && in >= 4) {
        ASSERT_EQ(r.trimap(x, y), 255) << x << "," << y;
      }
      if (box && in < 2) {
        ASSERT_EQ(r.trimap(x, y), 128) << x << "," << y;
      }
    }
  EXPECT_EQ(r.trimap(2, 2), 0);
}

// The wall (the learnt background) is the clean plate, the box (another colour, measured depth in
// front) is not; without the option the result holds no likeness.
TEST_P(ForegroundPipelineTest, CleanPlateLikenessOnTheWallNoneOnTheBox) {
  const test::BoxScene s;
  const int bg = 30, frames = 34;
  EXPECT_TRUE(run_all(s, frames, bg, device()).back().plate_likeness.empty());
  const auto res = run_all(s, frames, bg, device(), true);
  const auto& r = res.back();
  ASSERT_EQ(r.plate_likeness.width(), s.width);
  const int dx = frames - 1 - bg;
  int wall = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool box = x >= s.box_x0 + dx && x < s.box_x1 + dx && y >= s.box_y0 && y < s.box_y1;
      const bool near = x >= s.box_x0 + dx - 3 && x < s.box_x1 + dx + s.shadow_px() + 3 && y >= s.box_y0 - 3 &&
                        y < s.box_y1 + 3;
      if (box) {
        ASSERT_EQ(r.plate_likeness(x, y), 0) << x << "," << y;
      } else if (!near) {
        // noise sigma 2 on a 200-level wall: a relative colour distortion near 0.01, likeness ~250
        ASSERT_GE(r.plate_likeness(x, y), 230) << x << "," << y;
        ++wall;
      }
    }
  EXPECT_GT(wall, s.width * s.height / 2);
}

TEST_P(ForegroundPipelineTest, MatchesTheCpuBackendExactly) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity: the CUDA instance compares with the CPU";
  test::BoxScene s;
  s.noise_sigma = 6;
  const auto ref = run_all(s, 24, 12, Device::CPU, true);
  const auto got = run_all(s, 24, 12, device(), true);
  ASSERT_EQ(ref.size(), got.size());
  for (std::size_t f = 0; f < ref.size(); ++f) {
    const auto &a = ref[f], &b = got[f];
    for (std::size_t i = 0; i < a.mask.size(); ++i) {
      ASSERT_EQ(a.mask_color.data()[i], b.mask_color.data()[i]) << f;
      ASSERT_EQ(a.mask_depth.data()[i], b.mask_depth.data()[i]) << f;
      ASSERT_EQ(a.trimap.data()[i], b.trimap.data()[i]) << f;
      ASSERT_EQ(a.depth_filled.data()[i], b.depth_filled.data()[i]) << f;
      ASSERT_EQ(a.nmd_class.data()[i], b.nmd_class.data()[i]) << f;
      ASSERT_EQ(a.plate_likeness.data()[i], b.plate_likeness.data()[i]) << f;
    }
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ForegroundPipelineTest);
