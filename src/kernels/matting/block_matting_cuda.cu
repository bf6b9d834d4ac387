// CUDA backend of the block solver. Per frame: the windows of every block are built on the device
// (block_windows_cuda.cu: distinct windows once, no host window list), then one thread block per
// image block runs the Jacobi-PCG of block_cg_impl.h and writes the block's alpha. The search
// direction p and the product A p live in global memory (CudaCgLaunch::shared_vars 0, the default;
// optionally in shared memory when the block fits, window products are shared-memory atomics
// then), block reductions use warp shuffles (two values fused where the CG needs two), so an
// iteration costs a handful of barriers. Profiled (Nsight Compute, results/gpu 2026-12-13): the
// CG is latency-bound (36 % of the warp stalls wait on global loads) and one slow block sets a
// frame's time; src/matting/README.md has the figures. No per-block host round trips; the
// solution stays on the device. Same algorithm, window order and stopping rule as the CPU
// backend; only the order of floating-point sums differs (tests: alpha within 1e-4).
// Window records are factored (WindowFactor, 160 bytes) unless CudaCgLaunch::factored_windows is
// off: 13-20 % less CG time than the dense triangles (360 bytes), not the 2x that halving the
// bytes would give if the CG streamed at the memory's rate. What we measured instead (results/gpu,
// 2026-12-13): the slowest block sets a frame's CG time (actor-1: one block of ~6500 variables,
// ~100 iterations, 11.2 of the CG's 11.7 ms); fewer threads per block, even with two or three
// blocks per multiprocessor, is much slower; shared memory for its p and A p changes nothing; an
// L1 prefetch of the next window was slower. A thread applies its windows one after another, each
// with 9 atomic adds (shared memory: a compare-and-swap loop, ATOMS.CAST.SPIN.64 in the machine
// code; global: a native ATOM.ADD.F64). Combining the overlapping outputs of a warp's consecutive
// 3x3 windows before the atomics (window_products) cut the CG by 12-19 % (H100, 2f74962 against
// c3b64b6: actor-1 11.73 -> 9.48 ms, ellipse band 1.70 -> 1.50 ms). Since then (ablation on the
// H100, results/gpu/run-2026-12-13-h100-0ac0f95.md): the window products are 74 % of an
// iteration and their atomics only 11 %; a block's iteration costs ~12 ns per window and ~6 ns
// per variable on its multiprocessor. Loading the next window's indices ahead (one round trip
// less per window) was slower.
// Optionally (CudaCgLaunch::cluster) the blocks with the most windows each run on a thread-block
// cluster of several multiprocessors (Hopper): the same CG with its loops split over the cluster's thread
// blocks, cluster barriers, and the block sums combined through distributed shared memory. It cuts
// the slowest block's time (H200: 1.60 -> 0.98 ms) but the frame gains only 1-3 %, as the other
// blocks then fill the time (results/gpu, 67af400). Off by default.
// A plan of one block over the whole image (the global solve, temporal:solver=global) runs on
// every multiprocessor at once: a cooperative launch of the same CG with grid barriers (GridTeam).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <cooperative_groups.h>
#include <cub/device/device_select.cuh>
#include <thrust/iterator/counting_iterator.h>

#include "core/parallel_for_cuda.cuh"
#include "kernels/matting/block_cg_impl.h"
#include "kernels/matting/block_matting_cuda.cuh"

namespace t3d {

using namespace kernels::matting;

namespace {


// Sums v[0..N-1] over the thread block; every thread gets the totals. `red` holds 32 * N doubles.
template <int N>
__device__ void block_sum(double (&v)[N], double* red) {
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5, nwarps = blockDim.x >> 5;
  for (int k = 0; k < N; ++k)
    for (int off = 16; off > 0; off >>= 1) v[k] += __shfl_down_sync(0xffffffffu, v[k], off);
  if (lane == 0)
    for (int k = 0; k < N; ++k) red[k * 32 + warp] = v[k];
  __syncthreads();
  if (warp == 0) {
    for (int k = 0; k < N; ++k) {
      double s = lane < nwarps ? red[k * 32 + lane] : 0.0;
      for (int off = 16; off > 0; off >>= 1) s += __shfl_down_sync(0xffffffffu, s, off);
      if (lane == 0) red[k * 32] = s;
    }
  }
  __syncthreads();
  for (int k = 0; k < N; ++k) v[k] = red[k * 32];
  __syncthreads();
}

// The threads that solve one image block: one thread block (CtaTeam) or a cluster of them
// (ClusterTeam). Loops over variables and windows start at first() and step by stride().
struct CtaTeam {
  __device__ int unit() const { return blockIdx.x; }  // index into the launch's block order
  __device__ int rank() const { return 0; }
  // (unsigned, as threadIdx.x and blockDim.x: the loops' index arithmetic, and so the code the
  // compiler makes of them, is that of the loops written with threadIdx.x directly.)
  __device__ unsigned first() const { return threadIdx.x; }
  __device__ unsigned stride() const { return blockDim.x; }
  __device__ void sync() const { __syncthreads(); }
  __device__ void finish() const {}
  // `site` tells the reductions of one iteration apart (used by the cluster only).
  template <int N>
  __device__ void sum(double (&v)[N], double* red, int /*site*/) const {
    block_sum(v, red);
  }
};

constexpr int kMaxCluster = 8;    // portable cluster size limit
constexpr int kSumSites = 3;      // reductions per CG iteration with distinct partial slots
constexpr int kClusterPartials = kSumSites * kMaxCluster * 3;

struct ClusterTeam {
  cooperative_groups::cluster_group cl;
  double* partials;  // kClusterPartials doubles of this thread block's shared memory
  int r, size;
  __device__ explicit ClusterTeam(double* p)
      : cl(cooperative_groups::this_cluster()), partials(p), r(int(cl.block_rank())), size(int(cl.num_blocks())) {}
  __device__ int unit() const { return blockIdx.x / size; }
  __device__ int rank() const { return r; }
  __device__ unsigned first() const { return r * blockDim.x + threadIdx.x; }
  __device__ unsigned stride() const { return size * blockDim.x; }
  // Release/acquire at cluster scope: the global-memory writes and atomics of every thread block
  // of the cluster before the barrier are seen by all after it.
  __device__ void sync() const { cl.sync(); }
  // No thread block may exit while another can still read its shared memory.
  __device__ void finish() const { cl.sync(); }
  // Each thread block's sum goes to its slot in rank 0's shared memory; after the barrier every
  // thread adds the slots in rank order (the same total everywhere, so all thread blocks take the
  // same CG decisions). Sites have their own slots, so a fast thread block writing the next
  // reduction's partial cannot overwrite one that a slow block still reads.
  template <int N>
  __device__ void sum(double (&v)[N], double* red, int site) const {
    block_sum(v, red);
    double* root = cl.map_shared_rank(partials, 0);
    if (threadIdx.x == 0)
      for (int k = 0; k < N; ++k) root[(site * kMaxCluster + r) * 3 + k] = v[k];
    cl.sync();
    for (int k = 0; k < N; ++k) {
      double t = 0;
      for (int q = 0; q < size; ++q) t += root[(site * kMaxCluster + q) * 3 + k];
      v[k] = t;
    }
  }
};

// All thread blocks of a cooperative launch on one system (the global solve: a plan of one
// block over the whole image, is_image_system). Barriers are grid barriers; each sum goes to the
// thread block's slot in `partials` (global memory, kSumSites x gridDim.x x 3 doubles), and after
// the barrier warp 0 of every thread block adds the slots in the same order (lane-strided, then a
// shuffle tree), so all thread blocks get the same total and take the same CG decisions.
struct GridTeam {
  cooperative_groups::grid_group g;
  double* partials;
  __device__ explicit GridTeam(double* p) : g(cooperative_groups::this_grid()), partials(p) {}
  __device__ int unit() const { return 0; }
  __device__ int rank() const { return int(blockIdx.x); }
  __device__ unsigned first() const { return blockIdx.x * blockDim.x + threadIdx.x; }
  __device__ unsigned stride() const { return gridDim.x * blockDim.x; }
  __device__ void sync() const { g.sync(); }
  __device__ void finish() const {}
  template <int N>
  __device__ void sum(double (&v)[N], double* red, int site) const {
    block_sum(v, red);
    double* slots = partials + std::size_t(site) * gridDim.x * 3;
    if (threadIdx.x == 0)
      for (int k = 0; k < N; ++k) slots[blockIdx.x * 3 + k] = v[k];
    g.sync();
    if (threadIdx.x < 32) {
      for (int k = 0; k < N; ++k) {
        double t = 0;
        for (unsigned q = threadIdx.x; q < gridDim.x; q += 32) t += slots[q * 3 + k];
        for (int off = 16; off > 0; off >>= 1) t += __shfl_down_sync(0xffffffffu, t, off);
        if (threadIdx.x == 0) red[k] = t;
      }
    }
    __syncthreads();
    for (int k = 0; k < N; ++k) v[k] = red[k];
    __syncthreads();
  }
};

__device__ inline unsigned long long global_ns() {
  unsigned long long t;
  asm volatile("mov.u64 %0, %globaltimer;" : "=l"(t));
  return t;
}

struct Vecs {
  double *x, *d, *b, *r, *dinv, *p, *ap;  // num_vars each, by global variable index
};

struct WindowData {
  const int* __restrict__ idx;
  const int* __restrict__ coef_ref;  // record entry, or ~entry for a dense record (window_ref)
  const double* __restrict__ coef;   // the record pool, `stride` doubles per entry
  const double* __restrict__ prior;
  int stride;
};

__device__ inline const double* window_rec(const WindowData& wd, int w, bool& dense) {
  const int ref = __ldg(wd.coef_ref + w);
  dense = ref < 0;
  return wd.coef + std::size_t(dense ? ~ref : ref) * wd.stride;
}

// A factored record copied into registers by ten 16-byte loads (the pool comes from cudaMalloc,
// 256-byte aligned, and in a pool of factored records they are 160 bytes apart, so each is
// 16-byte aligned; the plain field reads compiled to 29 separate 4- and 8-byte loads per window).
// H100, same call, f8f63bf -> eb2253e (these loads and the launch order by window count):
// actor-1 CG 9.49 -> 7.43 ms, nearly all from the loads (slowest block 9.04 -> 7.14 ms).
__device__ inline WindowFactor load_factor(const double* rec) {
  static_assert(sizeof(WindowFactor) == 10 * sizeof(uint4), "a factored record is ten 16-byte words");
  union {
    uint4 words[10];
    WindowFactor f;
  } u;
  const uint4* src = reinterpret_cast<const uint4*>(rec);
#pragma unroll
  for (int k = 0; k < 10; ++k) u.words[k] = __ldg(src + k);
  return u.f;
}

// out[v - o] += (L_w in)[v] for every window of the block (apply_window_record_at's arithmetic,
// with the block-local arrays in or out of shared memory; shared-memory atomics then).
// A warp takes 32 consecutive windows, and the 3x3 windows of a row come in runs (consecutive
// slots, centres one apart), whose outputs overlap: the left column of a window's 3x3 is the
// middle column of the window before and the right column of the one before that. So each lane
// of such a run adds those two neighbours' columns (warp shuffles) to its left column and issues
// only its 3 atomics; a column goes out on its own only where the run ends. That is ~3 atomic
// adds per 3x3 window instead of 9; KNN windows keep their 9. "3x3" is read off the indices (the
// raster pattern around the centre), so the combination is exact for any window that has it.
template <class Team>
__device__ void window_products(const Team& team, const BlockDesc& blk, const WindowData& wd, const double* in,
                                double* out) {
  const int o = blk.var_offset, ew = blk.ew;
  const unsigned full = 0xffffffffu;
  const int lane = int(threadIdx.x & 31u);
  const int w1 = blk.win_offset + blk.win_count;
  // The loop runs while any lane of the warp has a window (team.stride() is a multiple of 32), so
  // that every lane takes part in the shuffles.
  for (int w = blk.win_offset + int(team.first()); w - lane < w1; w += int(team.stride())) {
    const bool valid = w < w1;
    int loc[kWin];
    double y[kWin];
    for (int i = 0; i < kWin; ++i) loc[i] = -1, y[i] = 0.0;
    if (valid) {
      const int* id = wd.idx + std::size_t(w) * kWin;
      bool dense;
      const double* c = window_rec(wd, w, dense);
#pragma unroll
      for (int i = 0; i < kWin; ++i) {
        const int k = __ldg(id + i);
        loc[i] = k >= 0 ? k - o : -1;
      }
      if (dense) {
        apply_window_record_at(loc, c, true, in, [&](int i, int, double v) { y[i] = v; });
      } else {
        // (Records of a pool with the dense stride, 360 bytes, are only 8-byte aligned: the
        // 3x3 windows under kHadamardCentred; read field by field there.)
        const WindowFactor f = wd.stride == kWinFactor ? load_factor(c) : as_factor(c);
        apply_window_factor_at(loc, f, in, [&](int i, int, double v) { y[i] = v; });
      }
    }
    // A 3x3 raster around loc[4]. (All nine are then >= 0: loc[0] always is, a 3x3 window's
    // corner or a KNN window's own pixel, and the raster's indices only grow from it.)
    bool grid = valid;
#pragma unroll
    for (int i = 0; i < kWin; ++i) grid = grid && loc[i] == loc[4] + (i / 3 - 1) * ew + (i % 3 - 1);
    const int centre = grid ? loc[4] : -2;
    const int prev_centre = __shfl_up_sync(full, centre, 1);
    // cons: this window continues the run of the window in the lane before.
    const bool cons = grid && lane >= 1 && prev_centre == centre - 1;
    const bool prev_cons = __shfl_up_sync(full, int(cons), 1) != 0 && lane >= 1;
    const bool next_cons = __shfl_down_sync(full, int(cons), 1) != 0 && lane <= 30;
    const bool next2_cons = __shfl_down_sync(full, int(cons), 2) != 0 && lane <= 29;
#pragma unroll
    for (int r = 0; r < 3; ++r) {
      const double mid_prev = __shfl_up_sync(full, y[3 * r + 1], 1);
      const double right_prev2 = __shfl_up_sync(full, y[3 * r + 2], 2);
      if (!valid) continue;
      if (!grid) {
        for (int c = 0; c < 3; ++c)
          if (loc[3 * r + c] >= 0) atomicAdd(out + loc[3 * r + c], y[3 * r + c]);
        continue;
      }
      double left = y[3 * r];
      if (cons) left += mid_prev;
      if (cons && prev_cons) left += right_prev2;
      atomicAdd(out + loc[3 * r], left);
      if (!next_cons) atomicAdd(out + loc[3 * r + 1], y[3 * r + 1]);  // else the next lane's left
      if (!(next_cons && next2_cons)) atomicAdd(out + loc[3 * r + 2], y[3 * r + 2]);
    }
  }
}

// order[rank] = b, blocks by window count, most first (ties: lower index first): the CG's launch
// order and the choice of the big blocks. A block's CG costs about windows x iterations, and the
// window count is known only here, on the device, after the enumeration; the extended rectangle's
// area, which the host knows, is a poor proxy (on actor-1 frames the largest rectangles are the
// top-level blocks with <= 100 unknowns, the cheapest). O(n^2) compares; n is a few hundred.
__global__ void order_by_windows_kernel(const int* win_count, int nb, int* order) {
  const int b = blockIdx.x * blockDim.x + threadIdx.x;
  if (b >= nb) return;
  const int mine = win_count[b];
  int rank = 0;
  for (int c = 0; c < nb; ++c) {
    const int other = __ldg(win_count + c);
    rank += other > mine || (other == mine && c < b);
  }
  order[rank] = b;
}

constexpr int kBlockStats = 3;  // per block: CG iterations, relative residual, time (us)

// One thread block per image block; blocks are taken most windows first (`order`) so that the
// costly systems do not end up in a last, nearly empty wave. The per-variable loops touch x, r, d
// and dinv in global memory (p and A p, which the window products gather and scatter, may be in
// shared memory); they are unrolled so that those loads overlap, and z = dinv r is recomputed
// where needed rather than stored.
// kMayShare false: p and A p are in global memory for every block, known at compile time, so the
// window products' loads and atomic adds are global ones (native double atomics in L2) rather
// than generic ones that may hit shared memory.
// kActive (the image system): the CG's per-variable loops run over `active` (the variables that
// some window touches, ascending, *n_active of them) instead of all n; every other variable's row
// is its trimap constraint alone (d x = b), solved in the first loop. (The block systems do not
// need it: most of a block's variables are in its windows; of the image system's, ~8 %.)
template <bool kMayShare, bool kActive = false, class Team>
__device__ __forceinline__ void cg_block(const Team& team, const BlockDesc* blocks, const int* order,
                                         Frames frames, SolveParams params, WindowData wd, Vecs v,
                                         ImageView<float> alpha, double* stats, int shared_vars,
                                         const int* active = nullptr, const int* n_active = nullptr,
                                         const unsigned char* is_active = nullptr) {
  extern __shared__ double smem[];
  __shared__ double red[3 * 32];
  const unsigned long long t_start = global_ns();
  const int bi = order[team.unit()];
  const BlockDesc blk = blocks[bi];
  const int n = frames.count * blk.ew * blk.eh;
  const int o = blk.var_offset;
  const bool in_shared = kMayShare && n <= shared_vars;  // (clusters: global vectors)
  double* P = in_shared ? smem : v.p + o;
  double* AP = in_shared ? smem + n : v.ap + o;
  double* __restrict__ X = v.x + o;
  double* __restrict__ D = v.d + o;
  double* __restrict__ B = v.b + o;
  double* __restrict__ R = v.r + o;
  double* __restrict__ DI = v.dinv + o;
  const int w0 = blk.win_offset, w1 = blk.win_offset + blk.win_count;
  const int nv = kActive ? *n_active : n;  // the loops below: k < nv, variable i = var(k)
  const auto var = [&](int k) { return kActive ? __ldg(active + k) : k; };
  for (int i = team.first(); i < n; i += team.stride()) {
    variable_constraint(blk, frames, params, i, D + i, B + i, X + i);
    if (kActive && !is_active[i]) X[i] = D[i] > 0 ? B[i] / D[i] : X[i];
  }
  team.sync();
  for (int w = w0 + team.first(); w < w1; w += team.stride()) {
    const double pw = wd.prior[std::size_t(w) * 2];
    if (pw == 0) continue;
    const int k = wd.idx[std::size_t(w) * kWin] - o;
    atomicAdd(D + k, pw);
    atomicAdd(B + k, wd.prior[std::size_t(w) * 2 + 1]);
  }
  team.sync();
  for (int k = team.first(); k < nv; k += team.stride()) DI[var(k)] = D[var(k)];
  team.sync();
  for (int w = w0 + team.first(); w < w1; w += team.stride()) {
    bool dense;
    const double* c = window_rec(wd, w, dense);
    for (int i = 0; i < kWin; ++i) {
      const int k = wd.idx[std::size_t(w) * kWin + i];
      if (k >= 0) atomicAdd(DI + (k - o), window_diagonal(c, dense, i));
    }
  }
  team.sync();
  for (int k = team.first(); k < nv; k += team.stride()) {
    const int i = var(k);
    DI[i] = DI[i] > 0 ? 1.0 / DI[i] : 0.0;
    P[i] = X[i];
    AP[i] = D[i] * X[i];
  }
  team.sync();
  window_products(team, blk, wd, P, AP);  // A x0
  team.sync();
  double s3[3] = {0, 0, 0};  // b.b, r.z, r.r
  for (int k = team.first(); k < nv; k += team.stride()) {
    const int i = var(k);
    const double r = B[i] - AP[i];
    const double z = DI[i] * r;
    R[i] = r;
    P[i] = z;
    AP[i] = D[i] * z;
    s3[0] += B[i] * B[i];
    s3[1] += r * z;
    s3[2] += r * r;
  }
  team.sum(s3, red, 0);  // (its barriers also order the P / AP writes before the products)
  CgState st;
  st.init(s3[0], s3[1], s3[2], params);
  while (st.running(params)) {
    window_products(team, blk, wd, P, AP);
    team.sync();
    double s1[1] = {0};
    for (int k = team.first(); k < nv; k += team.stride()) s1[0] += P[var(k)] * AP[var(k)];
    team.sum(s1, red, 1);
    const double a = st.step_length(s1[0]);
    if (a == 0) break;
    double s2[2] = {0, 0};  // r.z, r.r
#pragma unroll 4
    for (int k = team.first(); k < nv; k += team.stride()) {
      const int i = var(k);
      X[i] += a * P[i];
      const double r = R[i] - a * AP[i];
      const double z = DI[i] * r;
      R[i] = r;
      s2[0] += r * z;
      s2[1] += r * r;
    }
    team.sum(s2, red, 2);
    const double beta = st.next(s2[0], s2[1]);
#pragma unroll 4
    for (int k = team.first(); k < nv; k += team.stride()) {
      const int i = var(k);
      const double p = DI[i] * R[i] + beta * P[i];
      P[i] = p;
      AP[i] = D[i] * p;
    }
    team.sync();
  }
  for (int k = team.first(); k < blk.rw * blk.rh; k += team.stride()) write_block_pixel(blk, frames, v.x, alpha, k);
  if (team.rank() == 0 && threadIdx.x == 0) {
    stats[kBlockStats * bi] = st.iter;
    stats[kBlockStats * bi + 1] = st.relative_residual();
    stats[kBlockStats * bi + 2] = double(global_ns() - t_start) * 1e-3;  // us
  }
  team.finish();
}

// At most 512 threads (the bound keeps the warp-combined window products within the 128 registers
// a 512-thread block may have), so one block per multiprocessor. A frame's CG time is that of its
// slowest block, which runs faster alone on its multiprocessor: measured on the H100, CG 2.0 ms
// per frame with one block (ab1ada0..11d9b36) against 3.5 ms with 64 registers and two blocks per
// multiprocessor (adce42f) ...
// (kMayShare: CudaCgLaunch::shared_vars > 0.)
template <bool kMayShare>
__global__ void __launch_bounds__(512) cg_kernel(const BlockDesc* blocks, const int* order, Frames frames, SolveParams params,
                          WindowData wd, Vecs v, ImageView<float> alpha, double* stats, int shared_vars) {
  cg_block<kMayShare>(CtaTeam{}, blocks, order, frames, params, wd, v, alpha, stats, shared_vars);
}

// ... and a variant that fits 1024 threads (64 registers) for CudaCgLaunch::big_threads > 512.
__global__ void __launch_bounds__(1024)
    cg_kernel_1024(const BlockDesc* blocks, const int* order, Frames frames, SolveParams params, WindowData wd,
                   Vecs v, ImageView<float> alpha, double* stats, int shared_vars) {
  cg_block<true>(CtaTeam{}, blocks, order, frames, params, wd, v, alpha, stats, shared_vars);
}

// One image block per cluster (CudaCgLaunch::cluster thread blocks), vectors in global memory.
__global__ void __launch_bounds__(512) cg_cluster_kernel(const BlockDesc* blocks, const int* order, Frames frames, SolveParams params,
                                  WindowData wd, Vecs v, ImageView<float> alpha, double* stats) {
  __shared__ double partials[kClusterPartials];
  cg_block<false>(ClusterTeam(partials), blocks, order, frames, params, wd, v, alpha, stats, 0);
}

__global__ void __launch_bounds__(1024)
    cg_cluster_kernel_1024(const BlockDesc* blocks, const int* order, Frames frames, SolveParams params,
                           WindowData wd, Vecs v, ImageView<float> alpha, double* stats) {
  __shared__ double partials[kClusterPartials];
  cg_block<false>(ClusterTeam(partials), blocks, order, frames, params, wd, v, alpha, stats, 0);
}

// The image system on every multiprocessor (cooperative launch; vectors in global memory).
__global__ void __launch_bounds__(512) cg_grid_kernel(const BlockDesc* blocks, const int* order, Frames frames,
                                                      SolveParams params, WindowData wd, Vecs v,
                                                      ImageView<float> alpha, double* stats, double* partials,
                                                      const int* active, const int* n_active,
                                                      const unsigned char* is_active) {
  cg_block<false, true>(GridTeam(partials), blocks, order, frames, params, wd, v, alpha, stats, 0, active, n_active,
                        is_active);
}

// is_active[k] = 1 for every variable k of a window of block 0 (the image system; zeroed before).
__global__ void mark_active_kernel(const BlockDesc* blocks, const int* idx, unsigned char* is_active) {
  const BlockDesc b = blocks[0];
  const long long n = (long long)b.win_count * kWin;
  for (long long e = blockIdx.x * (long long)blockDim.x + threadIdx.x; e < n; e += (long long)gridDim.x * blockDim.x) {
    const int k = idx[std::size_t(b.win_offset) * kWin + e];
    if (k >= 0) is_active[k - b.var_offset] = 1;
  }
}

}  // namespace

namespace cuda {

void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out) {
  parallel_for_2d_cuda(out.width, out.height, FeatureBlur{in, out});
}

void band_union(const BandUnion& k) { parallel_for_2d_cuda(k.out.width, k.out.height, k); }

void colour_denoise(const ColourDenoise& k) { parallel_for_2d_cuda(k.out.width, k.out.height, k); }

void still_alpha_mean(const StillAlphaMean& k) { parallel_for_2d_cuda(k.alpha.width, k.alpha.height, k); }

void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha) {
  parallel_for_2d_cuda(alpha.width, alpha.height, TrimapAlpha{trimap, alpha});
}

BlockMattingSolver::CudaWorkspace* make_workspace() { return new BlockMattingSolver::CudaWorkspace; }
void destroy_workspace(BlockMattingSolver::CudaWorkspace* ws) { delete ws; }

std::vector<double> workspace_solution(const BlockMattingSolver::CudaWorkspace& ws) {
  std::vector<double> x(ws.num_vars);
  if (ws.num_vars)
    T3D_CUDA_CHECK(cudaMemcpy(x.data(), ws.vecs.ptr, x.size() * sizeof(double), cudaMemcpyDeviceToHost));
  return x;
}

void solve_blocks(const BlockPlan& plan, const Frames& frames, const SolveParams& method_params,
                  ImageView<float> alpha, BlockMattingSolver::CudaWorkspace& ws,
                  BlockSolveStats& stats, const CudaCgLaunch& launch) {
  SolveParams params = method_params;
  params.factored_windows = launch.factored_windows;
  const int nb = int(plan.blocks.size());
  const std::size_t nv = std::size_t(plan.num_vars);
  ws.num_vars = plan.num_vars;
  if (nb == 0) return;
  cudaEvent_t ev[3];
  for (cudaEvent_t& e : ev) T3D_CUDA_CHECK(cudaEventCreate(&e));
  T3D_CUDA_CHECK(cudaEventRecord(ev[0]));
  build_block_windows(plan, frames, params, ws);
  ws.order.reserve(nb);
  order_by_windows_kernel<<<(nb + 255) / 256, 256>>>(ws.win_count.ptr, nb, ws.order.ptr);
  T3D_CUDA_CHECK(cudaGetLastError());
  T3D_CUDA_CHECK(cudaEventRecord(ev[1]));
  int max_shared = 0;  // the largest block that keeps p and A p in shared memory
  for (const BlockDesc& b : plan.blocks)
    if (frames.count * b.ew * b.eh <= launch.shared_vars)
      max_shared = std::max(max_shared, frames.count * b.ew * b.eh);
  ws.vecs.reserve(nv * 7);
  ws.residuals.reserve(std::size_t(nb) * kBlockStats);
  double* base = ws.vecs.ptr;
  const Vecs v{base, base + nv, base + 2 * nv, base + 3 * nv, base + 4 * nv, base + 5 * nv, base + 6 * nv};
  const WindowData wd{ws.idx.ptr, ws.coef_ref.ptr, ws.coef.ptr, ws.prior.ptr, window_record_size(params)};
  const int smem = int(2 * max_shared * sizeof(double));
  // Launches the blocks order[first .. first + count) with `threads` threads on `stream`.
  auto launch_cg = [&](int first, int count, int threads, cudaStream_t stream) {
    if (count <= 0) return;
    auto kernel = threads > 512 ? cg_kernel_1024 : (launch.shared_vars > 0 ? cg_kernel<true> : cg_kernel<false>);
    T3D_CUDA_CHECK(cudaFuncSetAttribute(kernel, cudaFuncAttributeMaxDynamicSharedMemorySize, smem));
    kernel<<<count, threads, smem, stream>>>(ws.blocks.ptr, ws.order.ptr + first, frames, params, wd, v, alpha,
                                             ws.residuals.ptr, launch.shared_vars);
    T3D_CUDA_CHECK(cudaGetLastError());
  };
  // The first `count` blocks of the order (most windows), one per cluster of launch.cluster thread blocks.
  auto launch_cluster = [&](int count, int threads, cudaStream_t stream) {
    if (count <= 0) return;
    auto kernel = threads > 512 ? cg_cluster_kernel_1024 : cg_cluster_kernel;
    cudaLaunchConfig_t cfg = {};
    cfg.gridDim = dim3(unsigned(count * launch.cluster));
    cfg.blockDim = dim3(unsigned(threads));
    cfg.dynamicSmemBytes = 0;
    cfg.stream = stream;
    cudaLaunchAttribute attr[1];
    attr[0].id = cudaLaunchAttributeClusterDimension;
    attr[0].val.clusterDim.x = unsigned(launch.cluster);
    attr[0].val.clusterDim.y = 1;
    attr[0].val.clusterDim.z = 1;
    cfg.attrs = attr;
    cfg.numAttrs = 1;
    T3D_CUDA_CHECK(cudaLaunchKernelEx(&cfg, kernel, static_cast<const BlockDesc*>(ws.blocks.ptr),
                                      static_cast<const int*>(ws.order.ptr), frames, params, wd, v, alpha,
                                      ws.residuals.ptr));
    T3D_CUDA_CHECK(cudaGetLastError());
  };
  const int big = std::min(launch.big_blocks, nb);
  if (is_image_system(plan, frames)) {
    // Every multiprocessor on the one system: as many 512-thread blocks as can be resident at once
    // (a grid barrier needs them all running).
    int device = 0, sms = 0, per_sm = 0;
    T3D_CUDA_CHECK(cudaGetDevice(&device));
    T3D_CUDA_CHECK(cudaDeviceGetAttribute(&sms, cudaDevAttrMultiProcessorCount, device));
    T3D_CUDA_CHECK(cudaOccupancyMaxActiveBlocksPerMultiprocessor(&per_sm, cg_grid_kernel, 512, 0));
    const int grid = std::max(1, per_sm) * sms;
    ws.partials.reserve(std::size_t(kSumSites) * grid * 3);
    // The active variables, ascending (an ordered compaction: the same list, and so the same sums,
    // every run).
    ws.is_active.reserve(nv);
    ws.active.reserve(nv);
    ws.n_active.reserve(1);
    T3D_CUDA_CHECK(cudaMemset(ws.is_active.ptr, 0, nv));
    mark_active_kernel<<<132 * 8, 256>>>(ws.blocks.ptr, ws.idx.ptr, ws.is_active.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
    std::size_t temp = 0;
    T3D_CUDA_CHECK(cub::DeviceSelect::Flagged(nullptr, temp, thrust::counting_iterator<int>(0), ws.is_active.ptr,
                                              ws.active.ptr, ws.n_active.ptr, int(nv)));
    ws.select_temp.reserve(temp);
    T3D_CUDA_CHECK(cub::DeviceSelect::Flagged(ws.select_temp.ptr, temp, thrust::counting_iterator<int>(0),
                                              ws.is_active.ptr, ws.active.ptr, ws.n_active.ptr, int(nv)));
    const int* active = ws.active.ptr;
    const int* n_active = ws.n_active.ptr;
    const unsigned char* is_active = ws.is_active.ptr;
    const BlockDesc* blocks = ws.blocks.ptr;
    const int* order = ws.order.ptr;
    double* stats_ptr = ws.residuals.ptr;
    double* partials = ws.partials.ptr;
    void* args[] = {&blocks, &order, const_cast<Frames*>(&frames), &params, const_cast<WindowData*>(&wd),
                    const_cast<Vecs*>(&v), &alpha, &stats_ptr, &partials, &active, &n_active, &is_active};
    T3D_CUDA_CHECK(cudaLaunchCooperativeKernel(reinterpret_cast<const void*>(cg_grid_kernel), dim3(unsigned(grid)),
                                               dim3(512), args, 0, cudaStreamLegacy));
    T3D_CUDA_CHECK(cudaGetLastError());
  } else if (big == 0) {
    launch_cg(0, nb, launch.threads, cudaStreamLegacy);
  } else {
    // Two concurrent launches on streams of their own, ordered after the windows and before
    // everything that follows on the default stream.
    if (!ws.streams[0])
      for (cudaStream_t& st : ws.streams) T3D_CUDA_CHECK(cudaStreamCreateWithFlags(&st, cudaStreamNonBlocking));
    cudaEvent_t ready, done[2];
    T3D_CUDA_CHECK(cudaEventCreateWithFlags(&ready, cudaEventDisableTiming));
    for (cudaEvent_t& e : done) T3D_CUDA_CHECK(cudaEventCreateWithFlags(&e, cudaEventDisableTiming));
    T3D_CUDA_CHECK(cudaEventRecord(ready, cudaStreamLegacy));
    for (cudaStream_t st : ws.streams) T3D_CUDA_CHECK(cudaStreamWaitEvent(st, ready, 0));
    if (launch.cluster > 1)
      launch_cluster(big, launch.big_threads, ws.streams[0]);
    else
      launch_cg(0, big, launch.big_threads, ws.streams[0]);
    launch_cg(big, nb - big, launch.threads, ws.streams[1]);
    for (int i = 0; i < 2; ++i) {
      T3D_CUDA_CHECK(cudaEventRecord(done[i], ws.streams[i]));
      T3D_CUDA_CHECK(cudaStreamWaitEvent(cudaStreamLegacy, done[i], 0));
    }
    T3D_CUDA_CHECK(cudaEventDestroy(ready));
    for (cudaEvent_t e : done) T3D_CUDA_CHECK(cudaEventDestroy(e));
  }
  T3D_CUDA_CHECK(cudaEventRecord(ev[2]));
  std::vector<double> st(std::size_t(nb) * kBlockStats);
  T3D_CUDA_CHECK(cudaMemcpy(st.data(), ws.residuals.ptr, st.size() * sizeof(double), cudaMemcpyDeviceToHost));
  float ms[2];
  T3D_CUDA_CHECK(cudaEventElapsedTime(&ms[0], ev[0], ev[1]));
  T3D_CUDA_CHECK(cudaEventElapsedTime(&ms[1], ev[1], ev[2]));
  for (cudaEvent_t e : ev) T3D_CUDA_CHECK(cudaEventDestroy(e));
  stats.windows_ms = ms[0];
  stats.cg_ms = ms[1];
  stats.max_iterations = 0;
  stats.max_rel_residual = 0;
  stats.slowest_block_us = -1;
  // T3D_MATTING_PROFILE=2: each block's size, windows, CG iterations and time on stderr (the
  // CPU backend prints the same rows without the time).
  const char* profile_env = std::getenv("T3D_MATTING_PROFILE");
  if (profile_env && std::atoi(profile_env) >= 2) {
    std::vector<int> wc(nb);
    T3D_CUDA_CHECK(cudaMemcpy(wc.data(), ws.win_count.ptr, nb * sizeof(int), cudaMemcpyDeviceToHost));
    for (int b = 0; b < nb; ++b) {
      const BlockDesc& d = plan.blocks[b];
      const double* sb = &st[std::size_t(kBlockStats) * b];
      std::fprintf(stderr, "matting block %d: rect %dx%d, context %dx%d, windows %d, iterations %d, us %.1f\n", b,
                   d.rw, d.rh, d.ew, d.eh, wc[b], int(sb[0]), sb[2]);
    }
  }
  for (int b = 0; b < nb; ++b) {
    const double* sb = &st[std::size_t(kBlockStats) * b];
    stats.max_iterations = std::max(stats.max_iterations, int(sb[0]));
    stats.max_rel_residual = std::max(stats.max_rel_residual, sb[1]);
    if (sb[2] > stats.slowest_block_us) {
      stats.slowest_block_us = sb[2];
      stats.slowest_block_vars = frames.count * plan.blocks[b].ew * plan.blocks[b].eh;
      stats.slowest_block_iterations = int(sb[0]);
    }
  }
}

}  // namespace cuda
}  // namespace t3d
