#include "core/parallel_for_cuda.cuh"
#include "kernels/foreground/foreground.h"
#include "kernels/foreground/gmm_impl.h"

namespace t3d {
namespace cuda {

void gmm_rgb_update(ImageView<const Rgb8> color, ImageView<GaussRgb> model,
                    ImageView<std::uint8_t> mask, const GmmParams& p, ImageView<const std::uint8_t> hold) {
  parallel_for_2d_cuda(color.width, color.height, kernels::GmmRgbUpdate{color, model, mask, p, hold});
}
void gmm_depth_update(ImageView<const std::uint16_t> depth, ImageView<Gauss1> model,
                      ImageView<std::uint8_t> mask, const GmmParams& p, DepthToDisparity to_disp,
                      ImageView<const std::uint8_t> hold) {
  parallel_for_2d_cuda(depth.width, depth.height, kernels::GmmDepthUpdate{depth, model, mask, p, to_disp, hold});
}

void color_shadow_suppress(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                           ImageView<std::uint8_t> mask, ImageView<const std::uint8_t> depth_mask,
                           ImageView<const std::uint8_t> nmd_class, const ColorShadowParams& p) {
  parallel_for_2d_cuda(color.width, color.height,
                       kernels::ColorShadowSuppress{color, model, mask, depth_mask, nmd_class, p});
}

void depth_ahead_mask(ImageView<const std::uint16_t> depth, ImageView<const Gauss1> model,
                      ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> ahead,
                      const DepthAheadParams& p, DepthToDisparity to_disp) {
  parallel_for_2d_cuda(depth.width, depth.height,
                       kernels::DepthAheadMask{depth, model, nmd_class, ahead, p, to_disp});
}

void color_deviation(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                     ImageView<std::uint8_t> deviation, int nmixtures) {
  parallel_for_2d_cuda(color.width, color.height,
                       kernels::ColorDeviation{color, model, deviation, nmixtures});
}

void plate_likeness(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                    ImageView<const std::uint8_t> ahead, ImageView<std::uint8_t> likeness,
                    const PlateParams& p) {
  parallel_for_2d_cuda(color.width, color.height, kernels::PlateLikeness{color, model, ahead, likeness, p});
}

void chroma_foreground(ImageView<const Rgb8> color, ImageView<const GaussRgb> model,
                       ImageView<std::uint8_t> chroma, const ChromaParams& p) {
  parallel_for_2d_cuda(color.width, color.height, kernels::ChromaForeground{color, model, chroma, p});
}

void depth_hole_votes(ImageView<const std::uint8_t> nmd_class, ImageView<std::uint8_t> votes) {
  parallel_for_2d_cuda(votes.width, votes.height, kernels::DepthHoleVotes{nmd_class, votes});
}

}  // namespace cuda
}  // namespace t3d
