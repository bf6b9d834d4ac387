#include "matting/closed_form_foreground.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace t3d {

ForegroundEstimate estimate_foreground(const Image<Rgb8>& img, const Image<float>& alpha,
                                       const ForegroundOptions& o) {
  if (img.device() != Device::CPU || alpha.device() != Device::CPU)
    throw std::invalid_argument("estimate_foreground: CPU images expected");
  if (img.width() != alpha.width() || img.height() != alpha.height())
    throw std::invalid_argument("estimate_foreground: image and alpha sizes differ");
  if (o.band < 1 || o.band > 64 || !(o.smooth_floor >= 0))
    throw std::invalid_argument("estimate_foreground: band must be in [1, 64], smooth_floor >= 0");
  const int W = img.width(), H = img.height();
  const std::size_t N = img.size();
  ForegroundEstimate out{Image<Vec3f>(W, H, Device::CPU), Image<Vec3f>(W, H, Device::CPU)};
  auto colour = [&](std::size_t p, int c) {
    const Rgb8 v = img.data()[p];
    return (c == 0 ? v.r : c == 1 ? v.g : v.b) / 255.0;
  };
  for (std::size_t p = 0; p < N; ++p) {
    const Vec3f v{float(colour(p, 0)), float(colour(p, 1)), float(colour(p, 2))};
    out.foreground.data()[p] = v;
    out.background.data()[p] = v;
  }
  // Variables: pixels within `band` of a mixed pixel.
  std::vector<int> var(N, -1);
  int nv = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float a = alpha(x, y);
      if (!(a > o.alpha_low && a < o.alpha_high)) continue;
      for (int yy = std::max(0, y - o.band); yy <= std::min(H - 1, y + o.band); ++yy)
        for (int xx = std::max(0, x - o.band); xx <= std::min(W - 1, x + o.band); ++xx) {
          int& v = var[std::size_t(yy) * W + xx];
          if (v < 0) v = nv++;
        }
    }
  if (nv == 0) return out;
  // Unknown vector [F_0, B_0, F_1, B_1, ...] for one channel.
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<std::size_t> pix(nv);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(2 * nv, 3);
  const double reg = 1e-6;
  for (std::size_t p = 0; p < N; ++p) {
    const int v = var[p];
    if (v < 0) continue;
    pix[v] = p;
    const double a = std::clamp(double(alpha.data()[p]), 0.0, 1.0);
    const int f = 2 * v, b = 2 * v + 1;
    trip.emplace_back(f, f, a * a + reg);
    trip.emplace_back(b, b, (1 - a) * (1 - a) + reg);
    trip.emplace_back(f, b, a * (1 - a));
    trip.emplace_back(b, f, a * (1 - a));
    for (int c = 0; c < 3; ++c) {
      rhs(f, c) += a * colour(p, c) + reg * colour(p, c);
      rhs(b, c) += (1 - a) * colour(p, c) + reg * colour(p, c);
    }
  }
  // Smoothness over 4-neighbour pairs with at least one variable; a fixed partner (F = B = I)
  // moves to the right-hand side.
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t p = std::size_t(y) * W + x;
      const std::size_t nb[2] = {x + 1 < W ? p + 1 : p, y + 1 < H ? p + W : p};
      for (std::size_t q : nb) {
        if (q == p) continue;
        const int vp = var[p], vq = var[q];
        if (vp < 0 && vq < 0) continue;
        const double w = std::abs(double(alpha.data()[p]) - alpha.data()[q]) + o.smooth_floor;
        for (int k = 0; k < 2; ++k) {  // F and B
          if (vp >= 0) trip.emplace_back(2 * vp + k, 2 * vp + k, w);
          if (vq >= 0) trip.emplace_back(2 * vq + k, 2 * vq + k, w);
          if (vp >= 0 && vq >= 0) {
            trip.emplace_back(2 * vp + k, 2 * vq + k, -w);
            trip.emplace_back(2 * vq + k, 2 * vp + k, -w);
          } else {
            // A fixed partner holds I, which is its F only where alpha is 1 and its B only where
            // alpha is 0; elsewhere the layer is undetermined there and the pair is dropped.
            const int v = vp >= 0 ? vp : vq;
            const std::size_t fixed = vp >= 0 ? q : p;
            const float af = alpha.data()[fixed];
            const bool meaningful = k == 0 ? af >= o.alpha_high : af <= o.alpha_low;
            if (!meaningful) {
              trip.emplace_back(2 * v + k, 2 * v + k, -w);  // undo the diagonal added above
              continue;
            }
            for (int c = 0; c < 3; ++c) rhs(2 * v + k, c) += w * colour(fixed, c);
          }
        }
      }
    }
  Eigen::SparseMatrix<double> A(2 * nv, 2 * nv);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success) throw std::runtime_error("estimate_foreground: factorisation failed");
  const Eigen::MatrixXd sol = ldlt.solve(rhs);
  for (int v = 0; v < nv; ++v) {
    auto cl = [](double d) { return float(std::clamp(d, 0.0, 1.0)); };
    out.foreground.data()[pix[v]] = {cl(sol(2 * v, 0)), cl(sol(2 * v, 1)), cl(sol(2 * v, 2))};
    out.background.data()[pix[v]] = {cl(sol(2 * v + 1, 0)), cl(sol(2 * v + 1, 1)), cl(sol(2 * v + 1, 2))};
  }
  return out;
}

}  // namespace t3d
