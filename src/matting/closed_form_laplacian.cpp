#include "matting/closed_form_laplacian.h"

#include <stdexcept>

#include "kernels/matting/matting_impl.h"

namespace t3d {

using namespace kernels::matting;

Eigen::SparseMatrix<double> matting_laplacian(const Image<Rgb8>& img, double epsilon,
                                              const std::vector<std::uint8_t>& window_mask) {
  if (img.device() != Device::CPU) throw std::invalid_argument("matting_laplacian: CPU image expected");
  const int W = img.width(), H = img.height();
  std::vector<Eigen::Triplet<double>> trip;
  for (int cy = 1; cy + 1 < H; ++cy)
    for (int cx = 1; cx + 1 < W; ++cx) {
      if (!window_mask.empty() && !window_mask[std::size_t(cy) * W + cx]) continue;
      float col[kWin][3];
      int id[kWin];
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx, ++n) {
          const Rgb8 c = img(cx + dx, cy + dy);
          col[n][0] = to_unit(c.r);
          col[n][1] = to_unit(c.g);
          col[n][2] = to_unit(c.b);
          id[n] = (cy + dy) * W + cx + dx;
        }
      double coef[kWinCoef];
      window_laplacian(col, kWin, epsilon, coef);
      for (int i = 0; i < kWin; ++i)
        for (int j = 0; j < kWin; ++j) trip.emplace_back(id[i], id[j], coef[tri_index(i, j)]);
    }
  Eigen::SparseMatrix<double> L(std::size_t(W) * H, std::size_t(W) * H);
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

}  // namespace t3d
