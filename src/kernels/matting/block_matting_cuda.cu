// CUDA backend of the block solver: one upload of the frame's plan, a kernel assembling every
// window (one thread per window, build_window of matting_impl.h), and a kernel running the
// Jacobi-PCG of every block (one thread block per image block, block-wide double reductions,
// window products with double atomics), which also writes the block's alpha. No per-block host
// round trips; the solution and per-block statistics stay on the device.
#include <algorithm>
#include <vector>

#include "core/cuda_check.h"
#include "core/parallel_for_cuda.cuh"
#include "kernels/matting/block_cg_impl.h"
#include "kernels/matting/block_matting.h"

namespace t3d {

using namespace kernels::matting;

namespace {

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
  ~DevBuf() {
    if (ptr) cudaFree(ptr);
  }
};

constexpr int kThreads = 256;

__global__ void build_windows_kernel(const WindowDesc* windows, int nw, const BlockDesc* blocks,
                                     Frames frames, SolveParams params, int* idx, double* coef,
                                     double* prior) {
  const int w = blockIdx.x * blockDim.x + threadIdx.x;
  if (w >= nw) return;
  const WindowDesc wd = windows[w];
  build_window(wd, blocks[wd.block], frames, params, idx + std::size_t(w) * kWin,
               coef + std::size_t(w) * kWinCoef, prior + std::size_t(w) * 2);
}

__device__ double block_sum(double v, double* sh) {
  sh[threadIdx.x] = v;
  __syncthreads();
  for (int s = blockDim.x / 2; s > 0; s >>= 1) {
    if (threadIdx.x < s) sh[threadIdx.x] += sh[threadIdx.x + s];
    __syncthreads();
  }
  const double r = sh[0];
  __syncthreads();
  return r;
}

struct Vecs {
  double *x, *d, *b, *r, *z, *p, *ap, *dinv;
};

__device__ void block_matvec(const BlockDesc& blk, int n, const int* idx, const double* coef,
                             const double* d, const double* in, double* out) {
  const int o = blk.var_offset;
  for (int i = threadIdx.x; i < n; i += blockDim.x) out[o + i] = d[o + i] * in[o + i];
  __syncthreads();
  for (int w = blk.win_offset + threadIdx.x; w < blk.win_offset + blk.win_count; w += blockDim.x)
    apply_window(idx + std::size_t(w) * kWin, coef + std::size_t(w) * kWinCoef, in,
                 [&](int v, double val) { atomicAdd(out + v, val); });
  __syncthreads();
}

__global__ void cg_kernel(const BlockDesc* blocks, Frames frames, SolveParams params,
                          const int* idx, const double* coef, const double* prior, Vecs v,
                          ImageView<float> alpha,
                          int* iters, double* residuals) {
  __shared__ double sh[kThreads];
  const BlockDesc blk = blocks[blockIdx.x];
  const int n = frames.count * blk.ew * blk.eh;
  const int o = blk.var_offset;
  for (int i = threadIdx.x; i < n; i += blockDim.x) {
    variable_constraint(blk, frames, params, i, v.d + o + i, v.b + o + i, v.x + o + i);
  }
  __syncthreads();
  for (int w = blk.win_offset + threadIdx.x; w < blk.win_offset + blk.win_count; w += blockDim.x) {
    const double pw = prior[std::size_t(w) * 2];
    if (pw == 0) continue;
    const int k = idx[std::size_t(w) * kWin];
    atomicAdd(v.d + k, pw);
    atomicAdd(v.b + k, prior[std::size_t(w) * 2 + 1]);
  }
  __syncthreads();
  for (int i = threadIdx.x; i < n; i += blockDim.x) v.dinv[o + i] = v.d[o + i];
  __syncthreads();
  for (int w = blk.win_offset + threadIdx.x; w < blk.win_offset + blk.win_count; w += blockDim.x)
    for (int i = 0; i < kWin; ++i) {
      const int k = idx[std::size_t(w) * kWin + i];
      if (k >= 0) atomicAdd(v.dinv + k, coef[std::size_t(w) * kWinCoef + tri_index(i, i)]);
    }
  __syncthreads();
  for (int i = threadIdx.x; i < n; i += blockDim.x)
    v.dinv[o + i] = v.dinv[o + i] > 0 ? 1.0 / v.dinv[o + i] : 0.0;
  __syncthreads();
  block_matvec(blk, n, idx, coef, v.d, v.x, v.ap);
  double bb = 0, rz = 0, rr = 0;
  for (int i = threadIdx.x; i < n; i += blockDim.x) {
    const double r = v.b[o + i] - v.ap[o + i];
    const double z = v.dinv[o + i] * r;
    v.r[o + i] = r;
    v.z[o + i] = z;
    v.p[o + i] = z;
    bb += v.b[o + i] * v.b[o + i];
    rz += r * z;
    rr += r * r;
  }
  CgState st;
  st.init(block_sum(bb, sh), block_sum(rz, sh), block_sum(rr, sh), params);
  while (st.running(params)) {
    block_matvec(blk, n, idx, coef, v.d, v.p, v.ap);
    double pap = 0;
    for (int i = threadIdx.x; i < n; i += blockDim.x) pap += v.p[o + i] * v.ap[o + i];
    const double a = st.step_length(block_sum(pap, sh));
    if (a == 0) break;
    rz = 0;
    rr = 0;
    for (int i = threadIdx.x; i < n; i += blockDim.x) {
      v.x[o + i] += a * v.p[o + i];
      const double r = v.r[o + i] - a * v.ap[o + i];
      const double z = v.dinv[o + i] * r;
      v.r[o + i] = r;
      v.z[o + i] = z;
      rz += r * z;
      rr += r * r;
    }
    const double beta = st.next(block_sum(rz, sh), block_sum(rr, sh));
    for (int i = threadIdx.x; i < n; i += blockDim.x) v.p[o + i] = v.z[o + i] + beta * v.p[o + i];
    __syncthreads();
  }
  for (int k = threadIdx.x; k < blk.rw * blk.rh; k += blockDim.x)
    write_block_pixel(blk, frames, v.x, alpha, k);
  if (threadIdx.x == 0) {
    iters[blockIdx.x] = st.iter;
    residuals[blockIdx.x] = st.relative_residual();
  }
}

}  // namespace

struct BlockMattingSolver::CudaWorkspace {
  DevBuf<BlockDesc> blocks;
  DevBuf<WindowDesc> windows;
  DevBuf<int> idx;
  DevBuf<double> coef;
  DevBuf<double> prior;
  DevBuf<double> vecs;
  DevBuf<int> iters;
  DevBuf<double> residuals;
  int num_vars = 0;
};

namespace cuda {

void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out) {
  parallel_for_2d_cuda(out.width, out.height, FeatureBlur{in, out});
}

BlockMattingSolver::CudaWorkspace* make_workspace() { return new BlockMattingSolver::CudaWorkspace; }
void destroy_workspace(BlockMattingSolver::CudaWorkspace* ws) { delete ws; }

std::vector<double> workspace_solution(const BlockMattingSolver::CudaWorkspace& ws) {
  std::vector<double> x(ws.num_vars);
  if (ws.num_vars)
    T3D_CUDA_CHECK(cudaMemcpy(x.data(), ws.vecs.ptr, x.size() * sizeof(double), cudaMemcpyDeviceToHost));
  return x;
}

void solve_blocks(const BlockPlan& plan, const Frames& frames, const SolveParams& params,
                  ImageView<float> alpha, BlockMattingSolver::CudaWorkspace& ws,
                  BlockSolveStats& stats) {
  const int nb = int(plan.blocks.size());
  const int nw = int(plan.windows.size());
  const std::size_t nv = std::size_t(plan.num_vars);
  ws.num_vars = plan.num_vars;
  if (nb == 0) return;
  ws.blocks.upload(plan.blocks);
  ws.windows.upload(plan.windows);
  ws.idx.reserve(std::size_t(nw) * kWin);
  ws.coef.reserve(std::size_t(nw) * kWinCoef);
  ws.prior.reserve(std::size_t(nw) * 2);
  ws.vecs.reserve(nv * 8);
  ws.iters.reserve(nb);
  ws.residuals.reserve(nb);
  if (nw > 0) {
    build_windows_kernel<<<(nw + 127) / 128, 128>>>(ws.windows.ptr, nw, ws.blocks.ptr, frames,
                                                    params, ws.idx.ptr, ws.coef.ptr, ws.prior.ptr);
    T3D_CUDA_CHECK(cudaGetLastError());
  }
  double* base = ws.vecs.ptr;
  const Vecs v{base, base + nv, base + 2 * nv, base + 3 * nv,
               base + 4 * nv, base + 5 * nv, base + 6 * nv, base + 7 * nv};
  cg_kernel<<<nb, kThreads>>>(ws.blocks.ptr, frames, params, ws.idx.ptr, ws.coef.ptr,
                              ws.prior.ptr, v, alpha,
                              ws.iters.ptr, ws.residuals.ptr);
  T3D_CUDA_CHECK(cudaGetLastError());
  std::vector<int> it(nb);
  std::vector<double> res(nb);
  T3D_CUDA_CHECK(cudaMemcpy(it.data(), ws.iters.ptr, nb * sizeof(int), cudaMemcpyDeviceToHost));
  T3D_CUDA_CHECK(cudaMemcpy(res.data(), ws.residuals.ptr, nb * sizeof(double), cudaMemcpyDeviceToHost));
  stats.max_iterations = *std::max_element(it.begin(), it.end());
  stats.max_rel_residual = *std::max_element(res.begin(), res.end());
}

}  // namespace cuda
}  // namespace t3d
