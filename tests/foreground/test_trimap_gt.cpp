// The trimap's detail band (ours, mask_impl.h TrimapDetailBand) against the synthetic ground
// truth: on actor-1 the hair-strand tips beyond the silhouette are fractional-alpha pixels that
// both masks call background; with the detail band most of them enter the unknown band, at the
// cost of few extra unknown pixels, most of which are fractional themselves.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "datasets/generator.h"
#include "matting/foreground_pipeline.h"

using namespace t3d;

TEST(TrimapGroundTruth, DetailBandTakesHairTipsIntoTheUnknownBand) {
  synth::GenOptions g;
  const int first = 95, last = 110;
  g.frames = last + 2;
  auto gen = synth::make_generator("actor-1", g);
  matting::ForegroundPipeline pipe(gen->info(), matting::ForegroundOptions{});
  matting::TrimapOptions off;
  off.detail_margin = 0;
  matting::TrimapGenerator plain(off);
  std::map<int, Image<float>> alpha;
  double fractional = 0, covered_on = 0, covered_off = 0, unknown_on = 0, unknown_off = 0,
         added = 0, added_fractional = 0;
  for (int i = 0; i <= last + 1; ++i) {
    synth::SynthFrame f;
    gen->render(i, f);
    f.frame.index = i;
    if (i >= first && i <= last) alpha[i] = std::move(f.gt.alpha);
    auto r = pipe.push(f.frame);
    if (!r || r->index < first || r->index > last) continue;
    ASSERT_FALSE(r->color_deviation.empty());  // the default pipeline computes it
    Image<std::uint8_t> m, t_off;
    plain.process(r->mask_color, r->mask_depth, m, t_off, {&r->mask_ahead, &r->nmd_class});
    const Image<float>& a = alpha.at(r->index);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const bool frac = a.data()[k] > 0.f && a.data()[k] < 1.f;
      const bool on = r->trimap.data()[k] == 128, was = t_off.data()[k] == 128;
      ASSERT_TRUE(on || !was);  // the band only grows
      fractional += frac;
      covered_on += frac && on;
      covered_off += frac && was;
      unknown_on += on;
      unknown_off += was;
      added += on && !was;
      added_fractional += on && !was && frac;
    }
  }
  const double cov_on = covered_on / fractional, cov_off = covered_off / fractional;
  std::cout << "actor-1 frames " << first << "-" << last << ": coverage " << cov_off << " -> " << cov_on
            << ", unknown pixels +" << 100 * (unknown_on / unknown_off - 1) << " %, "
            << added_fractional / added << " of the added pixels fractional\n";
  EXPECT_GT(cov_on, cov_off + 0.02);               // the hair tips (4-5 % of the fractional pixels)
  EXPECT_LT(unknown_on, 1.05 * unknown_off);       // a thin addition, not a wider band
  EXPECT_GT(added_fractional, 0.5 * added);        // mostly pixels that need matting
}
