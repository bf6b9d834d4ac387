// Our extensions of the adaptive fusion (the depth interior near the depth edge and the colour
// rescue away from it, mask_impl.h FuseMasks; the thin boundary kernel, MaskBoundary) against the
// synthetic sequences' ground-truth alpha (> 0.5): on actor-2 (colour camouflage at the
// silhouette) and actor-3 (a hand flat on the wall, depth camouflage) each extension raises the
// fused mask's F-measure above the thesis' rule on the same masks; on actor-1 the thin kernel
// removes the depth mask's speckle at the background's own depth edges.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pipeline_gt.h"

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

// F of the default fusion (the pipeline's mask) and of each variant in `variants`, run on the
// pipeline's own masks, on frames [first, last] of `scene` (60 background frames).
std::vector<Counts> fusion_f(const std::string& scene, int first, int last, Counts& ours,
                             const std::vector<matting::TrimapOptions>& variants) {
  std::vector<matting::TrimapGenerator> fusions(variants.begin(), variants.end());
  std::vector<Counts> counts(variants.size());
  test::for_each_result(scene, first, last, [&](const matting::ForegroundResult& r, const Image<float>& alpha) {
    ours.add(r.mask, alpha);
    for (std::size_t k = 0; k < fusions.size(); ++k) {
      Image<std::uint8_t> m, t;
      fusions[k].process(r.mask_color, r.mask_depth, m, t, {&r.mask_ahead, &r.nmd_class});
      counts[k].add(m, alpha);
    }
  });
  return counts;
}

// The thesis' rule with the boundary kernel, and each of our extensions alone.
matting::TrimapOptions thesis_rule() {
  matting::TrimapOptions o;
  o.boundary_kernel = BoundaryKernel::Symmetric;
  o.depth_interior_radius = 0;
  o.color_rescue = false;
  o.noise_depth = false;
  return o;
}
matting::TrimapOptions with_interior() {
  auto o = thesis_rule();
  o.depth_interior_radius = matting::TrimapOptions{}.depth_interior_radius;
  return o;
}
matting::TrimapOptions with_rescue() {
  auto o = thesis_rule();
  o.color_rescue = true;
  return o;
}

// On frames [first, last] of `scene`: the extension `which` (1 interior, 2 rescue) alone and the
// default fusion each raise F above the thesis' rule by more than `gain`.
void expect_extension_gain(const std::string& scene, int first, int last, int which, double gain) {
  Counts ours;
  const auto v = fusion_f(scene, first, last, ours, {thesis_rule(), with_interior(), with_rescue()});
  std::cout << scene << " F: thesis " << v[0].f() << ", interior " << v[1].f() << ", rescue " << v[2].f()
            << ", default " << ours.f() << "\n";
  EXPECT_GT(v[which].f(), v[0].f() + gain);
  EXPECT_GT(ours.f(), v[0].f() + gain);
}
}  // namespace

TEST(FusionGroundTruth, InteriorRaisesFUnderColourCamouflage) {
  expect_extension_gain("actor-2", 95, 115, 1, 0.03);
}

TEST(FusionGroundTruth, RescueRaisesFUnderDepthCamouflage) {
  expect_extension_gain("actor-3", 80, 105, 2, 0.05);
}

TEST(FusionGroundTruth, ThinBoundaryDropsDepthSpeckleAtBackgroundEdges) {
  // actor-1: the chair's outline and a shelf edge flicker between two depths (lateral noise), so
  // the depth mask has 1-2 px speckle there, ~160 px per frame, which the symmetric kernel never
  // marks as boundary. With the thin kernel (the default) those pixels take the colour mask.
  matting::TrimapOptions symmetric;
  symmetric.boundary_kernel = BoundaryKernel::Symmetric;
  Counts ours;
  const auto v = fusion_f("actor-1", 95, 110, ours, {symmetric});
  std::cout << "actor-1 F: symmetric kernel " << v[0].f() << " (fp " << v[0].fp << "), thin (default) "
            << ours.f() << " (fp " << ours.fp << ")\n";
  EXPECT_GT(ours.f(), v[0].f() + 0.002);
  EXPECT_LT(ours.fp, 0.8 * v[0].fp);
  EXPECT_LE(ours.fn, 1.05 * v[0].fn);  // the speckle was no foreground: recall is not paid for it
}

TEST(FusionGroundTruth, NoiseDepthDropsTheBlendedRimOfNoiseFilledPixels) {
  // Near the silhouette the colour mask takes blended rim pixels (alpha < 0.5) for foreground;
  // where stage 2 filled their depth as noise, the depth mask (the joint-bilateral fill's
  // colour-matched choice) is right more often (src/matting/NOTES-foreground.md, "Noise depth").
  matting::TrimapOptions off, on;
  off.noise_depth = false;
  on.noise_depth = true;
  for (const char* scene : {"actor-1", "actor-5"}) {
    Counts ours;
    const auto v = fusion_f(scene, 95, 110, ours, {off, on});
    std::cout << scene << " F: noise depth off " << v[0].f() << " (fp " << v[0].fp << ", fn " << v[0].fn
              << "), on " << v[1].f() << " (fp " << v[1].fp << ", fn " << v[1].fn << ")\n";
    EXPECT_GT(v[1].f(), v[0].f() + 0.0005) << scene;
    EXPECT_LT(v[1].fp, v[0].fp) << scene;
  }
}
