#include "matting/trimap.h"

#include <utility>

#include "core/errors.h"
#include "kernels/foreground/foreground.h"

namespace t3d::matting {

Fusion fusion_from_string(const std::string& name) {
  if (name == "intersection") return Fusion::Intersection;
  if (name == "union") return Fusion::Union;
  if (name == "adaptive") return Fusion::Adaptive;
  throw UsageError("unknown fusion '" + name + "' (intersection, union, adaptive)");
}

std::string to_string(Fusion f) {
  switch (f) {
    case Fusion::Intersection: return "intersection";
    case Fusion::Union: return "union";
    case Fusion::Adaptive: return "adaptive";
  }
  return "?";
}

BoundaryKernel boundary_kernel_from_string(const std::string& name) {
  if (name == "thin") return BoundaryKernel::Thin;
  if (name == "symmetric") return BoundaryKernel::Symmetric;
  if (name == "thesis") return BoundaryKernel::Thesis;
  throw UsageError("unknown boundary kernel '" + name + "' (thin, symmetric, thesis)");
}

std::string to_string(BoundaryKernel k) {
  switch (k) {
    case BoundaryKernel::Thin: return "thin";
    case BoundaryKernel::Symmetric: return "symmetric";
    case BoundaryKernel::Thesis: return "thesis";
  }
  return "?";
}

void TrimapOptions::validate() const {
  if (boundary_dot < -4 || boundary_dot > 6) throw UsageError("trimap: boundary_dot must be in -4..6");
  if (window_radius < 0 || window_radius > 8) throw UsageError("trimap: window_radius must be in 0..8");
  if (boundary_distance < 1) throw UsageError("trimap: boundary_distance must be >= 1");
  if (depth_interior_radius < 0 || depth_interior_radius > 8)
    throw UsageError("trimap: depth_interior_radius must be in 0..8");
  if (diamond_radius < 1 || diamond_radius > 8) throw UsageError("trimap: diamond_radius must be in 1..8");
  if (erode_iterations < 0 || erode_iterations > 16 || dilate_iterations < 0 || dilate_iterations > 16)
    throw UsageError("trimap: iterations must be in 0..16");
  if (camouflage_contrast < 0 || camouflage_contrast > 255)
    throw UsageError("trimap: camouflage_contrast must be in 0..255");
  if (camouflage_radius < 1 || camouflage_radius > 16) throw UsageError("trimap: camouflage_radius must be in 1..16");
  if (camouflage_interior < 1 || camouflage_interior > 16)
    throw UsageError("trimap: camouflage_interior must be in 1..16");
  if (detail_margin < 0 || detail_margin > 16) throw UsageError("trimap: detail_margin must be in 0..16");
  if (detail_contrast < 0 || detail_contrast > 255)
    throw UsageError("trimap: detail_contrast must be in 0..255");
  if (gap_contrast < 0 || gap_contrast > 255) throw UsageError("trimap: gap_contrast must be in 0..255");
  if (gap_grow < 0 || gap_grow > 8) throw UsageError("trimap: gap_grow must be in 0..8");
  if (gap_reach < 2 || gap_reach > 16) throw UsageError("trimap: gap_reach must be in 2..16");
  if (silhouette_grow < 0 || silhouette_grow > 8 || silhouette_shrink < 0 || silhouette_shrink > 8)
    throw UsageError("trimap: silhouette_grow and silhouette_shrink must be in 0..8");
  if (!(silhouette_chroma >= 0.f && silhouette_chroma <= 255.f))
    throw UsageError("trimap: silhouette_chroma must be in 0..255");
  if (!(silhouette_chroma_relative >= 0.f && silhouette_chroma_relative <= 1.f))
    throw UsageError("trimap: silhouette_chroma_relative must be in 0..1");
  if (silhouette_plate < 0 || silhouette_plate > 255) throw UsageError("trimap: silhouette_plate must be in 0..255");
}

TrimapGenerator::TrimapGenerator(TrimapOptions options) : opt_(options) { opt_.validate(); }

void TrimapGenerator::morph(const Image<std::uint8_t>& in, Image<std::uint8_t>& out,
                            int iterations, bool dilate, int radius) {
  const Device d = in.device();
  out.resize(in.width(), in.height(), d);
  if (iterations == 0) {
    out.copy_from(in);
    return;
  }
  scratch_.resize(in.width(), in.height(), d);
  // Ping-pong so that the last step lands in `out`.
  const Image<std::uint8_t>* src = &in;
  for (int i = 0; i < iterations; ++i) {
    Image<std::uint8_t>& dst = ((iterations - i) % 2 == 1) ? out : scratch_;
    morph_diamond(src->view(), dst.view(), radius, dilate, d);
    src = &dst;
  }
}

void TrimapGenerator::refine_silhouette(Image<std::uint8_t>& mask, const TrimapEvidence& evidence) {
  const Device d = mask.device();
  refined_.resize(mask.width(), mask.height(), d);
  auto step = [&](const Image<std::uint8_t>& e, bool grow) {
    silhouette_step(mask.cview(), e.cview(), refined_.view(), grow, opt_.silhouette_plate, d);
    std::swap(mask, refined_);  // move-swap: no copy
  };
  if (evidence.chroma)
    for (int i = 0; i < opt_.silhouette_grow; ++i) step(*evidence.chroma, true);
  if (evidence.color_deviation)
    for (int i = 0; i < opt_.silhouette_shrink; ++i) step(*evidence.color_deviation, false);
}

void TrimapGenerator::process(const Image<std::uint8_t>& mask_color,
                              const Image<std::uint8_t>& mask_depth, Image<std::uint8_t>& mask,
                              Image<std::uint8_t>& trimap, TrimapEvidence evidence) {
  const Device d = mask_color.device();
  if (mask_depth.device() != d || mask_depth.width() != mask_color.width() ||
      mask_depth.height() != mask_color.height())
    throw std::invalid_argument("TrimapGenerator: colour and depth masks differ");
  for (const Image<std::uint8_t>* e :
       {evidence.ahead, evidence.nmd_class, evidence.color_deviation, evidence.hole_votes, evidence.chroma})
    if (e && (e->device() != d || e->width() != mask_color.width() || e->height() != mask_color.height()))
      throw std::invalid_argument(
          "TrimapGenerator: depth-ahead mask, NMD classes, colour deviation, hole votes or chroma map differ from the masks");
  const int w = mask_color.width(), h = mask_color.height();
  boundary_.resize(w, h, d);
  mask.resize(w, h, d);
  trimap.resize(w, h, d);
  const bool adaptive = opt_.fusion == Fusion::Adaptive;
  const bool interior = adaptive && opt_.depth_interior_radius > 0;
  const bool rescue = adaptive && opt_.color_rescue && evidence.ahead != nullptr;
  const bool camo = adaptive && opt_.camouflage_contrast > 0 && evidence.color_deviation != nullptr;
  const bool noise = adaptive && opt_.noise_depth && evidence.nmd_class != nullptr;
  const bool holes = adaptive && opt_.hole_color && evidence.nmd_class && evidence.hole_votes &&
                     !evidence.hole_votes->empty() && evidence.hole_vote_frames > 0;
  if (noise) seed_.resize(w, h, d);
  FusionParams p{opt_.fusion, opt_.boundary_dot, opt_.window_radius,
                 opt_.boundary_distance * opt_.boundary_distance, interior ? 1 : 0, rescue ? 1 : 0,
                 camo ? opt_.camouflage_contrast : 0, opt_.camouflage_radius, noise ? 1 : 0,
                 holes ? evidence.hole_vote_frames / 2 + 1 : 0};  // a majority of the frames
  if (adaptive)
    mask_boundary(mask_depth.view(), boundary_.view(), opt_.boundary_dot, opt_.boundary_kernel, d);
  else
    boundary_.set_zero();
  if (interior || camo) {
    const Image<std::uint8_t>* measured = &mask_depth;
    if (evidence.nmd_class) {
      measured_.resize(w, h, d);
      measured_mask(mask_depth.view(), evidence.nmd_class->view(), measured_.view(), d);
      measured = &measured_;
    }
    if (interior) morph(*measured, interior_, opt_.depth_interior_radius, false, 1);  // 3x3 cross
    if (camo) morph(*measured, camo_interior_, opt_.camouflage_interior, false, 1);
  }
  fuse_masks(mask_color.view(), mask_depth.view(), boundary_.view(),
             noise || holes ? evidence.nmd_class->cview() : ImageView<const std::uint8_t>{},
             interior ? interior_.cview() : ImageView<const std::uint8_t>{},
             rescue ? evidence.ahead->cview() : ImageView<const std::uint8_t>{},
             camo ? evidence.color_deviation->cview() : ImageView<const std::uint8_t>{},
             camo ? camo_interior_.cview() : ImageView<const std::uint8_t>{},
             holes ? evidence.hole_votes->cview() : ImageView<const std::uint8_t>{}, mask.view(),
             noise ? seed_.view() : ImageView<std::uint8_t>{}, p, d);
  // With the noise-depth rule the trimap is built from the mask without it (FuseMasks' seed):
  // the rule decides the binary mask, and 99.6 % of the pixels it changes lie in the seed's
  // unknown band anyway (actor-1..7, NOTES-foreground.md, "Noise depth"). Dilating the ruled mask
  // narrowed the band (coverage 0.990 -> 0.982); eroding it moved the known foreground at gaps
  // between the arms and the torso and cost the mattes (temporal MSE 1.01 -> 1.03).
  const Image<std::uint8_t>& band_mask = noise ? seed_ : mask;
  morph(band_mask, eroded_, opt_.erode_iterations, false, opt_.diamond_radius);
  morph(band_mask, dilated_, opt_.dilate_iterations, true, opt_.diamond_radius);
  if (opt_.detail_margin > 0 && evidence.color_deviation) {
    coarse_.resize(w, h, d);
    trimap_from_morph(eroded_.view(), dilated_.view(), coarse_.view(), d);
    const bool gaps = opt_.gap_contrast > 0;
    if (gaps) {
      gaps_.resize(w, h, d);
      trimap_gap_lines(coarse_.cview(), evidence.color_deviation->cview(), gaps_.view(),
                       opt_.gap_contrast, opt_.gap_reach, d);
      if (opt_.gap_grow > 0) {
        scratch_.resize(w, h, d);
        morph_diamond(gaps_.cview(), scratch_.view(), opt_.gap_grow, true, d);
        std::swap(gaps_, scratch_);  // move-swap: no copy
      }
    }
    trimap_detail_band(coarse_.cview(), evidence.color_deviation->cview(),
                       gaps ? gaps_.cview() : ImageView<const std::uint8_t>{}, trimap.view(),
                       DetailBandParams{opt_.detail_contrast, opt_.detail_margin, gaps ? 1 : 0}, d);
  } else {
    trimap_from_morph(eroded_.view(), dilated_.view(), trimap.view(), d);
  }
  if (adaptive) refine_silhouette(mask, evidence);
}

}  // namespace t3d::matting
