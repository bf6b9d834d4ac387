#pragma once
// Information-flow matting baseline (Aksoy, Aydin & Pollefeys, CVPR 2017) through OpenCV's
// alphamat module (cv::alphamat::infoFlow), per frame on the same trimap as the other methods.
// CPU only; a baseline, not one of the thesis' GPU stages.
#include <cstdint>

#include "core/image.h"

namespace t3d::baselines {

// Alpha in [0, 1] of `color` (CPU) on `trimap` (0 background, 255 foreground, other unknown).
// A trimap without unknowns returns the trimap itself; throws std::invalid_argument on a size
// mismatch.
Image<float> info_flow_matte(const Image<Rgb8>& color, const Image<std::uint8_t>& trimap);

}  // namespace t3d::baselines
