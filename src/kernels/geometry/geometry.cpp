#include "kernels/geometry/geometry.h"

#include <stdexcept>

#include "core/dispatch.h"

namespace t3d {

void depth_to_metres(ImageView<const std::uint16_t> in, ImageView<float> out, float scale,
                     Device device) {
  require_same_size(in, out, "depth_to_metres");
  if (!(scale > 0)) throw std::invalid_argument("depth_to_metres: scale must be positive");
  T3D_DISPATCH(device, depth_to_metres, in, out, scale);
}

void backproject(ImageView<const float> depth, const Intrinsics& K, ImageView<Vec3f> points,
                 Device device) {
  require_same_size(depth, points, "backproject");
  T3D_DISPATCH(device, backproject, depth, K, points);
}

void point_normals(ImageView<const Vec3f> points, ImageView<Vec3f> normals, Device device) {
  require_same_size(points, normals, "point_normals");
  T3D_DISPATCH(device, point_normals, points, normals);
}

Image<float> depth_to_metres(const Image<std::uint16_t>& in, float scale) {
  Image<float> out(in.width(), in.height(), in.device());
  depth_to_metres(in.view(), out.view(), scale, in.device());
  return out;
}

Image<Vec3f> backproject(const Image<float>& depth_m, const Intrinsics& K) {
  Image<Vec3f> out(depth_m.width(), depth_m.height(), depth_m.device());
  backproject(depth_m.view(), K, out.view(), depth_m.device());
  return out;
}

Image<Vec3f> point_normals(const Image<Vec3f>& points) {
  Image<Vec3f> out(points.width(), points.height(), points.device());
  point_normals(points.view(), out.view(), points.device());
  return out;
}

}  // namespace t3d
