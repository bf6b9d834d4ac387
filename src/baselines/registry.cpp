#include "baselines/registry.h"

#include <opencv2/core/version.hpp>

namespace t3d::baselines {
const char* opencv_version() { return CV_VERSION; }
}  // namespace t3d::baselines
