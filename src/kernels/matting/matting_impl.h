#pragma once
// Per-window matting math written once for both backends (DESIGN.md: one kernel, two backends).
//
//  * window_laplacian: Levin, Lischinski & Weiss (2008) closed-form matting. For n pixels with
//    colours I_i in [0,1]^3, mean mu and covariance S (1/n normalisation),
//      L(i,j) = delta_ij - (1 + (I_i - mu)^T (S + eps/n * Id)^-1 (I_j - mu)) / n.
//    Computed in double (divisions only, no transcendental functions) so both backends round alike.
//  * temporal (KNN) windows, thesis 4.5.2: the pixel and its 8 most similar pixels (5x5 RGB patch
//    feature) in the block's 3-frame sub-volume; the affinities are weighted by
//    MK(i,j) = exp(-dist3D(i,j)^2 / (2 sigma^2)), looked up in a host-built table indexed by the
//    integer squared distance dx^2+dy^2+dt^2 (the same table on both backends).
//  * apply_window / apply_window_factor: y += L_w x for one window from its dense triangle or its
//    factored record (the matrix-free SpMV of the block CG; the CPU uses the first, CUDA the second).
#include <cstdint>

#include "core/hostdevice.h"
#include "core/image_view.h"

namespace t3d::kernels::matting {

constexpr int kWin = 9;                  // pixels per window (3x3, or pixel + 8 neighbours)
constexpr int kWinCoef = kWin * (kWin + 1) / 2;  // upper triangle of the symmetric 9x9
constexpr int kMkTable = 128;            // MK table entries (squared distances 0..127)
constexpr int kMaxFrames = 3;

// Row-major upper-triangle index of (i, j), i <= j.
T3D_HD inline int tri_index(int i, int j) {
  if (i > j) {
    const int t = i;
    i = j;
    j = t;
  }
  return i * kWin - i * (i - 1) / 2 + (j - i);
}

// Weighted statistics of a window of n <= 9 colours col[i] in [0,1] with pixel weights w[i]
// (null: all 1): W = sum w, weighted mean mu, d_i = I_i - mu, and the inverse of the weighted
// covariance (normalised by W) plus eps/W Id, by its adjugate. Shared by both forms of the window
// Laplacian below, so they agree to rounding.
struct WindowMoments {
  double wt[kWin];
  double sw;
  double mu[3];
  double d[kWin][3];
  double inv[3][3];
};

T3D_HD inline void window_moments(const float (*col)[3], int n, double eps, const double* w,
                                  WindowMoments& m) {
  m.sw = 0;
  for (int i = 0; i < n; ++i) {
    m.wt[i] = w ? w[i] : 1.0;
    m.sw += m.wt[i];
  }
  for (int c = 0; c < 3; ++c) m.mu[c] = 0;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m.mu[c] += m.wt[i] * col[i][c];
  for (int c = 0; c < 3; ++c) m.mu[c] /= m.sw;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) m.d[i][c] = col[i][c] - m.mu[c];
  double s[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double acc = 0;
      for (int i = 0; i < n; ++i) acc += m.wt[i] * m.d[i][a] * m.d[i][b];
      s[a][b] = acc / m.sw;
    }
  for (int a = 0; a < 3; ++a) s[a][a] += eps / m.sw;
  const double c00 = s[1][1] * s[2][2] - s[1][2] * s[2][1];
  const double c01 = s[0][2] * s[2][1] - s[0][1] * s[2][2];
  const double c02 = s[0][1] * s[1][2] - s[0][2] * s[1][1];
  const double c11 = s[0][0] * s[2][2] - s[0][2] * s[2][0];
  const double c12 = s[0][2] * s[1][0] - s[0][0] * s[1][2];
  const double c22 = s[0][0] * s[1][1] - s[0][1] * s[1][0];
  const double det = s[0][0] * c00 + s[0][1] * (s[1][2] * s[2][0] - s[1][0] * s[2][2]) +
                     s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
  m.inv[0][0] = c00 / det, m.inv[0][1] = c01 / det, m.inv[0][2] = c02 / det;
  m.inv[1][0] = c01 / det, m.inv[1][1] = c11 / det, m.inv[1][2] = c12 / det;
  m.inv[2][0] = c02 / det, m.inv[2][1] = c12 / det, m.inv[2][2] = c22 / det;
}

// The n x n window Laplacian (n <= 9) of colours col[i] (in [0,1]) with pixel weights w[i]
// (null: all 1), written to the upper triangle `coef` (kWinCoef entries, entries for indices >= n
// left zero). It is the quadratic form of the weighted colour-line fit
//   min_{a,b} sum_i w_i (alpha_i - a^T I_i - b)^2 + eps |a|^2,
// i.e. with W = sum w, weighted mean mu and covariance S (normalised by W), d_i = I_i - mu:
//   L(i,j) = w_i delta_ij - w_i w_j (1 + d_i^T (S + eps/W Id)^-1 d_j) / W.
// With unit weights this is Levin et al.'s window Laplacian exactly; for any weights it is PSD and
// alpha affine in colour costs nothing when eps = 0 (the colour-line model).
T3D_HD inline void window_laplacian(const float (*col)[3], int n, double eps, double* coef,
                                    const double* w = nullptr) {
  for (int k = 0; k < kWinCoef; ++k) coef[k] = 0.0;
  if (n <= 0) return;
  WindowMoments m;
  window_moments(col, n, eps, w, m);
  for (int i = 0; i < n; ++i) {
    double g[3];
    for (int a = 0; a < 3; ++a)
      g[a] = m.inv[a][0] * m.d[i][0] + m.inv[a][1] * m.d[i][1] + m.inv[a][2] * m.d[i][2];
    for (int j = i; j < n; ++j) {
      const double q = g[0] * m.d[j][0] + g[1] * m.d[j][1] + g[2] * m.d[j][2];
      coef[tri_index(i, j)] = (i == j ? m.wt[i] : 0.0) - m.wt[i] * m.wt[j] * (1.0 + q) / m.sw;
    }
  }
}

// The same Laplacian (times `scale`) in factored form, what the CUDA block CG reads every
// iteration:
//   L x = scale * (W x - (w / W) o (1 (w^T x) + D inv D^T (w o x))),  D = rows d_i,
// i.e. the window's colours (bytes), weights, mean, the 6 entries of inv and two scalars: 160
// bytes against the 360 of the dense triangle, for about twice the arithmetic. Measured on the
// GPU: CG 13-20 % faster than with the dense records (results/gpu, 2026-12-13 runs).
// d_i is recomputed from the colour bytes exactly as window_moments computes it.
struct WindowFactor {
  std::uint32_t rgb[kWin];  // r | g << 8 | b << 16; 0 for pixels i >= n
  float wt[kWin];           // pixel weights (1 in 3x3 windows, MK in KNN windows; 0 for i >= n)
  double mu[3];
  double inv[6];            // symmetric inverse: 00 01 02 11 12 22
  double f;                 // scale / W
  double scale;
};
constexpr int kWinFactor = int(sizeof(WindowFactor) / sizeof(double));
static_assert(sizeof(WindowFactor) == 20 * sizeof(double), "packed record of 160 bytes");

T3D_HD inline float to_unit(std::uint8_t v) { return float(v) * (1.0f / 255.0f); }

T3D_HD inline void unpack_unit(std::uint32_t rgb, double* c) {
  c[0] = to_unit(std::uint8_t(rgb & 255u));
  c[1] = to_unit(std::uint8_t((rgb >> 8) & 255u));
  c[2] = to_unit(std::uint8_t((rgb >> 16) & 255u));
}

// Builds the factored record of the window of colours px[0..n-1] with weights w (null: all 1).
T3D_HD inline void window_factor(const Rgb8* px, int n, double eps, const double* w, double scale,
                                 WindowFactor& r) {
  float col[kWin][3];
  for (int i = 0; i < n; ++i) {
    col[i][0] = to_unit(px[i].r);
    col[i][1] = to_unit(px[i].g);
    col[i][2] = to_unit(px[i].b);
  }
  WindowMoments m;
  window_moments(col, n, eps, w, m);
  for (int i = 0; i < kWin; ++i) {
    r.rgb[i] = i < n ? std::uint32_t(px[i].r) | std::uint32_t(px[i].g) << 8 | std::uint32_t(px[i].b) << 16 : 0u;
    r.wt[i] = i < n ? float(m.wt[i]) : 0.0f;
  }
  for (int c = 0; c < 3; ++c) r.mu[c] = m.mu[c];
  r.inv[0] = m.inv[0][0], r.inv[1] = m.inv[0][1], r.inv[2] = m.inv[0][2];
  r.inv[3] = m.inv[1][1], r.inv[4] = m.inv[1][2], r.inv[5] = m.inv[2][2];
  r.f = scale / m.sw;
  r.scale = scale;
}

// d_i of a record's pixel i, and inv d.
T3D_HD inline void factor_d(const WindowFactor& r, int i, double* d) {
  double c[3];
  unpack_unit(r.rgb[i], c);
  for (int k = 0; k < 3; ++k) d[k] = c[k] - r.mu[k];
}
T3D_HD inline void factor_inv_times(const WindowFactor& r, const double* v, double* u) {
  u[0] = r.inv[0] * v[0] + r.inv[1] * v[1] + r.inv[2] * v[2];
  u[1] = r.inv[1] * v[0] + r.inv[3] * v[1] + r.inv[4] * v[2];
  u[2] = r.inv[2] * v[0] + r.inv[4] * v[1] + r.inv[5] * v[2];
}

// L(i, j) of a factored record (tests, and the Jacobi diagonal for i == j).
T3D_HD inline double factor_entry(const WindowFactor& r, int i, int j) {
  double di[3], dj[3], u[3];
  factor_d(r, i, di);
  factor_d(r, j, dj);
  factor_inv_times(r, dj, u);
  const double q = di[0] * u[0] + di[1] * u[1] + di[2] * u[2];
  const double wi = r.wt[i], wj = r.wt[j];
  return (i == j ? r.scale * wi : 0.0) - r.f * wi * wj * (1.0 + q);
}

// Weights the window Laplacian element-wise by mk (row-major n x n; the thesis' Hadamard product)
// and then double-centres it, L' = P (MK o L) P with P = I - 11^T/n. Choice: the Hadamard
// product alone is PSD (Schur product theorem) but drops the constant vector from the null space,
// which pulls alpha towards 0 in every unknown region; rebuilding the diagonal from the row sums
// restores the null space but is indefinite in practice (negative affinities). The centring keeps
// both: L' is congruent to a PSD matrix (so PSD) and L' 1 = 0 ("a constant alpha costs nothing").
T3D_HD inline void weight_window(const float* mk, int n, double* coef) {
  double m[kWin][kWin];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m[i][j] = coef[tri_index(i, j)] * mk[i * kWin + j];
  double row[kWin], all = 0;
  for (int i = 0; i < n; ++i) {
    double r = 0;
    for (int j = 0; j < n; ++j) r += m[i][j];
    row[i] = r / n;
    all += r;
  }
  all /= double(n) * n;
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) coef[tri_index(i, j)] = m[i][j] - row[i] - row[j] + all;
}

// y[idx[i]] += sum_j L(i,j) x[idx[j]] through `add(i, idx[i], value)` (the window position i,
// then the variable: plain += on the CPU, an atomic add or a combination with the neighbouring
// windows' outputs on the GPU). Entries with idx < 0 are absent.
template <class AddAt>
T3D_HD inline void apply_window_at(const int* idx, const double* coef, const double* x, AddAt add) {
  double xv[kWin];
  for (int i = 0; i < kWin; ++i) xv[i] = idx[i] >= 0 ? x[idx[i]] : 0.0;
  for (int i = 0; i < kWin; ++i) {
    if (idx[i] < 0) continue;
    double acc = 0;
    for (int j = 0; j < kWin; ++j) acc += coef[tri_index(i, j)] * xv[j];
    add(i, idx[i], acc);
  }
}
// The same through `add(idx[i], value)`.
template <class Add>
T3D_HD inline void apply_window(const int* idx, const double* coef, const double* x, Add add) {
  apply_window_at(idx, coef, x, [&](int, int k, double v) { add(k, v); });
}

// apply_window_at for a factored record: the same product to rounding.
template <class AddAt>
T3D_HD inline void apply_window_factor_at(const int* idx, const WindowFactor& r, const double* x, AddAt add) {
  double xv[kWin];
  for (int i = 0; i < kWin; ++i) xv[i] = idx[i] >= 0 ? x[idx[i]] : 0.0;
  double s = 0, v[3] = {0, 0, 0};
  for (int i = 0; i < kWin; ++i) {
    const double wx = double(r.wt[i]) * xv[i];
    double d[3];
    factor_d(r, i, d);
    s += wx;
    for (int k = 0; k < 3; ++k) v[k] += d[k] * wx;
  }
  double u[3];
  factor_inv_times(r, v, u);
  for (int i = 0; i < kWin; ++i) {
    if (idx[i] < 0) continue;
    double d[3];
    factor_d(r, i, d);
    const double wi = r.wt[i];
    add(i, idx[i], r.scale * wi * xv[i] - r.f * wi * (s + (d[0] * u[0] + d[1] * u[1] + d[2] * u[2])));
  }
}
template <class Add>
T3D_HD inline void apply_window_factor(const int* idx, const WindowFactor& r, const double* x, Add add) {
  apply_window_factor_at(idx, r, x, [&](int, int k, double v) { add(k, v); });
}

// ----- block systems (one per image block of the trimap partition) -----------------------------

// Trimap label helpers: 0 = background, 255 = foreground, anything else = unknown.
T3D_HD inline bool is_unknown(std::uint8_t t) { return t != 0 && t != 255; }

// One image block: its rectangle R (alpha written back there) and the extended rectangle E
// (R plus a margin of context, clipped to the image) whose pixels in every frame are the
// variables of the block's system: var = var_offset + t*ew*eh + (y-ey)*ew + (x-ex).
struct BlockDesc {
  int rx, ry, rw, rh;
  int ex, ey, ew, eh;
  int var_offset;
  int win_offset, win_count;
};

enum WindowKind : int { kSpatial = 0, kKnn = 1 };

// How MK weights a KNN window (temporal_matting.h says why the default is the colour-line one).
enum KnnWeighting : int {
  kColourLineWeights = 0,  // weighted colour-line fit, pixel weights MK(p, q_j)
  kHadamardCentred = 1,    // P (MK o L) P, P = I - 11^T/n (the literal Hadamard product, centred)
};

// A window of a block system: a 3x3 spatial window centred at (x, y) of frame t, or the
// KNN window of the unknown pixel (x, y) of frame t.
struct WindowDesc {
  int block, t, x, y, kind;
};

struct Frames {
  ImageView<const Rgb8> color[kMaxFrames];
  // Colours the KNN patch distance is computed on (null data: `color`). Temporal matting passes a
  // lightly smoothed copy of the volume so that the neighbour choice follows the image structure
  // rather than each frame's sensor noise (see temporal_matting.h).
  ImageView<const Rgb8> feature[kMaxFrames];
  ImageView<const std::uint8_t> trimap[kMaxFrames];
  // Optional (null data: none): the alpha already solved for frame 0 of the volume (the previous
  // frame). The CG starts from it (warm start) and, with SolveParams::prior_weight > 0, each
  // unknown of the current frame is pulled towards the MK-weighted mean of it over the window's
  // neighbours in the previous frame (build_window's `prior` output; temporal_matting.h says why).
  ImageView<const float> prior;
  // Optional (null data: none): the current frame's alpha from a previous pass over all blocks
  // (overlapping Schwarz, SolveParams::passes). The unknowns of the current frame on the outer
  // kSchwarzRing px of a block's context E (where E does not end at the image border) are held
  // to it (weight lambda, like known pixels), and every current-frame unknown starts from it.
  ImageView<const float> boundary;
  // Optional (null data: none): the current frame's clean-plate likeness, 0-255; with
  // SolveParams::plate_weight each unknown of the current frame gets the data term
  // plate_weight * likeness / 255 towards alpha 0 (temporal_matting.h, plate_weight).
  ImageView<const std::uint8_t> plate;
  int count;    // 1 (per-frame closed form) or 3 (previous, current, next)
  int current;  // index of the frame whose alpha is kept
};

struct SolveParams {
  double eps = 1e-7;       // epsilon of the 3x3 spatial windows (Levin et al.)
  double eps_knn = 1e-7;   // epsilon of the KNN windows (see temporal_matting.h)
  double knn_weight = 1.0; // scale of every KNN window's Laplacian
  int knn_weighting = kColourLineWeights;
  double prior_weight = 0.0;  // weight of the previous alpha along the KNN links (see Frames::prior)
  double plate_weight = 0.0;  // scale of the plate prior (see Frames::plate)
  double lambda = 100.0;
  int knn = 8;            // neighbours of the KNN window (window size knn + 1 <= 9)
  int search_radius = 3;  // KNN candidates within +-radius px (and all frames) inside E
  int max_iter = 300;
  double tol = 1e-6;      // stop when |r| <= tol * max(|b|, lambda)
  // Passes over all blocks (1 or 2): the second holds each block's context ring to the first
  // pass's alpha (Frames::boundary), one overlapping Schwarz step towards the whole-frame solve.
  int passes = 1;
  // Window records in factored form (see window_is_dense); set by the backend, not a method option.
  bool factored_windows = false;
  float mk[kMkTable];     // exp(-d2 / (2 sigma^2)), built on the host
};

// ----- window records: what build_window writes and the block CG reads ------------------------
// With SolveParams::factored_windows (the CUDA backend's default) a window's record is its
// WindowFactor (kWinFactor doubles), except for KNN windows weighted by the literal Hadamard
// product (an ablation), which has no such factorisation; otherwise (the CPU backend) it is the
// dense upper triangle (kWinCoef doubles). The CPU's CG works on cache-resident blocks and is
// bound by arithmetic, where the dense product's 81 multiply-adds are cheaper than the factored
// ~300 operations (measured: CG 383 vs 608 ms on matting/temporal_640x480/cpu); on the GPU the
// smaller records gave 13-20 % (results/gpu, 2026-12-13). A pool of records has one stride, the
// larger where needed.
T3D_HD inline bool window_is_dense(int kind, const SolveParams& p) {
  return !p.factored_windows || (kind == kKnn && p.knn_weighting == kHadamardCentred);
}
T3D_HD inline int window_record_size(const SolveParams& p) {
  return !p.factored_windows || p.knn_weighting == kHadamardCentred ? kWinCoef : kWinFactor;
}
// (The records live in a double array; a factored one is read through WindowFactor, whose
// alignment is that of double.)
T3D_HD inline const WindowFactor& as_factor(const double* rec) { return *reinterpret_cast<const WindowFactor*>(rec); }

T3D_HD inline double window_diagonal(const double* rec, bool dense, int i) {
  return dense ? rec[tri_index(i, i)] : factor_entry(as_factor(rec), i, i);
}

template <class AddAt>
T3D_HD inline void apply_window_record_at(const int* idx, const double* rec, bool dense, const double* x, AddAt add) {
  if (dense)
    apply_window_at(idx, rec, x, add);
  else
    apply_window_factor_at(idx, as_factor(rec), x, add);
}
template <class Add>
T3D_HD inline void apply_window_record(const int* idx, const double* rec, bool dense, const double* x, Add add) {
  apply_window_record_at(idx, rec, dense, x, [&](int, int k, double v) { add(k, v); });
}

// The dense upper triangle of any record (tests and oracles).
inline void window_coefficients(const double* rec, bool dense, double* coef) {
  for (int i = 0; i < kWin; ++i)
    for (int j = i; j < kWin; ++j)
      coef[tri_index(i, j)] = dense ? rec[tri_index(i, j)] : factor_entry(as_factor(rec), i, j);
}

T3D_HD inline int var_index(const BlockDesc& b, int t, int x, int y) {
  return b.var_offset + t * b.ew * b.eh + (y - b.ey) * b.ew + (x - b.ex);
}

// Squared distance of the 5x5 RGB patches around p and q (image borders clamped), exact integer.
// Stops early once the partial sum reaches `bound` (the sum only grows, so a candidate that
// cannot enter the k best is rejected the same either way); returns a value >= bound then.
T3D_HD inline std::int32_t patch_distance(ImageView<const Rgb8> a, int ax, int ay,
                                          ImageView<const Rgb8> b, int bx, int by,
                                          std::int32_t bound = 0x7fffffff) {
  std::int32_t acc = 0;
  const bool interior = ax >= 2 && ay >= 2 && ax + 2 < a.width && ay + 2 < a.height && bx >= 2 &&
                        by >= 2 && bx + 2 < b.width && by + 2 < b.height;
  for (int dy = -2; dy <= 2; ++dy) {
    if (interior) {  // the same sum without the clamps
      const Rgb8* ra = a.data + std::ptrdiff_t(ay + dy) * a.stride + (ax - 2);
      const Rgb8* rb = b.data + std::ptrdiff_t(by + dy) * b.stride + (bx - 2);
      for (int dx = 0; dx < 5; ++dx) {
        const int r = int(ra[dx].r) - int(rb[dx].r), g = int(ra[dx].g) - int(rb[dx].g),
                  bl = int(ra[dx].b) - int(rb[dx].b);
        acc += r * r + g * g + bl * bl;
      }
    } else {
      for (int dx = -2; dx <= 2; ++dx) {
        const Rgb8 pa = a(clamp_value(ax + dx, 0, a.width - 1), clamp_value(ay + dy, 0, a.height - 1));
        const Rgb8 pb = b(clamp_value(bx + dx, 0, b.width - 1), clamp_value(by + dy, 0, b.height - 1));
        const int r = int(pa.r) - int(pb.r), g = int(pa.g) - int(pb.g), bl = int(pa.b) - int(pb.b);
        acc += r * r + g * g + bl * bl;
      }
    }
    if (acc >= bound) return acc;
  }
  return acc;
}

// The KNN neighbours of pixel (wx, wy) of frame wt: the k pixels with the smallest patch
// distance among the candidates (x, y) in [x0, x1] x [y0, y1] of every frame (the pixel itself
// excluded), in ascending distance, ties to the earlier candidate in the scan order (t, y, x).
// Writes them to px/py/pt[1..cnt] and returns cnt. Integer distances and a fixed scan order make
// the result identical on both backends (and whether it is cached or recomputed, see
// build_window).
struct KnnHits {
  int count;
  short x[kWin - 1], y[kWin - 1];
  signed char t[kWin - 1];
};

T3D_HD inline void knn_search(const Frames& f, const SolveParams& p, int wt, int wx, int wy, int x0,
                              int x1, int y0, int y1, KnnHits& out) {
  const int k = p.knn < kWin - 1 ? p.knn : kWin - 1;
  std::int32_t best[kWin - 1];
  int cnt = 0;
  const ImageView<const Rgb8> fa = f.feature[wt].data ? f.feature[wt] : f.color[wt];
  for (int t = 0; t < f.count; ++t) {
    const ImageView<const Rgb8> fb = f.feature[t].data ? f.feature[t] : f.color[t];
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (t == wt && x == wx && y == wy) continue;
        const std::int32_t bound = cnt == k ? best[k - 1] : 0x7fffffff;
        const std::int32_t dist = patch_distance(fa, wx, wy, fb, x, y, bound);
        if (cnt == k && dist >= best[k - 1]) continue;
        int pos = cnt < k ? cnt : k - 1;  // insertion (stable: equal distances stay earlier)
        while (pos > 0 && best[pos - 1] > dist) {
          best[pos] = best[pos - 1];
          out.x[pos] = out.x[pos - 1];
          out.y[pos] = out.y[pos - 1];
          out.t[pos] = out.t[pos - 1];
          --pos;
        }
        best[pos] = dist;
        out.x[pos] = short(x);
        out.y[pos] = short(y);
        out.t[pos] = static_cast<signed char>(t);
        if (cnt < k) ++cnt;
      }
  }
  out.count = cnt;
}

// Search rectangle of a KNN window: +-search_radius px around the pixel, clipped to `b`'s
// extended rectangle (b null: to the image).
T3D_HD inline void knn_rect(const SolveParams& p, const BlockDesc* b, int w, int h, int x, int y,
                            int& x0, int& x1, int& y0, int& y1) {
  const int lx = b ? b->ex : 0, ly = b ? b->ey : 0;
  const int hx = b ? b->ex + b->ew - 1 : w - 1, hy = b ? b->ey + b->eh - 1 : h - 1;
  x0 = x - p.search_radius > lx ? x - p.search_radius : lx;
  x1 = x + p.search_radius < hx ? x + p.search_radius : hx;
  y0 = y - p.search_radius > ly ? y - p.search_radius : ly;
  y1 = y + p.search_radius < hy ? y + p.search_radius : hy;
}

// Whether the neighbours `h` searched over the whole image are also those of the search in the
// rectangle [x0, x1] x [y0, y1] (a block's clipped search rectangle): exactly when they all lie
// inside it. (The k best of a candidate subset that holds the k best of the whole set are the
// same k, in the same order, ties included, since the scan order of the subset is the scan order
// of the whole.) Saves the search of most windows whose rectangle the block cuts.
T3D_HD inline bool knn_cache_valid(const KnnHits& h, int x0, int x1, int y0, int y1) {
  for (int i = 0; i < h.count; ++i)
    if (h.x[i] < x0 || h.x[i] > x1 || h.y[i] < y0 || h.y[i] > y1) return false;
  return true;
}

// Builds one window of a block system: its variable indices (idx, -1 where absent) and its
// Laplacian coefficients. Deterministic on both backends (integer KNN distances, fixed scan order,
// ties to the earlier candidate). `cached` (optional): the KNN neighbours of the window's pixel
// searched over the whole image (knn_rect with b = null); used wherever they are exactly what the
// search in the block would return (knn_cache_valid), else the block's search runs.
// `rec`: the window's record (window_is_dense says which form; window_record_size(p) doubles);
// null: indices and prior only (a window whose record is shared with an identical window of
// another block). Returns whether the cached neighbours were used.
T3D_HD inline bool build_window(const WindowDesc& w, const BlockDesc& b, const Frames& f,
                                const SolveParams& p, int* idx, double* rec,
                                double* prior = nullptr, const KnnHits* cached = nullptr) {
  if (prior) prior[0] = prior[1] = 0.0;
  int px[kWin], py[kWin], pt[kWin];
  int n = 0;
  bool used_cache = false;
  if (w.kind == kSpatial) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        px[n] = w.x + dx;
        py[n] = w.y + dy;
        pt[n] = w.t;
        ++n;
      }
  } else {
    px[0] = w.x;
    py[0] = w.y;
    pt[0] = w.t;
    int x0, x1, y0, y1;
    knn_rect(p, &b, f.color[w.t].width, f.color[w.t].height, w.x, w.y, x0, x1, y0, y1);
    KnnHits local;
    const KnnHits* hits = cached && knn_cache_valid(*cached, x0, x1, y0, y1) ? cached : nullptr;
    used_cache = hits != nullptr;
    if (!hits) {
      knn_search(f, p, w.t, w.x, w.y, x0, x1, y0, y1, local);
      hits = &local;
    }
    for (int i = 0; i < hits->count; ++i) {
      px[1 + i] = hits->x[i];
      py[1 + i] = hits->y[i];
      pt[1 + i] = hits->t[i];
    }
    n = 1 + hits->count;
  }
  Rgb8 px_col[kWin];
  for (int i = 0; i < n; ++i) px_col[i] = f.color[pt[i]](px[i], py[i]);
  double wt[kWin];
  const double* weights = nullptr;  // null: unit weights
  const double eps = w.kind == kKnn ? p.eps_knn : p.eps, scale = w.kind == kKnn ? p.knn_weight : 1.0;
  if (w.kind == kKnn && p.knn_weighting == kColourLineWeights) {
    // MK's row of the window's own pixel as the weights of a weighted colour-line fit: the
    // affinity becomes (w w^T) o A, the Hadamard product with a rank-one kernel matrix, and a
    // blend of two colours stays exact (see window_laplacian).
    for (int i = 0; i < n; ++i) {
      const int dx = px[i] - px[0], dy = py[i] - py[0], dt = pt[i] - pt[0];
      const int d2 = dx * dx + dy * dy + dt * dt;
      wt[i] = d2 < kMkTable ? double(p.mk[d2]) : 0.0;
    }
    weights = wt;
    // Temporal prior of the window's own pixel (current frame only): its nearest neighbour (by
    // feature) in the previous frame, if any, with weight prior_weight * MK; target the alpha
    // solved there (prior[0] = weight, prior[1] = weight * target, added to D and to the
    // right-hand side). The nearest one only: a mean over several neighbours is biased wherever
    // their alphas differ (a curved edge), which is flicker of its own.
    if (prior && p.prior_weight > 0 && f.prior.data && f.count == 3 && w.t == f.current)
      for (int i = 1; i < n; ++i)
        if (pt[i] == 0) {
          prior[0] = p.prior_weight * wt[i];
          prior[1] = p.prior_weight * wt[i] * double(f.prior(px[i], py[i]));
          break;
        }
  }
  if (rec && !window_is_dense(w.kind, p)) {
    window_factor(px_col, n, eps, weights, scale, *reinterpret_cast<WindowFactor*>(rec));
  } else if (rec) {
    float col[kWin][3];
    for (int i = 0; i < n; ++i) {
      col[i][0] = to_unit(px_col[i].r);
      col[i][1] = to_unit(px_col[i].g);
      col[i][2] = to_unit(px_col[i].b);
    }
    window_laplacian(col, n, eps, rec, weights);
    if (w.kind == kKnn && p.knn_weighting == kHadamardCentred) {
      float mk[kWin * kWin];
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int dx = px[i] - px[j], dy = py[i] - py[j], dt = pt[i] - pt[j];
          const int d2 = dx * dx + dy * dy + dt * dt;
          mk[i * kWin + j] = d2 < kMkTable ? p.mk[d2] : 0.0f;
        }
      weight_window(mk, n, rec);
    }
    if (scale != 1.0)
      for (int k = 0; k < kWinCoef; ++k) rec[k] *= scale;
  }
  for (int i = 0; i < kWin; ++i) idx[i] = i < n ? var_index(b, pt[i], px[i], py[i]) : -1;
  return used_cache;
}

// 3x3 binomial blur ([1 2 1]^T [1 2 1] / 16, rounded, borders clamped) of the colours the KNN
// features are built from; integer arithmetic, so both backends agree bit for bit.
struct FeatureBlur {
  ImageView<const Rgb8> in;
  ImageView<Rgb8> out;
  T3D_HD void operator()(int x, int y) const {
    int acc[3] = {0, 0, 0};
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int w = (dx == 0 ? 2 : 1) * (dy == 0 ? 2 : 1);
        const Rgb8 c = in(clamp_value(x + dx, 0, in.width - 1), clamp_value(y + dy, 0, in.height - 1));
        acc[0] += w * c.r;
        acc[1] += w * c.g;
        acc[2] += w * c.b;
      }
    out(x, y) = Rgb8{std::uint8_t((acc[0] + 8) >> 4), std::uint8_t((acc[1] + 8) >> 4),
                     std::uint8_t((acc[2] + 8) >> 4)};
  }
};

// Temporal colour denoising of temporal matting's input (ours; TemporalMattingOptions::
// denoise_frames). Per pixel, the running mean of its colour over the frames in which it stayed
// within `levels` of that mean on every channel (still), at most max_frames of them; a pixel that
// moved restarts from its own colour. The colour-line windows read sensor noise along F - B as an
// alpha change in every frame; averaging a still pixel over time removes that flicker. Fixed
// point (1/256 level, integer division) so that both backends agree exactly.
struct ColourDenoise {
  ImageView<const Rgb8> in;
  ImageView<std::uint16_t> mean;  // width 3 W: r, g, b of each pixel, 1/256 levels
  ImageView<std::uint8_t> count;  // frames in the mean; 0: none yet (the first frame)
  ImageView<Rgb8> out;
  int max_frames, levels;
  T3D_HD void operator()(int x, int y) const {
    const Rgb8 c = in(x, y);
    const int v[3] = {c.r * 256, c.g * 256, c.b * 256};
    std::uint16_t* m = mean.row(y) + 3 * x;
    int n = count(x, y);
    bool still = n > 0;
    for (int k = 0; k < 3 && still; ++k) {
      const int d = v[k] - int(m[k]);
      still = (d < 0 ? -d : d) < levels * 256;
    }
    n = still ? (n < max_frames ? n + 1 : max_frames) : 1;
    int o[3];
    for (int k = 0; k < 3; ++k) {
      const int mk = still ? int(m[k]) + (v[k] - int(m[k])) / n : v[k];
      m[k] = std::uint16_t(mk);
      o[k] = (mk + 128) >> 8;
    }
    count(x, y) = std::uint8_t(n);
    out(x, y) = Rgb8{std::uint8_t(o[0]), std::uint8_t(o[1]), std::uint8_t(o[2])};
  }
};

// The mean of a still pixel's solved alpha over time (ours; TemporalMattingOptions::
// alpha_frames), after the solve. Per pixel, the running mean of the alpha of the frames in which
// it stayed unknown and no colour of its 3x3 window moved (`colour_count` > 1: a ColourDenoise run
// over the matting's colour that did not restart this frame), at most max_frames of them. Where
// the scene did not change, its alpha did not either, so what the solve changes there is noise;
// a pixel that is known, enters the band or sees its window move restarts from its own alpha, so
// moving edges lag nothing. Float, no fused multiply-add: both backends agree exactly.
struct StillAlphaMean {
  ImageView<const std::uint8_t> colour_count;  // the colour run's frames after this frame
  ImageView<const std::uint8_t> trimap;
  ImageView<float> alpha;       // in: the solved alpha; out: the run's mean
  ImageView<float> mean;        // the alpha run's mean
  ImageView<std::uint8_t> count;  // frames in the alpha run; 0: none (known, or no frame yet)
  int max_frames;
  T3D_HD void operator()(int x, int y) const {
    const bool unknown = is_unknown(trimap(x, y));
    int n = count(x, y);
    bool still = unknown && n > 0;
    for (int dy = -1; dy <= 1 && still; ++dy)
      for (int dx = -1; dx <= 1 && still; ++dx) {
        const int xx = x + dx < 0 ? 0 : x + dx >= alpha.width ? alpha.width - 1 : x + dx;
        const int yy = y + dy < 0 ? 0 : y + dy >= alpha.height ? alpha.height - 1 : y + dy;
        still = colour_count(xx, yy) > 1;
      }
    const float a = alpha(x, y);
    n = still ? (n < max_frames ? n + 1 : max_frames) : (unknown ? 1 : 0);
    const float m = still ? mean(x, y) + (a - mean(x, y)) / float(n) : a;
    mean(x, y) = m;
    count(x, y) = std::uint8_t(n);
    alpha(x, y) = m;
  }
};

// out = own, with 128 where own is known but one of the `count` (0..2) others is unknown: the
// union of the unknown bands, known labels kept outside it (temporal matting's band_union).
struct BandUnion {
  ImageView<const std::uint8_t> own, other[2];
  int count;
  ImageView<std::uint8_t> out;
  T3D_HD void operator()(int x, int y) const {
    std::uint8_t v = own(x, y);
    if (!is_unknown(v))
      for (int i = 0; i < count; ++i)
        if (is_unknown(other[i](x, y))) v = 128;
    out(x, y) = v;
  }
};

// Width of the context ring a Schwarz pass holds (Frames::boundary): the 3x3 windows couple
// pixels 2 apart, so with 2 rings held every pixel further in has all of its windows, i.e. the
// whole-frame system's equation, inside the block.
constexpr int kSchwarzRing = 2;

// Whether (x, y), a pixel of b's context E, lies on E's outer kSchwarzRing px on a side where E
// does not end at the image border (w x h).
T3D_HD inline bool on_schwarz_ring(const BlockDesc& b, int x, int y, int w, int h) {
  return (x < b.ex + kSchwarzRing && b.ex > 0) || (x >= b.ex + b.ew - kSchwarzRing && b.ex + b.ew < w) ||
         (y < b.ey + kSchwarzRing && b.ey > 0) || (y >= b.ey + b.eh - kSchwarzRing && b.ey + b.eh < h);
}

// Constraint of a variable: lambda on known pixels (D), right-hand side lambda * beta; with
// Frames::boundary, lambda towards it on the context ring of the current frame.
T3D_HD inline void variable_constraint(const BlockDesc& b, const Frames& f, const SolveParams& p,
                                       int local, double* d, double* rhs, double* x0) {
  const int plane = b.ew * b.eh;
  const int t = local / plane;
  const int r = local - t * plane;
  const int y = b.ey + r / b.ew, x = b.ex + r % b.ew;
  const std::uint8_t tri = f.trimap[t](x, y);
  const double beta = tri == 255 ? 1.0 : 0.0;
  // The plate prior's data term towards alpha 0 (no right-hand side).
  const double plate = f.plate.data != nullptr && t == f.current ? p.plate_weight * double(f.plate(x, y)) / 255.0 : 0.0;
  if (is_unknown(tri) && f.boundary.data != nullptr && t == f.current) {
    const double a = double(f.boundary(x, y));
    const bool held = on_schwarz_ring(b, x, y, f.boundary.width, f.boundary.height);
    *d = held ? p.lambda : plate;
    *rhs = held ? p.lambda * a : 0.0;
    *x0 = a;
    return;
  }
  if (is_unknown(tri)) {
    *d = plate;
    *rhs = 0.0;
    *x0 = f.prior.data != nullptr && f.count == 3 ? double(f.prior(x, y)) : 0.5;
    return;
  }
  *d = p.lambda;
  *rhs = p.lambda * beta;
  *x0 = beta;
}

}  // namespace t3d::kernels::matting
