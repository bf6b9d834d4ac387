// SequenceWriter -> native reader round trip: every image byte-exact, gt and meta preserved,
// nothing visible before commit().
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

SequenceInfo small_info() {
  SequenceInfo info;
  info.width = 7;
  info.height = 5;
  info.fps = 15;
  info.depth_scale = 5000;
  info.intrinsics = {520.5f, 519.25f, 3.5f, 2.25f};
  info.background_frames = 1;
  info.sensor = "unit-test";
  return info;
}

Frame make_frame(int w, int h, int seed) {
  Frame f;
  f.color = Image<Rgb8>(w, h);
  f.depth = Image<std::uint16_t>(w, h);
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    f.color.data()[i] = {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
    f.depth.data()[i] = std::uint16_t(rng());  // full 16-bit range, including 0 and 65535
  }
  f.depth.data()[0] = 0;
  f.depth.data()[1] = 65535;
  return f;
}

GroundTruthFrame make_gt(int w, int h, int seed) {
  GroundTruthFrame g;
  std::mt19937 rng(seed);
  g.depth = Image<float>(w, h);
  g.alpha = Image<float>(w, h);
  g.foreground = Image<Rgb8>(w, h);
  g.nmd_label = Image<std::uint8_t>(w, h);
  g.object_id = Image<std::uint16_t>(w, h);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (std::size_t i = 0; i < g.depth.size(); ++i) {
    g.depth.data()[i] = 0.5f + 4.f * u(rng);
    g.alpha.data()[i] = u(rng);
    g.foreground.data()[i] = {std::uint8_t(rng()), 0, std::uint8_t(rng())};
    g.nmd_label.data()[i] = std::uint8_t(rng() % 6);
    g.object_id.data()[i] = std::uint16_t(rng());
  }
  g.alpha.data()[0] = 0.f;
  g.alpha.data()[1] = 1.f;
  return g;
}

template <typename T>
bool same(const Image<T>& a, const Image<T>& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data(), b.data(), a.bytes()) == 0;
}

}  // namespace

TEST(SequenceWriter, RoundTripIsByteExact) {
  test::TempDir tmp;
  const fs::path out = tmp / "seq";
  const SequenceInfo info = small_info();
  std::vector<Frame> frames;
  std::vector<GroundTruthFrame> gts;
  const nlohmann::json meta = {{"floor", {{"normal", {0, -1, 0}}, {"d", 1.25}}}, {"actor", "x"}};
  {
    io::SequenceWriter w(out, info, false);
    for (int i = 0; i < 3; ++i) {
      frames.push_back(make_frame(info.width, info.height, i));
      gts.push_back(make_gt(info.width, info.height, 100 + i));
    }
    w.write(frames[0], &gts[0]);
    w.write(frames[1], nullptr);  // no gt for this frame
    GroundTruthFrame partial;
    partial.depth = gts[2].depth.clone();  // only gt depth: other images skipped
    w.write(frames[2], &partial);
    w.set_meta(meta);
    EXPECT_FALSE(fs::exists(out)) << "output visible before commit";
    w.commit();
  }
  ASSERT_TRUE(fs::is_regular_file(out / "sequence.json"));
  // No temporary sibling left behind.
  int entries = 0;
  for (auto& e : fs::directory_iterator(tmp.path)) entries += 1, (void)e;
  EXPECT_EQ(entries, 1);

  auto r = io::open_sequence(out.string());
  const SequenceInfo& got = r->info();
  EXPECT_EQ(got.format, "tele3d");
  EXPECT_EQ(got.frames, 3);
  EXPECT_EQ(got.width, info.width);
  EXPECT_EQ(got.height, info.height);
  EXPECT_EQ(got.fps, info.fps);
  EXPECT_EQ(got.depth_scale, info.depth_scale);
  EXPECT_EQ(got.intrinsics.fx, info.intrinsics.fx);
  EXPECT_EQ(got.intrinsics.fy, info.intrinsics.fy);
  EXPECT_EQ(got.intrinsics.cx, info.intrinsics.cx);
  EXPECT_EQ(got.intrinsics.cy, info.intrinsics.cy);
  EXPECT_EQ(got.background_frames, 1);
  EXPECT_EQ(got.sensor, "unit-test");
  EXPECT_EQ(r->meta(), meta);
  for (int i = 0; i < 3; ++i) {
    const Frame f = r->read(i);
    EXPECT_TRUE(same(f.color, frames[i].color)) << "colour of frame " << i;
    EXPECT_TRUE(same(f.depth, frames[i].depth)) << "depth of frame " << i;
    EXPECT_EQ(f.index, i);
    EXPECT_EQ(f.depth_scale, info.depth_scale);
  }
  auto g0 = r->ground_truth(0);
  ASSERT_TRUE(g0.has_value());
  EXPECT_TRUE(same(g0->depth, gts[0].depth));  // float EXR: exact
  EXPECT_TRUE(same(g0->foreground, gts[0].foreground));
  EXPECT_TRUE(same(g0->nmd_label, gts[0].nmd_label));
  EXPECT_TRUE(same(g0->object_id, gts[0].object_id));
  ASSERT_EQ(g0->alpha.size(), gts[0].alpha.size());
  for (std::size_t i = 0; i < g0->alpha.size(); ++i) {
    // 16-bit quantization: exactly round(alpha*65535)/65535.
    const float want = std::lround(gts[0].alpha.data()[i] * 65535.f) / 65535.f;
    ASSERT_EQ(g0->alpha.data()[i], want) << i;
  }
  EXPECT_EQ(g0->alpha.data()[0], 0.f);
  EXPECT_EQ(g0->alpha.data()[1], 1.f);
  EXPECT_FALSE(r->ground_truth(1).has_value());
  auto g2 = r->ground_truth(2);
  ASSERT_TRUE(g2.has_value());
  EXPECT_TRUE(same(g2->depth, gts[2].depth));
  EXPECT_TRUE(g2->alpha.empty());
  EXPECT_TRUE(g2->object_id.empty());
}

TEST(SequenceWriter, UncommittedWriterLeavesNothing) {
  test::TempDir tmp;
  {
    io::SequenceWriter w(tmp / "seq", small_info(), false);
    w.write(make_frame(7, 5, 1));
  }
  EXPECT_TRUE(fs::is_empty(tmp.path));
}

TEST(SequenceWriter, ExistingOutputNeedsForce) {
  test::TempDir tmp;
  fs::create_directories(tmp / "seq");
  EXPECT_THROW(io::SequenceWriter(tmp / "seq", small_info(), false), UsageError);
  io::SequenceWriter w(tmp / "seq", small_info(), true);
  w.write(make_frame(7, 5, 1));
  w.commit();
  EXPECT_EQ(io::open_sequence((tmp / "seq").string())->size(), 1);
}

TEST(SequenceWriter, RejectsWrongFrameSize) {
  test::TempDir tmp;
  io::SequenceWriter w(tmp / "seq", small_info(), false);
  EXPECT_THROW(w.write(make_frame(8, 5, 1)), InputError);
}

TEST(SequenceWriter, RejectsInvalidIntrinsics) {
  test::TempDir tmp;
  SequenceInfo info = small_info();
  info.intrinsics.fx = NAN;
  EXPECT_THROW(io::SequenceWriter(tmp / "seq", info, false), InputError);
  info.intrinsics.fx = -1;
  EXPECT_THROW(io::SequenceWriter(tmp / "seq", info, false), InputError);
  EXPECT_TRUE(fs::is_empty(tmp.path));
}
