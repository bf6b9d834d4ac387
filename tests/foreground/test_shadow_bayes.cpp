// How well can any detector find the projector shadows in the synthetic sensor's labels? The
// Bayes oracle knows each pixel's label without jitter (label_here, which includes this frame's
// dropout draws) and the law of the sensor's lateral jitter (SensorDebug), and only not the
// jitter's draw; for an NMD pixel it predicts "shadow" where P(label = shadow | NMD) > 1/2, which
// gives the fewest expected errors of any rule. A detector sees less (the measured frame only),
// so it cannot expect fewer errors.
// The scene oracle knows the scene (label_here without its dropouts, and where dropouts may be
// drawn) but neither random draw: the jitter's nor the dropouts'. It is the best rule that uses
// the scene and the pixel's own observation; a detector could still learn a little about a
// dropout draw from the neighbours that measure the same source pixel, so it is not a strict
// bound, but it says how much of the oracle's lead comes from knowing the dropouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "core/ground_truth.h"
#include "datasets/generator.h"
#include "matting/preprocess.h"

using namespace t3d;

namespace {
double phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// P(round(mean + sigma g) = k), g standard normal.
double rounded_normal(int k, double mean, double sigma) {
  return phi((k + 0.5 - mean) / sigma) - phi((k - 0.5 - mean) / sigma);
}

// P(the source pixel measures no depth): 1 for every NMD label but the dropouts; where
// `know_dropouts` is false, a dropout site (label valid or dropout) has the dropout probability.
double nmd_probability(const synth::SensorDebug& d, int x, int y, bool know_dropouts) {
  const std::uint8_t c = d.label_here(x, y);
  if (!know_dropouts && (c == kNmdValid || c == kNmdDropout))
    return d.dropout_site(x, y) ? d.dropout_probability : 0.0;
  return c == kNmdValid ? 0.0 : 1.0;
}

// P(label = shadow | the pixel measured no depth), from the sensor's own jitter law.
double shadow_probability(const synth::SensorDebug& d, int x, int y, bool know_dropouts = true) {
  const double s = d.jitter_sigma(x, y), m = d.jitter_mean_x(x, y);
  if (s == 0) return d.label_here(x, y) == kNmdShadow;  // outside the edge band: no jitter
  const int W = d.label_here.width(), H = d.label_here.height();
  const int rx = int(std::ceil(std::fabs(m) + 6 * s)), ry = int(std::ceil(6 * s));
  double shadow = 0, nmd = 0;
  for (int l = -ry; l <= ry; ++l) {
    const double wy = rounded_normal(l, 0, s);
    const int sy = std::clamp(y + l, 0, H - 1);  // the sensor clamps its sources too
    for (int k = -rx; k <= rx; ++k) {
      const double w = wy * rounded_normal(k, m, s);
      const int sx = std::clamp(x + k, 0, W - 1);
      nmd += w * nmd_probability(d, sx, sy, know_dropouts);
      if (d.label_here(sx, sy) == kNmdShadow) shadow += w;
    }
  }
  return nmd > 0 ? shadow / nmd : 0;
}

struct Errors {
  double tp = 0, fp = 0, fn = 0;
  double p() const { return tp / (tp + fp); }
  double r() const { return tp / (tp + fn); }
  double errors() const { return fp + fn; }
  void merge(const Errors& o) { tp += o.tp, fp += o.fp, fn += o.fn; }
  void add(bool predicted, bool truth) {
    tp += predicted && truth;
    fp += predicted && !truth;
    fn += !predicted && truth;
  }
};
}  // namespace

// actor-1 ... actor-7, four frames each with the person in view (the eval's 200-frame videos
// with 60 background frames), the default shadow rules against the oracle.
TEST(ShadowBayesOracle, NoDetectorExpectsFewerErrorsAndTheOracleIsCalibrated) {
  Errors ours, oracle, scene;
  Errors strict[4];  // the oracle with a higher threshold: P(shadow) > 0.6, 0.7, 0.8, 0.9
  Errors scene_at[9];  // the scene oracle at P(shadow) > 0.5, 0.55, ..., 0.9
  double expected_oracle_errors = 0, expected_scene_errors = 0, shadows = 0;
  matting::PreprocessOptions opt;
  opt.temporal = false;  // classification only; the filling does not change the classes
  for (int n = 1; n <= 7; ++n) {
    synth::GenOptions g;
    g.frames = 200;
    auto gen = synth::make_generator("actor-" + std::to_string(n), g);
    const SequenceInfo& info = gen->info();
    const matting::ShadowGeometry geo{info.intrinsics.fx, info.baseline_m, info.depth_scale};
    Errors video_ours, video_oracle;
    for (int i : {80, 110, 140, 170}) {
      synth::SynthFrame f;
      gen->render(i, f, {true, false, true});
      ASSERT_FALSE(f.debug.label_here.empty());
      Image<std::uint16_t> filled;
      Image<std::uint8_t> cls;
      matting::Preprocessor(opt).process(nullptr, f.frame, nullptr, geo, filled, cls);
      for (int y = 0; y < cls.height(); ++y)
        for (int x = 0; x < cls.width(); ++x) {
          if (f.frame.depth(x, y) != 0) continue;  // the NMD pixels, as `eval masks` scores them
          const bool truth = f.gt.nmd_label(x, y) == kNmdShadow;
          const double p = shadow_probability(f.debug, x, y);
          video_ours.add(cls(x, y) == kClassShadow, truth);
          video_oracle.add(p > 0.5, truth);
          for (int k = 0; k < 4; ++k) strict[k].add(p > 0.6 + 0.1 * k, truth);
          expected_oracle_errors += std::min(p, 1 - p);
          const double ps = shadow_probability(f.debug, x, y, false);
          scene.add(ps > 0.5, truth);
          for (int k = 0; k < 9; ++k) scene_at[k].add(ps > 0.5 + 0.05 * k, truth);
          expected_scene_errors += std::min(ps, 1 - ps);
          shadows += truth;
        }
    }
    std::cout << "actor-" << n << ": ours P " << video_ours.p() << " R " << video_ours.r()
              << "; oracle P " << video_oracle.p() << " R " << video_oracle.r() << "\n";
    ours.merge(video_ours);
    oracle.merge(video_oracle);
  }
  std::cout << "all: ours P " << ours.p() << " R " << ours.r() << " errors " << ours.errors()
            << "; oracle P " << oracle.p() << " R " << oracle.r() << " errors " << oracle.errors()
            << " (expected " << expected_oracle_errors << "); shadow pixels " << shadows
            << "; P, R >= 0.95 allow at most " << 0.05 * shadows + 0.05 / 0.95 * shadows << "\n";
  for (int k = 0; k < 4; ++k)
    std::cout << "oracle, P(shadow) > " << 0.6 + 0.1 * k << ": P " << strict[k].p() << " R "
              << strict[k].r() << "\n";
  std::cout << "scene oracle: P " << scene.p() << " R " << scene.r() << " errors "
            << scene.errors() << " (expected " << expected_scene_errors << ")\n";
  for (int k = 0; k < 9; ++k)
    std::cout << "scene oracle, P(shadow) > " << 0.5 + 0.05 * k << ": P " << scene_at[k].p()
              << " R " << scene_at[k].r() << " errors " << scene_at[k].errors() << "\n";
  ASSERT_GT(shadows, 10000) << "the frames must show projector shadows";
  // Calibration: the oracle's realised errors match the errors its probabilities predict, which
  // holds only if the jitter law in SensorDebug is the one the sensor draws from.
  EXPECT_NEAR(oracle.errors(), expected_oracle_errors, 0.05 * expected_oracle_errors);
  EXPECT_LE(oracle.errors(), ours.errors());
  // The scene oracle is calibrated only if the dropout law (a draw with dropout_probability at
  // each dropout site) is the sensor's, and it knows less than the oracle, so it expects more
  // errors.
  EXPECT_NEAR(scene.errors(), expected_scene_errors, 0.05 * expected_scene_errors);
  EXPECT_GE(expected_scene_errors, expected_oracle_errors);
}
