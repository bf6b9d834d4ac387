// CPU launchers of the depth-filter kernels (math in depth_filter_impl.h).
#include "core/parallel_for_cpu.h"
#include "kernels/depth_filter/depth_filter.h"
#include "kernels/depth_filter/depth_filter_impl.h"

#include <algorithm>
#include <atomic>
#include <vector>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define T3D_DEPTH_AVX2 1
#endif

namespace t3d {
namespace cpu {

namespace {
std::atomic<bool> g_vector_paths{true};

bool use_avx2() {
#ifdef T3D_DEPTH_AVX2
  static const bool ok = __builtin_cpu_supports("avx2");
  return ok && g_vector_paths.load(std::memory_order_relaxed);
#else
  return false;
#endif
}

// Integral image I(x+1, y+1) = sum over x' <= x, y' <= y of value(x', y'); row 0 / column 0 zero.
// Integer sums: the result does not depend on the order (same as the CUDA scan). Pass 1: row
// prefix sums, rows over threads; pass 2: column sums, strips of 64 columns over threads (one
// parallel region, each thread walks its strip down the rows).
template <class T, class F>
void integral(int w, int h, ImageView<T> I, const F& value) {
  for (int x = 0; x <= w; ++x) I(x, 0) = T{};
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    T run{};
    I(0, y + 1) = T{};
    for (int x = 0; x < w; ++x) {
      run.add(value(x, y));
      I(x + 1, y + 1) = run;
    }
  }
  constexpr int kStrip = 64;
  const int strips = (w + kStrip - 1) / kStrip;
#pragma omp parallel for schedule(static)
  for (int sidx = 0; sidx < strips; ++sidx) {
    const int xa = 1 + sidx * kStrip, xb = xa + kStrip < w + 1 ? xa + kStrip : w + 1;
    for (int y = 1; y < h; ++y)
      for (int x = xa; x < xb; ++x) I(x, y + 1).add(I(x, y));
  }
}

// Rows in chunks of 8, dynamically: per-pixel cost varies a lot (window sizes, holes, early exits).
template <class F>
void for_rows_dynamic(int width, int height, const F& f) {
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) f(x, y);
}

#ifdef T3D_DEPTH_AVX2
// Stage 3 for 8 neighbouring pixels of one row at once, one pixel per AVX2 lane: the lanes run
// exactly the float operations of kernels::MsdaFilter::pixel's interior branch, in the same tap
// order (mul and add separately, no FMA, the same table entries), so every lane's result is
// bitwise the scalar (and CUDA) result; test MsdaVectorPaths.EqualScalar checks it. Used only
// where all 8 pixels take the same window side and every window lies inside the image; other
// pixels run the scalar functor. Why it pays: the 8 pixels read the same tap offsets, so a tap is
// one contiguous 8-pixel load instead of 8 scattered ones.
__attribute__((target("avx2"))) bool msda_filter8(const kernels::MsdaFilter& k,
                                                  const std::uint16_t* pad, std::ptrdiff_t pstride,
                                                  int x, int y) {
  const kernels::MsdaFilterParams& P = k.P;
  const std::uint8_t* srow = k.scale.row(y);
  const std::uint8_t* lrow = k.label.row(y);
  int side = 0;
  for (int l = 0; l < 8 && side == 0; ++l) side = lrow[x + l] != 0 ? srow[x + l] : 0;
  if (side == 0) return false;
  const int eff = side > P.min_window ? side : P.min_window;
  alignas(32) float c[8], inv_sigma[8], gx[8], gy[8];
  alignas(32) int feb[8], skip[8], live[8];
  const int nt = P.tap_count[eff];
  bool same_fe = true;
  for (int l = 0; l < 8; ++l) {
    const int s = srow[x + l], lab = lrow[x + l];
    live[l] = lab != 0 && s != 0 ? -1 : 0;  // dead lanes (holes left open) give 0, as pixel()
    if (live[l] && s != side) return false;
    const float cl = k.center(x + l, y);
    float sigma = P.sigma_d;
    if (P.inv_ref2 > 0.f) sigma = P.sigma_d * (cl * cl * P.inv_ref2);
    c[l] = cl;
    inv_sigma[l] = 1.f / sigma;
    const Vec2f e = k.e1(x + l, y), g = k.grad(x + l, y);
    feb[l] = P.fe_ones;
    if (P.direction != kernels::kDirOff && (e.x != 0.f || e.y != 0.f))
      feb[l] = kernels::kDirBins * P.tap_begin[eff] +
               kernels::direction_bin(e, P.bin_cos, P.bin_sin) * nt;
    if (!live[l]) feb[l] = P.fe_ones;
    same_fe = same_fe && feb[l] == feb[0];
    gx[l] = P.slope ? g.x : 0.f;
    gy[l] = P.slope ? g.y : 0.f;
    skip[l] = (lab >= 2 && lab <= 3) ? -1 : P.tap_centre[eff];
  }
  const __m256 vc = _mm256_load_ps(c), vis = _mm256_load_ps(inv_sigma);
  const __m256 vgx = _mm256_load_ps(gx), vgy = _mm256_load_ps(gy);
  const __m256i vfeb = _mm256_load_si256(reinterpret_cast<const __m256i*>(feb));
  const __m256i vskip = _mm256_load_si256(reinterpret_cast<const __m256i*>(skip));
  const __m256 abs_mask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  const __m256 per_unit = _mm256_set1_ps(float(kernels::kGaussPerUnit));
  const __m256 half = _mm256_set1_ps(0.5f);
  const __m256 last = _mm256_set1_ps(float(kernels::kGaussSize - 1));
  const __m256i zero = _mm256_setzero_si256(), ones = _mm256_set1_epi32(-1);
  __m256 sum = _mm256_setzero_ps(), wsum = _mm256_setzero_ps();
  const kernels::Tap* t = P.taps + P.tap_begin[eff];
  const float* fe0 = P.fe + feb[0];
  const std::uint16_t* base = pad + std::ptrdiff_t(y) * pstride + x;
  for (int i = 0; i < nt; ++i) {
    const kernels::Tap tp = t[i];
    const __m128i raw = _mm_loadu_si128(
        reinterpret_cast<const __m128i*>(base + std::ptrdiff_t(tp.dy) * pstride + tp.dx));
    const __m256i dqi = _mm256_cvtepu16_epi32(raw);
    const __m256 dq = _mm256_cvtepi32_ps(dqi);
    const __m256 off = _mm256_add_ps(_mm256_mul_ps(vgx, _mm256_set1_ps(tp.fx)),
                                     _mm256_mul_ps(vgy, _mm256_set1_ps(tp.fy)));
    const __m256 val = _mm256_sub_ps(dq, off);
    const __m256 tt = _mm256_mul_ps(_mm256_and_ps(_mm256_sub_ps(val, vc), abs_mask), vis);
    // gauss_lookup: s < last ? s : last (NaN -> last); min_ps returns its 2nd operand on NaN
    const __m256 sc = _mm256_min_ps(_mm256_add_ps(_mm256_mul_ps(tt, per_unit), half), last);
    const __m256 gw = _mm256_i32gather_ps(P.gauss, _mm256_cvttps_epi32(sc), 4);
    const __m256 few =
        same_fe ? _mm256_set1_ps(fe0[i])
                : _mm256_i32gather_ps(P.fe, _mm256_add_epi32(vfeb, _mm256_set1_epi32(i)), 4);
    // taps outside the image read the zero padding: dq == 0 drops them as pixel() skips them
    // (adding val * 0 leaves the sums bitwise unchanged)
    const __m256i keep = _mm256_andnot_si256(
        _mm256_or_si256(_mm256_cmpeq_epi32(dqi, zero),
                        _mm256_cmpeq_epi32(vskip, _mm256_set1_epi32(i))),
        ones);
    const __m256 w = _mm256_and_ps(_mm256_mul_ps(gw, few), _mm256_castsi256_ps(keep));
    sum = _mm256_add_ps(sum, _mm256_mul_ps(val, w));
    wsum = _mm256_add_ps(wsum, w);
  }
  alignas(32) float s8[8], w8[8];
  _mm256_store_ps(s8, sum);
  _mm256_store_ps(w8, wsum);
  std::uint16_t* o = k.out.row(y) + x;
  for (int l = 0; l < 8; ++l) {
    if (!live[l]) o[l] = 0;
    else if (!(w8[l] > 0.f)) o[l] = lrow[x + l] == 1 ? kernels::to_u16(c[l]) : std::uint16_t(0);
    else o[l] = kernels::to_u16(s8[l] / w8[l]);
  }
  return true;
}
#endif
}  // namespace

void set_vector_paths(bool on) { g_vector_paths.store(on, std::memory_order_relaxed); }

void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n) {
  parallel_for_2d_cpu(dst.width, dst.height,
                      kernels::BilateralKinfu{src, dst, R, space_w, color_w, color_n});
}

void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<kernels::Moments> ii,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, ImageView<Vec2f> grad,
                     const kernels::MsdaScaleParams& params) {
  integral(depth.width, depth.height, ii,
           [&](int x, int y) { return kernels::pixel_moments(depth(x, y), x, y); });
  for_rows_dynamic(depth.width, depth.height,
                      kernels::MultiScale{depth, ii, scale, label, center, grad, params});
}

void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<kernels::Tensor3> tensor, ImageView<kernels::Tensor3> ii,
                    ImageView<Vec2f> e1, int gr, const float* g, const float* dg,
                    float coherence_min) {
  parallel_for_2d_cpu(depth.width, depth.height, kernels::DogGradient{depth, tensor, gr, g, dg});
  integral(depth.width, depth.height, ii, [&](int x, int y) { return tensor(x, y); });
  parallel_for_2d_cpu(depth.width, depth.height, kernels::Eigen2{ii, scale, e1, coherence_min});
}

void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<const Vec2f> grad,
                 ImageView<std::uint16_t> out, const kernels::MsdaFilterParams& params) {
  const kernels::MsdaFilter k{depth, scale, label, center, e1, grad, out, params};
#ifdef T3D_DEPTH_AVX2
  if (use_avx2()) {
    // Zero-padded copy of the depth (apron of the largest window radius) so that no lane needs
    // a bounds check; reused between calls.
    const int w = depth.width, h = depth.height, R = params.max_side / 2 + 1;
    const std::ptrdiff_t ps = w + 2 * R + 8;
    static thread_local std::vector<std::uint16_t> buf;
    buf.assign(std::size_t(ps) * std::size_t(h + 2 * R), 0);
    const std::uint16_t* pad = buf.data() + R * ps + R;
    for (int y = 0; y < h; ++y)
      std::copy(depth.row(y), depth.row(y) + w, buf.data() + (y + R) * ps + R);
#pragma omp parallel for schedule(dynamic, 8)
    for (int y = 0; y < depth.height; ++y)
      for (int x = 0; x < depth.width;) {
        if (x + 8 <= depth.width && msda_filter8(k, pad, ps, x, y)) {
          x += 8;
        } else {
          k(x, y);
          ++x;
        }
      }
    return;
  }
#endif
  for_rows_dynamic(depth.width, depth.height, k);
}

}  // namespace cpu
}  // namespace t3d
