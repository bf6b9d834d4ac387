#pragma once
// Minimal POD vector types usable inside kernels on both backends
// (Eigen is used on the host side; kernels keep to these plain structs).
#include <cmath>

#include "core/hostdevice.h"

namespace t3d {

// isfinite/sqrt that compile the same on host and device.
T3D_HD inline bool finite(float v) {
#if defined(__CUDA_ARCH__)
  return isfinite(v);
#else
  return std::isfinite(v);
#endif
}
T3D_HD inline float sqrt_f(float v) {
#if defined(__CUDA_ARCH__)
  return sqrtf(v);
#else
  return std::sqrt(v);
#endif
}

struct Vec2f {
  float x, y;
};

struct Vec3f {
  float x, y, z;
  T3D_HD Vec3f operator+(const Vec3f& o) const { return {x + o.x, y + o.y, z + o.z}; }
  T3D_HD Vec3f operator-(const Vec3f& o) const { return {x - o.x, y - o.y, z - o.z}; }
  T3D_HD Vec3f operator*(float s) const { return {x * s, y * s, z * s}; }
};

T3D_HD inline float dot(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
T3D_HD inline Vec3f cross(const Vec3f& a, const Vec3f& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
T3D_HD inline float norm(const Vec3f& a) { return sqrt_f(dot(a, a)); }

// A point map pixel with no valid measurement holds NaN in every component.
T3D_HD inline bool is_finite(const Vec3f& a) {
  return finite(a.x) && finite(a.y) && finite(a.z);
}

}  // namespace t3d
