#pragma once
// THE entry point to every depth-filter method (tools, `tele3d eval filter`, `reproduce filter`).
//
//   for (const auto& name : t3d::baselines::filter_method_names()) {
//     auto f = t3d::baselines::make_filter(name, params, Device::CUDA);  // UsageError if bad
//     f->set_debug(true);                        // msda: keep scale map, labels, eigenvectors
//     f->reset();                                // new sequence (temporal filters)
//     f->process(frame_in, frame_out);           // uint16 depth in and out, same depth_scale
//     if (auto* maps = f->debug_maps()) ...      // maps->scale, maps->labels, maps->e1 (CPU)
//   }
//
// Methods: none, msda, bilateral-kinfu, bilateral-11, rs-spatial, rs-temporal (src/depth, no
// OpenCV) and joint-bilateral, guided, depth-cleaner (OpenCV, CPU only, here). A method without
// a CUDA backend asked for CUDA runs on the CPU; f->device() tells where it ran.
#include <memory>
#include <string>
#include <vector>

#include "core/device.h"
#include "depth/depth_filter.h"
#include "depth/methods.h"
#include "depth/options.h"

namespace t3d::baselines {

using depth::DebugMaps;
using depth::DepthFilter;
using depth::ParamMap;

// All method names in a stable order (msda first after none, then the baselines).
std::vector<std::string> filter_method_names();
// Name, description, options (default, range, description) and backends of one method.
// Throws UsageError for an unknown name (listing the known ones).
const depth::FilterMethod& filter_method(const std::string& name);
// A new filter; UsageError (exit code 2) for an unknown method or a bad or unknown parameter.
// `name` may carry parameters as an alias, "method:k=v:k=v" (e.g. "msda:direction=0:multiscale=0",
// for ablations in a --methods list); `params` override the alias' values.
std::unique_ptr<DepthFilter> make_filter(const std::string& name, const ParamMap& params,
                                         Device backend);
// Split "method:k=v:k=v" into the method name and its parameters (UsageError if malformed).
std::string split_method_alias(const std::string& name, ParamMap* params);

}  // namespace t3d::baselines
