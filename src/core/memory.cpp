#include "core/memory.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include "core/errors.h"

#ifdef TELE3D_WITH_CUDA
#include "core/cuda_check.h"
#endif

namespace t3d {

void* device_malloc(std::size_t bytes, Device d) {
  if (d == Device::CPU) {
    // 64-byte alignment for vectorised loops; aligned_alloc needs a multiple of the alignment.
    void* p = std::aligned_alloc(64, (bytes + 63) / 64 * 64);
    if (!p) throw std::bad_alloc();
    return p;
  }
  require_device(d);
#ifdef TELE3D_WITH_CUDA
  // Stream-ordered allocation from the device's default pool, kept (not returned to the driver)
  // between frames: the per-frame temporaries of every stage cost no cudaMalloc, and freeing one
  // does not synchronise the device as cudaFree does. All work runs on the legacy default stream,
  // so a buffer freed there is reused only after the kernels that read it.
  static const bool pool_kept = [] {
    int dev = 0;
    cudaMemPool_t pool;
    T3D_CUDA_CHECK(cudaGetDevice(&dev));
    T3D_CUDA_CHECK(cudaDeviceGetDefaultMemPool(&pool, dev));
    std::uint64_t keep = UINT64_MAX;
    T3D_CUDA_CHECK(cudaMemPoolSetAttribute(pool, cudaMemPoolAttrReleaseThreshold, &keep));
    return true;
  }();
  (void)pool_kept;
  void* p = nullptr;
  T3D_CUDA_CHECK(cudaMallocAsync(&p, bytes, cudaStreamLegacy));
  return p;
#else
  return nullptr;
#endif
}

void device_free(void* p, Device d) noexcept {
  if (!p) return;
  if (d == Device::CPU) {
    std::free(p);
    return;
  }
#ifdef TELE3D_WITH_CUDA
  cudaFreeAsync(p, cudaStreamLegacy);
#endif
}

#ifdef TELE3D_WITH_CUDA
static cudaMemcpyKind copy_kind(Device dst, Device src) {
  if (dst == Device::CPU) return src == Device::CPU ? cudaMemcpyHostToHost : cudaMemcpyDeviceToHost;
  return src == Device::CPU ? cudaMemcpyHostToDevice : cudaMemcpyDeviceToDevice;
}
#endif

void device_memcpy(void* dst, Device dst_dev, const void* src, Device src_dev, std::size_t bytes) {
  if (bytes == 0) return;
  if (dst_dev == Device::CPU && src_dev == Device::CPU) {
    std::memcpy(dst, src, bytes);
    return;
  }
  require_device(Device::CUDA);
#ifdef TELE3D_WITH_CUDA
  T3D_CUDA_CHECK(cudaMemcpy(dst, src, bytes, copy_kind(dst_dev, src_dev)));
#endif
}

void device_memcpy_2d(void* dst, std::size_t dst_pitch, Device dst_dev, const void* src,
                      std::size_t src_pitch, Device src_dev, std::size_t row_bytes,
                      std::size_t rows) {
  if (row_bytes == 0 || rows == 0) return;
  if (dst_dev == Device::CPU && src_dev == Device::CPU) {
    for (std::size_t r = 0; r < rows; ++r)
      std::memcpy(static_cast<char*>(dst) + r * dst_pitch,
                  static_cast<const char*>(src) + r * src_pitch, row_bytes);
    return;
  }
  require_device(Device::CUDA);
#ifdef TELE3D_WITH_CUDA
  T3D_CUDA_CHECK(cudaMemcpy2D(dst, dst_pitch, src, src_pitch, row_bytes, rows,
                              copy_kind(dst_dev, src_dev)));
#endif
}

void device_memset(void* p, int value, std::size_t bytes, Device d) {
  if (bytes == 0) return;
  if (d == Device::CPU) {
    std::memset(p, value, bytes);
    return;
  }
  require_device(d);
#ifdef TELE3D_WITH_CUDA
  T3D_CUDA_CHECK(cudaMemset(p, value, bytes));
#endif
}

PinnedHostBuffer::~PinnedHostBuffer() { release(); }

void PinnedHostBuffer::release() noexcept {
  if (!p_) return;
#ifdef TELE3D_WITH_CUDA
  if (pinned_) cudaFreeHost(p_);
#endif
  if (!pinned_) std::free(p_);
  p_ = nullptr;
  bytes_ = 0;
}

void* PinnedHostBuffer::reserve(std::size_t bytes) {
  if (bytes <= bytes_ && p_) return p_;
  release();
  pinned_ = false;
#ifdef TELE3D_WITH_CUDA
  if (cuda_available()) {
    T3D_CUDA_CHECK(cudaMallocHost(&p_, bytes));
    pinned_ = true;
  }
#endif
  if (!pinned_) p_ = device_malloc(bytes, Device::CPU);
  bytes_ = bytes;
  return p_;
}

}  // namespace t3d
