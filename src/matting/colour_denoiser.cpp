#include "matting/colour_denoiser.h"

#include "kernels/matting/block_matting.h"

namespace t3d {

Image<Rgb8> ColourDenoiser::apply(const Image<Rgb8>& color, Device device) {
  const int W = color.width(), H = color.height();
  if (count_.empty() || count_.device() != device || count_.width() != W || count_.height() != H) {
    mean_.resize(3 * W, H, device);
    count_.resize(W, H, device);
    count_.set_zero();  // no frame yet: the first frame is its own mean
  }
  Image<Rgb8> moved;
  if (color.device() != device) moved = color.to(device);
  const Image<Rgb8>& in = color.device() == device ? color : moved;
  Image<Rgb8> out(W, H, device);
  colour_denoise({in.cview(), mean_.view(), count_.view(), out.view(), max_frames_, levels_}, device);
  return out;
}

}  // namespace t3d
