#pragma once
// Regions of a frame for the filter evaluation: ROI polygons or masks, the ground-truth object,
// or the k-th largest plane of the raw depth found automatically.
#include <cstdint>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/ground_truth.h"
#include "core/intrinsics.h"

namespace t3d::eval {

// Ground-truth object region: pixels of object `id`; id 0 = the most frequent id among
// `candidates` (any non-zero id when empty). Eroded by `erode_px` (Chebyshev) so that pixels near
// the object's silhouette, where the sensor mixes foreground and background, are left out.
Image<std::uint8_t> object_region(const GroundTruthFrame& gt, int id = 0,
                                  const std::vector<int>& candidates = {}, int erode_px = 0);

// The `rank`-th largest plane of `depth` (sequential RANSAC on a subsample, each plane's inliers
// removed before the next), as the largest 8-connected component of its inlier pixels with holes
// closed (so missing measurements inside the plane count against valid_fraction). Inlier band at
// a pixel: max(steps * quantization step(z), 4 mm). Empty (all zero) when no plane is found.
Image<std::uint8_t> plane_region(const Image<std::uint16_t>& depth, float scale, const Intrinsics& K,
                                 int rank, double steps);

}  // namespace t3d::eval
