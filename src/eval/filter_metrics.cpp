#include "eval/filter_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace t3d::eval {

double quantization_step_m(double z, double fx, double b, double s) { return z * z / (s * fx * b); }

DeviationStats deviation_stats(const std::vector<double>& dev, const std::vector<double>& step) {
  if (dev.size() != step.size()) throw std::invalid_argument("deviation_stats: size mismatch");
  DeviationStats st;
  st.count = dev.size();
  if (dev.empty()) return st;
  double ss = 0, sa = 0, ss_steps = 0;
  std::size_t half = 0;
  std::vector<double> absdev(dev.size());
  for (std::size_t i = 0; i < dev.size(); ++i) {
    const double a = std::abs(dev[i]);
    absdev[i] = a;
    ss += a * a;
    sa += a;
    const double r = a / step[i];
    ss_steps += r * r;
    half += a <= 0.5 * step[i];
  }
  const double n = double(dev.size());
  const std::size_t rank = std::size_t(std::ceil(0.95 * n));  // 1-based nearest rank
  std::nth_element(absdev.begin(), absdev.begin() + (rank - 1), absdev.end());
  st.rmse_mm = 1000.0 * std::sqrt(ss / n);
  st.mae_mm = 1000.0 * sa / n;
  st.p95_mm = 1000.0 * absdev[rank - 1];
  st.rmse_steps = std::sqrt(ss_steps / n);
  st.within_half_step = double(half) / n;
  return st;
}

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  if (bins <= 0 || !(hi > lo)) throw std::invalid_argument("histogram: need bins > 0 and hi > lo");
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins, 0);
  const double w = (hi - lo) / bins;
  for (double v : values) {
    if (v < lo) {
      ++h.below;
    } else if (v >= hi) {
      ++h.above;
    } else {
      const int i = std::min(bins - 1, int((v - lo) / w));
      ++h.counts[i];
    }
  }
  return h;
}

namespace {

double jump_threshold(double z_near, double fx, const EdgeOptions& o) {
  return std::max(o.jump_steps * quantization_step_m(z_near, fx), o.jump_min_m);
}

bool is_edge(float a, float b, double fx, const EdgeOptions& o) {
  if (a <= 0 || b <= 0) return false;
  return std::abs(a - b) > jump_threshold(std::min(a, b), fx, o);
}

}  // namespace

Image<std::uint8_t> edge_band(const Image<float>& gt, double fx, const EdgeOptions& o) {
  const int w = gt.width(), h = gt.height();
  Image<std::uint8_t> touch(w, h, std::uint8_t(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w && is_edge(gt(x, y), gt(x + 1, y), fx, o)) touch(x, y) = touch(x + 1, y) = 1;
      if (y + 1 < h && is_edge(gt(x, y), gt(x, y + 1), fx, o)) touch(x, y) = touch(x, y + 1) = 1;
    }
  // Dilate by band_px (Chebyshev): separable max over rows then columns.
  const int r = o.band_px;
  Image<std::uint8_t> rows(w, h, std::uint8_t(0)), band(w, h, std::uint8_t(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t m = 0;
      for (int dx = -r; dx <= r && !m; ++dx) {
        const int xx = x + dx;
        if (xx >= 0 && xx < w) m = touch(xx, y);
      }
      rows(x, y) = m;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t m = 0;
      for (int dy = -r; dy <= r && !m; ++dy) {
        const int yy = y + dy;
        if (yy >= 0 && yy < h) m = rows(x, yy);
      }
      band(x, y) = m ? 255 : 0;
    }
  return band;
}

EdgeStats edge_stats(const Image<float>& gt, const Image<std::uint16_t>& depth, float scale,
                     double fx, const EdgeOptions& o, const Image<std::uint16_t>* support) {
  if (gt.width() != depth.width() || gt.height() != depth.height() ||
      (support && (support->width() != gt.width() || support->height() != gt.height())))
    throw std::invalid_argument("edge_stats: ground truth and depth sizes differ");
  const Image<std::uint8_t> band = edge_band(gt, fx, o);
  const int w = gt.width(), h = gt.height(), r = o.band_px;
  EdgeStats st;
  double ss = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!band(x, y) || gt(x, y) <= 0) continue;
      if (support && !(*support)(x, y)) continue;
      ++st.band_pixels;
      if (depth(x, y) == 0) continue;
      ++st.compared;
      const double d = depth(x, y) / double(scale);
      ss += (d - gt(x, y)) * (d - gt(x, y));
      double zn = 1e30, zf = 0;
      for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx) {
          const float g = gt(xx, yy);
          if (g <= 0) continue;
          zn = std::min<double>(zn, g);
          zf = std::max<double>(zf, g);
        }
      const double k = o.flying_steps;
      if (d > zn + k * quantization_step_m(zn, fx) && d < zf - k * quantization_step_m(zf, fx))
        ++st.flying;
    }
  if (st.compared) {
    st.edge_rmse_mm = 1000.0 * std::sqrt(ss / double(st.compared));
    st.flying_fraction = double(st.flying) / double(st.compared);
  }
  return st;
}

}  // namespace t3d::eval
