#pragma once
// Per-pixel math of the depth filters, written once for both backends (DESIGN.md). Included by
// exactly depth_filter_cpu.cpp and depth_filter_cuda.cu. Every functor covers the full output
// grid [0, width) x [0, height); its border policy is stated beside it.
//
// Parity: integer moments (exact, order-free integral images), double arithmetic on exact
// integers, IEEE sqrt/division (nvcc -prec-sqrt/-prec-div, --fmad=false, host -ffp-contract=off)
// and Gaussian tables built on the host: CPU and CUDA give identical outputs (no exp in kernels).
#include <cstdint>

#include "core/hostdevice.h"
#include "core/image_view.h"
#include "core/vec.h"

namespace t3d {
namespace kernels {

T3D_HD inline int imin(int a, int b) { return a < b ? a : b; }
T3D_HD inline int imax(int a, int b) { return a > b ? a : b; }
T3D_HD inline float fabs_f(float v) { return v < 0.f ? -v : v; }
T3D_HD inline double sqrt_d(double v) {
#if defined(__CUDA_ARCH__)
  return sqrt(v);
#else
  return __builtin_sqrt(v);
#endif
}
// Round half to even, as CUDA's __float2int_rn (PCL) does; rintf in the default rounding mode.
T3D_HD inline float round_even(float v) {
#if defined(__CUDA_ARCH__)
  return rintf(v);
#else
  return __builtin_rintf(v);
#endif
}
T3D_HD inline std::uint16_t to_u16(float v) {
  const float r = round_even(v);
  return r <= 0.f ? std::uint16_t(0) : (r >= 65535.f ? std::uint16_t(65535) : std::uint16_t(r));
}

// exp(-t^2/2) sampled at t = k / kGaussPerUnit, k = 0 .. kGaussSize-1 (built on the host by
// make_gauss_table), the last entry (t = 8) 0; nearest entry, 0 at and beyond t = 8. Max error
// of the weight t exp(-t^2/2) / (2 kGaussPerUnit) < 6e-4 (a fine table instead of the
// interpolation: one load and no float->int->float round trip per tap).
constexpr int kGaussPerUnit = 512;
constexpr int kGaussSize = 8 * kGaussPerUnit + 1;
T3D_HD inline float gauss_lookup(const float* table, float t) {
  float s = t * float(kGaussPerUnit) + 0.5f;
  s = s < float(kGaussSize - 1) ? s : float(kGaussSize - 1);  // also maps NaN to the 0 entry
  return table[int(s)];
}

// ---------------------------------------------------------------------------------------------
// Bilateral filter of PCL KinectFusion (gpu/kinfu/src/cuda/bilateral_pyrdown.cu, bilateralKernel),
// reproduced with its quirks: the window runs from max(x-R, 0) to min(x+R+1, cols-1) exclusive
// (so the last column/row is never a neighbour), zero-depth neighbours are NOT skipped (their
// range weight exp(-d^2/(2 sc^2)) is ~0 for a valid centre; a zero centre averages its zero
// neighbours back to 0), weights exp(-space2/(2 ss^2)) * exp(-color2/(2 sc^2)) from host tables
// (PCL: one __expf of the sum; same value up to float rounding), float sums, round half to even.
// PCL clamps to 32767 (mm); we clamp to the uint16 range so other depth scales are not cut.
struct BilateralKinfu {
  ImageView<const std::uint16_t> src;
  ImageView<std::uint16_t> dst;
  int R;
  const float* space_w;  // (2R+1)^2, row-major by (dy + R, dx + R)
  const float* color_w;  // color_w[d] = exp(-d^2 / (2 sigma_color^2)), d < color_n; 0 beyond
  int color_n;
  template <class Src>
  T3D_HD static std::uint16_t pixel(const Src& s, int x, int y, int width, int height, int R,
                                    const float* space_w, const float* color_w, int color_n) {
    const int value = s(x, y);
    const int D = 2 * R + 1;
    const int tx = imin(x - R + D, width - 1);
    const int ty = imin(y - R + D, height - 1);
    float sum1 = 0.f, sum2 = 0.f;
    for (int cy = imax(y - R, 0); cy < ty; ++cy)
      for (int cx = imax(x - R, 0); cx < tx; ++cx) {
        const int tmp = s(cx, cy);
        const int ad = value > tmp ? value - tmp : tmp - value;
        const float cw = ad < color_n ? color_w[ad] : 0.f;
        const float w = space_w[(cy - y + R) * D + (cx - x + R)] * cw;
        sum1 += float(tmp) * w;
        sum2 += w;
      }
    if (!(sum2 > 0.f)) return 0;  // PCL: 0/0 -> NaN -> __float2int_rn gives 0
    return to_u16(sum1 / sum2);
  }
  T3D_HD void operator()(int x, int y) const {
    dst(x, y) = pixel(src, x, y, src.width, src.height, R, space_w, color_w, color_n);
  }
};

// ---------------------------------------------------------------------------------------------
// msda stage 1 inputs: integer moments of the valid depth, summed in integral images.
// Coordinates are absolute pixel indices; z is the raw uint16 depth. int64 sums are exact for
// any image up to 4096 x 4096, so the integral image is the same whatever the summation order.
struct Moments {
  long long n, x, y, z, xx, yy, xy, xz, yz, zz;
  T3D_HD void add(const Moments& o) {
    n += o.n; x += o.x; y += o.y; z += o.z; xx += o.xx; yy += o.yy; xy += o.xy;
    xz += o.xz; yz += o.yz; zz += o.zz;
  }
  T3D_HD void sub(const Moments& o) {
    n -= o.n; x -= o.x; y -= o.y; z -= o.z; xx -= o.xx; yy -= o.yy; xy -= o.xy;
    xz -= o.xz; yz -= o.yz; zz -= o.zz;
  }
};
// Structure-tensor entries of the fixed-point gradients (stage 2), also summed in integral images.
struct Tensor3 {
  long long xx, xy, yy;
  T3D_HD void add(const Tensor3& o) { xx += o.xx; xy += o.xy; yy += o.yy; }
  T3D_HD void sub(const Tensor3& o) { xx -= o.xx; xy -= o.xy; yy -= o.yy; }
};

T3D_HD inline Moments pixel_moments(std::uint16_t d, int x, int y) {
  if (d == 0) return Moments{0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const long long X = x, Y = y, Z = d;
  return Moments{1, X, Y, Z, X * X, Y * Y, X * Y, X * Z, Y * Z, Z * Z};
}

// Sum over the window [x0, x1) x [y0, y1) of an integral image I of size (w+1) x (h+1), where
// I(x, y) = sum over x' < x, y' < y.
template <class T>
T3D_HD inline T box_sum(ImageView<const T> I, int x0, int y0, int x1, int y1) {
  T s = I(x1, y1);
  s.sub(I(x0, y1));
  s.sub(I(x1, y0));
  s.add(I(x0, y0));
  return s;
}

// Kinect-v1 quantization step (depth units) at depth z (depth units): z^2 / (scale * 8 f b).
struct StepModel {
  float inv_scale_fb8;  // 1 / (scale * subpixel * f * b)
  T3D_HD float step(float z) const { return z * z * inv_scale_fb8; }
};

// Plane fit z = mu + b u + c v (u, v relative to the pixel) over a window's moments.
struct PlaneFit {
  double mu, var;  // plane value at the pixel, mean squared residual
  double gx, gy;   // plane gradient (depth units per pixel)
};
// n*Cov computed in exact int64 from integer moments, the 2x2 solve in double. A window whose
// valid pixels are (nearly) collinear falls back to the constant model (mean, variance).
T3D_HD inline PlaneFit fit_plane(const Moments& m, int px, int py) {
  const long long n = m.n, X = px, Y = py;
  const long long Su = m.x - n * X, Sv = m.y - n * Y;
  const long long Suu = m.xx - 2 * X * m.x + n * X * X;
  const long long Svv = m.yy - 2 * Y * m.y + n * Y * Y;
  const long long Suv = m.xy - X * m.y - Y * m.x + n * X * Y;
  const long long Suz = m.xz - X * m.z, Svz = m.yz - Y * m.z;
  const long long A = n * Suu - Su * Su, B = n * Suv - Su * Sv, C = n * Svv - Sv * Sv;
  const long long P = n * Suz - Su * m.z, Q = n * Svz - Sv * m.z;
  const long long R = n * m.zz - m.z * m.z;
  const double dn = double(n), inv_n2 = 1.0 / (dn * dn);
  PlaneFit f;
  const long long det = A * C - B * B;
  // Require det to be a clear fraction of A*C: rules out windows with collinear support.
  if (n >= 6 && det > 0 && double(det) > 1e-3 * double(A) * double(C)) {
    const double ddet = double(det);
    const double b = (double(C) * double(P) - double(B) * double(Q)) / ddet;
    const double c = (double(A) * double(Q) - double(B) * double(P)) / ddet;
    double ssr = (double(R) - b * double(P) - c * double(Q)) * inv_n2;
    f.var = ssr > 0.0 ? ssr : 0.0;
    f.mu = (double(m.z) - b * double(Su) - c * double(Sv)) / dn;
    f.gx = b;
    f.gy = c;
  } else {
    const double v = double(R) * inv_n2;
    f.var = v > 0.0 ? v : 0.0;
    f.mu = double(m.z) / dn;
    f.gx = f.gy = 0.0;
  }
  return f;
}

constexpr int kMaxScales = 12;

struct MsdaScaleParams {
  int count;                 // number of candidate scales
  int radius[kMaxScales];    // half window sizes, ascending
  float t_con;               // conformity: |D - mu| <= t_con * sqrt(var + step^2 / 12)
  float t_cov;               // covariance: sqrt(var) <= t_cov * step
  float min_support;         // valid fraction of the window needed to use a scale
  float fill_balance;        // holes: max centroid offset of the support, fraction of r (1 = off)
  bool multiscale;           // false: every pixel takes the largest scale (ablation)
  StepModel model;
};

// Stage 1, multi-scale analysis (thesis 3.4.1). Per pixel, from the largest scale down: a plane
// fit over the window's valid pixels gives (mu_i, Sigma_i = residual variance). Border policy:
// windows are clipped to the image; min_support is measured against the full window area.
struct MultiScale {
  ImageView<const std::uint16_t> depth;
  ImageView<const Moments> integral;  // (w+1) x (h+1)
  ImageView<std::uint8_t> scale;      // window side (0 = hole)
  ImageView<std::uint8_t> label;      // depth::MsdaLabel values
  ImageView<float> center;            // range-kernel centre: D(p), or mu for noise / filled
  ImageView<Vec2f> grad;              // plane gradient at the chosen scale (0 where none)
  MsdaScaleParams P;
  T3D_HD void operator()(int x, int y) const {
    const std::uint16_t d = depth(x, y);
    const bool valid = d != 0;
    int best = -1;
    double best_mu = 0.0, best_gx = 0.0, best_gy = 0.0;
    bool conform = false;
    double small_mu = 0.0;
    bool have_small = false;
    for (int i = P.count - 1; i >= 0; --i) {
      const int r = P.radius[i];
      const int x0 = imax(x - r, 0), y0 = imax(y - r, 0);
      const int x1 = imin(x + r + 1, depth.width), y1 = imin(y + r + 1, depth.height);
      // Leave-one-out: the distribution of the neighbourhood without the pixel itself, so an
      // outlier cannot make itself conform (and mu of a noise pixel is its neighbours' plane).
      Moments m = box_sum(integral, x0, y0, x1, y1);
      m.sub(pixel_moments(d, x, y));
      const int side = 2 * r + 1;
      if (m.n < 3 || double(m.n) < double(P.min_support) * double(side * side)) continue;
      const PlaneFit f = fit_plane(m, x, y);
      const double zc = valid ? double(d) : f.mu;
      const double q = double(P.model.step(float(zc)));
      small_mu = f.mu;
      have_small = true;
      const double tc = double(P.t_cov) * q;
      bool cov_ok = f.var <= tc * tc || !P.multiscale;
      // A hole is filled only from support that surrounds it ("NMD pixels inside surfaces"):
      // the centroid of the window's valid pixels within fill_balance * r of the pixel. Support
      // on one side only (the hole band beside a depth edge, where a smaller window sees just
      // one of the two surfaces) would extrapolate that surface across the discontinuity; support
      // on both sides of an edge fails t_cov. Exact integers, compared in double.
      if (!valid && cov_ok) {
        const double su = double(m.x - m.n * (long long)x), sv = double(m.y - m.n * (long long)y);
        const double lim = double(P.fill_balance) * double(r) * double(m.n);
        cov_ok = su * su + sv * sv <= lim * lim;
      }
      if (cov_ok && best < 0) {
        best = i;
        best_mu = f.mu;
        best_gx = f.gx;
        best_gy = f.gy;
      }
      if (valid) {
        const double dev = double(d) - f.mu;
        const double lim = double(P.t_con) * double(P.t_con) * (f.var + q * q / 12.0);
        if (dev * dev <= lim) conform = true;
      }
      if (best >= 0 && (conform || !valid)) break;
      if (!P.multiscale) break;
    }
    std::uint8_t lab, s;
    float c;
    if (!valid) {
      lab = best >= 0 ? std::uint8_t(4) : std::uint8_t(0);
      s = best >= 0 ? std::uint8_t(2 * P.radius[best] + 1) : std::uint8_t(0);
      c = best >= 0 ? float(best_mu) : 0.f;
    } else if (!conform) {
      lab = 1;
      const int i = best >= 0 ? best : 0;
      s = std::uint8_t(2 * P.radius[i] + 1);
      c = best >= 0 ? float(best_mu) : (have_small ? float(small_mu) : float(d));
    } else if (best < 0) {
      lab = 2;
      s = std::uint8_t(2 * P.radius[0] + 1);
      c = float(d);
    } else {
      lab = 3;
      s = std::uint8_t(2 * P.radius[best] + 1);
      c = float(d);
    }
    label(x, y) = lab;
    scale(x, y) = s;
    center(x, y) = c;
    grad(x, y) = best >= 0 ? Vec2f{float(best_gx), float(best_gy)} : Vec2f{0.f, 0.f};
  }
};

// Stage 2a: derivative-of-Gaussian gradient (thesis 3.4.2 (i)) with a host table g[k], dg[k],
// k = 0..2*gr, in fixed point (1/16 depth unit per pixel) so the tensor sums are exact integers.
// Border policy: pixels whose (2gr+1)^2 support leaves the image or holds a hole get 0 (they add
// nothing to the tensor).
struct DogGradient {
  ImageView<const std::uint16_t> depth;
  ImageView<Tensor3> tensor;
  int gr;
  const float* g;   // Gaussian, normalised to sum 1
  const float* dg;  // derivative of Gaussian, normalised so that a unit ramp gives slope 1
  template <class Src>
  T3D_HD static Tensor3 pixel(const Src& s, int x, int y, int width, int height, int gr,
                              const float* g, const float* dg) {
    Tensor3 t{0, 0, 0};
    if (x < gr || y < gr || x + gr >= width || y + gr >= height) return t;
    float gx = 0.f, gy = 0.f;
    for (int j = -gr; j <= gr; ++j)
      for (int i = -gr; i <= gr; ++i) {
        const std::uint16_t v = s(x + i, y + j);
        if (v == 0) return t;
        gx += float(v) * dg[i + gr] * g[j + gr];
        gy += float(v) * g[i + gr] * dg[j + gr];
      }
    const long long ix = (long long)round_even(gx * 16.f), iy = (long long)round_even(gy * 16.f);
    t.xx = ix * ix;
    t.xy = ix * iy;
    t.yy = iy * iy;
    return t;
  }
  T3D_HD void operator()(int x, int y) const {
    tensor(x, y) = pixel(depth, x, y, depth.width, depth.height, gr, g, dg);
  }
};

// Stage 2b: structure tensor summed over the optimal window (from S), closed-form eigenvectors.
// e1 = (0, 0) marks "isotropic" (no gradient or coherence (l1-l2)/(l1+l2) below coherence_min):
// the filter then uses f_e = 1. Border policy: windows clipped to the image.
struct Eigen2 {
  ImageView<const Tensor3> integral;  // (w+1) x (h+1)
  ImageView<const std::uint8_t> scale;
  ImageView<Vec2f> e1;
  float coherence_min;
  T3D_HD void operator()(int x, int y) const {
    const int r = scale(x, y) / 2;
    Vec2f e{0.f, 0.f};
    if (r > 0) {
      const int w = scale.width, h = scale.height;
      const Tensor3 t = box_sum(integral, imax(x - r, 0), imax(y - r, 0), imin(x + r + 1, w),
                                imin(y + r + 1, h));
      const double a = double(t.xx), b = double(t.xy), c = double(t.yy);
      const double tr = a + c;
      if (tr > 0.0) {
        const double hd = 0.5 * (a - c);
        const double disc = sqrt_d(hd * hd + b * b);
        const double l1 = 0.5 * tr + disc;
        if (2.0 * disc >= double(coherence_min) * tr) {
          // Eigenvector of l1: (b, l1 - a) or (l1 - c, b); take the better conditioned one.
          double vx = b, vy = l1 - a;
          const double ux = l1 - c, uy = b;
          if (ux * ux + uy * uy > vx * vx + vy * vy) {
            vx = ux;
            vy = uy;
          }
          const double len = sqrt_d(vx * vx + vy * vy);
          if (len > 0.0) e = Vec2f{float(vx / len), float(vy / len)};
        }
      }
    }
    e1(x, y) = e;
  }
};

enum DirectionMode : int { kDirOff = 0, kDirCross = 1, kDirGradient = 2, kDirTangent = 3 };

// One sample of a filtering window: offset, as ints and as floats (the slope term).
struct Tap {
  int dx, dy;
  float fx, fy;
};
constexpr int kMaxSide = 51;
// f_e is tabulated per tap over kDirBins bins of e1's axis angle in [0, pi) (host-built by
// make_direction_tables): the per-tap dot products, min and Gaussian become one table load.
// The bin's centre angle stands for e1, an angular error of at most 90/kDirBins = 1.4 degrees
// (sigma_e is 30 degrees). Tested against the unbinned formula (MsdaFilterVsDirectFormula).
constexpr int kDirBins = 64;

// Bin of the axis of unit vector e (e and -e are the same axis): fold into angles [0, pi), then
// the largest k with angle >= k pi / kDirBins by binary search on the host's boundary unit
// vectors (bc[k], bs[k]) = (cos, sin)(k pi / kDirBins): sin(angle - k pi/B) >= 0 is monotone in
// k there. Plain products and compares, so CPU and CUDA pick the same bin.
T3D_HD inline int direction_bin(Vec2f e, const float* bc, const float* bs) {
  float ex = e.x, ey = e.y;
  if (ey < 0.f || (ey == 0.f && ex < 0.f)) {
    ex = -ex;
    ey = -ey;
  }
  int lo = 0, hi = kDirBins;
  while (hi - lo > 1) {
    const int mid = (lo + hi) >> 1;
    if (bc[mid] * ey - bs[mid] * ex >= 0.f) lo = mid;
    else hi = mid;
  }
  return lo;
}

struct MsdaFilterParams {
  float sigma_d;        // range sigma at the reference depth (depth units)
  float inv_ref2;       // 1 / z_ref^2 (depth units) for sigma scaling with the step; 0 = fixed
  float inv_sin_sigma_e;  // 1 / sin(sigma_e) (host: builds fe)
  int direction;        // DirectionMode
  int min_window;       // filtering window side at least this (edges guarded by f_d)
  int max_side;         // largest window side in use (max of the scales and min_window)
  bool slope;           // f_d and the average relative to the window's plane (see MsdaFilter)
  const float* gauss;   // exp(-t^2/2) table
  const Tap* taps;      // tap tables of every odd side (host-built, see make_tap_tables)
  const float* fe;      // f_e of side s, bin b, tap i at kDirBins*tap_begin[s] + b*tap_count[s] + i;
                        // from fe_ones on: all ones (f_e = 1: direction off or isotropic)
  int fe_ones;
  int tap_centre[kMaxSide + 2];  // index of the centre tap in side s's list
  float bin_cos[kDirBins], bin_sin[kDirBins];  // bin boundaries (direction_bin)
  int tap_begin[kMaxSide + 2];  // taps of side s: [tap_begin[s], tap_begin[s] + tap_count[s])
  int tap_count[kMaxSide + 2];
};

// Stage 3, filtering (thesis 3.4.3): D'(p) = sum_q D(q) f_d f_e / W over Omega(p) from S.
// f_d = exp(-((D(q) - c)/sigma)^2 / 2), c = D(p) (mu for noise and holes), sigma = sigma_d scaled
// (with `slope`, D(q) is first moved onto p along the plane fitted in stage 1, D(q) - g.(q-p),
// both in f_d and in the average: on a slanted surface the range kernel then compares residuals
// instead of preferring neighbours that share p's noise, which otherwise keeps the noise);
// with the quantization step (z/z_ref)^2. f_e = exp(-(m / sin(sigma_e))^2 / 2) where m is the
// sine of the angle between v and the nearest eigen axis (cross: min(|v.e1|, |v.e2|)) or
// between v and the e1 axis (gradient: |v.e2|) or the e2 axis (tangent: |v.e1|, along the
// stripes), tabulated per tap and e1 bin (fe above; 1 at the centre). Holes and noise pixels exclude themselves.
// Windows larger than the tap budget are sampled by a point-symmetric stratified jittered
// pattern (one tap per k x k cell; make_tap_tables): symmetric, so planes stay unbiased, and
// jittered, so quantization stripes of any period and direction do not alias.
// Border policy: taps outside the image are skipped (checked only for windows that cross it).
struct MsdaFilter {
  ImageView<const std::uint16_t> depth;
  ImageView<const std::uint8_t> scale;
  ImageView<const std::uint8_t> label;
  ImageView<const float> center;
  ImageView<const Vec2f> e1;
  ImageView<const Vec2f> grad;
  ImageView<std::uint16_t> out;
  MsdaFilterParams P;
  template <class Src>
  T3D_HD static std::uint16_t pixel(const Src& s, int x, int y, int width, int height, int side,
                                    int lab, float c, Vec2f e, Vec2f g,
                                    const MsdaFilterParams& P) {
    if (lab == 0 || side == 0) return 0;
    const int eff = side > P.min_window ? side : P.min_window;
    float sigma = P.sigma_d;
    if (P.inv_ref2 > 0.f) sigma = P.sigma_d * (c * c * P.inv_ref2);
    const float inv_sigma = 1.f / sigma;
    const bool self = lab >= 2 && lab <= 3;
    const Tap* t = P.taps + P.tap_begin[eff];
    const int nt = P.tap_count[eff];
    const float* fe = P.fe + P.fe_ones;
    if (P.direction != kDirOff && (e.x != 0.f || e.y != 0.f))
      fe = P.fe + kDirBins * P.tap_begin[eff] + direction_bin(e, P.bin_cos, P.bin_sin) * nt;
    const float gx = P.slope ? g.x : 0.f, gy = P.slope ? g.y : 0.f;
    const int r = eff / 2;
    const int skip = self ? -1 : P.tap_centre[eff];  // holes and noise exclude themselves
    float sum = 0.f, wsum = 0.f;
    if (x >= r && y >= r && x + r < width && y + r < height) {
      // window inside the image: no bounds checks, no branches on the taps
      for (int i = 0; i < nt; ++i) {
        const Tap tp = t[i];
        const std::uint16_t dq = s(x + tp.dx, y + tp.dy);
        const float val = float(dq) - (gx * tp.fx + gy * tp.fy);  // D(q) onto p's plane
        float w = gauss_lookup(P.gauss, fabs_f(val - c) * inv_sigma) * fe[i];
        w = (dq != 0 && i != skip) ? w : 0.f;
        sum += val * w;
        wsum += w;
      }
    } else {
      for (int i = 0; i < nt; ++i) {
        const Tap tp = t[i];
        const int qx = x + tp.dx, qy = y + tp.dy;
        if (qx < 0 || qy < 0 || qx >= width || qy >= height || i == skip) continue;
        const std::uint16_t dq = s(qx, qy);
        if (dq == 0) continue;
        const float val = float(dq) - (gx * tp.fx + gy * tp.fy);
        const float w = gauss_lookup(P.gauss, fabs_f(val - c) * inv_sigma) * fe[i];
        sum += val * w;
        wsum += w;
      }
    }
    if (!(wsum > 0.f)) return lab == 1 ? to_u16(c) : std::uint16_t(0);
    return to_u16(sum / wsum);
  }
  T3D_HD void operator()(int x, int y) const {
    out(x, y) = pixel(depth, x, y, depth.width, depth.height, scale(x, y), label(x, y),
                      center(x, y), e1(x, y), grad(x, y), P);
  }
};

}  // namespace kernels
}  // namespace t3d
