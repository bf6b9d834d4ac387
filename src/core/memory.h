#pragma once
// Raw buffer allocation and copies between devices. Every CUDA call is checked.
#include <cstddef>

#include "core/device.h"

namespace t3d {

void* device_malloc(std::size_t bytes, Device d);
void device_free(void* p, Device d) noexcept;
// Copies `bytes` from src (on src_dev) to dst (on dst_dev).
void device_memcpy(void* dst, Device dst_dev, const void* src, Device src_dev, std::size_t bytes);
// Pitched 2-D copy: rows of `row_bytes`, strides in bytes.
void device_memcpy_2d(void* dst, std::size_t dst_pitch, Device dst_dev, const void* src,
                      std::size_t src_pitch, Device src_dev, std::size_t row_bytes,
                      std::size_t rows);
void device_memset(void* p, int value, std::size_t bytes, Device d);

// A host buffer reused from frame to frame, page-locked where CUDA runs (device-to-host copies
// into it go at bus speed, without the driver's staging copy of pageable memory), plain aligned
// memory otherwise. Pinning is slow, so the buffer only grows; contents are not kept on growth.
class PinnedHostBuffer {
 public:
  PinnedHostBuffer() = default;
  ~PinnedHostBuffer();
  PinnedHostBuffer(const PinnedHostBuffer&) = delete;
  PinnedHostBuffer& operator=(const PinnedHostBuffer&) = delete;
  // At least `bytes` of host memory, valid until the next call or destruction.
  void* reserve(std::size_t bytes);

 private:
  void release() noexcept;
  void* p_ = nullptr;
  std::size_t bytes_ = 0;
  bool pinned_ = false;
};

}  // namespace t3d
