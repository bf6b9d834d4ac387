#pragma once
// Measures of foreground extraction against ground truth (tele3d eval masks):
//  - binary masks: the changedetection.net measures from summed confusion counts (per video);
//  - trimaps: coverage of fractional alpha by the unknown band, known-region errors, band width;
//  - shadow detection: precision/recall of "shadow" against the ground-truth NMD labels;
//  - hole filling: error of the filled depth against ground truth, in mm and quantization steps.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/image.h"

namespace t3d::eval {

// Binary confusion counts; foreground = mask != 0, truth = alpha > 0.5.
struct BinaryCounts {
  double tp = 0, fp = 0, tn = 0, fn = 0;
  void add(const Image<std::uint8_t>& mask, const Image<float>& alpha);
  BinaryCounts& operator+=(const BinaryCounts& o);
  // changedetection.net: recall, specificity, fpr, fnr, pwc (percent), precision, f_measure.
  nlohmann::json measures() const;
};

// Trimap (255 fg, 0 bg, 128 unknown) against alpha.
struct TrimapCounts {
  double fractional = 0;          // pixels with 0 < alpha < 1
  double fractional_unknown = 0;  // ... of which in the unknown band
  double fractional_bg = 0;       // ... of which marked known background (beyond the band)
  double fractional_faint = 0;    // ... of which alpha < 0.1 (faint hair-strand coverage)
  double fractional_faint_unknown = 0;  // ... faint ones in the unknown band
  double known_fg = 0, known_fg_wrong = 0;  // trimap 255; of which alpha < 0.5
  double known_bg = 0, known_bg_wrong = 0;  // trimap 0; of which alpha > 0.5
  double unknown = 0;             // unknown pixels
  double contour = 0;             // ground-truth contour pixels (alpha > 0.5, a 4-neighbour not)
  void add(const Image<std::uint8_t>& trimap, const Image<float>& alpha);
  TrimapCounts& operator+=(const TrimapCounts& o);
  // unknown_coverage, known_fg_error, known_bg_error, unknown_width_px (= unknown / contour),
  // fractional_in_bg / fractional_in_fg (where the uncovered fractional pixels are),
  // unknown_coverage_alpha_ge_0.1 (coverage of the pixels with 0.1 <= alpha < 1).
  nlohmann::json measures() const;
};

// Shadow detection over pixels without measured depth: predicted = nmd_class == 1, truth =
// ground-truth label == kNmdShadow.
struct ShadowCounts {
  double tp = 0, fp = 0, fn = 0;
  void add(const Image<std::uint8_t>& nmd_class, const Image<std::uint8_t>& gt_label,
           const Image<std::uint16_t>& raw_depth);
  ShadowCounts& operator+=(const ShadowCounts& o);
  double precision() const;
  double recall() const;
};

// Errors of filled depth at the raw NMD pixels with ground truth, split by the ground-truth
// label: shadow and everything else ("noise"). Steps: the sensor's depth quantization at the
// true depth, z^2 / (fx * baseline * subpixel).
struct HoleErrors {
  std::vector<float> shadow_mm, noise_mm, shadow_steps, noise_steps;
  void add(const Image<std::uint16_t>& filled, const Image<std::uint16_t>& raw_depth,
           const Image<float>& gt_depth_m, const Image<std::uint8_t>& gt_label, float depth_scale,
           float fx, float baseline_m, float subpixel);
  void merge(const HoleErrors& o);
  // shadow_mae_mm, shadow_median_mm, shadow_median_steps, noise_* likewise, counts.
  nlohmann::json measures() const;
};

// Mean of each numeric field over several JSON objects with the same keys.
nlohmann::json average_measures(const std::vector<nlohmann::json>& per_video);

}  // namespace t3d::eval
