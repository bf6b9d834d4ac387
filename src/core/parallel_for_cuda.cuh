#pragma once
// The CUDA loop of the one-kernel-two-backends pattern: one thread per pixel in 16x16 blocks,
// bounds-checked to exactly [0, width) x [0, height) like parallel_for_2d_cpu, the launch error
// checked. Include only from *_cuda.cu files.
#include "core/cuda_check.h"

namespace t3d {

template <class F>
__global__ void parallel_for_2d_kernel(int width, int height, F f) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x < width && y < height) f(x, y);
}

template <class F>
void parallel_for_2d_cuda(int width, int height, const F& f, cudaStream_t stream = nullptr) {
  if (width <= 0 || height <= 0) return;
  const dim3 block(16, 16);
  const dim3 grid((width + block.x - 1) / block.x, (height + block.y - 1) / block.y);
  parallel_for_2d_kernel<<<grid, block, 0, stream>>>(width, height, f);
  T3D_CUDA_CHECK(cudaGetLastError());
}

}  // namespace t3d
