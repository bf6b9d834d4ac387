#pragma once
// Phong-shaded rendering of an organized point cloud (thesis Fig. 3.7), without a display: the
// depth map's pixels become a triangle mesh (two triangles per 2x2 pixel quad; edges across depth
// jumps are cut), rasterized in software with a z-buffer, per-pixel interpolated normals and the
// Phong lighting model. Quantization bumps show up as shading ripples.
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/image.h"
#include "core/intrinsics.h"

namespace t3d::eval {

struct MeshRenderOptions {
  int width = 0, height = 0;     // output size; 0 = the depth map's size
  cv::Rect zoom;                 // depth-map pixel rectangle that fills the output (empty = all)
  double yaw_deg = 0, pitch_deg = 0;  // view rotation about the cloud's centroid
  double jump_steps = 6;         // cut a mesh edge when its depth difference exceeds
  double jump_min_m = 0.01;      //   max(jump_steps * quantization step, jump_min_m)
  double light[3] = {-0.4, -0.5, -1.0};  // direction towards the light, view space (x right, y down)
  double ambient = 0.12, diffuse = 0.75, specular = 0.35, shininess = 24;
  cv::Vec3b background{40, 40, 40};  // BGR
};

// BGR 8-bit image of `depth` (uint16, `scale` units per metre, 0 = none) seen through `K`.
cv::Mat render_shaded_mesh(const Image<std::uint16_t>& depth, float scale, const Intrinsics& K,
                           const MeshRenderOptions& o = {});

// Side-by-side panels with a caption above each (all resized to the first panel's height).
cv::Mat compose_row(const std::vector<cv::Mat>& panels, const std::vector<std::string>& captions);

}  // namespace t3d::eval
