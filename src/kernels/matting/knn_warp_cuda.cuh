#pragma once
// knn_search (matting_impl.h) run by the 32 lanes of one warp: the lanes take the candidates in
// turn (candidate c of the scan order (t, y, x) goes to lane c % 32), each keeps its own k best
// in the same stable insertion order, and the warp merges the 32 lists by the key (distance,
// candidate index). The k best of the whole candidate set are the first k keys, and the key order
// is the serial search's order, ties to the earlier candidate included, so the result equals
// knn_search exactly (tests: CPU/CUDA parity of the solution). Each lane's early-exit bound is
// its own k-th distance, looser than the serial one, which only costs work: a candidate is still
// rejected only when at least k candidates are better.
// The patch distances are computed on a packed copy of the feature volume (one 32-bit word per
// pixel, R G B 0), four channels per __vabsdiffu4 + __dp4a: the same integer sum as
// patch_distance with a third of the instructions and loads.
#include <cstdint>

#include "kernels/matting/matting_impl.h"

namespace t3d::kernels::matting {

// The KNN features of every frame (Frames::feature, or colour where absent), packed R, G, B, 0 into
// one word per pixel, rows of `width` words.
struct PackedFeatures {
  const unsigned* px[kMaxFrames];
  int width, height, count;
};

__device__ inline unsigned pack_rgb(Rgb8 c) { return unsigned(c.r) | unsigned(c.g) << 8 | unsigned(c.b) << 16; }

// The 5x5 patch around (x, y) of frame t, borders clamped as in patch_distance.
__device__ inline void load_patch(const PackedFeatures& pf, int t, int x, int y, unsigned (&q)[25]) {
#pragma unroll
  for (int dy = -2; dy <= 2; ++dy)
#pragma unroll
    for (int dx = -2; dx <= 2; ++dx) {
      const int xx = clamp_value(x + dx, 0, pf.width - 1), yy = clamp_value(y + dy, 0, pf.height - 1);
      q[(dy + 2) * 5 + dx + 2] = __ldg(pf.px[t] + std::size_t(yy) * pf.width + xx);
    }
}

// patch_distance of the query patch q and the patch around (x, y) of frame t: the same sum of
// squared channel differences, the same early exit after each row once it reaches `bound`.
__device__ inline std::int32_t patch_distance_packed(const unsigned (&q)[25], const PackedFeatures& pf,
                                                     int t, int x, int y, std::int32_t bound) {
  unsigned acc = 0;
  const bool interior = x >= 2 && y >= 2 && x + 2 < pf.width && y + 2 < pf.height;
#pragma unroll
  for (int dy = 0; dy < 5; ++dy) {
#pragma unroll
    for (int dx = 0; dx < 5; ++dx) {
      const int xx = interior ? x + dx - 2 : clamp_value(x + dx - 2, 0, pf.width - 1);
      const int yy = interior ? y + dy - 2 : clamp_value(y + dy - 2, 0, pf.height - 1);
      const unsigned d = __vabsdiffu4(q[dy * 5 + dx], __ldg(pf.px[t] + std::size_t(yy) * pf.width + xx));
      acc = __dp4a(d, d, acc);
    }
    if (std::int32_t(acc) >= bound) return std::int32_t(acc);
  }
  return std::int32_t(acc);
}

// Every lane of the (full, converged) warp calls it with the same query; every lane gets `out`.
__device__ inline void knn_search_warp(const PackedFeatures& pf, const SolveParams& p, int wt, int wx,
                                       int wy, int x0, int x1, int y0, int y1, KnnHits& out) {
  const int lane = threadIdx.x & 31;
  const int k = p.knn < kWin - 1 ? p.knn : kWin - 1;
  const int cw = x1 - x0 + 1, plane = cw * (y1 - y0 + 1), total = plane * pf.count;
  std::int32_t best[kWin - 1];
  int cand[kWin - 1];
  int cnt = 0;
  unsigned q[25];
  load_patch(pf, wt, wx, wy, q);
  for (int c = lane; c < total; c += 32) {
    const int t = c / plane, r = c - t * plane, y = y0 + r / cw, x = x0 + r % cw;
    if (t == wt && x == wx && y == wy) continue;
    const std::int32_t bound = cnt == k ? best[k - 1] : 0x7fffffff;
    const std::int32_t dist = patch_distance_packed(q, pf, t, x, y, bound);
    if (cnt == k && dist >= best[k - 1]) continue;
    int pos = cnt < k ? cnt : k - 1;
    while (pos > 0 && best[pos - 1] > dist) {
      best[pos] = best[pos - 1];
      cand[pos] = cand[pos - 1];
      --pos;
    }
    best[pos] = dist;
    cand[pos] = c;
    if (cnt < k) ++cnt;
  }
  // Merge: k rounds of a warp-wide minimum of the lanes' list heads.
  int head = 0, found = 0;
  for (int r = 0; r < k; ++r) {
    unsigned long long key = ~0ull;
    for (int i = 0; i < kWin - 1; ++i)  // best[head] without dynamic register indexing
      if (i == head && head < cnt) key = (static_cast<unsigned long long>(best[i]) << 32) | unsigned(cand[i]);
    unsigned long long m = key;
    for (int off = 16; off > 0; off >>= 1) {
      const unsigned long long o = __shfl_xor_sync(0xffffffffu, m, off);
      m = o < m ? o : m;
    }
    if (m == ~0ull) break;
    if (m == key) ++head;
    const int c = int(m & 0xffffffffu), t = c / plane, rr = c - t * plane;
    out.x[found] = short(x0 + rr % cw);
    out.y[found] = short(y0 + rr / cw);
    out.t[found] = static_cast<signed char>(t);
    ++found;
  }
  out.count = found;
}

}  // namespace t3d::kernels::matting
