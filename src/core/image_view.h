#pragma once
// A non-owning 2-D view: pointer, width, height and row stride (in elements).
// Passed by value into kernels on both backends.
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/hostdevice.h"

namespace t3d {

template <typename T>
struct ImageView {
  T* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride = 0;  // elements between the starts of two rows

  T3D_HD T& operator()(int x, int y) const { return data[y * stride + x]; }
  T3D_HD T* row(int y) const { return data + y * stride; }
  T3D_HD bool contains(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height;
  }
  T3D_HD bool empty() const { return width <= 0 || height <= 0; }
  // Implicit conversion of a mutable view to a view of const elements.
  template <typename U = T, typename = std::enable_if_t<!std::is_const<U>::value>>
  T3D_HD operator ImageView<const U>() const {
    return {data, width, height, stride};
  }
};

struct Rgb8 {
  std::uint8_t r, g, b;
};

template <typename T>
T3D_HD inline T clamp_value(T v, T lo, T hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace t3d
