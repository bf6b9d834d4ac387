#include "core/parallel_for_cpu.h"
#include "kernels/geometry/geometry.h"
#include "kernels/geometry/geometry_impl.h"

namespace t3d {
namespace cpu {

void depth_to_metres(ImageView<const std::uint16_t> in, ImageView<float> out, float scale) {
  parallel_for_2d_cpu(out.width, out.height, kernels::DepthToMetres{in, out, scale});
}
void backproject(ImageView<const float> depth, const Intrinsics& K, ImageView<Vec3f> points) {
  parallel_for_2d_cpu(points.width, points.height, kernels::BackProject{depth, points, K});
}
void point_normals(ImageView<const Vec3f> points, ImageView<Vec3f> normals) {
  parallel_for_2d_cpu(normals.width, normals.height, kernels::PointNormals{points, normals});
}

}  // namespace cpu
}  // namespace t3d
