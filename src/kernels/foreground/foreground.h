#pragma once
// Foreground extraction kernels on either backend (thesis 4.2-4.4); the device is where all the
// views' memory lives. Math in gmm_impl.h, nmd_impl.h, mask_impl.h; parameters in
// foreground_types.h. Sizes are checked here (std::invalid_argument on mismatch).
#include <cstdint>

#include "core/device.h"
#include "core/image_view.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d {

// Stage 1 / 4.4.1: update the per-pixel mixtures with one frame and write the foreground mask.
// model: width = frame width * p.nmixtures, height = frame height. hold (optional, frame size):
// pixels where it is nonzero learn at p.held_learning_rate (selective update, gmm_impl.h).
void gmm_rgb_update(ImageView<const Rgb8> color, ImageView<GaussRgb> model,
                    ImageView<std::uint8_t> mask, const GmmParams& p, Device device,
                    ImageView<const std::uint8_t> hold = {});
void gmm_depth_update(ImageView<const std::uint16_t> depth, ImageView<Gauss1> model,
                      ImageView<std::uint8_t> mask, const GmmParams& p, DepthToDisparity to_disp,
                      Device device, ImageView<const std::uint8_t> hold = {});
// Optional (not in the thesis): colour-mask pixels that look like cast shadows on the
// background become background (ColorShadowParams). model as for gmm_rgb_update. depth_mask
// and nmd_class (frame size) are read only when p.depth_gate (else they may be empty views).
void color_shadow_suppress(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                           ImageView<std::uint8_t> mask, ImageView<const std::uint8_t> depth_mask,
                           ImageView<const std::uint8_t> nmd_class, const ColorShadowParams& p,
                           Device device);
// Optional (not in the thesis): ahead = 255 where depth is measured (nmd class valid) and at
// least p.min_steps disparity steps in front of the depth model's top Gaussian (DepthAheadParams).
// model as for gmm_depth_update, after it.
void depth_ahead_mask(ImageView<const std::uint16_t> depth, ImageView<const Gauss1> model,
                      ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> ahead,
                      const DepthAheadParams& p, DepthToDisparity to_disp, Device device);

// Optional (not in the thesis): deviation = max over channels of |colour - mean of the colour
// model's top Gaussian|, 8-bit levels (ColorDeviation). model as for gmm_rgb_update, after it.
void color_deviation(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                     ImageView<std::uint8_t> deviation, int nmixtures, Device device);

// Optional (not in the thesis): likeness = how well the colour fits the colour model's top mean,
// lit or in a cast shadow, 0-255, 0 where `ahead` (optional, null data: no gate) is set
// (PlateLikeness). model as for gmm_rgb_update, after it.
void plate_likeness(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                    ImageView<const std::uint8_t> ahead, ImageView<std::uint8_t> likeness,
                    const PlateParams& p, Device device);

// Optional (not in the thesis): chroma = 255 where the colour leaves the line through the colour
// model's top mean (ChromaForeground), else 0. model as for gmm_rgb_update, after it.
void chroma_foreground(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                       ImageView<std::uint8_t> chroma, const ChromaParams& p, Device device);

// Optional (not in the thesis): votes += 1 (saturating) where nmd_class is not kClassValid, one
// call per learning frame (DepthHoleVotes; read by fuse_masks' hole rule).
void depth_hole_votes(ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> votes, Device device);

// Stage 2 / 4.3: classify NMD runs (nmd_class) and fill them (filled); then the noise pixels'
// joint bilateral. prev/next (and their colour) may be empty views (first/last frame);
// background, the depth mixture of stage 1, may be empty (no background rule).
void nmd_classify_fill(ImageView<const std::uint16_t> prev, ImageView<const std::uint16_t> cur,
                       ImageView<const std::uint16_t> next, ImageView<std::uint16_t> filled,
                       ImageView<std::uint8_t> nmd_class, ImageView<const Gauss1> background,
                       const ShadowParams& p, Device device);
void nmd_noise_bilateral(const ImageView<const std::uint16_t> depth[3],
                         const ImageView<const Rgb8> color[3],
                         ImageView<const std::uint8_t> nmd_class, ImageView<std::uint16_t> filled,
                         const BilateralTables& tables, Device device);

// Stage 3 / 4.4.2-4.4.3.
void mask_boundary(ImageView<const std::uint8_t> mask, ImageView<std::uint8_t> boundary, int dot,
                   BoundaryKernel kernel, Device device);
// nmd_class is read and seed (the mask without the noise-depth rule) written with p.noise_depth,
// depth_interior with p.depth_interior, ahead with p.color_rescue, deviation and camo_interior
// with p.camo_contrast > 0, hole_votes (and nmd_class) with p.hole_min_votes > 0 (else may be empty).
void fuse_masks(ImageView<const std::uint8_t> color, ImageView<const std::uint8_t> depth,
                ImageView<const std::uint8_t> boundary, ImageView<const std::uint8_t> nmd_class,
                ImageView<const std::uint8_t> depth_interior,
                ImageView<const std::uint8_t> ahead, ImageView<const std::uint8_t> deviation,
                ImageView<const std::uint8_t> camo_interior, ImageView<const std::uint8_t> hole_votes,
                ImageView<std::uint8_t> out, ImageView<std::uint8_t> seed, const FusionParams& p,
                Device device);
// out = 255 where mask is foreground and nmd_class is kClassValid (measured depth), else 0.
void measured_mask(ImageView<const std::uint8_t> mask, ImageView<const std::uint8_t> nmd_class,
                   ImageView<std::uint8_t> out, Device device);
void morph_diamond(ImageView<const std::uint8_t> in, ImageView<std::uint8_t> out, int radius,
                   bool dilate, Device device);
void trimap_from_morph(ImageView<const std::uint8_t> eroded, ImageView<const std::uint8_t> dilated,
                       ImageView<std::uint8_t> trimap, Device device);
// Optional (not in the thesis): in -> out with the detail band (TrimapDetailBand); in != out.
// gaps is read with p.gaps (else may be empty).
void trimap_detail_band(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> deviation,
                        ImageView<const std::uint8_t> gaps, ImageView<std::uint8_t> out,
                        const DetailBandParams& p, Device device);
// The gap lines of the known foreground (TrimapGapLines).
void trimap_gap_lines(ImageView<const std::uint8_t> trimap, ImageView<const std::uint8_t> deviation,
                      ImageView<std::uint8_t> out, int gap_contrast, int reach, Device device);
// One step of the adaptive fusion's silhouette refinement (SilhouetteStep): grow adds background
// pixels next to the mask whose `evidence` (ChromaForeground) is set; otherwise foreground pixels
// next to the background whose `evidence` (ColorDeviation) is below max_deviation are removed.
void silhouette_step(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> evidence,
                     ImageView<std::uint8_t> out, bool grow, int max_deviation, Device device);

#define T3D_FOREGROUND_BACKEND_DECLS                                                           \
  void gmm_rgb_update(ImageView<const Rgb8>, ImageView<GaussRgb>, ImageView<std::uint8_t>,     \
                      const GmmParams&, ImageView<const std::uint8_t>);                        \
  void gmm_depth_update(ImageView<const std::uint16_t>, ImageView<Gauss1>,                     \
                        ImageView<std::uint8_t>, const GmmParams&, DepthToDisparity,           \
                        ImageView<const std::uint8_t>);                                        \
  void color_shadow_suppress(ImageView<const Rgb8>, ImageView<const GaussRgb>,                \
                             ImageView<std::uint8_t>, ImageView<const std::uint8_t>,           \
                             ImageView<const std::uint8_t>, const ColorShadowParams&);         \
  void depth_ahead_mask(ImageView<const std::uint16_t>, ImageView<const Gauss1>,               \
                        ImageView<const std::uint8_t>, ImageView<std::uint8_t>,                \
                        const DepthAheadParams&, DepthToDisparity);                            \
  void color_deviation(ImageView<const Rgb8>, ImageView<const GaussRgb>, ImageView<std::uint8_t>, \
                       int);                                                                   \
  void plate_likeness(ImageView<const Rgb8>, ImageView<const GaussRgb>, ImageView<const std::uint8_t>, \
                      ImageView<std::uint8_t>, const PlateParams&);                            \
  void chroma_foreground(ImageView<const Rgb8>, ImageView<const GaussRgb>, ImageView<std::uint8_t>, \
                         const ChromaParams&);                                                 \
  void depth_hole_votes(ImageView<const std::uint8_t>, ImageView<std::uint8_t>);               \
  void nmd_classify_fill(ImageView<const std::uint16_t>, ImageView<const std::uint16_t>,       \
                         ImageView<const std::uint16_t>, ImageView<std::uint16_t>,             \
                         ImageView<std::uint8_t>, ImageView<const Gauss1>, const ShadowParams&); \
  void nmd_noise_bilateral(const ImageView<const std::uint16_t>*, const ImageView<const Rgb8>*, \
                           ImageView<const std::uint8_t>, ImageView<std::uint16_t>,            \
                           const BilateralTables&);                                            \
  void mask_boundary(ImageView<const std::uint8_t>, ImageView<std::uint8_t>, int, BoundaryKernel); \
  void fuse_masks(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,                \
                  ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,                \
                  ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,                \
                  ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,                \
                  ImageView<const std::uint8_t>, ImageView<std::uint8_t>, ImageView<std::uint8_t>, \
                  const FusionParams&);                                                        \
  void measured_mask(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,             \
                     ImageView<std::uint8_t>);                                                 \
  void morph_diamond(ImageView<const std::uint8_t>, ImageView<std::uint8_t>, int, bool);       \
  void trimap_from_morph(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,         \
                         ImageView<std::uint8_t>);                                             \
  void trimap_detail_band(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,        \
                          ImageView<const std::uint8_t>, ImageView<std::uint8_t>,              \
                          const DetailBandParams&);                                            \
  void trimap_gap_lines(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,          \
                        ImageView<std::uint8_t>, int, int);                                    \
  void silhouette_step(ImageView<const std::uint8_t>, ImageView<const std::uint8_t>,           \
                       ImageView<std::uint8_t>, bool, int);

namespace cpu {
T3D_FOREGROUND_BACKEND_DECLS
}  // namespace cpu
namespace cuda {
T3D_FOREGROUND_BACKEND_DECLS
}  // namespace cuda

}  // namespace t3d
