// The msda ablation table (eval/filter_ablation.h): cells and mean ratios against values worked
// out by hand from a small made-up evaluation result.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "eval/filter_ablation.h"

using nlohmann::json;

TEST(AblationTable, CellsRatiosEdgeAndFlyingPixels) {
  const json wall = {{"methods",
                      {{"bilateral-kinfu", {{"rmse_mm", 2.0}, {"edge_rmse_mm", nullptr}}},
                       {"msda", {{"rmse_mm", 1.0}}},
                       {"msda:direction=0", {{"rmse_mm", 1.5}}}}}};
  const json room = {{"methods",
                      {{"bilateral-kinfu",
                        {{"rmse_mm", 4.0}, {"edge_rmse_mm", 30.0}, {"flying_fraction", 0.1}}},
                       {"msda", {{"rmse_mm", 3.0}, {"edge_rmse_mm", 20.5}, {"flying_fraction", 0.0125}}},
                       {"msda:direction=0", {{"rmse_mm", nullptr}}}}}};
  const std::string md = t3d::eval::ablation_markdown(
      {{"wall", wall}, {"room", room}}, {"bilateral-kinfu", "msda", "msda:direction=0"});
  EXPECT_NE(md.find("| wall | 2.00 | 1.00 (0.500) | 1.50 (0.750) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| room | 4.00; edge 30.0, fly 10.00% | 3.00 (0.750); edge 20.5"), std::string::npos) << md;
  EXPECT_NE(md.find(", fly 1.25% | - |"), std::string::npos) << md;
  // mean ratios: msda (0.5 + 0.75) / 2, direction=0 only the wall (room has no RMSE)
  EXPECT_NE(md.find("| **mean ratio to bilateral-kinfu** | - | **0.625** | **0.750** |"),
            std::string::npos) << md;
}

TEST(AblationTable, DefaultVariantsMeasureDirectionWithAndWithoutSlope) {
  const auto& v = t3d::eval::default_ablation_variants();
  for (const char* name : {"bilateral-kinfu", "msda", "msda:direction=0", "msda:multiscale=0",
                           "msda:slope=0", "msda:slope=0:direction=0"}) {
    EXPECT_NE(std::find(v.begin(), v.end(), name), v.end()) << name;
    t3d::eval::check_method_name(name);  // throws if the alias were malformed
  }
}
