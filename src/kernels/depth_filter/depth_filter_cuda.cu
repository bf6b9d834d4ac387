// CUDA launchers of the depth-filter kernels (math in depth_filter_impl.h, shared with the CPU).
// Integral images: one warp per row (shuffle scan, carry between 32-pixel chunks), then one
// thread per column; integer sums, so the result equals the CPU's bit for bit.
// Filtering kernels (bilateral, msda stage 3): 16x16 blocks with the depth tile plus apron in
// shared memory, calling the same T3D_HD pixel() functions as the CPU loop.
#include "core/cuda_check.h"
#include "core/parallel_for_cuda.cuh"
#include "kernels/depth_filter/depth_filter.h"
#include "kernels/depth_filter/depth_filter_impl.h"

namespace t3d {
namespace cuda {

namespace {
using kernels::Moments;
using kernels::Tensor3;

__device__ inline long long shfl_up(long long v, int d) { return __shfl_up_sync(0xffffffffu, v, d); }
__device__ inline long long shfl_idx(long long v, int l) { return __shfl_sync(0xffffffffu, v, l); }

__device__ inline Moments shfl_up(const Moments& m, int d) {
  return Moments{shfl_up(m.n, d), shfl_up(m.x, d), shfl_up(m.y, d), shfl_up(m.z, d),
                 shfl_up(m.xx, d), shfl_up(m.yy, d), shfl_up(m.xy, d), shfl_up(m.xz, d),
                 shfl_up(m.yz, d), shfl_up(m.zz, d)};
}
__device__ inline Moments shfl_idx(const Moments& m, int l) {
  return Moments{shfl_idx(m.n, l), shfl_idx(m.x, l), shfl_idx(m.y, l), shfl_idx(m.z, l),
                 shfl_idx(m.xx, l), shfl_idx(m.yy, l), shfl_idx(m.xy, l), shfl_idx(m.xz, l),
                 shfl_idx(m.yz, l), shfl_idx(m.zz, l)};
}
__device__ inline Tensor3 shfl_up(const Tensor3& t, int d) {
  return Tensor3{shfl_up(t.xx, d), shfl_up(t.xy, d), shfl_up(t.yy, d)};
}
__device__ inline Tensor3 shfl_idx(const Tensor3& t, int l) {
  return Tensor3{shfl_idx(t.xx, l), shfl_idx(t.xy, l), shfl_idx(t.yy, l)};
}

struct MomentSource {
  ImageView<const std::uint16_t> d;
  __device__ Moments operator()(int x, int y) const { return kernels::pixel_moments(d(x, y), x, y); }
};
struct TensorSource {
  ImageView<const Tensor3> t;
  __device__ Tensor3 operator()(int x, int y) const { return t(x, y); }
};

// Row pass: warp w scans row w; I(x+1, y+1) = sum of row y up to x. Row 0 / column 0 zeroed.
template <class T, class Src>
__global__ void row_scan(int w, int h, Src src, ImageView<T> I) {
  const int lane = threadIdx.x & 31;
  const int y = blockIdx.x * (blockDim.x / 32) + threadIdx.x / 32;
  if (y == 0)
    for (int x = lane; x <= w; x += 32) I(x, 0) = T{};
  if (y >= h) return;
  if (lane == 0) I(0, y + 1) = T{};
  T carry{};
  for (int base = 0; base < w; base += 32) {
    const int x = base + lane;
    T v = x < w ? src(x, y) : T{};
    for (int d = 1; d < 32; d <<= 1) {
      const T o = shfl_up(v, d);
      if (lane >= d) v.add(o);
    }
    v.add(carry);
    if (x < w) I(x + 1, y + 1) = v;
    carry = shfl_idx(v, 31);
  }
}
// Column pass: thread per column accumulates rows top-down.
template <class T>
__global__ void column_scan(int w, int h, ImageView<T> I) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x + 1;
  if (x > w) return;
  T run = I(x, 1);
  for (int y = 2; y <= h; ++y) {
    T v = I(x, y);
    v.add(run);
    I(x, y) = v;
    run = v;
  }
}
template <class T, class Src>
void integral(int w, int h, Src src, ImageView<T> I) {
  const int warps = 8;
  row_scan<T><<<(h + warps - 1) / warps, warps * 32>>>(w, h, src, I);
  T3D_CUDA_CHECK(cudaGetLastError());
  column_scan<T><<<(w + 127) / 128, 128>>>(w, h, I);
  T3D_CUDA_CHECK(cudaGetLastError());
}

// A shared-memory tile of depth with an apron of R pixels; reads outside the image are never
// made by the pixel functions (they bounds-check against the image first).
constexpr int kBlock = 16;
struct Tile {
  const std::uint16_t* s;
  int x0, y0, pitch;
  __device__ std::uint16_t operator()(int x, int y) const { return s[(y - y0) * pitch + (x - x0)]; }
};
__device__ inline Tile load_tile(ImageView<const std::uint16_t> d, int R, std::uint16_t* smem) {
  const int pitch = kBlock + 2 * R;
  const int x0 = int(blockIdx.x) * kBlock - R, y0 = int(blockIdx.y) * kBlock - R;
  for (int i = threadIdx.y * kBlock + threadIdx.x; i < pitch * pitch; i += kBlock * kBlock) {
    const int tx = x0 + i % pitch, ty = y0 + i / pitch;
    smem[i] = (tx >= 0 && ty >= 0 && tx < d.width && ty < d.height) ? d(tx, ty) : 0;
  }
  __syncthreads();
  return Tile{smem, x0, y0, pitch};
}

__global__ void bilateral_tiled(kernels::BilateralKinfu k) {
  extern __shared__ std::uint16_t smem[];
  const Tile t = load_tile(k.src, k.R, smem);
  const int x = blockIdx.x * kBlock + threadIdx.x, y = blockIdx.y * kBlock + threadIdx.y;
  if (x >= k.src.width || y >= k.src.height) return;
  k.dst(x, y) = kernels::BilateralKinfu::pixel(t, x, y, k.src.width, k.src.height, k.R, k.space_w,
                                                k.color_w, k.color_n);
}

__global__ void msda_filter_tiled(kernels::MsdaFilter k, int R) {
  extern __shared__ std::uint16_t smem[];
  const Tile t = load_tile(k.depth, R, smem);
  const int x = blockIdx.x * kBlock + threadIdx.x, y = blockIdx.y * kBlock + threadIdx.y;
  if (x >= k.depth.width || y >= k.depth.height) return;
  k.out(x, y) = kernels::MsdaFilter::pixel(t, x, y, k.depth.width, k.depth.height, k.scale(x, y),
                                           k.label(x, y), k.center(x, y), k.e1(x, y),
                                           k.grad(x, y), k.P);
}

dim3 grid_of(int w, int h) { return dim3((w + kBlock - 1) / kBlock, (h + kBlock - 1) / kBlock); }
}  // namespace

void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n) {
  if (src.empty()) return;
  const std::size_t smem = std::size_t(kBlock + 2 * R) * (kBlock + 2 * R) * sizeof(std::uint16_t);
  bilateral_tiled<<<grid_of(src.width, src.height), dim3(kBlock, kBlock), smem>>>(
      kernels::BilateralKinfu{src, dst, R, space_w, color_w, color_n});
  T3D_CUDA_CHECK(cudaGetLastError());
}

void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<Moments> ii,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, ImageView<Vec2f> grad,
                     const kernels::MsdaScaleParams& params) {
  if (depth.empty()) return;
  integral<Moments>(depth.width, depth.height, MomentSource{depth}, ii);
  parallel_for_2d_cuda(depth.width, depth.height,
                       kernels::MultiScale{depth, ii, scale, label, center, grad, params});
}

void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<Tensor3> tensor, ImageView<Tensor3> ii, ImageView<Vec2f> e1, int gr,
                    const float* g, const float* dg, float coherence_min) {
  if (depth.empty()) return;
  parallel_for_2d_cuda(depth.width, depth.height, kernels::DogGradient{depth, tensor, gr, g, dg});
  integral<Tensor3>(depth.width, depth.height, TensorSource{tensor}, ii);
  parallel_for_2d_cuda(depth.width, depth.height, kernels::Eigen2{ii, scale, e1, coherence_min});
}

void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<const Vec2f> grad,
                 ImageView<std::uint16_t> out, const kernels::MsdaFilterParams& params) {
  if (depth.empty()) return;
  // Apron of the largest window side in use (the host sets max_side; every side of the scale
  // map is at most that).
  const int apron = params.max_side / 2;
  const std::size_t smem =
      std::size_t(kBlock + 2 * apron) * (kBlock + 2 * apron) * sizeof(std::uint16_t);
  msda_filter_tiled<<<grid_of(depth.width, depth.height), dim3(kBlock, kBlock), smem>>>(
      kernels::MsdaFilter{depth, scale, label, center, e1, grad, out, params}, apron);
  T3D_CUDA_CHECK(cudaGetLastError());
}

}  // namespace cuda
}  // namespace t3d
