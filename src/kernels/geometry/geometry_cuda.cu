#include "core/parallel_for_cuda.cuh"
#include "kernels/geometry/geometry.h"
#include "kernels/geometry/geometry_impl.h"

namespace t3d {
namespace cuda {

void depth_to_metres(ImageView<const std::uint16_t> in, ImageView<float> out, float scale) {
  parallel_for_2d_cuda(out.width, out.height, kernels::DepthToMetres{in, out, scale});
}
void backproject(ImageView<const float> depth, const Intrinsics& K, ImageView<Vec3f> points) {
  parallel_for_2d_cuda(points.width, points.height, kernels::BackProject{depth, points, K});
}
void point_normals(ImageView<const Vec3f> points, ImageView<Vec3f> normals) {
  parallel_for_2d_cuda(normals.width, normals.height, kernels::PointNormals{points, normals});
}

}  // namespace cuda
}  // namespace t3d
