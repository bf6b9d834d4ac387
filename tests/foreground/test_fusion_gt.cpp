// The adaptive fusion's two extensions (depth interior near the depth edge, colour rescue away
// from it; mask_impl.h FuseMasks) against the synthetic sequences' ground-truth alpha (> 0.5):
// on actor-2 (colour camouflage at the silhouette) and actor-3 (a hand flat on the wall, depth
// camouflage) each raises the fused mask's F-measure above the thesis' rule on the same masks.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>
#include <utility>

#include "datasets/generator.h"
#include "matting/foreground_pipeline.h"

using namespace t3d;

namespace {
struct Counts {
  double tp = 0, fp = 0, fn = 0;
  double f() const { return 2 * tp / (2 * tp + fp + fn); }
  void add(const Image<std::uint8_t>& m, const Image<float>& alpha) {
    for (std::size_t k = 0; k < m.size(); ++k) {
      const bool p = m.data()[k] != 0, t = alpha.data()[k] > 0.5f;
      tp += p && t;
      fp += p && !t;
      fn += !p && t;
    }
  }
};

// F of the default fusion (the pipeline's mask), of the thesis' rule, and of each extension
// alone, on frames [first, last] of `scene` (60 background frames).
void fusion_f(const std::string& scene, int first, int last, Counts& ours, Counts& thesis,
              Counts& interior_only, Counts& rescue_only) {
  synth::GenOptions g;
  g.frames = last + 2;
  auto gen = synth::make_generator(scene, g);
  matting::ForegroundPipeline pipe(gen->info(), matting::ForegroundOptions{});
  matting::TrimapOptions o_thesis, o_interior, o_rescue;
  o_thesis.depth_interior_radius = o_rescue.depth_interior_radius = 0;
  o_thesis.color_rescue = o_interior.color_rescue = false;
  matting::TrimapGenerator t_thesis(o_thesis), t_interior(o_interior), t_rescue(o_rescue);
  std::map<int, Image<float>> alpha;
  for (int i = 0; i <= last + 1; ++i) {
    synth::SynthFrame f;
    gen->render(i, f);
    f.frame.index = i;
    if (i >= first && i <= last) alpha[i] = std::move(f.gt.alpha);
    auto r = pipe.push(f.frame);
    if (!r || r->index < first || r->index > last) continue;
    ours.add(r->mask, alpha.at(r->index));
    Image<std::uint8_t> m, t;
    t_thesis.process(r->mask_color, r->mask_depth, m, t, {&r->mask_ahead, &r->nmd_class});
    thesis.add(m, alpha.at(r->index));
    t_interior.process(r->mask_color, r->mask_depth, m, t, {&r->mask_ahead, &r->nmd_class});
    interior_only.add(m, alpha.at(r->index));
    t_rescue.process(r->mask_color, r->mask_depth, m, t, {&r->mask_ahead, &r->nmd_class});
    rescue_only.add(m, alpha.at(r->index));
  }
}
}  // namespace

TEST(FusionGroundTruth, InteriorRaisesFUnderColourCamouflage) {
  Counts ours, thesis, interior, rescue;
  fusion_f("actor-2", 95, 115, ours, thesis, interior, rescue);
  std::cout << "actor-2 F: thesis " << thesis.f() << ", interior " << interior.f() << ", rescue "
            << rescue.f() << ", both " << ours.f() << "\n";
  EXPECT_GT(interior.f(), thesis.f() + 0.03);
  EXPECT_GT(ours.f(), thesis.f() + 0.03);
}

TEST(FusionGroundTruth, RescueRaisesFUnderDepthCamouflage) {
  Counts ours, thesis, interior, rescue;
  fusion_f("actor-3", 80, 105, ours, thesis, interior, rescue);
  std::cout << "actor-3 F: thesis " << thesis.f() << ", interior " << interior.f() << ", rescue "
            << rescue.f() << ", both " << ours.f() << "\n";
  EXPECT_GT(rescue.f(), thesis.f() + 0.05);
  EXPECT_GT(ours.f(), thesis.f() + 0.05);
}
