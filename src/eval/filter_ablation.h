#pragma once
// msda ablation table: filter variants (method aliases "msda:k=v", see baselines::make_filter)
// evaluated on sequences, as a Markdown table of RMSE (ratio to bilateral-kinfu) and edge RMSE.
// Used by `tele3d eval ablation` and `tele3d reproduce filter` (ablation.md).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace t3d::eval {

// The ablation variants of issue 4: the default and each part switched off.
const std::vector<std::string>& default_ablation_variants();

// Throws UsageError unless `name` is a known method or a valid alias "method:k=v[:k=v]".
void check_method_name(const std::string& name);

// rows: (sequence label, evaluate_filters() result whose methods include the variants).
// Cell: rmse_mm, "(ratio to bilateral-kinfu)" where that was evaluated, "; edge E, fly F%" where
// the edge-band RMSE and the flying-pixel fraction apply; last row: mean ratio per variant.
std::string ablation_markdown(const std::vector<std::pair<std::string, nlohmann::json>>& rows,
                              const std::vector<std::string>& variants);

}  // namespace t3d::eval
