// CPU launchers of the depth-filter kernels (math in depth_filter_impl.h).
#include "core/parallel_for_cpu.h"
#include "kernels/depth_filter/depth_filter.h"
#include "kernels/depth_filter/depth_filter_impl.h"

#include <algorithm>
#include <atomic>
#ifdef _OPENMP
#include <omp.h>
#endif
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
// Integer sums: the result does not depend on the order (same as the CUDA scan). One pass per
// row block (a thread each): I(., y+1) = I(., y) + running row sum, the block's first row starting
// from zero; then every block but the first adds the true integral row above it (the blocks'
// last rows summed in order). ~1.5 passes over the image instead of a row pass plus a column pass.
template <class T, class F>
void integral(int w, int h, ImageView<T> I, const F& value) {
  for (int x = 0; x <= w; ++x) I(x, 0) = T{};
  int blocks = 1;
#ifdef _OPENMP
  blocks = omp_get_max_threads();
#endif
  blocks = blocks < 1 ? 1 : (blocks > h ? (h > 0 ? h : 1) : blocks);
  auto y_begin = [&](int b) { return int((long long)h * b / blocks); };
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
  for (int b = 0; b < blocks; ++b) {
    const int y0 = y_begin(b), y1 = y_begin(b + 1);
    for (int y = y0; y < y1; ++y) {
      T run{};
      T* out = I.row(y + 1);
      const T* above = y > y0 ? I.row(y) : nullptr;
      out[0] = T{};
      for (int x = 0; x < w; ++x) {
        run.add(value(x, y));
        T v = run;
        if (above) v.add(above[x + 1]);
        out[x + 1] = v;
      }
    }
  }
  if (blocks == 1) return;
  // offset of block b = sum of the local last rows of blocks 0..b-1, computed in place: block b's
  // last row becomes true once its offset is added, so walk the blocks in order for that row,
  // then add the offsets to the other rows in parallel.
  std::vector<T> offsets(std::size_t(blocks) * std::size_t(w + 1));
  for (int b = 1; b < blocks; ++b) {
    const T* prev_last = I.row(y_begin(b));  // true last row of block b-1 (fixed below for b-1 > 0)
    T* off = offsets.data() + std::size_t(b) * (w + 1);
    T* last = I.row(y_begin(b + 1));
    for (int x = 0; x <= w; ++x) {
      off[x] = prev_last[x];
      last[x].add(off[x]);
    }
  }
  // integral rows y_begin(1)+1 .. h; row r belongs to the block of image row r-1; the blocks'
  // last rows are done. All threads share these rows (block 0 needs none).
  const int r0 = y_begin(1) + 1;
#pragma omp parallel for schedule(static)
  for (int r = r0; r <= h; ++r) {
    int b = 1;
    while (y_begin(b + 1) < r) ++b;  // r in (y_begin(b), y_begin(b + 1)]
    if (r == y_begin(b + 1)) continue;
    const T* off = offsets.data() + std::size_t(b) * (w + 1);
    T* row = I.row(r);
    for (int x = 0; x <= w; ++x) row[x].add(off[x]);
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
static_assert(kernels::kDirBins == 64, "direction_bin8 unrolls the binary search for 64 bins");

// The bin boundaries rearranged per level of kernels::direction_bin's binary search: at level
// l = 1..6 the lanes' lo is a multiple of 2^(7-l) and mid = lo + 2^(6-l), so mid is entry
// lo >> (7-l) of level l's table of 2^(l-1) boundaries. Built per call (cheap).
struct BinLevels {
  alignas(32) float c[6][32], s[6][32];
  explicit BinLevels(const kernels::MsdaFilterParams& P) {
    for (int l = 1; l <= 6; ++l)
      for (int j = 0; j < (1 << (l - 1)); ++j) {
        const int mid = j * (1 << (7 - l)) + (1 << (6 - l));
        c[l - 1][j] = P.bin_cos[mid];
        s[l - 1][j] = P.bin_sin[mid];
      }
  }
};

// 32-entry table lookup by idx (0..31; entries beyond the level's size unused) with permutes.
__attribute__((target("avx2"))) inline __m256 lookup32(const float* t, __m256i idx, int n) {
  __m256 r = _mm256_permutevar8x32_ps(_mm256_load_ps(t), idx);
  for (int base = 8; base < n; base += 8) {
    const __m256 v = _mm256_permutevar8x32_ps(_mm256_load_ps(t + base), idx);
    const __m256i in = _mm256_cmpgt_epi32(idx, _mm256_set1_epi32(base - 1));
    r = _mm256_blendv_ps(r, v, _mm256_castsi256_ps(in));
  }
  return r;
}

// kernels::direction_bin for 8 vectors at once, the same comparisons on the same products (the
// search always takes exactly 6 halvings for 64 bins), so the same bins.
__attribute__((target("avx2"))) __m256i direction_bin8(__m256 ex, __m256 ey, const BinLevels& L) {
  const __m256 zero = _mm256_setzero_ps();
  const __m256 flip = _mm256_or_ps(
      _mm256_cmp_ps(ey, zero, _CMP_LT_OQ),
      _mm256_and_ps(_mm256_cmp_ps(ey, zero, _CMP_EQ_OQ), _mm256_cmp_ps(ex, zero, _CMP_LT_OQ)));
  const __m256 sign = _mm256_and_ps(flip, _mm256_set1_ps(-0.f));
  ex = _mm256_xor_ps(ex, sign);
  ey = _mm256_xor_ps(ey, sign);
  __m256i lo = _mm256_setzero_si256();
  for (int l = 1; l <= 6; ++l) {
    const __m256i j = _mm256_srli_epi32(lo, 7 - l);
    const int n = 1 << (l - 1);
    const __m256 bc = lookup32(L.c[l - 1], j, n), bs = lookup32(L.s[l - 1], j, n);
    const __m256 d = _mm256_sub_ps(_mm256_mul_ps(bc, ey), _mm256_mul_ps(bs, ex));
    const __m256i up = _mm256_castps_si256(_mm256_cmp_ps(d, zero, _CMP_GE_OQ));
    lo = _mm256_add_epi32(lo, _mm256_and_si256(up, _mm256_set1_epi32(1 << (6 - l))));
  }
  return lo;
}

// Stage 3 for 8 neighbouring pixels of one row at once, one pixel per AVX2 lane: the lanes run
// exactly the float operations of kernels::MsdaFilter::pixel's interior branch, in the same tap
// order (mul and add separately, no FMA, the same table entries), so every lane's result is
// bitwise the scalar (and CUDA) result; test MsdaVectorPaths.EqualScalarFunctors checks it.
// Taps outside the image read the zero padding `pad`, which drops them as pixel() does. One call
// handles the lanes of `todo` (bit l = pixel x + l) that take the window side of the first of
// them, and the holes left open (output 0); returns the lanes it wrote. The caller repeats for
// the rest (a row of a few sides costs a few passes). Why it pays: the lanes read the same tap
// offsets, so a tap is one contiguous 8-pixel load instead of 8 scattered ones.
__attribute__((target("avx2"))) unsigned msda_filter8(const kernels::MsdaFilter& k,
                                                      const std::uint16_t* pad,
                                                      std::ptrdiff_t pstride,
                                                      const BinLevels& levels, int x, int y,
                                                      unsigned todo) {
  const kernels::MsdaFilterParams& P = k.P;
  const std::uint8_t* srow = k.scale.row(y);
  const std::uint8_t* lrow = k.label.row(y);
  int side = 0;
  for (int l = 0; l < 8 && side == 0; ++l)
    if (todo >> l & 1u) side = lrow[x + l] != 0 ? srow[x + l] : 0;
  std::uint16_t* o = k.out.row(y) + x;
  if (side == 0) {  // only open holes left
    for (int l = 0; l < 8; ++l)
      if (todo >> l & 1u) o[l] = 0;
    return todo;
  }
  unsigned done = 0;
  const int eff = side > P.min_window ? side : P.min_window;
  alignas(32) float c[8], inv_sigma[8], gx[8], gy[8];
  alignas(32) int feb[8], skip[8], live[8];
  const int nt = P.tap_count[eff];
  alignas(32) int bin[8];
  if (P.direction != kernels::kDirOff) {
    alignas(32) float ex[8], ey[8];
    for (int l = 0; l < 8; ++l) {
      const Vec2f e = k.e1(x + l, y);
      ex[l] = e.x;
      ey[l] = e.y;
    }
    _mm256_store_si256(reinterpret_cast<__m256i*>(bin),
                       direction_bin8(_mm256_load_ps(ex), _mm256_load_ps(ey), levels));
  }
  bool same_fe = true;
  for (int l = 0; l < 8; ++l) {
    const int s = srow[x + l], lab = lrow[x + l];
    live[l] = lab != 0 && s != 0 ? -1 : 0;  // dead lanes (holes left open) give 0, as pixel()
    if ((todo >> l & 1u) && (!live[l] || s == side)) done |= 1u << l;
    if (s != side) live[l] = 0;  // another pass (or not ours): computed as a dead lane
    const float cl = k.center(x + l, y);
    float sigma = P.sigma_d;
    if (P.inv_ref2 > 0.f) sigma = P.sigma_d * (cl * cl * P.inv_ref2);
    c[l] = cl;
    inv_sigma[l] = 1.f / sigma;
    const Vec2f e = k.e1(x + l, y), g = k.grad(x + l, y);
    feb[l] = P.fe_ones;
    if (P.direction != kernels::kDirOff && (e.x != 0.f || e.y != 0.f))
      feb[l] = kernels::kDirBins * P.tap_begin[eff] + bin[l] * nt;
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
  const __m256i zero = _mm256_setzero_si256();
  __m256 sum = _mm256_setzero_ps(), wsum = _mm256_setzero_ps();
  const kernels::Tap* t = P.taps + P.tap_begin[eff];
  const float* fe0 = P.fe + feb[0];
  const std::uint16_t* base = pad + std::ptrdiff_t(y) * pstride + x;
  const int centre = P.tap_centre[eff];
  const __m256 self_drop = _mm256_castsi256_ps(_mm256_cmpeq_epi32(vskip, _mm256_set1_epi32(centre)));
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
    // (adding val * 0 leaves the sums bitwise unchanged); the centre tap also drops the lanes
    // whose pixel excludes itself (skip == the centre's index)
    __m256 drop = _mm256_castsi256_ps(_mm256_cmpeq_epi32(dqi, zero));
    if (i == centre) drop = _mm256_or_ps(drop, self_drop);
    const __m256 w = _mm256_andnot_ps(drop, _mm256_mul_ps(gw, few));
    sum = _mm256_add_ps(sum, _mm256_mul_ps(val, w));
    wsum = _mm256_add_ps(wsum, w);
  }
  alignas(32) float s8[8], w8[8];
  _mm256_store_ps(s8, sum);
  _mm256_store_ps(w8, wsum);
  for (int l = 0; l < 8; ++l) {
    if (!(done >> l & 1u)) continue;
    if (!live[l]) o[l] = 0;
    else if (!(w8[l] > 0.f)) o[l] = lrow[x + l] == 1 ? kernels::to_u16(c[l]) : std::uint16_t(0);
    else o[l] = kernels::to_u16(s8[l] / w8[l]);
  }
  return done;
}

// Stage 2a (kernels::DogGradient::pixel) for 8 neighbouring pixels of row y, x + 7 + gr < width,
// x >= gr and the rows y-gr..y+gr inside the image: per lane the functor's operations in its
// order (gx += v*dg*g, gy += v*g*dg, left to right; round half to even of 16 g), so the tensors
// are bitwise the functor's. Lanes whose support holds a hole get 0, as pixel() returns.
__attribute__((target("avx2"))) void dog8(const kernels::DogGradient& k, int x, int y) {
  const int gr = k.gr;
  const __m256i zero = _mm256_setzero_si256();
  __m256 gx = _mm256_setzero_ps(), gy = _mm256_setzero_ps();
  __m256i hole = zero;
  for (int j = -gr; j <= gr; ++j) {
    const std::uint16_t* row = k.depth.row(y + j) + x;
    const __m256 gj = _mm256_set1_ps(k.g[j + gr]), dgj = _mm256_set1_ps(k.dg[j + gr]);
    for (int i = -gr; i <= gr; ++i) {
      const __m256i vi =
          _mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row + i)));
      hole = _mm256_or_si256(hole, _mm256_cmpeq_epi32(vi, zero));
      const __m256 v = _mm256_cvtepi32_ps(vi);
      gx = _mm256_add_ps(gx, _mm256_mul_ps(_mm256_mul_ps(v, _mm256_set1_ps(k.dg[i + gr])), gj));
      gy = _mm256_add_ps(gy, _mm256_mul_ps(_mm256_mul_ps(v, _mm256_set1_ps(k.g[i + gr])), dgj));
    }
  }
  const __m256 s16 = _mm256_set1_ps(16.f);
  const int rnd = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  alignas(32) float rx[8], ry[8];
  alignas(32) int h8[8];
  _mm256_store_ps(rx, _mm256_round_ps(_mm256_mul_ps(gx, s16), rnd));
  _mm256_store_ps(ry, _mm256_round_ps(_mm256_mul_ps(gy, s16), rnd));
  _mm256_store_si256(reinterpret_cast<__m256i*>(h8), hole);
  kernels::Tensor3* out = k.tensor.row(y) + x;
  for (int l = 0; l < 8; ++l) {
    if (h8[l]) {
      out[l] = kernels::Tensor3{0, 0, 0};
      continue;
    }
    const long long ix = (long long)rx[l], iy = (long long)ry[l];
    out[l] = kernels::Tensor3{ix * ix, ix * iy, iy * iy};
  }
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
  const kernels::DogGradient dog{depth, tensor, gr, g, dg};
#ifdef T3D_DEPTH_AVX2
  if (use_avx2()) {
    const int w = depth.width, h = depth.height;
#pragma omp parallel for schedule(static)
    for (int y = 0; y < h; ++y) {
      int x = 0;
      if (y >= gr && y + gr < h)
        for (; x < w; ++x) {
          if (x >= gr && x + 7 + gr < w) {
            dog8(dog, x, y);
            x += 7;
          } else if (x >= gr) {
            break;
          } else {
            dog(x, y);
          }
        }
      for (; x < w; ++x) dog(x, y);
    }
  } else
#endif
    parallel_for_2d_cpu(depth.width, depth.height, dog);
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
    const BinLevels levels(params);
#pragma omp parallel for schedule(dynamic, 8)
    for (int y = 0; y < depth.height; ++y) {
      int x = 0;
      if (w >= 8)
        for (; x < w; x += 8) {
          // the last group overlaps the previous one: lanes already written are not in todo
          const int x0 = x + 8 <= w ? x : w - 8;
          unsigned todo = 0xffu & ~((1u << (x - x0)) - 1u);
          while (todo) todo &= ~msda_filter8(k, pad, ps, levels, x0, y, todo);
        }
      for (; x < w; ++x) k(x, y);  // images narrower than 8
    }
    return;
  }
#endif
  for_rows_dynamic(depth.width, depth.height, k);
}

}  // namespace cpu
}  // namespace t3d
