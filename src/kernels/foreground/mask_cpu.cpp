#include "core/parallel_for_cpu.h"
#include "kernels/foreground/foreground.h"
#include "kernels/foreground/mask_impl.h"

namespace t3d {
namespace cpu {

void mask_boundary(ImageView<const std::uint8_t> mask, ImageView<std::uint8_t> boundary, int dot,
                   BoundaryKernel kernel) {
  parallel_for_2d_cpu(mask.width, mask.height, kernels::MaskBoundary{mask, boundary, dot, kernel});
}
void fuse_masks(ImageView<const std::uint8_t> color, ImageView<const std::uint8_t> depth,
                ImageView<const std::uint8_t> boundary, ImageView<const std::uint8_t> nmd_class,
                ImageView<const std::uint8_t> depth_interior,
                ImageView<const std::uint8_t> ahead, ImageView<const std::uint8_t> deviation,
                ImageView<const std::uint8_t> camo_interior, ImageView<const std::uint8_t> hole_votes,
                ImageView<std::uint8_t> out, ImageView<std::uint8_t> seed, const FusionParams& p) {
  parallel_for_2d_cpu(out.width, out.height,
                       kernels::FuseMasks{color, depth, boundary, nmd_class, depth_interior, ahead, deviation, camo_interior, hole_votes, out, seed, p});
}
void measured_mask(ImageView<const std::uint8_t> mask, ImageView<const std::uint8_t> nmd_class,
                   ImageView<std::uint8_t> out) {
  parallel_for_2d_cpu(out.width, out.height, kernels::MeasuredMask{mask, nmd_class, out});
}
void morph_diamond(ImageView<const std::uint8_t> in, ImageView<std::uint8_t> out, int radius,
                   bool dilate) {
  parallel_for_2d_cpu(out.width, out.height, kernels::MorphDiamond{in, out, radius, dilate});
}
void trimap_from_morph(ImageView<const std::uint8_t> eroded, ImageView<const std::uint8_t> dilated,
                       ImageView<std::uint8_t> trimap) {
  parallel_for_2d_cpu(trimap.width, trimap.height, kernels::TrimapFromMorph{eroded, dilated, trimap});
}

void trimap_detail_band(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> deviation,
                        ImageView<const std::uint8_t> gaps, ImageView<std::uint8_t> out,
                        const DetailBandParams& p) {
  parallel_for_2d_cpu(out.width, out.height, kernels::TrimapDetailBand{in, deviation, gaps, out, p});
}
void trimap_gap_lines(ImageView<const std::uint8_t> trimap, ImageView<const std::uint8_t> deviation,
                      ImageView<std::uint8_t> out, int gap_contrast, int reach) {
  parallel_for_2d_cpu(out.width, out.height, kernels::TrimapGapLines{trimap, deviation, out, gap_contrast, reach});
}

void silhouette_step(ImageView<const std::uint8_t> in, ImageView<const std::uint8_t> evidence,
                     ImageView<std::uint8_t> out, bool grow, int max_deviation) {
  parallel_for_2d_cpu(out.width, out.height, kernels::SilhouetteStep{in, evidence, out, grow, max_deviation});
}

}  // namespace cpu
}  // namespace t3d
