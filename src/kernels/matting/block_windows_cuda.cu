// The windows of every block of a frame, built on the device (no host window list, no upload):
//  1. pixel_knn_kernel (a warp per 32 pixels) searches the KNN neighbours of every unknown pixel
//     over the whole image; pixel_windows_kernel, one thread per (frame, pixel), builds the
//     coefficients (and temporal prior) of its KNN window and, where its 3x3 window touches an
//     unknown, that window's coefficients. These are the windows of every block that does not
//     change them, so each is built once although the blocks' extended rectangles overlap (a
//     pixel lies in ~3 of them), and the pool of distinct coefficients stays small enough for the
//     L2 cache during the CG.
//  2. enumerate_windows_kernel, one thread block per image block: the block's windows in
//     build_block_plan's order (per frame: 3x3 windows in scan order, then KNN windows), by an
//     ordered compaction; each slot gets its variable indices and a reference into the pool. A
//     KNN window whose search the block cuts, and its image-wide neighbours with it
//     (knn_cache_valid), is only queued there;
//     A plan of one block over the whole image (the global solve) is enumerated by tiles over
//     the whole GPU instead (enumerate_tiles_kernel);
//  3. cut_knn_kernel, one warp per queued window, searches inside the block, and
//     cut_windows_kernel builds the window's own pool entry from it, exactly as build_window does
//     on the CPU. (Searching them inside step 2 left most threads of a block waiting at its
//     barriers for the few with a cut window.)
#include "kernels/matting/block_matting_cuda.cuh"
#include "kernels/matting/knn_warp_cuda.cuh"

namespace t3d {

using namespace kernels::matting;

namespace {

constexpr int kEnumThreads = 256;

__device__ bool touches_unknown(ImageView<const std::uint8_t> tri, int x, int y) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (is_unknown(tri(x + dx, y + dy))) return true;
  return false;
}

// The whole image as one block: build_window with it gives the image-wide (uncut) windows.
__device__ BlockDesc image_block(int w, int h) {
  BlockDesc b{};
  b.rw = b.ew = w;
  b.rh = b.eh = h;
  return b;
}

__global__ void pack_features_kernel(Frames f, unsigned* out) {
  const int W = f.color[0].width, H = f.color[0].height;
  const long long plane = (long long)W * H;
  for (long long i = blockIdx.x * (long long)blockDim.x + threadIdx.x; i < plane * f.count;
       i += (long long)gridDim.x * blockDim.x) {
    const int t = int(i / plane), r = int(i - t * plane), y = r / W, x = r - y * W;
    out[i] = pack_rgb(f.feature[t].data ? f.feature[t](x, y) : f.color[t](x, y));
  }
}

// One warp per 32 consecutive (frame, pixel) entries: the warp searches the KNN neighbours of
// each unknown pixel among them together (knn_search_warp). (A thread per pixel left three
// quarters of each warp idle along the thin band.)
__global__ void pixel_knn_kernel(Frames f, PackedFeatures pf, SolveParams p, KnnHits* hits) {
  const int W = f.color[0].width, H = f.color[0].height;
  const long long plane = (long long)W * H, total = plane * f.count;
  const int lane = threadIdx.x & 31;
  const long long segments = (total + 31) / 32, warps = (long long)gridDim.x * blockDim.x / 32;
  for (long long seg = (blockIdx.x * (long long)blockDim.x + threadIdx.x) / 32; seg < segments; seg += warps) {
    const long long i = seg * 32 + lane;
    const bool valid = i < total;
    const int t = valid ? int(i / plane) : 0;
    const int r = valid ? int(i - t * plane) : 0, y = r / W, x = r - y * W;
    const bool unknown = valid && is_unknown(f.trimap[t](x, y));
    for (unsigned m = __ballot_sync(0xffffffffu, unknown); m; m &= m - 1) {
      const int l = __ffs(m) - 1;
      const int tl = __shfl_sync(0xffffffffu, t, l), xl = __shfl_sync(0xffffffffu, x, l),
                yl = __shfl_sync(0xffffffffu, y, l);
      int x0, x1, y0, y1;
      knn_rect(p, nullptr, W, H, xl, yl, x0, x1, y0, y1);
      KnnHits h;
      knn_search_warp(pf, p, tl, xl, yl, x0, x1, y0, y1, h);
      if (lane == 0) hits[seg * 32 + l] = h;
    }
  }
}

// One thread per (frame, pixel): where the pixel is unknown, its KNN window (from its image-wide
// neighbours) and temporal prior; where its 3x3 window touches an unknown, that window.
__global__ void pixel_windows_kernel(Frames f, SolveParams p, bool spatial, bool knn,
                                     const KnnHits* hits, double* coef, double* pix_prior) {
  const int W = f.color[0].width, H = f.color[0].height;
  const long long plane = (long long)W * H, total = plane * f.count;
  const BlockDesc img = image_block(W, H);
  int idx[kWin];
  for (long long i = blockIdx.x * (long long)blockDim.x + threadIdx.x; i < total;
       i += (long long)gridDim.x * blockDim.x) {
    const int t = int(i / plane);
    const int r = int(i - t * plane), y = r / W, x = r - y * W;
    const std::size_t stride = std::size_t(window_record_size(p));
    if (knn && is_unknown(f.trimap[t](x, y)))
      build_window(WindowDesc{0, t, x, y, kKnn}, img, f, p, idx,
                   coef + std::size_t(total + i) * stride, pix_prior + std::size_t(i) * 2, &hits[i]);
    if (spatial && x >= 1 && y >= 1 && x + 1 < W && y + 1 < H && touches_unknown(f.trimap[t], x, y))
      build_window(WindowDesc{0, t, x, y, kSpatial}, img, f, p, idx, coef + std::size_t(i) * stride);
  }
}

// A slot's reference into the record pool: the entry, or ~entry where the record is dense.
__device__ int window_ref(long long entry, bool dense) { return dense ? ~int(entry) : int(entry); }

struct SlotOut {
  int* idx;
  int* coef_ref;
  double* prior;
  double* coef;  // the pool
  long long knn_base, private_base;  // pool entries of the KNN table and of the per-slot entries
  CutWindow* cut;                    // queue of KNN windows whose search the block cuts
  int* cut_count;
};

__device__ void write_spatial(const BlockDesc& b, const SolveParams& p, int t, int x, int y, int slot,
                              long long key, const SlotOut& o) {
  int k = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) o.idx[std::size_t(slot) * kWin + k++] = var_index(b, t, x + dx, y + dy);
  o.coef_ref[slot] = window_ref(key, window_is_dense(kSpatial, p));
  o.prior[std::size_t(slot) * 2] = o.prior[std::size_t(slot) * 2 + 1] = 0.0;
}

__device__ void write_knn(const BlockDesc& b, int bi, const Frames& f, const SolveParams& p, int t,
                          int x, int y, int slot, long long key, const KnnHits* hits,
                          const double* pix_prior, const SlotOut& o) {
  const int W = f.color[0].width, H = f.color[0].height;
  int x0, x1, y0, y1;
  knn_rect(p, &b, W, H, x, y, x0, x1, y0, y1);
  int* idx = o.idx + std::size_t(slot) * kWin;
  double* prior = o.prior + std::size_t(slot) * 2;
  const KnnHits& h = hits[key];
  if (knn_cache_valid(h, x0, x1, y0, y1)) {
    idx[0] = var_index(b, t, x, y);
    for (int i = 0; i < kWin - 1; ++i) idx[1 + i] = i < h.count ? var_index(b, h.t[i], h.x[i], h.y[i]) : -1;
    o.coef_ref[slot] = window_ref(o.knn_base + key, window_is_dense(kKnn, p));
    prior[0] = pix_prior[std::size_t(key) * 2];
    prior[1] = pix_prior[std::size_t(key) * 2 + 1];
    return;
  }
  o.coef_ref[slot] = window_ref(o.private_base + slot, window_is_dense(kKnn, p));
  o.cut[atomicAdd(o.cut_count, 1)] = CutWindow{bi, t, x, y, slot};
}

// One warp per queued window: its search in the block's rectangle (knn_search_warp).
__global__ void cut_knn_kernel(const BlockDesc* blocks, PackedFeatures pf, SolveParams p, SlotOut o,
                               KnnHits* cut_hits) {
  const int n = *o.cut_count, lane = threadIdx.x & 31;
  const int warps = gridDim.x * blockDim.x / 32;
  for (int i = (blockIdx.x * blockDim.x + threadIdx.x) / 32; i < n; i += warps) {
    const CutWindow c = o.cut[i];
    int x0, x1, y0, y1;
    knn_rect(p, &blocks[c.block], pf.width, pf.height, c.x, c.y, x0, x1, y0, y1);
    KnnHits h;
    knn_search_warp(pf, p, c.t, c.x, c.y, x0, x1, y0, y1, h);
    if (lane == 0) cut_hits[i] = h;
  }
}

// One thread per queued window: the window from its block's own search (which build_window
// takes as it is: knn_cache_valid holds for it).
__global__ void cut_windows_kernel(const BlockDesc* blocks, Frames f, SolveParams p, SlotOut o,
                                   const KnnHits* cut_hits) {
  const int n = *o.cut_count;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const CutWindow c = o.cut[i];
    build_window(WindowDesc{c.block, c.t, c.x, c.y, kKnn}, blocks[c.block], f, p, o.idx + std::size_t(c.slot) * kWin,
                 o.coef + std::size_t(o.private_base + c.slot) * window_record_size(p), o.prior + std::size_t(c.slot) * 2,
                 &cut_hits[i]);
  }
}

// The windows of block b (index bi) whose centres lie in [sx0, sx1) x [sy0, sy1) (clipped to the
// block's context and, for 3x3 windows, one pixel inside it), in build_block_plan's order (per
// frame: 3x3 windows in scan order, then KNN windows), by an ordered compaction over the thread
// block; with kWrite, written to the slots from `base` on. Returns the count (every thread).
template <bool kWrite>
__device__ int enumerate_range(const BlockDesc& b, int bi, int sx0, int sy0, int sx1, int sy1, const Frames& f,
                               const SolveParams& p, bool spatial, bool knn, const KnnHits* hits,
                               const double* pix_prior, const SlotOut& o, int base) {
  __shared__ int warp_base[kEnumThreads / 32];
  __shared__ int chunk_total;
  const int W = f.color[0].width;
  const long long plane = (long long)W * f.color[0].height;
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5, nwarps = blockDim.x >> 5;
  int count = 0;
  for (int t = 0; t < f.count; ++t)
    for (int kind = kSpatial; kind <= kKnn; ++kind) {
      if ((kind == kSpatial && !spatial) || (kind == kKnn && !knn)) continue;
      const int inset = kind == kSpatial ? 1 : 0;
      const int cx0 = max(sx0, b.ex + inset), cx1 = min(sx1, b.ex + b.ew - inset);
      const int cy0 = max(sy0, b.ey + inset), cy1 = min(sy1, b.ey + b.eh - inset);
      const int cw = cx1 - cx0, ch = cy1 - cy0;
      if (cw <= 0 || ch <= 0) continue;
      const int ncand = cw * ch;
      for (int c0 = 0; c0 < ncand; c0 += blockDim.x) {
        const int c = c0 + threadIdx.x;
        int x = 0, y = 0;
        bool take = false;
        if (c < ncand) {
          x = cx0 + c % cw;
          y = cy0 + c / cw;
          take = kind == kSpatial ? touches_unknown(f.trimap[t], x, y) : is_unknown(f.trimap[t](x, y));
        }
        const unsigned m = __ballot_sync(0xffffffffu, take);
        if (lane == 0) warp_base[warp] = __popc(m);
        __syncthreads();
        if (threadIdx.x == 0) {
          int s = 0;
          for (int w = 0; w < nwarps; ++w) {
            const int v = warp_base[w];
            warp_base[w] = s;
            s += v;
          }
          chunk_total = s;
        }
        __syncthreads();
        if (kWrite && take) {
          const int slot = base + count + warp_base[warp] + __popc(m & ((1u << lane) - 1u));
          const long long key = t * plane + (long long)y * W + x;
          if (kind == kSpatial) write_spatial(b, p, t, x, y, slot, key, o);
          else write_knn(b, bi, f, p, t, x, y, slot, key, hits, pix_prior, o);
        }
        count += chunk_total;
        __syncthreads();
      }
    }
  return count;
}

// One thread block per image block: all windows of its context.
__global__ void enumerate_windows_kernel(BlockDesc* blocks, Frames f, SolveParams p, bool spatial,
                                         bool knn, const KnnHits* hits, const double* pix_prior,
                                         SlotOut o, int* win_count) {
  const BlockDesc b = blocks[blockIdx.x];
  const int count = enumerate_range<true>(b, int(blockIdx.x), b.ex, b.ey, b.ex + b.ew, b.ey + b.eh, f, p,
                                          spatial, knn, hits, pix_prior, o, b.win_offset);
  if (threadIdx.x == 0) {
    win_count[blockIdx.x] = count;
    blocks[blockIdx.x].win_count = count;
  }
}

// The whole-image system (a plan of one block whose context is the image: the global solve):
// its windows enumerated by kTileW x kTileH tiles of centres, one thread block per tile, in two
// passes (count, then write at the tile's offset), so the enumeration runs over the whole GPU
// instead of one multiprocessor. Order: by tile, then as enumerate_range; the same window set
// as the CPU's one-block plan.
constexpr int kTileW = 32, kTileH = 24;

template <bool kWrite>
__global__ void enumerate_tiles_kernel(const BlockDesc* blocks, Frames f, SolveParams p, bool spatial, bool knn,
                                       const KnnHits* hits, const double* pix_prior, SlotOut o, int* tile_count,
                                       const int* tile_offset) {
  const BlockDesc b = blocks[0];
  const int tiles_x = (b.ew + kTileW - 1) / kTileW;
  const int tx = int(blockIdx.x) % tiles_x, ty = int(blockIdx.x) / tiles_x;
  const int sx0 = b.ex + tx * kTileW, sy0 = b.ey + ty * kTileH;
  const int n = enumerate_range<kWrite>(b, 0, sx0, sy0, sx0 + kTileW, sy0 + kTileH, f, p, spatial, knn, hits,
                                        pix_prior, o, kWrite ? b.win_offset + tile_offset[blockIdx.x] : 0);
  if (!kWrite && threadIdx.x == 0) tile_count[blockIdx.x] = n;
}

// Exclusive scan of the tile counts (one thread block, tiles in chunks per thread, in order), and
// the total as the block's window count.
__global__ void scan_tiles_kernel(const int* tile_count, int n, int* tile_offset, BlockDesc* blocks, int* win_count) {
  __shared__ int part[1024];
  const int per = (n + blockDim.x - 1) / blockDim.x;
  const int i0 = threadIdx.x * per, i1 = min(n, i0 + per);
  int s = 0;
  for (int i = i0; i < i1; ++i) s += tile_count[i];
  part[threadIdx.x] = s;
  __syncthreads();
  if (threadIdx.x == 0) {
    int acc = 0;
    for (unsigned k = 0; k < blockDim.x; ++k) {
      const int v = part[k];
      part[k] = acc;
      acc += v;
    }
    win_count[0] = acc;
    blocks[0].win_count = acc;
  }
  __syncthreads();
  int acc = part[threadIdx.x];
  for (int i = i0; i < i1; ++i) {
    tile_offset[i] = acc;
    acc += tile_count[i];
  }
}

}  // namespace

namespace cuda {

std::size_t build_block_windows(const BlockPlan& plan, const Frames& frames, const SolveParams& params,
                                BlockMattingSolver::CudaWorkspace& ws) {
  const int nb = int(plan.blocks.size());
  std::vector<BlockDesc> blocks = plan.blocks;
  std::size_t cap = 0, knn_cap = 0;  // window slots; those of KNN windows (the cut queue's bound)
  for (BlockDesc& b : blocks) {
    b.win_offset = int(cap);
    b.win_count = 0;
    const std::size_t knn = plan.knn_windows ? std::size_t(b.ew) * b.eh * frames.count : 0;
    cap += (plan.spatial_windows ? std::size_t(std::max(0, b.ew - 2)) * std::max(0, b.eh - 2) : 0) *
               frames.count + knn;
    knn_cap += knn;
  }
  ws.blocks.upload(blocks);
  ws.win_count.reserve(nb);
  const std::size_t plane = std::size_t(frames.color[0].width) * frames.color[0].height;
  const std::size_t total = plane * frames.count;
  ws.hits.reserve(plan.knn_windows ? total : 1);
  ws.pix_prior.reserve(total * 2);
  ws.coef.reserve((2 * total + cap) * std::size_t(window_record_size(params)));
  ws.idx.reserve(cap * kWin);
  ws.coef_ref.reserve(cap);
  ws.prior.reserve(cap * 2);
  ws.cut.reserve(knn_cap);
  ws.cut_hits.reserve(knn_cap);
  ws.cut_count.reserve(1);
  // (Zero also for a plan without windows: the CG's launch order is ranked by these counts.)
  T3D_CUDA_CHECK(cudaMemset(ws.win_count.ptr, 0, std::size_t(std::max(nb, 1)) * sizeof(int)));
  if (cap == 0) return 0;
  T3D_CUDA_CHECK(cudaMemset(ws.cut_count.ptr, 0, sizeof(int)));
  const int threads = 128;
  const int grid = int(std::min<std::size_t>((total + threads - 1) / threads, 132 * 32));
  ws.packed.reserve(total);
  PackedFeatures pf{};
  pf.width = frames.color[0].width;
  pf.height = frames.color[0].height;
  pf.count = frames.count;
  for (int t = 0; t < frames.count; ++t) pf.px[t] = ws.packed.ptr + t * plane;
  if (plan.knn_windows) {
    pack_features_kernel<<<grid, threads>>>(frames, ws.packed.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
    pixel_knn_kernel<<<grid, threads>>>(frames, pf, params, ws.hits.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
  }
  pixel_windows_kernel<<<grid, threads>>>(frames, params, plan.spatial_windows, plan.knn_windows,
                                          ws.hits.ptr, ws.coef.ptr, ws.pix_prior.ptr);
  T3D_CUDA_CHECK(cudaGetLastError());
  const SlotOut o{ws.idx.ptr, ws.coef_ref.ptr, ws.prior.ptr, ws.coef.ptr, (long long)total,
                  (long long)(2 * total), ws.cut.ptr, ws.cut_count.ptr};
  if (is_image_system(plan, frames)) {
    const int tiles = ((blocks[0].ew + kTileW - 1) / kTileW) * ((blocks[0].eh + kTileH - 1) / kTileH);
    ws.tile_count.reserve(tiles);
    ws.tile_offset.reserve(tiles);
    enumerate_tiles_kernel<false><<<tiles, kEnumThreads>>>(ws.blocks.ptr, frames, params, plan.spatial_windows,
                                                           plan.knn_windows, ws.hits.ptr, ws.pix_prior.ptr, o,
                                                           ws.tile_count.ptr, ws.tile_offset.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
    scan_tiles_kernel<<<1, 1024>>>(ws.tile_count.ptr, tiles, ws.tile_offset.ptr, ws.blocks.ptr, ws.win_count.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
    enumerate_tiles_kernel<true><<<tiles, kEnumThreads>>>(ws.blocks.ptr, frames, params, plan.spatial_windows,
                                                          plan.knn_windows, ws.hits.ptr, ws.pix_prior.ptr, o,
                                                          ws.tile_count.ptr, ws.tile_offset.ptr);
  } else {
    enumerate_windows_kernel<<<nb, kEnumThreads>>>(ws.blocks.ptr, frames, params, plan.spatial_windows,
                                                   plan.knn_windows, ws.hits.ptr, ws.pix_prior.ptr, o,
                                                   ws.win_count.ptr);
  }
  T3D_CUDA_CHECK(cudaGetLastError());
  if (plan.knn_windows) {
    cut_knn_kernel<<<132 * 16, 128>>>(ws.blocks.ptr, pf, params, o, ws.cut_hits.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
    cut_windows_kernel<<<132 * 4, 128>>>(ws.blocks.ptr, frames, params, o, ws.cut_hits.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
  }
  return cap;
}

}  // namespace cuda
}  // namespace t3d
