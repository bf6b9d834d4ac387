#pragma once
// Pinhole camera intrinsics: back-projection and projection.
#include <string>

#include "core/hostdevice.h"
#include "core/vec.h"

namespace t3d {

struct Intrinsics {
  float fx = 0, fy = 0, cx = 0, cy = 0;

  // Pixel (u, v) at depth z metres -> camera-space point (x right, y down, z forward).
  T3D_HD Vec3f backproject(float u, float v, float z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }
  // Camera-space point -> pixel coordinates (u, v).
  T3D_HD Vec2f project(const Vec3f& p) const {
    return {fx * p.x / p.z + cx, fy * p.y / p.z + cy};
  }

  // Throws InputError(source, ...) when any value is non-finite or fx, fy <= 0.
  void validate(const std::string& source) const;
};

}  // namespace t3d
