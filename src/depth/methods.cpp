#include "depth/methods.h"

#include "core/errors.h"
#include "depth/bilateral.h"
#include "depth/msda.h"
#include "depth/rs_filters.h"

namespace t3d::depth {

const std::vector<FilterMethod>& depth_methods() {
  static const std::vector<FilterMethod> methods = [] {
    std::vector<FilterMethod> m;
    m.push_back({"none", "no filtering (raw depth)", {}, true,
                 [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   OptionValues("none", {}, p);
                   return std::make_unique<NoFilter>(d);
                 }});
    m.push_back({"msda", "multi-scale direction-aware filter (thesis ch. 3)", MsdaOptions::specs(),
                 true, [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   return std::make_unique<MsdaFilter>(MsdaOptions::from(p), d);
                 }});
    m.push_back({"bilateral-kinfu", "PCL KinectFusion bilateral, 13x13, 4.5 px, 30 mm",
                 BilateralOptions::specs(6), true,
                 [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   return std::make_unique<BilateralKinfuFilter>(
                       "bilateral-kinfu", BilateralOptions::from("bilateral-kinfu", p, 6), d);
                 }});
    m.push_back({"bilateral-11", "PCL KinectFusion bilateral with an 11x11 window",
                 BilateralOptions::specs(5), true,
                 [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   return std::make_unique<BilateralKinfuFilter>(
                       "bilateral-11", BilateralOptions::from("bilateral-11", p, 5), d);
                 }});
    m.push_back({"rs-spatial", "RealSense-style domain-transform spatial filter (disparity)",
                 RsSpatialOptions::specs(), false,
                 [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   return std::make_unique<RsSpatialFilter>(RsSpatialOptions::from(p), d);
                 }});
    m.push_back({"rs-temporal", "RealSense-style recursive temporal filter (stateful)",
                 RsTemporalOptions::specs(), false,
                 [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
                   return std::make_unique<RsTemporalFilter>(RsTemporalOptions::from(p), d);
                 }});
    return m;
  }();
  return methods;
}

}  // namespace t3d::depth
