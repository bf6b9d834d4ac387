#include "kernels/foreground/foreground.h"

#include <stdexcept>
#include <string>

#include "core/dispatch.h"

namespace t3d {

namespace {
template <class A, class B>
void same_size(const A& a, const B& b, const char* what) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(what) + ": image sizes differ");
}
void check_mixtures(const GmmParams& p, int model_w, int w, const char* what) {
  if (p.nmixtures < 1 || p.nmixtures > kMaxMixtures)
    throw std::invalid_argument(std::string(what) + ": nmixtures must be in 1..8");
  if (model_w != w * p.nmixtures)
    throw std::invalid_argument(std::string(what) + ": model width must be width * nmixtures");
}
template <class V>
void optional_same(const V& v, const V& ref, const char* what) {
  if (!v.empty()) same_size(v, ref, what);
}
}  // namespace

void gmm_rgb_update(ImageView<const Rgb8> color, ImageView<GaussRgb> model,
                    ImageView<std::uint8_t> mask, const GmmParams& p, Device device,
                    ImageView<const std::uint8_t> hold) {
  same_size(color, mask, "gmm_rgb_update");
  if (!hold.empty()) same_size(hold, mask, "gmm_rgb_update (hold)");
  check_mixtures(p, model.width, color.width, "gmm_rgb_update");
  if (model.height != color.height) throw std::invalid_argument("gmm_rgb_update: model height");
  T3D_DISPATCH(device, gmm_rgb_update, color, model, mask, p, hold);
}

void color_shadow_suppress(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                           ImageView<std::uint8_t> mask, ImageView<const std::uint8_t> depth_mask,
                           ImageView<const std::uint8_t> nmd_class, const ColorShadowParams& p,
                           Device device) {
  same_size(color, mask, "color_shadow_suppress");
  if (p.depth_gate) {
    same_size(color, depth_mask, "color_shadow_suppress (depth mask)");
    same_size(color, nmd_class, "color_shadow_suppress (nmd class)");
  }
  if (p.nmixtures < 1 || p.nmixtures > kMaxMixtures || model.width != color.width * p.nmixtures ||
      model.height != color.height)
    throw std::invalid_argument("color_shadow_suppress: model size");
  T3D_DISPATCH(device, color_shadow_suppress, color, model, mask, depth_mask, nmd_class, p);
}

void gmm_depth_update(ImageView<const std::uint16_t> depth, ImageView<Gauss1> model,
                      ImageView<std::uint8_t> mask, const GmmParams& p, DepthToDisparity to_disp,
                      Device device, ImageView<const std::uint8_t> hold) {
  same_size(depth, mask, "gmm_depth_update");
  if (!hold.empty()) same_size(hold, mask, "gmm_depth_update (hold)");
  check_mixtures(p, model.width, depth.width, "gmm_depth_update");
  if (model.height != depth.height) throw std::invalid_argument("gmm_depth_update: model height");
  T3D_DISPATCH(device, gmm_depth_update, depth, model, mask, p, to_disp, hold);
}

void depth_ahead_mask(ImageView<const std::uint16_t> depth, ImageView<const Gauss1> model,
                      ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> ahead,
                      const DepthAheadParams& p, DepthToDisparity to_disp, Device device) {
  same_size(depth, ahead, "depth_ahead_mask");
  same_size(depth, nmd_class, "depth_ahead_mask (nmd class)");
  if (p.nmixtures < 1 || p.nmixtures > kMaxMixtures || model.width != depth.width * p.nmixtures ||
      model.height != depth.height)
    throw std::invalid_argument("depth_ahead_mask: model size");
  if (!(p.min_steps > 0.f)) throw std::invalid_argument("depth_ahead_mask: min_steps must be > 0");
  T3D_DISPATCH(device, depth_ahead_mask, depth, model, nmd_class, ahead, p, to_disp);
}

void color_deviation(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                     ImageView<std::uint8_t> deviation, int nmixtures, Device device) {
  same_size(color, deviation, "color_deviation");
  if (nmixtures < 1 || nmixtures > kMaxMixtures || model.width != color.width * nmixtures ||
      model.height != color.height)
    throw std::invalid_argument("color_deviation: model size");
  T3D_DISPATCH(device, color_deviation, color, model, deviation, nmixtures);
}

void plate_likeness(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                    ImageView<const std::uint8_t> ahead, ImageView<std::uint8_t> likeness,
                    const PlateParams& p, Device device) {
  same_size(color, likeness, "plate_likeness");
  if (ahead.data) same_size(color, ahead, "plate_likeness (ahead)");
  if (p.nmixtures < 1 || p.nmixtures > kMaxMixtures || model.width != color.width * p.nmixtures ||
      model.height != color.height)
    throw std::invalid_argument("plate_likeness: model size");
  if (!(p.s_lo > 0.f) || !(p.s_hi >= p.s_lo) || !(p.cd2_max > 0.f))
    throw std::invalid_argument("plate_likeness: needs 0 < s_lo <= s_hi and cd2_max > 0");
  T3D_DISPATCH(device, plate_likeness, color, model, ahead, likeness, p);
}

void chroma_foreground(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                       ImageView<std::uint8_t> chroma, const ChromaParams& p, Device device) {
  same_size(color, chroma, "chroma_foreground");
  if (p.nmixtures < 1 || p.nmixtures > kMaxMixtures || model.width != color.width * p.nmixtures ||
      model.height != color.height)
    throw std::invalid_argument("chroma_foreground: model size");
  if (!(p.min_e2 >= 0.f) || !(p.min_rel2 >= 0.f))
    throw std::invalid_argument("chroma_foreground: thresholds must be >= 0");
  T3D_DISPATCH(device, chroma_foreground, color, model, chroma, p);
}

void depth_hole_votes(ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> votes, Device device) {
  same_size(nmd_class, votes, "depth_hole_votes");
  T3D_DISPATCH(device, depth_hole_votes, nmd_class, votes);
}

void nmd_classify_fill(ImageView<const std::uint16_t> prev, ImageView<const std::uint16_t> cur,
                       ImageView<const std::uint16_t> next, ImageView<std::uint16_t> filled,
                       ImageView<std::uint8_t> nmd_class, ImageView<const Gauss1> background,
                       const ShadowParams& p, Device device) {
  same_size(cur, filled, "nmd_classify_fill");
  same_size(cur, nmd_class, "nmd_classify_fill");
  optional_same(prev, cur, "nmd_classify_fill (previous frame)");
  optional_same(next, cur, "nmd_classify_fill (next frame)");
  if (p.fill_pixels < 1 || p.fill_pixels > kMaxFillPixels)
    throw std::invalid_argument("nmd_classify_fill: fill_pixels must be in 1..16");
  if (!background.empty() &&
      (p.bg_nmixtures < 1 || p.bg_nmixtures > kMaxMixtures || !(p.disp_c > 0.f) ||
       background.width != cur.width * p.bg_nmixtures || background.height != cur.height))
    throw std::invalid_argument("nmd_classify_fill: background model size or disparity constant");
  T3D_DISPATCH(device, nmd_classify_fill, prev, cur, next, filled, nmd_class, background, p);
}

void nmd_noise_bilateral(const ImageView<const std::uint16_t> depth[3],
                         const ImageView<const Rgb8> color[3],
                         ImageView<const std::uint8_t> nmd_class, ImageView<std::uint16_t> filled,
                         const BilateralTables& tables, Device device) {
  same_size(depth[1], filled, "nmd_noise_bilateral");
  same_size(depth[1], nmd_class, "nmd_noise_bilateral");
  same_size(depth[1], color[1], "nmd_noise_bilateral (colour)");
  for (int f = 0; f < 3; f += 2) {
    optional_same(depth[f], depth[1], "nmd_noise_bilateral (neighbour frame)");
    if (depth[f].empty() != color[f].empty())
      throw std::invalid_argument("nmd_noise_bilateral: neighbour frame without colour");
    optional_same(color[f], color[1], "nmd_noise_bilateral (neighbour colour)");
  }
  if (tables.radius < 0 || tables.radius > kMaxBilateralRadius)
    throw std::invalid_argument("nmd_noise_bilateral: radius must be in 0..4");
  T3D_DISPATCH(device, nmd_noise_bilateral, depth, color, nmd_class, filled, tables);
}

void mask_boundary(ImageView<const std::uint8_t> mask, ImageView<std::uint8_t> boundary, int dot,
                   BoundaryKernel kernel, Device device) {
  same_size(mask, boundary, "mask_boundary");
  T3D_DISPATCH(device, mask_boundary, mask, boundary, dot, kernel);
}

void fuse_masks(ImageView<const std::uint8_t> color, ImageView<const std::uint8_t> depth,
                ImageView<const std::uint8_t> boundary, ImageView<const std::uint8_t> nmd_class,
                ImageView<const std::uint8_t> depth_interior,
                ImageView<const std::uint8_t> ahead, ImageView<const std::uint8_t> deviation,
                ImageView<const std::uint8_t> camo_interior, ImageView<const std::uint8_t> hole_votes,
                ImageView<std::uint8_t> out, ImageView<std::uint8_t> seed, const FusionParams& p,
                Device device) {
  same_size(color, out, "fuse_masks");
  same_size(depth, out, "fuse_masks");
  same_size(boundary, out, "fuse_masks");
  if (p.mode == Fusion::Adaptive && p.depth_interior) same_size(depth_interior, out, "fuse_masks (depth interior)");
  if (p.mode == Fusion::Adaptive && p.noise_depth) {
    same_size(nmd_class, out, "fuse_masks (nmd class)");
    same_size(seed, out, "fuse_masks (seed)");
  }
  if (p.mode == Fusion::Adaptive && p.hole_min_votes > 0) {
    same_size(nmd_class, out, "fuse_masks (nmd class)");
    same_size(hole_votes, out, "fuse_masks (hole votes)");
  }
  if (p.mode == Fusion::Adaptive && p.color_rescue) same_size(ahead, out, "fuse_masks (depth ahead)");
  if (p.mode == Fusion::Adaptive && p.camo_contrast > 0) {
    same_size(deviation, out, "fuse_masks (colour deviation)");
    same_size(camo_interior, out, "fuse_masks (camouflage interior)");
  }
  T3D_DISPATCH(device, fuse_masks, color, depth, boundary, nmd_class, depth_interior, ahead, deviation, camo_interior, hole_votes, out, seed, p);
}

void measured_mask(ImageView<const std::uint8_t> mask, ImageView<const std::uint8_t> nmd_class,
                   ImageView<std::uint8_t> out, Device device) {
  same_size(mask, out, "measured_mask");
  same_size(nmd_class, out, "measured_mask (nmd class)");
  T3D_DISPATCH(device, measured_mask, mask, nmd_class, out);
}

void morph_diamond(ImageView<const std::uint8_t> in, ImageView<std::uint8_t> out, int radius,
                   bool dilate, Device device) {
  same_size(in, out, "morph_diamond");
  if (radius < 0) throw std::invalid_argument("morph_diamond: negative radius");
  T3D_DISPATCH(device, morph_diamond, in, out, radius, dilate);
}

void trimap_from_morph(ImageView<const std::uint8_t> eroded, ImageView<const std::uint8_t> dilated,
                       ImageView<std::uint8_t> trimap, Device device) {
  same_size(eroded, trimap, "trimap_from_morph");
  same_size(dilated, trimap, "trimap_from_morph");
  T3D_DISPATCH(device, trimap_from_morph, eroded, dilated, trimap);
}

void trimap_detail_band(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> deviation,
                        ImageView<const std::uint8_t> gaps, ImageView<std::uint8_t> out,
                        const DetailBandParams& p, Device device) {
  same_size(in, out, "trimap_detail_band");
  same_size(deviation, out, "trimap_detail_band (deviation)");
  if (p.gaps) same_size(gaps, out, "trimap_detail_band (gaps)");
  if (in.data == out.data) throw std::invalid_argument("trimap_detail_band: in and out alias");
  if (p.margin < 0 || p.contrast < 0) throw std::invalid_argument("trimap_detail_band: negative parameter");
  T3D_DISPATCH(device, trimap_detail_band, in, deviation, gaps, out, p);
}

void trimap_gap_lines(ImageView<const std::uint8_t> trimap, ImageView<const std::uint8_t> deviation,
                      ImageView<std::uint8_t> out, int gap_contrast, int reach, Device device) {
  same_size(trimap, out, "trimap_gap_lines");
  same_size(deviation, out, "trimap_gap_lines (deviation)");
  if (reach < 2) throw std::invalid_argument("trimap_gap_lines: reach must be >= 2");
  T3D_DISPATCH(device, trimap_gap_lines, trimap, deviation, out, gap_contrast, reach);
}

void silhouette_step(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> evidence,
                     ImageView<std::uint8_t> out, bool grow, int max_deviation, Device device) {
  same_size(in, out, "silhouette_step");
  same_size(evidence, out, "silhouette_step (evidence)");
  if (in.data == out.data) throw std::invalid_argument("silhouette_step: in and out must differ");
  T3D_DISPATCH(device, silhouette_step, in, evidence, out, grow, max_deviation);
}

}  // namespace t3d
