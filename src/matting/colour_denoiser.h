#pragma once
// Temporal colour denoising of temporal matting's input (ours, beyond the thesis;
// TemporalMattingOptions::denoise_frames): each pixel's colour is the running mean over the
// frames in which it stayed still (within denoise_levels of that mean on every channel), at most
// denoise_frames of them (ColourDenoise in kernels/matting/matting_impl.h). Measured in
// src/matting/NOTES-matting.md ("Temporal colour denoising").
#include "core/device.h"
#include "core/image.h"

namespace t3d {

class ColourDenoiser {
 public:
  ColourDenoiser(int max_frames, int levels) : max_frames_(max_frames), levels_(levels) {}

  // The denoised colour of the next frame of a sequence, on `device`: call once per frame, in
  // order (the state lives on the device of the last call; a change of device or size starts
  // afresh).
  Image<Rgb8> apply(const Image<Rgb8>& color, Device device);
  // Starts a new sequence: the next frame is its own mean.
  void reset() { count_ = Image<std::uint8_t>(); }
  // Frames in each pixel's mean after the last apply(): 1 where it restarted (moved) there.
  const Image<std::uint8_t>& count() const { return count_; }

 private:
  int max_frames_, levels_;
  Image<std::uint16_t> mean_;  // 3 W x H, 1/256 levels
  Image<std::uint8_t> count_;  // W x H; empty: no frame yet
};

}  // namespace t3d
