#include "eval/filter_ablation.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "baselines/filter_methods.h"
#include "core/errors.h"
#include "eval/filter_eval.h"

namespace t3d::eval {

const std::vector<std::string>& default_ablation_variants() {
  // slope=0 with and without direction=0: direction-awareness measured both next to the
  // plane-slope term and in the thesis' literal range kernel (src/depth/README.md).
  static const std::vector<std::string> v = {"bilateral-kinfu",  "msda",
                                             "msda:direction=0", "msda:multiscale=0",
                                             "msda:slope=0",     "msda:slope=0:direction=0"};
  return v;
}

void check_method_name(const std::string& name) {
  depth::ParamMap p;
  const std::string base = baselines::split_method_alias(name, &p);  // UsageError if malformed
  const auto known = available_methods();
  if (std::find(known.begin(), known.end(), base) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw UsageError("unknown method '" + base + "' (known: " + list + ")");
  }
  if (base == "none") {
    if (!p.empty()) throw UsageError("method 'none' takes no parameters ('" + name + "')");
    return;
  }
  baselines::make_filter(name, {}, Device::CPU);  // UsageError for a bad parameter
}

namespace {
std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}
bool number(const nlohmann::json& m, const char* key) {
  return m.is_object() && m.contains(key) && m[key].is_number();
}
}  // namespace

std::string ablation_markdown(const std::vector<std::pair<std::string, nlohmann::json>>& rows,
                              const std::vector<std::string>& variants) {
  std::ostringstream md;
  md << "| sequence |";
  for (const auto& v : variants) md << " " << v << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) md << "---|";
  md << "\n";
  std::vector<double> ratio_sum(variants.size(), 0.0);
  std::vector<int> ratio_n(variants.size(), 0);
  for (const auto& [label, r] : rows) {
    const nlohmann::json none = nlohmann::json::object();
    const auto& ms = r.contains("methods") ? r["methods"] : none;
    const auto& bil = ms.contains("bilateral-kinfu") ? ms["bilateral-kinfu"] : none;
    md << "| " << label << " |";
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const auto& m = ms.contains(variants[i]) ? ms[variants[i]] : none;
      md << " " << (number(m, "rmse_mm") ? fixed(m["rmse_mm"].get<double>(), 2) : "-");
      if (number(bil, "rmse_mm") && number(m, "rmse_mm") && variants[i] != "bilateral-kinfu") {
        const double q = m["rmse_mm"].get<double>() / bil["rmse_mm"].get<double>();
        md << " (" << fixed(q, 3) << ")";
        ratio_sum[i] += q;
        ++ratio_n[i];
      }
      if (number(m, "edge_rmse_mm")) md << "; edge " << fixed(m["edge_rmse_mm"].get<double>(), 1);
      if (number(m, "flying_fraction"))
        md << ", fly " << fixed(100.0 * m["flying_fraction"].get<double>(), 2) << "%";
      md << " |";
    }
    md << "\n";
  }
  md << "| **mean ratio to bilateral-kinfu** |";
  for (std::size_t i = 0; i < variants.size(); ++i)
    md << (ratio_n[i] ? " **" + fixed(ratio_sum[i] / ratio_n[i], 3) + "** |" : " - |");
  md << "\n";
  return md.str();
}

}  // namespace t3d::eval
