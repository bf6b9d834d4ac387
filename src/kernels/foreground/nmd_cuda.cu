#include "core/parallel_for_cuda.cuh"
#include "kernels/foreground/foreground.h"
#include "kernels/foreground/nmd_impl.h"

namespace t3d {
namespace cuda {

void nmd_classify_fill(ImageView<const std::uint16_t> prev, ImageView<const std::uint16_t> cur,
                       ImageView<const std::uint16_t> next, ImageView<std::uint16_t> filled,
                       ImageView<std::uint8_t> nmd_class, ImageView<const Gauss1> background,
                       const ShadowParams& p) {
  parallel_for_2d_cuda(cur.width, cur.height,
                      kernels::NmdRuns{prev, cur, next, background, filled, nmd_class, p});
}
void nmd_noise_bilateral(const ImageView<const std::uint16_t>* depth,
                         const ImageView<const Rgb8>* color, ImageView<const std::uint8_t> nmd_class,
                         ImageView<std::uint16_t> filled, const BilateralTables& tables) {
  const kernels::NoiseBilateral k{{depth[0], depth[1], depth[2]},
                                  {color[0], color[1], color[2]},
                                  nmd_class,
                                  filled,
                                  tables};
  parallel_for_2d_cuda(filled.width, filled.height, k);
}

}  // namespace cuda
}  // namespace t3d
