#pragma once
// Image<T>: an owning, device-tagged 2-D buffer (densely packed rows).
// Copies between devices are explicit (`to`, `copy_from`) and checked.
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "core/device.h"
#include "core/errors.h"
#include "core/image_view.h"
#include "core/memory.h"

namespace t3d {

template <typename T>
class Image {
  static_assert(std::is_trivially_copyable<T>::value, "Image<T> needs a trivially copyable T");

 public:
  Image() = default;
  Image(int width, int height, Device device = Device::CPU) { allocate(width, height, device); }
  // A CPU image filled with `value`.
  Image(int width, int height, const T& value) {
    allocate(width, height, Device::CPU);
    fill(value);
  }
  ~Image() { release(); }

  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;
  Image(Image&& o) noexcept { swap(o); }
  Image& operator=(Image&& o) noexcept {
    if (this != &o) {
      release();
      swap(o);
    }
    return *this;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return std::size_t(width_) * std::size_t(height_); }
  std::size_t bytes() const { return size() * sizeof(T); }
  bool empty() const { return size() == 0; }
  Device device() const { return device_; }
  T* data() { return data_; }
  const T* data() const { return data_; }

  ImageView<T> view() { return {data_, width_, height_, width_}; }
  ImageView<const T> view() const { return {data_, width_, height_, width_}; }
  ImageView<const T> cview() const { return view(); }

  // Host access (CPU images only; checked in debug builds by the caller's contract).
  T& operator()(int x, int y) { return data_[std::size_t(y) * width_ + x]; }
  const T& operator()(int x, int y) const { return data_[std::size_t(y) * width_ + x]; }

  // Reallocates only when the size or device changes; contents are then undefined.
  void resize(int width, int height, Device device) {
    if (width == width_ && height == height_ && device == device_ && (data_ || size() == 0)) return;
    release();
    allocate(width, height, device);
  }

  // A deep copy on `device`.
  Image to(Device device) const {
    Image out(width_, height_, device);
    if (bytes()) device_memcpy(out.data_, device, data_, device_, bytes());
    return out;
  }
  Image clone() const { return to(device_); }

  // Copies the contents of `src` (any device) into this image, resizing on this image's device.
  void copy_from(const Image& src) {
    resize(src.width_, src.height_, device_);
    if (bytes()) device_memcpy(data_, device_, src.data_, src.device_, bytes());
  }

  void fill(const T& value) {
    if (device_ != Device::CPU) {
      Image host(width_, height_, Device::CPU);
      host.fill(value);
      copy_from(host);
      return;
    }
    for (std::size_t i = 0; i < size(); ++i) data_[i] = value;
  }
  // Sets every byte to zero on any device.
  void set_zero() {
    if (bytes()) device_memset(data_, 0, bytes(), device_);
  }

 private:
  void allocate(int width, int height, Device device) {
    if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
    width_ = width;
    height_ = height;
    device_ = device;
    data_ = bytes() ? static_cast<T*>(device_malloc(bytes(), device)) : nullptr;
  }
  void release() noexcept {
    if (data_) device_free(data_, device_);
    data_ = nullptr;
    width_ = height_ = 0;
  }
  void swap(Image& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(width_, o.width_);
    std::swap(height_, o.height_);
    std::swap(device_, o.device_);
  }

  T* data_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  Device device_ = Device::CPU;
};

}  // namespace t3d
