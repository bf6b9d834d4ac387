#pragma once
// The matting Laplacian of Levin et al. (2008) as an Eigen sparse matrix (host, tests and the
// Global solver). Pixel index = y * width + x.
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace t3d {

// Sum of the 3x3 window Laplacians of every window fully inside the image for which
// use_window(cx, cy) is true (all windows when `window_mask` is empty; else windows whose
// centre has window_mask[cy*w+cx] != 0). Size (w*h) x (w*h).
Eigen::SparseMatrix<double> matting_laplacian(const Image<Rgb8>& img, double epsilon,
                                              const std::vector<std::uint8_t>& window_mask = {});

}  // namespace t3d
