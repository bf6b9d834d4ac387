#include "matting/preprocess.h"

#include <cmath>
#include <stdexcept>

#include "core/errors.h"
#include "kernels/foreground/foreground.h"

namespace t3d::matting {

void PreprocessOptions::validate() const {
  if (!(shadow_threshold_px >= 0.f)) throw UsageError("preprocess: shadow_threshold_px must be >= 0");
  if (!(min_shadow_width_px >= 0.f)) throw UsageError("preprocess: min_shadow_width_px must be >= 0");
  if (fill_pixels < 3 || fill_pixels > kMaxFillPixels)
    throw UsageError("preprocess: fill_pixels must be in 3..16");
  if (edge_search_px < 0 || edge_search_px > 8)
    throw UsageError("preprocess: edge_search_px must be in 0..8");
  if (split_margin_px < -1 || split_margin_px > 16)
    throw UsageError("preprocess: split_margin_px must be in -1..16");
  if (background_shadow_min_px < 0 || background_shadow_min_px > 16)
    throw UsageError("preprocess: background_shadow_min_px must be in 0..16");
  if (!(temporal_sigma > 0.f)) throw UsageError("preprocess: temporal_sigma must be > 0");
  if (!(temporal_range_steps >= 0.f && temporal_range_steps <= 64.f))
    throw UsageError("preprocess: temporal_range_steps must be in [0, 64]");
  if (bilateral_radius < 0 || bilateral_radius > kMaxBilateralRadius)
    throw UsageError("preprocess: bilateral_radius must be in 0..4");
  if (!(bilateral_sigma_space > 0.f) || !(bilateral_sigma_color > 0.f))
    throw UsageError("preprocess: bilateral sigmas must be > 0");
}

Preprocessor::Preprocessor(PreprocessOptions options) : opt_(options) {
  opt_.validate();
  // Gaussian tables, built once on the host and passed by value to both backends.
  const double s2 = 2.0 * double(opt_.bilateral_sigma_space) * opt_.bilateral_sigma_space;
  const double r2 = 2.0 * double(opt_.bilateral_sigma_color) * opt_.bilateral_sigma_color;
  tables_.radius = opt_.bilateral_radius;
  for (int t = 0; t < 3; ++t)
    for (int dy = -kMaxBilateralRadius; dy <= kMaxBilateralRadius; ++dy)
      for (int dx = -kMaxBilateralRadius; dx <= kMaxBilateralRadius; ++dx) {
        const double d2 = double(dx * dx + dy * dy + (t - 1) * (t - 1));
        tables_.space[t][dy + kMaxBilateralRadius][dx + kMaxBilateralRadius] =
            float(std::exp(-d2 / s2));
      }
  for (int d = 0; d < 256; ++d) tables_.range[d] = float(std::exp(-double(d) * d / r2));
  const double t2 = 2.0 * double(opt_.temporal_sigma) * opt_.temporal_sigma;
  temporal_w_[0] = temporal_w_[2] = float(std::exp(-1.0 / t2));
  temporal_w_[1] = 1.f;
}

ShadowParams Preprocessor::shadow_params(const ShadowGeometry& g) const {
  ShadowParams p{};
  p.fb_px_m = g.fx * g.baseline_m;
  p.depth_scale = g.depth_scale;
  p.threshold_px = opt_.shadow_threshold_px;
  p.min_width_px = opt_.min_shadow_width_px;
  p.fill_pixels = opt_.fill_pixels;
  p.edge_search_px = opt_.edge_search_px;
  p.vertical_vote = opt_.vertical_vote ? 1 : 0;
  p.split_margin_px = opt_.split_margin_px;
  p.bg_min_px = opt_.background_shadow_min_px;  // bg_nmixtures: process()
  for (int i = 0; i < 3; ++i) p.temporal_w[i] = temporal_w_[i];
  p.temporal_range_steps = opt_.temporal_range_steps;
  p.disp_c = g.disparity().c;
  return p;
}

void Preprocessor::process(const Frame* prev, const Frame& cur, const Frame* next,
                           const ShadowGeometry& geometry, Image<std::uint16_t>& filled,
                           Image<std::uint8_t>& nmd_class, const DepthBackground& background) const {
  const Device d = cur.depth.device();
  if (!opt_.temporal) prev = next = nullptr;
  for (const Frame* f : {prev, &cur, next}) {
    if (!f) continue;
    if (f->depth.device() != d || f->color.device() != d)
      throw std::invalid_argument("Preprocessor: frames on different devices");
    if (f->color.width() != cur.depth.width() || f->color.height() != cur.depth.height() ||
        f->depth.width() != cur.depth.width() || f->depth.height() != cur.depth.height())
      throw std::invalid_argument("Preprocessor: frames of different sizes");
  }
  filled.resize(cur.width(), cur.height(), d);
  nmd_class.resize(cur.width(), cur.height(), d);
  const ImageView<const std::uint16_t> none{};
  const ImageView<const Rgb8> no_color{};
  const ImageView<const std::uint16_t> depth[3] = {prev ? prev->depth.view() : none,
                                                    cur.depth.view(),
                                                    next ? next->depth.view() : none};
  const ImageView<const Rgb8> color[3] = {prev ? prev->color.view() : no_color, cur.color.view(),
                                          next ? next->color.view() : no_color};
  ShadowParams sp = shadow_params(geometry);
  ImageView<const Gauss1> bg{};
  if (background.model && !background.model->empty()) {
    if (background.model->device() != d)
      throw std::invalid_argument("Preprocessor: background depth model on another device");
    bg = background.model->cview();
    sp.bg_nmixtures = background.nmixtures;
  }
  nmd_classify_fill(depth[0], depth[1], depth[2], filled.view(), nmd_class.view(), bg, sp, d);
  nmd_noise_bilateral(depth, color, nmd_class.cview(), filled.view(), tables_, d);
}

}  // namespace t3d::matting
