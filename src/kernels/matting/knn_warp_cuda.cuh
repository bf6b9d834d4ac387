#pragma once
// knn_search (matting_impl.h) run by the 32 lanes of one warp: the lanes take the candidates in
// turn (candidate c of the scan order (t, y, x) goes to lane c % 32), each keeps its own k best
// in the same stable insertion order, and the warp merges the 32 lists by the key (distance,
// candidate index). The k best of the whole candidate set are the first k keys, and the key order
// is the serial search's order, ties to the earlier candidate included, so the result equals
// knn_search exactly (tests: CPU/CUDA parity of the solution). Each lane's early-exit bound is
// its own k-th distance, looser than the serial one, which only costs work: a candidate is still
// rejected only when at least k candidates are better.
#include <cstdint>

#include "kernels/matting/matting_impl.h"

namespace t3d::kernels::matting {

// Every lane of the (full, converged) warp calls it with the same query; every lane gets `out`.
__device__ inline void knn_search_warp(const Frames& f, const SolveParams& p, int wt, int wx, int wy,
                                       int x0, int x1, int y0, int y1, KnnHits& out) {
  const int lane = threadIdx.x & 31;
  const int k = p.knn < kWin - 1 ? p.knn : kWin - 1;
  const int cw = x1 - x0 + 1, plane = cw * (y1 - y0 + 1), total = plane * f.count;
  std::int32_t best[kWin - 1];
  int cand[kWin - 1];
  int cnt = 0;
  const ImageView<const Rgb8> fa = f.feature[wt].data ? f.feature[wt] : f.color[wt];
  for (int c = lane; c < total; c += 32) {
    const int t = c / plane, r = c - t * plane, y = y0 + r / cw, x = x0 + r % cw;
    if (t == wt && x == wx && y == wy) continue;
    const ImageView<const Rgb8> fb = f.feature[t].data ? f.feature[t] : f.color[t];
    const std::int32_t bound = cnt == k ? best[k - 1] : 0x7fffffff;
    const std::int32_t dist = patch_distance(fa, wx, wy, fb, x, y, bound);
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
