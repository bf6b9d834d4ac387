#pragma once
// Depth-filter baselines on OpenCV (CPU only): colour-guided joint bilateral and guided filters
// (cv::ximgproc) and cv::rgbd::DepthCleaner. Holes stay holes: the guided filters run on depth
// and on the validity mask and divide, so missing pixels never pull the result towards 0.
#include <vector>

#include "depth/methods.h"

namespace t3d::baselines {

std::vector<depth::FilterMethod> opencv_filter_methods();

}  // namespace t3d::baselines
