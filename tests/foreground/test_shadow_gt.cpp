// Shadow detection against an independent oracle: the synthetic sensor's ground-truth NMD
// labels (projector shadow, traced from the projector, label 1) on actor-1 frames with the
// person in view. Yu's literal rule (edge_search_px 0) against the default edge search.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "core/ground_truth.h"
#include "datasets/generator.h"
#include "matting/preprocess.h"

using namespace t3d;

namespace {
struct PR {
  double tp = 0, fp = 0, fn = 0;
  double p() const { return tp / (tp + fp); }
  double r() const { return tp / (tp + fn); }
  double f() const { return 2 * p() * r() / (p() + r()); }
};

// Shadow detection with options `a` and `b` on frames `at` of `scene` (`frames` long; scanline rules,
// no temporal filling), tallied against the ground-truth labels of the NMD pixels. With
// b_background, `b` also gets a depth background model: one Gaussian per pixel at the depth of
// the background-only frame 0 (none where it measured nothing).
void tally(const std::string& scene, matting::PreprocessOptions a, matting::PreprocessOptions b,
           PR& pa, PR& pb, bool b_background = false, int frames = 120,
           std::vector<int> at = {80, 95, 110}) {
  synth::GenOptions g;
  g.frames = frames;
  auto gen = synth::make_generator(scene, g);
  const SequenceInfo& info = gen->info();
  const matting::ShadowGeometry geo{info.intrinsics.fx, info.baseline_m, info.depth_scale,
                                    info.disparity_subpixel};
  a.temporal = b.temporal = false;
  const DepthToDisparity to_disp = geo.disparity();
  Image<Gauss1> model;
  if (b_background) {
    synth::SynthFrame f0;
    gen->render(0, f0, {false, false, false});
    model = Image<Gauss1>(f0.frame.depth.width(), f0.frame.depth.height(), Device::CPU);
    for (int y = 0; y < model.height(); ++y)
      for (int x = 0; x < model.width(); ++x) {
        const std::uint16_t raw = f0.frame.depth(x, y);
        model(x, y) = Gauss1{1.f, raw ? 1.f : 0.f, raw ? to_disp(raw) : 0.f, 4.f};
      }
  }
  const matting::DepthBackground background{b_background ? &model : nullptr, 1};
  for (int i : at) {
    synth::SynthFrame f;
    gen->render(i, f, {true, false, false});
    ASSERT_FALSE(f.gt.nmd_label.empty());
    for (int v = 0; v < 2; ++v) {
      Image<std::uint16_t> filled;
      Image<std::uint8_t> cls;
      matting::Preprocessor(v ? b : a)
          .process(nullptr, f.frame, nullptr, geo, filled, cls, v ? background : matting::DepthBackground{});
      PR& c = v ? pb : pa;
      for (std::size_t k = 0; k < cls.size(); ++k) {
        if (f.frame.depth.data()[k] != 0) continue;
        const bool p = cls.data()[k] == kClassShadow, t = f.gt.nmd_label.data()[k] == kNmdShadow;
        c.tp += p && t;
        c.fp += p && !t;
        c.fn += !p && t;
      }
    }
  }
}
}  // namespace

TEST(ShadowGroundTruth, EdgeSearchRaisesRecallAndFOnAnActorSequence) {
  matting::PreprocessOptions literal, search;
  literal.edge_search_px = 0;
  search.edge_search_px = 2;
  literal.vertical_vote = search.vertical_vote = false;  // the scanline rules (the vote: next test)
  PR yu, ours;
  tally("actor-1", literal, search, yu, ours);
  std::cout << "Yu: P " << yu.p() << " R " << yu.r() << "; edge search 2: P " << ours.p() << " R "
            << ours.r() << "\n";
  ASSERT_GT(yu.tp + yu.fn, 1000) << "the frames must show projector shadows";
  EXPECT_GT(ours.r(), yu.r() + 0.02);
  EXPECT_GT(ours.f(), yu.f());
}

// The vertical vote (rows above and below vote on a run's class) against the same labels, with
// the default edge search: the F-measure of shadow detection must rise.
TEST(ShadowGroundTruth, VerticalVoteRaisesFOnAnActorSequence) {
  matting::PreprocessOptions no_vote, vote;
  no_vote.vertical_vote = false;
  vote.vertical_vote = true;
  PR off, on;
  tally("actor-7", no_vote, vote, off, on);  // actor-7: close to the camera, wide shadows
  std::cout << "no vote: P " << off.p() << " R " << off.r() << "; vote: P " << on.p() << " R "
            << on.r() << "\n";
  ASSERT_GT(off.tp + off.fn, 1000) << "the frames must show projector shadows";
  EXPECT_GT(on.f(), off.f());
}

// The background rule (a run inside the shadow its occluder casts on the background's depth)
// against the same labels, on actor-1 as `eval masks` scores it (200 frames), where the gaps
// between the torso and the arms lie wholly in shadow, which Yu's width (from the arm right of
// them) calls noise. Recall must rise by at least 0.03 and F with it.
TEST(ShadowGroundTruth, BackgroundRuleFindsGapsInShadowOnAnActorSequence) {
  matting::PreprocessOptions yu, ours;
  yu.background_shadow_min_px = 0;
  PR off, on;
  tally("actor-1", yu, ours, off, on, true, 200, {110, 140, 170});
  std::cout << "no background rule: P " << off.p() << " R " << off.r() << "; rule: P " << on.p()
            << " R " << on.r() << "\n";
  ASSERT_GT(off.tp + off.fn, 1000) << "the frames must show projector shadows";
  EXPECT_GT(on.r(), off.r() + 0.03);
  EXPECT_GT(on.f(), off.f());
}
