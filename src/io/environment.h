#pragma once
// The environment stored with every result file: build configuration, CPU, GPU, time.
#include <nlohmann/json.hpp>

namespace t3d::io {

nlohmann::json environment_json();

}  // namespace t3d::io
