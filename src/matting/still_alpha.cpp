#include "matting/still_alpha.h"

#include "kernels/matting/block_matting.h"

namespace t3d {

void StillAlpha::apply(const Image<Rgb8>& color, ImageView<const std::uint8_t> trimap, Image<float>& alpha,
                       Device device) {
  const int W = alpha.width(), H = alpha.height();
  if (count_.empty() || count_.device() != device || count_.width() != W || count_.height() != H) {
    mean_.resize(W, H, device);
    count_.resize(W, H, device);
    count_.set_zero();
    colour_.reset();
  }
  colour_.apply(color, device);  // the denoised colour itself is not used, only where it restarted
  still_alpha_mean({colour_.count().cview(), trimap, alpha.view(), mean_.view(), count_.view(), max_frames_},
                   device);
}

void StillAlpha::reset() {
  count_ = Image<std::uint8_t>();
  colour_.reset();
}

}  // namespace t3d
