// Our extensions of the adaptive fusion (the depth interior near the depth edge and the colour
// rescue away from it, mask_impl.h FuseMasks; the thin boundary kernel, MaskBoundary) against the
// synthetic sequences' ground-truth alpha (> 0.5): on actor-2 (colour camouflage at the
// silhouette) and actor-3 (a hand flat on the wall, depth camouflage) each extension raises the
// fused mask's F-measure above the thesis' rule on the same masks; on actor-1 the thin kernel
// removes the depth mask's speckle at the background's own depth edges.
// The silhouette refinement raises F on actor-2 and leaves the trimap as it was.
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
// pipeline's own masks, on frames [first, last] of `scene` (60 background frames). The variants
// get no colour evidence, so neither the camouflage rule nor the silhouette refinement runs in
// them.
std::vector<Counts> fusion_f(const std::string& scene, int first, int last, Counts& ours,
                             const std::vector<matting::TrimapOptions>& variants,
                             const matting::ForegroundOptions& options = {}) {
  std::vector<matting::TrimapGenerator> fusions(variants.begin(), variants.end());
  std::vector<Counts> counts(variants.size());
  test::for_each_result(scene, first, last, [&](const matting::ForegroundResult& r, const Image<float>& alpha) {
    ours.add(r.mask, alpha);
    for (std::size_t k = 0; k < fusions.size(); ++k) {
      Image<std::uint8_t> m, t;
      fusions[k].process(r.mask_color, r.mask_depth, m, t, {&r.mask_ahead, &r.nmd_class});
      counts[k].add(m, alpha);
    }
  }, options);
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
  matting::ForegroundOptions no_refinement;  // ours as the variant: without the silhouette refinement
  no_refinement.trimap.silhouette_grow = no_refinement.trimap.silhouette_shrink = 0;
  Counts ours;
  const auto v = fusion_f("actor-1", 95, 110, ours, {symmetric}, no_refinement);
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

TEST(FusionGroundTruth, SilhouetteRefinementRaisesFAndLeavesTheTrimap) {
  // actor-2 as it walks in (cast shadows beside it, clothing close to the wall's colour): the
  // refinement's grow must take blended rim pixels (alpha > 0.5) that the colour mask's
  // 2.5-sigma test missed, not the shadows, which keep the background's chromaticity; the trimap
  // is built before it (src/matting/NOTES-foreground.md, "Silhouette refinement"). Measured
  // here: F 0.9778 -> 0.9867, misses 6,562 -> 2,646, false positives 5,236 -> 4,452.
  matting::ForegroundOptions off;
  off.trimap.silhouette_grow = off.trimap.silhouette_shrink = 0;
  std::map<int, Image<std::uint8_t>> trimap_off;
  Counts without, with;
  test::for_each_result("actor-2", 95, 110, [&](const matting::ForegroundResult& r, const Image<float>& alpha) {
    without.add(r.mask, alpha);
    trimap_off[r.index] = r.trimap.clone();
  }, off);
  int frames = 0;
  test::for_each_result("actor-2", 95, 110, [&](const matting::ForegroundResult& r, const Image<float>& alpha) {
    with.add(r.mask, alpha);
    const auto& t = trimap_off.at(r.index);
    for (std::size_t k = 0; k < t.size(); ++k) ASSERT_EQ(r.trimap.data()[k], t.data()[k]) << r.index;
    ++frames;
  });
  std::cout << "actor-2 F: refinement off " << without.f() << " (fp " << without.fp << ", fn " << without.fn
            << "), on " << with.f() << " (fp " << with.fp << ", fn " << with.fn << ")\n";
  EXPECT_EQ(frames, 16);
  EXPECT_GT(with.f(), without.f() + 0.005);
  EXPECT_LT(with.fn, 0.6 * without.fn);  // the grow finds missed foreground
  EXPECT_LT(with.fp, without.fp);        // without taking the shadows; the shrink drops some
}
