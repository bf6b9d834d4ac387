#pragma once
// Device state of the CUDA block solver, shared by its two translation units:
// block_windows_cuda.cu (the windows of every block built on the device) and block_matting_cuda.cu
// (the block CG). Buffers grow on demand and are kept between frames.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/cuda_check.h"
#include "kernels/matting/block_matting.h"

namespace t3d {

template <class T>
struct DevBuf {
  T* ptr = nullptr;
  std::size_t cap = 0;
  void reserve(std::size_t n) {
    if (n <= cap) return;
    if (ptr) cudaFree(ptr);
    ptr = nullptr;
    cap = 0;
    T3D_CUDA_CHECK(cudaMalloc(&ptr, std::max<std::size_t>(n, 1) * sizeof(T)));
    cap = n;
  }
  void upload(const std::vector<T>& v) {
    reserve(v.size());
    if (!v.empty())
      T3D_CUDA_CHECK(cudaMemcpy(ptr, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice));
  }
  DevBuf() = default;
  DevBuf(const DevBuf&) = delete;
  DevBuf& operator=(const DevBuf&) = delete;
  ~DevBuf() {
    if (ptr) cudaFree(ptr);
  }
};

// A KNN window whose search rectangle its block cuts (searched and built after the enumeration).
struct CutWindow {
  int block, t, x, y, slot;
};

struct BlockMattingSolver::CudaWorkspace {
  DevBuf<kernels::matting::BlockDesc> blocks;  // win_offset: start of the block's window slots
  DevBuf<int> win_count;                       // windows of each block (written on the device)
  DevBuf<int> order;                           // CG launch order: most windows first (on the device)
  // Per (frame, pixel) of the whole image, written only where needed: the KNN neighbours searched
  // over the image, and the coefficients (+ prior) of the 3x3 and KNN windows of that pixel.
  DevBuf<kernels::matting::KnnHits> hits;
  DevBuf<double> coef;   // window record pool (window_record_size doubles per entry): [spatial | knn | per-slot]
  DevBuf<double> pix_prior;
  // Per window slot: variable indices, coefficient entry in the pool, prior (weight, target).
  DevBuf<int> idx;
  DevBuf<int> coef_ref;
  DevBuf<double> prior;
  DevBuf<unsigned> packed;  // KNN features, one word per (frame, pixel) (knn_warp_cuda.cuh)
  DevBuf<CutWindow> cut;  // queue of cut KNN windows, and its length
  DevBuf<int> cut_count;
  DevBuf<kernels::matting::KnnHits> cut_hits;  // their neighbours (searched in the block)
  DevBuf<double> vecs;      // x, d, b, r, dinv, p, ap (num_vars each; p, ap used by blocks
                            // too large for shared memory)
  DevBuf<double> residuals; // per block: CG iterations, relative residual
  DevBuf<int> tile_count, tile_offset;  // the image system's enumeration tiles
  DevBuf<double> partials;              // the image system's grid-wide CG sums
  DevBuf<unsigned char> is_active;      // ... its variables touched by a window (flags)
  DevBuf<int> active, n_active;         // ... and their ascending list
  DevBuf<unsigned char> select_temp;    // ... the compaction's scratch
  cudaStream_t streams[2] = {nullptr, nullptr};  // CudaCgLaunch::big_blocks launches
  int num_vars = 0;
  CudaWorkspace() = default;
  CudaWorkspace(const CudaWorkspace&) = delete;
  CudaWorkspace& operator=(const CudaWorkspace&) = delete;
  ~CudaWorkspace() {
    for (cudaStream_t s : streams)
      if (s) cudaStreamDestroy(s);
  }
};

namespace cuda {
inline bool is_image_system(const BlockPlan& plan, const kernels::matting::Frames& frames) {
  return t3d::is_image_system(plan, frames.color[0].width, frames.color[0].height);
}
// Builds the windows of every block of `plan` on the device (the same set as build_block_plan
// puts into plan.windows) into ws.idx / coef_ref / prior and ws.win_count; ws.blocks holds the
// plan's blocks with win_offset set to their slot ranges. Returns the slot capacity.
std::size_t build_block_windows(const BlockPlan& plan, const kernels::matting::Frames& frames,
                                const kernels::matting::SolveParams& params,
                                BlockMattingSolver::CudaWorkspace& ws);
}  // namespace cuda

}  // namespace t3d
