#pragma once
// Geometry kernels on either backend; the device is where all views' memory lives.
#include <cstdint>

#include "core/device.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/vec.h"

namespace t3d {

void depth_to_metres(ImageView<const std::uint16_t> in, ImageView<float> out, float scale,
                     Device device);
void backproject(ImageView<const float> depth_m, const Intrinsics& K, ImageView<Vec3f> points,
                 Device device);
void point_normals(ImageView<const Vec3f> points, ImageView<Vec3f> normals, Device device);

// Convenience wrappers allocating the output on the input's device.
Image<float> depth_to_metres(const Image<std::uint16_t>& in, float scale);
Image<Vec3f> backproject(const Image<float>& depth_m, const Intrinsics& K);
Image<Vec3f> point_normals(const Image<Vec3f>& points);

namespace cpu {
void depth_to_metres(ImageView<const std::uint16_t>, ImageView<float>, float);
void backproject(ImageView<const float>, const Intrinsics&, ImageView<Vec3f>);
void point_normals(ImageView<const Vec3f>, ImageView<Vec3f>);
}  // namespace cpu
namespace cuda {
void depth_to_metres(ImageView<const std::uint16_t>, ImageView<float>, float);
void backproject(ImageView<const float>, const Intrinsics&, ImageView<Vec3f>);
void point_normals(ImageView<const Vec3f>, ImageView<Vec3f>);
}  // namespace cuda

}  // namespace t3d
