#pragma once
// Baselines are reached through the algorithm registries of their areas (filter methods,
// matting methods); this header only names the library's version for result files.
namespace t3d::baselines {
const char* opencv_version();
}
