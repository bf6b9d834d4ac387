#include "sensor.h"

#include <algorithm>
#include <cmath>

#include "core/ground_truth.h"
#include "rng.h"

namespace t3d::synth {

float sigma_axial(float z, float theta) {
  const float q = theta / (1.5707963f - theta);
  return 0.0012f + 0.0019f * (z - 0.4f) * (z - 0.4f) + 0.0001f / std::sqrt(z) * q * q;
}

float sigma_lateral(float theta) { return 0.8f + 0.035f * theta / (1.5707963f - theta); }

namespace {

// A static, smooth misregistration field in [-1, 1] (the calibration error does not change
// from frame to frame): value noise with a period of about 64 px.
float misregistration_field(std::uint64_t seed, int x, int y) {
  const float fx = x / 64.f, fy = y / 64.f;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  const float u = fx - ix, v = fy - iy;
  auto L = [&](int a, int b) {
    return 2.f * uniform01(hash_key(seed, std::uint64_t(std::uint32_t(a)),
                                    std::uint32_t(b), kStreamMisregistration)) - 1.f;
  };
  const float su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  return (L(ix, iy) * (1 - su) + L(ix + 1, iy) * su) * (1 - sv) +
         (L(ix, iy + 1) * (1 - su) + L(ix + 1, iy + 1) * su) * sv;
}

}  // namespace

void Sensor::measure(const RenderLayers& in, const SensorParams& P, const Intrinsics& K,
                     std::uint64_t seed, int frame_index, Frame& out,
                     Image<std::uint8_t>& labels, SensorDebug* debug) {
  const int W = in.depth.width(), H = in.depth.height();
  const std::size_t N = std::size_t(W) * H;
  const std::uint64_t fr = std::uint64_t(frame_index);
  out.color.resize(W, H, Device::CPU);
  out.depth.resize(W, H, Device::CPU);
  out.depth_scale = P.depth_scale;
  labels.resize(W, H, Device::CPU);
  if (debug) {
    debug->noisy_m.resize(W, H, Device::CPU);
    debug->quantized_m.resize(W, H, Device::CPU);
    debug->label_here.resize(W, H, Device::CPU);
    debug->jitter_mean_x.resize(W, H, Device::CPU);
    debug->jitter_sigma.resize(W, H, Device::CPU);
    debug->dropout_site.resize(W, H, Device::CPU);
    debug->dropout_probability = P.dropout;
  }
  white_.resize(N);
  tmp_.resize(N);
  field_.resize(N);
  edge_.resize(N);
  band_.resize(N);

  // 1. Spatially correlated unit-variance noise: white Gaussian noise blurred by a separable
  //    Gaussian whose 1-D taps have unit energy (so the 2-D field has unit variance).
  const float sc = P.noise_correlation;
  const int R = sc > 0 ? int(std::ceil(2.5f * sc)) : 0;
  std::vector<float> k(2 * R + 1);
  {
    double e = 0;
    for (int j = -R; j <= R; ++j) {
      k[j + R] = sc > 0 ? std::exp(-0.5f * j * j / (sc * sc)) : 1.f;
      e += double(k[j + R]) * k[j + R];
    }
    for (float& v : k) v = float(v / std::sqrt(e));
  }
#pragma omp parallel for schedule(static)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      white_[i] = gaussian(hash_key(seed, fr, i, kStreamDepthNoise));
    }
  // Borders wrap around (periodic), which keeps the variance exactly 1 everywhere. Rows are
  // padded so that the inner loops are plain (vectorisable) multiply-adds.
#pragma omp parallel
  {
    std::vector<float> row(std::size_t(W) + 2 * R);
#pragma omp for schedule(static)
    for (int y = 0; y < H; ++y) {
      const float* src = &white_[std::size_t(y) * W];
      for (int x = -R; x < W + R; ++x) row[x + R] = src[((x % W) + W) % W];
      float* dst = &tmp_[std::size_t(y) * W];
      for (int x = 0; x < W; ++x) dst[x] = 0;
      for (int j = 0; j <= 2 * R; ++j) {
        const float kj = k[j];
        const float* r = row.data() + j;
        for (int x = 0; x < W; ++x) dst[x] += kj * r[x];
      }
    }
#pragma omp for schedule(static)
    for (int y = 0; y < H; ++y) {
      float* dst = &field_[std::size_t(y) * W];
      for (int x = 0; x < W; ++x) dst[x] = 0;
      for (int j = -R; j <= R; ++j) {
        const float kj = k[j + R];
        const float* r = &tmp_[std::size_t(((y + j) % H + H) % H) * W];
        for (int x = 0; x < W; ++x) dst[x] += kj * r[x];
      }
    }
  }

  // 2. Depth discontinuities (jump over 4 % of the depth) and the band within 2 px of them.
#pragma omp parallel for schedule(static)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float z = in.depth(x, y);
      bool e = false;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int j = 0; j < 4 && !e; ++j) {
        if (nx[j] < 0 || ny[j] < 0 || nx[j] >= W || ny[j] >= H) continue;
        const float z2 = in.depth(nx[j], ny[j]);
        e = (z > 0) != (z2 > 0) || std::fabs(z - z2) > 0.04f * std::min(z, z2);
      }
      edge_[std::size_t(y) * W + x] = e;
    }
  // Band: dilation by a 5x5 square, separably (rows into band_, then columns into tmp8).
#pragma omp parallel for schedule(static)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      std::uint8_t b = 0;
      for (int dx = std::max(0, x - 2); dx <= std::min(W - 1, x + 2); ++dx) b |= edge_[std::size_t(y) * W + dx];
      band_[std::size_t(y) * W + x] = b;
    }
  band2_.resize(N);
#pragma omp parallel for schedule(static)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      std::uint8_t b = 0;
      for (int dy = std::max(0, y - 2); dy <= std::min(H - 1, y + 2); ++dy) b |= band_[std::size_t(dy) * W + x];
      band2_[std::size_t(y) * W + x] = b;
    }
  band_.swap(band2_);

  // 3. Per pixel: noise, quantization, lateral jitter and misregistration in the edge band, NMD.
  const float fb = K.fx * P.baseline;
  const float cos_grazing = std::cos(P.grazing_deg * 3.14159265f / 180.f);
  auto measure_at = [&](int x, int y, float& noisy, float& zq) -> std::uint8_t {
    const float z = in.depth(x, y);
    noisy = 0;
    zq = 0;
    if (!(z > 0) || z < P.z_min || z > P.z_max) return kNmdOutOfRange;
    const float ci = clamp_value(in.cos_incidence(x, y), 0.f, 1.f);
    const float theta = std::acos(ci);
    const std::size_t i = std::size_t(y) * W + x;
    noisy = z + P.noise_scale * sigma_axial(z, std::min(theta, 1.5f)) * field_[i];
    const std::uint8_t f = in.flags(x, y);
    if (f & kFlagProjectorShadow) return kNmdShadow;
    if (ci < cos_grazing) return kNmdGrazing;
    if (f & kFlagNoDepth) return kNmdMaterial;
    if (edge_[i] && P.dropout > 0 &&
        uniform01(hash_key(seed, fr, i, kStreamDropout)) < P.dropout)
      return kNmdDropout;
    const float d = fb / std::max(noisy, 1e-3f);
    const float dq = std::nearbyint(d * P.subpixel) / P.subpixel;
    zq = dq > 0 ? fb / dq : 0.f;
    return kNmdValid;
  };
#pragma omp parallel for schedule(static)
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      int sx = x, sy = y;
      float mean_x = 0, sl = 0;
      if (band_[i]) {
        const float ci = clamp_value(in.cos_incidence(x, y), 0.f, 1.f);
        sl = P.noise_scale * sigma_lateral(std::min(std::acos(ci), 1.5f));
        mean_x = P.misregistration * misregistration_field(seed, x, y);
        const std::uint64_t h = hash_key(seed, fr, i, kStreamLateral);
        const float ox = mean_x + sl * gaussian(h);
        const float oy = sl * gaussian(mix64(h));
        sx = clamp_value(x + int(std::lround(ox)), 0, W - 1);
        sy = clamp_value(y + int(std::lround(oy)), 0, H - 1);
      }
      float noisy, zq;
      labels(x, y) = measure_at(sx, sy, noisy, zq);
      if (debug) {
        float n2, q2;
        debug->label_here(x, y) = measure_at(x, y, n2, q2);
        debug->jitter_mean_x(x, y) = mean_x;
        debug->jitter_sigma(x, y) = sl;
        debug->dropout_site(x, y) = edge_[i];
        debug->noisy_m(x, y) = n2;
        debug->quantized_m(x, y) = zq;
      }
      const float units = zq * P.depth_scale;
      out.depth(x, y) = zq > 0 ? std::uint16_t(std::min(65535.f, std::nearbyint(units))) : 0;
      // Colour: sensor noise per channel; auto-exposure off (gain fixed by the scene).
      const Vec3f c = in.colour(x, y);
      const float cs[3] = {c.x, c.y, c.z};
      std::uint8_t o[3];
      const std::uint64_t hc = hash_key(seed, fr, i, kStreamColour);
      for (int ch = 0; ch < 3; ++ch) {
        float v = cs[ch];
        if (P.colour_noise > 0) v += P.colour_noise * gaussian(ch == 0 ? hc : mix64(hc + ch));
        o[ch] = std::uint8_t(clamp_value(std::nearbyint(v), 0.f, 255.f));
      }
      out.color(x, y) = {o[0], o[1], o[2]};
    }
}

}  // namespace t3d::synth
