#pragma once
// Per-pixel geometry kernels, written once for both backends (see DESIGN.md).
// Included by exactly geometry_cpu.cpp and geometry_cuda.cu. Each functor is called for every
// pixel of the output grid [0, width) x [0, height); its border policy is stated beside it.
#include <cmath>
#include <cstdint>

#include "core/hostdevice.h"
#include "core/image_view.h"
#include "core/intrinsics.h"
#include "core/vec.h"

namespace t3d {
namespace kernels {

// Raw depth (units per metre = scale, 0 = none) to float metres; no measurement -> 0.
// A true division (not a multiply by 1/scale) so both backends round identically.
struct DepthToMetres {
  ImageView<const std::uint16_t> in;
  ImageView<float> out;
  float scale;
  T3D_HD void operator()(int x, int y) const {
    const std::uint16_t d = in(x, y);
    out(x, y) = d == 0 ? 0.0f : float(d) / scale;
  }
};

// Metric depth -> organized point map in the camera frame; depth <= 0 or non-finite -> NaN point.
struct BackProject {
  ImageView<const float> depth;
  ImageView<Vec3f> points;
  Intrinsics K;
  T3D_HD void operator()(int x, int y) const {
    const float z = depth(x, y);
    if (!(z > 0.0f) || !finite(z)) {
      const float nan = NAN;
      points(x, y) = {nan, nan, nan};
      return;
    }
    points(x, y) = K.backproject(float(x), float(y), z);
  }
};

// Normals from an organized point map by central differences:
// n = normalize((P(x+1,y) - P(x-1,y)) x (P(x,y+1) - P(x,y-1))), oriented towards the camera
// (n . P < 0). Border pixels, pixels with an invalid 4-neighbour and degenerate cross products
// get a NaN normal.
struct PointNormals {
  ImageView<const Vec3f> points;
  ImageView<Vec3f> normals;
  T3D_HD void operator()(int x, int y) const {
    const float nan = NAN;
    normals(x, y) = {nan, nan, nan};
    if (x < 1 || y < 1 || x + 1 >= points.width || y + 1 >= points.height) return;
    const Vec3f c = points(x, y), l = points(x - 1, y), r = points(x + 1, y);
    const Vec3f u = points(x, y - 1), d = points(x, y + 1);
    if (!is_finite(c) || !is_finite(l) || !is_finite(r) || !is_finite(u) || !is_finite(d)) return;
    Vec3f n = cross(r - l, d - u);
    const float len = norm(n);
    if (!(len > 0.0f)) return;
    n = n * (1.0f / len);
    if (dot(n, c) > 0.0f) n = n * -1.0f;
    normals(x, y) = n;
  }
};

}  // namespace kernels
}  // namespace t3d
