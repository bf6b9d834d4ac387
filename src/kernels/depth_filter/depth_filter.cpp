#include "kernels/depth_filter/depth_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/dispatch.h"

namespace t3d {

namespace {
template <class A, class B>
void integral_size(const A& a, const B& ii, const char* what) {
  if (ii.width != a.width + 1 || ii.height != a.height + 1)
    throw std::invalid_argument(std::string(what) + ": integral image must be (w+1) x (h+1)");
}
}  // namespace

void make_gauss_table(float* table) {
  for (int k = 0; k < kernels::kGaussSize; ++k) {
    const double t = double(k) / kernels::kGaussPerUnit;
    table[k] = k == kernels::kGaussSize - 1 ? 0.f : float(std::exp(-0.5 * t * t));
  }
}

std::vector<kernels::Tap> make_tap_tables(int taps_per_axis, int* begin, int* count) {
  std::vector<kernels::Tap> taps;
  for (int s = 0; s <= kernels::kMaxSide + 1; ++s) begin[s] = count[s] = 0;
  auto push = [&](int dx, int dy) {
    taps.push_back({dx, dy, float(dx), float(dy)});
  };
  for (int side = 1; side <= kernels::kMaxSide; side += 2) {
    const int r = side / 2;
    begin[side] = int(taps.size());
    if (taps_per_axis <= 0 || side <= taps_per_axis) {
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) push(dx, dy);
    } else {
      const int k = (side + taps_per_axis - 1) / taps_per_axis;
      const int n = r / k;
      // A fixed hash of (side, cell) -> jitter in [-(k-1)/2, (k-1)/2]; the cell (-i,-j) takes the
      // negated jitter of (i,j), so the pattern is point-symmetric around the centre.
      auto jitter = [&](int i, int j, int axis) {
        unsigned h = unsigned(side) * 73856093u ^ unsigned(i + 64) * 19349663u ^
                     unsigned(j + 64) * 83492791u ^ unsigned(axis) * 2654435761u;
        h ^= h >> 13;
        h *= 0x5bd1e995u;
        h ^= h >> 15;
        return int(h % unsigned(k)) - (k - 1) / 2;
      };
      for (int j = -n; j <= n; ++j)
        for (int i = -n; i <= n; ++i) {
          if (i == 0 && j == 0) {
            push(0, 0);
            continue;
          }
          // canonical half: (j > 0) or (j == 0 and i > 0); the other half mirrors it
          const bool canon = j > 0 || (j == 0 && i > 0);
          const int ci = canon ? i : -i, cj = canon ? j : -j;
          int ox = ci * k + jitter(ci, cj, 0), oy = cj * k + jitter(ci, cj, 1);
          ox = ox > r ? r : (ox < -r ? -r : ox);
          oy = oy > r ? r : (oy < -r ? -r : oy);
          if (canon) push(ox, oy);
          else push(-ox, -oy);
        }
    }
    count[side] = int(taps.size()) - begin[side];
  }
  return taps;
}

std::vector<float> make_direction_tables(const std::vector<kernels::Tap>& taps, int direction,
                                         double sigma_e_deg, kernels::MsdaFilterParams& p) {
  const int B = kernels::kDirBins;
  for (int k = 0; k < B; ++k) {
    p.bin_cos[k] = float(std::cos(k * M_PI / B));
    p.bin_sin[k] = float(std::sin(k * M_PI / B));
  }
  int max_count = 0;
  for (int side = 1; side <= kernels::kMaxSide; side += 2) {
    max_count = std::max(max_count, p.tap_count[side]);
    p.tap_centre[side] = -1;
    for (int i = 0; i < p.tap_count[side]; ++i) {
      const kernels::Tap& t = taps[std::size_t(p.tap_begin[side] + i)];
      if (t.dx == 0 && t.dy == 0) p.tap_centre[side] = i;
    }
  }
  std::vector<float> fe;
  p.fe_ones = 0;
  if (direction == kernels::kDirOff) {
    fe.assign(std::size_t(max_count), 1.f);
    return fe;
  }
  const double inv_sin = 1.0 / std::sin(sigma_e_deg * M_PI / 180.0);
  fe.resize(std::size_t(B) * taps.size());
  for (int side = 1; side <= kernels::kMaxSide; side += 2) {
    const int n = p.tap_count[side], b0 = p.tap_begin[side];
    for (int b = 0; b < B; ++b) {
      const double a = (b + 0.5) * M_PI / B, ex = std::cos(a), ey = std::sin(a);
      for (int i = 0; i < n; ++i) {
        const kernels::Tap& t = taps[std::size_t(b0 + i)];
        const double len = std::sqrt(double(t.dx) * t.dx + double(t.dy) * t.dy);
        const double ux = len > 0 ? t.dx / len : 0.0, uy = len > 0 ? t.dy / len : 0.0;
        const double c1 = std::fabs(ux * ex + uy * ey);  // |v.e1|, v the unit vector p -> q
        const double c2 = std::fabs(uy * ex - ux * ey);  // |v.e2|, e2 = (-e1y, e1x)
        const double m = direction == kernels::kDirCross ? std::min(c1, c2)
                         : direction == kernels::kDirTangent ? c1 : c2;
        const bool centre = t.dx == 0 && t.dy == 0;
        fe[std::size_t(B) * b0 + std::size_t(b) * n + i] =
            centre ? 1.f : float(std::exp(-0.5 * (m * inv_sin) * (m * inv_sin)));
      }
    }
  }
  p.fe_ones = int(fe.size());
  fe.resize(fe.size() + std::size_t(max_count), 1.f);
  return fe;
}

void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n, Device device) {
  require_same_size(src, dst, "bilateral_kinfu");
  if (R < 0) throw std::invalid_argument("bilateral_kinfu: negative radius");
  T3D_DISPATCH(device, bilateral_kinfu, src, dst, R, space_w, color_w, color_n);
}

void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<kernels::Moments> integral,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, ImageView<Vec2f> grad,
                     const kernels::MsdaScaleParams& params, Device device) {
  require_same_size(depth, scale, "msda_multiscale");
  require_same_size(depth, label, "msda_multiscale");
  require_same_size(depth, center, "msda_multiscale");
  require_same_size(depth, grad, "msda_multiscale");
  integral_size(depth, integral, "msda_multiscale");
  if (params.count < 1 || params.count > kernels::kMaxScales)
    throw std::invalid_argument("msda_multiscale: bad number of scales");
  T3D_DISPATCH(device, msda_multiscale, depth, integral, scale, label, center, grad, params);
}

void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<kernels::Tensor3> tensor, ImageView<kernels::Tensor3> integral,
                    ImageView<Vec2f> e1, int gr, const float* g, const float* dg,
                    float coherence_min, Device device) {
  require_same_size(depth, scale, "msda_direction");
  require_same_size(depth, tensor, "msda_direction");
  require_same_size(depth, e1, "msda_direction");
  integral_size(depth, integral, "msda_direction");
  T3D_DISPATCH(device, msda_direction, depth, scale, tensor, integral, e1, gr, g, dg,
               coherence_min);
}

void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<const Vec2f> grad,
                 ImageView<std::uint16_t> out, const kernels::MsdaFilterParams& params,
                 Device device) {
  require_same_size(depth, scale, "msda_filter");
  require_same_size(depth, label, "msda_filter");
  require_same_size(depth, center, "msda_filter");
  require_same_size(depth, e1, "msda_filter");
  require_same_size(depth, grad, "msda_filter");
  require_same_size(depth, out, "msda_filter");
  T3D_DISPATCH(device, msda_filter, depth, scale, label, center, e1, grad, out, params);
}

}  // namespace t3d
