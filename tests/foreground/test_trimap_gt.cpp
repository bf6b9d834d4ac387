// The trimap's detail band (ours, mask_impl.h TrimapDetailBand, TrimapGapLines) against the
// synthetic ground truth of actor-1: hair-strand tips beyond the silhouette are fractional-alpha
// pixels that both masks call background, and the background seen between the arms and the
// body is called foreground by both. With the strand rule most of the tips enter the unknown
// band at the cost of few extra unknown pixels, most of them fractional themselves; the gap rule
// takes most of the background out of the known foreground.
#include <gtest/gtest.h>

#include <iostream>

#include "pipeline_gt.h"

using namespace t3d;

namespace {
struct TrimapCounts {
  double fractional = 0, covered = 0, unknown = 0, fg_wrong = 0;  // fg_wrong: known fg, alpha < 0.5
  void add(const Image<std::uint8_t>& t, const Image<float>& a) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      const float v = a.data()[k];
      const bool frac = v > 0.f && v < 1.f, u = t.data()[k] == 128;
      fractional += frac;
      covered += frac && u;
      unknown += u;
      fg_wrong += t.data()[k] == 255 && v < 0.5f;
    }
  }
  double coverage() const { return covered / fractional; }
};
}  // namespace

TEST(TrimapGroundTruth, DetailBandTakesHairTipsAndLimbGapsIntoTheUnknownBand) {
  const int first = 95, last = 110;
  matting::TrimapOptions off, strands;
  off.detail_margin = 0;
  strands.gap_contrast = 0;
  matting::TrimapGenerator plain(off), strands_only(strands);
  TrimapCounts c_off, c_strands, c_default;
  double added = 0, added_fractional = 0;  // by the strand rule
  bool deviation = true;
  int shrunk = 0;  // pixels unknown without the strand rule but not with it
  test::for_each_result("actor-1", first, last, [&](const matting::ForegroundResult& r, const Image<float>& a) {
    if (r.color_deviation.empty()) {  // the default pipeline computes it
      deviation = false;
      return;
    }
    const matting::TrimapEvidence e{&r.mask_ahead, &r.nmd_class, &r.color_deviation};
    Image<std::uint8_t> m, t_off, t_strands;
    plain.process(r.mask_color, r.mask_depth, m, t_off, e);
    strands_only.process(r.mask_color, r.mask_depth, m, t_strands, e);
    c_off.add(t_off, a);
    c_strands.add(t_strands, a);
    c_default.add(r.trimap, a);
    for (std::size_t k = 0; k < a.size(); ++k) {
      const bool on = t_strands.data()[k] == 128, was = t_off.data()[k] == 128;
      shrunk += was && !on;
      added += on && !was;
      added_fractional += on && !was && a.data()[k] > 0.f && a.data()[k] < 1.f;
    }
  });
  ASSERT_TRUE(deviation);
  EXPECT_EQ(shrunk, 0);  // the band only grows
  std::cout << "actor-1 frames " << first << "-" << last << ": coverage " << c_off.coverage()
            << " -> strands " << c_strands.coverage() << " -> with gaps (default) " << c_default.coverage()
            << "; unknown pixels " << c_off.unknown << " / " << c_strands.unknown << " / " << c_default.unknown
            << "; known fg with alpha < 0.5 " << c_off.fg_wrong << " / " << c_strands.fg_wrong << " / "
            << c_default.fg_wrong << "; " << added_fractional / added << " of the strand rule's pixels fractional\n";
  EXPECT_GT(c_strands.coverage(), c_off.coverage() + 0.02);  // the tips: 4-5 % of the fractional pixels
  EXPECT_LT(c_strands.unknown, 1.05 * c_off.unknown);        // a thin addition, not a wider band
  EXPECT_GT(added_fractional, 0.5 * added);                  // mostly pixels that need matting
  EXPECT_LT(c_default.fg_wrong, 0.7 * c_strands.fg_wrong);   // the gaps leave the known foreground
  EXPECT_GE(c_default.coverage(), c_strands.coverage());
}
