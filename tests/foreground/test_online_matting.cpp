// The online pipeline (stages 1-3 + temporal matting, matting/online_matting.h) on every device:
// two frames of latency, every frame once and in order, the alphas of the explicit composition
// of ForegroundPipeline and TemporalMatting (previous, current, next frame), with and without
// the plate prior, CPU parity.
#include <algorithm>
#include <cmath>

#include "device_test.h"
#include "matting/online_matting.h"
#include "scenes.h"

using namespace t3d;
using matting::ForegroundOptions;
using matting::ForegroundPipeline;
using matting::ForegroundResult;
using matting::OnlineAlpha;
using matting::OnlineMatting;

namespace {
constexpr int kFrames = 18, kBackground = 10;

Frame box_frame(const test::BoxScene& s, int t) {
  return s.frame(t, t >= kBackground, t >= kBackground ? t - kBackground : 0);
}

std::vector<OnlineAlpha> run_online(const test::BoxScene& s, Device d, const TemporalMattingOptions& m = {}) {
  ForegroundOptions o;
  o.device = d;
  OnlineMatting online(s.info(kFrames, kBackground), o, m);
  std::vector<OnlineAlpha> out;
  for (int t = 0; t < kFrames; ++t) {
    std::vector<OnlineAlpha> got = online.push(box_frame(s, t));
    EXPECT_EQ(got.size(), t >= 2 ? 1u : 0u) << "push " << t;  // two frames of latency
    for (auto& a : got) {
      EXPECT_EQ(a.index, t - 2);
      out.push_back(std::move(a));
    }
  }
  for (auto& a : online.flush()) out.push_back(std::move(a));
  EXPECT_TRUE(online.flush().empty());
  return out;
}

// The explicit composition of the stages, against which the online pipeline's alphas must agree;
// with plate_weight > 0 also stage 1's clean-plate likeness passed to the solve (MatteFrame::plate).
// Returns the online alphas.
std::vector<OnlineAlpha> expect_the_explicit_composition(const test::BoxScene& s, Device device,
                                                         const TemporalMattingOptions& m) {
  std::vector<OnlineAlpha> online = run_online(s, device, m);
  EXPECT_EQ(int(online.size()), kFrames);
  if (int(online.size()) != kFrames) return online;
  // Reference: all stage 1-3 results first, then temporal matting frame by frame with the
  // neighbours (none before the first and after the last frame), each frame's colour passed
  // through the matting's input (the temporal colour denoising) once, in order.
  ForegroundOptions o;
  o.device = device;
  o.plate_likeness = m.plate_weight > 0;
  ForegroundPipeline p(s.info(kFrames, kBackground), o);
  std::vector<ForegroundResult> fg;
  std::vector<Image<Rgb8>> color;
  TemporalMatting tm(m);
  for (int t = 0; t < kFrames; ++t) {
    const Frame f = box_frame(s, t);
    color.push_back(tm.input_colour(f.color, device));
    if (auto r = p.push(f)) fg.push_back(std::move(*r));
  }
  fg.push_back(std::move(*p.flush()));
  int unknown_frames = 0;
  for (int t = 0; t < kFrames; ++t) {
    const MatteFrame prev = t > 0 ? MatteFrame{&color[t - 1], &fg[t - 1].trimap} : MatteFrame{};
    const MatteFrame next = t + 1 < kFrames ? MatteFrame{&color[t + 1], &fg[t + 1].trimap} : MatteFrame{};
    const Image<float> want =
        tm.process(prev, {&color[t], &fg[t].trimap, &fg[t].plate_likeness}, next, device).to(Device::CPU);
    const OnlineAlpha& a = online[t];
    EXPECT_EQ(a.index, t);
    EXPECT_EQ(a.background_frame, t < kBackground);
    EXPECT_EQ(a.alpha.width(), s.width);
    EXPECT_EQ(a.alpha.device(), Device::CPU);
    if (a.index != t || a.alpha.width() != s.width || a.alpha.device() != Device::CPU) return online;
    const Image<std::uint8_t> tri = fg[t].trimap.to(Device::CPU);
    unknown_frames += std::count(tri.data(), tri.data() + tri.size(), std::uint8_t(128)) > 0;
    // CPU: bit for bit. CUDA: the block CG adds window products with atomics, whose order (and so
    // the last bits of a sum) differs between two launches of the same system; seen at 1 ulp.
    const float tol = device == Device::CPU ? 0.0f : 1e-6f;
    float worst = 0;
    for (std::size_t i = 0; i < want.size(); ++i) worst = std::max(worst, std::abs(a.alpha.data()[i] - want.data()[i]));
    EXPECT_LE(worst, tol) << "frame " << t;
  }
  EXPECT_GE(unknown_frames, kFrames - kBackground);  // the box frames were matted, not just labelled
  return online;
}
}  // namespace

class OnlineMattingTest : public test::DeviceTest {};

TEST_P(OnlineMattingTest, EveryFrameOnceInOrderAsTheExplicitComposition) {
  test::BoxScene s;
  s.noise_sigma = 4;
  expect_the_explicit_composition(s, device(), {});
}

// The plate prior's path through the online pipeline: the likeness reaches the solve (the alphas
// differ from the run without it) and the composition still holds.
TEST_P(OnlineMattingTest, WithThePlatePriorAsTheExplicitComposition) {
  test::BoxScene s;
  s.noise_sigma = 4;
  TemporalMattingOptions m;
  m.plate_weight = 1;  // the box's band is mostly near known background: the strongest weight
  const std::vector<OnlineAlpha> with = expect_the_explicit_composition(s, device(), m);
  const std::vector<OnlineAlpha> without = run_online(s, device());
  ASSERT_EQ(with.size(), without.size());
  double changed = 0;
  for (std::size_t f = 0; f < with.size(); ++f)
    for (std::size_t i = 0; i < with[f].alpha.size(); ++i)
      changed = std::max(changed, double(std::fabs(with[f].alpha.data()[i] - without[f].alpha.data()[i])));
  EXPECT_GT(changed, 1e-3);
}

TEST_P(OnlineMattingTest, MatchesTheCpuBackend) {
  if (device() == Device::CPU) GTEST_SKIP() << "parity of a device with the CPU";
  test::BoxScene s;
  s.noise_sigma = 4;
  const std::vector<OnlineAlpha> ref = run_online(s, Device::CPU), got = run_online(s, device());
  ASSERT_EQ(ref.size(), got.size());
  double worst = 0;
  for (std::size_t f = 0; f < ref.size(); ++f)
    for (std::size_t i = 0; i < ref[f].alpha.size(); ++i)
      worst = std::max(worst, double(std::fabs(ref[f].alpha.data()[i] - got[f].alpha.data()[i])));
  EXPECT_LE(worst, 1e-4);  // the block solver's CPU/CUDA tolerance (block_matting.h)
}

T3D_INSTANTIATE_DEVICE_TEST(OnlineMattingTest);
