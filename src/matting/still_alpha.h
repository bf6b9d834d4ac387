#pragma once
// The mean of a still pixel's alpha over time, after temporal matting's solve (ours, beyond the
// thesis; TemporalMattingOptions::alpha_frames): each unknown pixel whose 3x3 window's colour did
// not move (a ColourDenoiser run over the matting's colour that did not restart) keeps the running
// mean of its solved alpha over at most max_frames frames; a pixel that is known, enters the band
// or sees its window move restarts from its own alpha (StillAlphaMean in
// kernels/matting/matting_impl.h). Measured in src/matting/NOTES-matting.md ("Still alpha").
#include <cstdint>

#include "core/device.h"
#include "core/image.h"
#include "matting/colour_denoiser.h"

namespace t3d {

class StillAlpha {
 public:
  StillAlpha(int max_frames, int levels) : max_frames_(max_frames), colour_(max_frames, levels) {}

  // Replaces `alpha` (the solved alpha of the next frame of a sequence, on `device`) by the mean
  // of its still run. `color` is the colour the matting saw and `trimap` the frame's trimap; call
  // once per frame, in order (a change of device or size starts afresh).
  void apply(const Image<Rgb8>& color, ImageView<const std::uint8_t> trimap, Image<float>& alpha,
             Device device);
  // Starts a new sequence: the next frame restarts every pixel.
  void reset();

 private:
  int max_frames_;
  ColourDenoiser colour_;      // its counts say where the colour moved
  Image<float> mean_;          // W x H
  Image<std::uint8_t> count_;  // W x H; empty: no frame yet
};

}  // namespace t3d
