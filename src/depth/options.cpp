#include "depth/options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"

namespace t3d::depth {

void add_param(ParamMap& params, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
    throw UsageError("--param '" + kv + "': expected key=value");
  const std::string key = kv.substr(0, eq);
  if (params.count(key)) throw UsageError("--param " + key + " given twice");
  params[key] = kv.substr(eq + 1);
}

ParamMap parse_params(const std::vector<std::string>& kvs) {
  ParamMap p;
  for (const auto& kv : kvs) add_param(p, kv);
  return p;
}

OptionValues::OptionValues(const std::string& method, const std::vector<OptionSpec>& specs,
                           const ParamMap& params, const std::vector<std::string>& extra_keys) {
  for (const auto& s : specs) values_[s.name] = s.default_value;
  for (const auto& [key, text] : params) {
    bool extra = false;
    for (const auto& e : extra_keys) extra = extra || e == key;
    if (extra) continue;
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      for (const auto& e : extra_keys) known += (known.empty() ? "" : ", ") + e;
      throw UsageError("method " + method + ": unknown parameter '" + key + "' (known: " +
                       (known.empty() ? "none" : known) + ")");
    }
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      throw UsageError("method " + method + ": parameter " + key + "='" + text +
                       "' is not a number");
    if (v < spec->min || v > spec->max) {
      std::ostringstream msg;
      msg << "method " << method << ": parameter " << key << "=" << text << " outside its range ["
          << spec->min << ", " << spec->max << "]";
      throw UsageError(msg.str());
    }
    if (spec->integer && v != std::floor(v))
      throw UsageError("method " + method + ": parameter " + key + " must be a whole number");
    values_[key] = v;
  }
}

double OptionValues::operator[](const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("OptionValues: no option " + name);
  return it->second;
}

std::string describe_options(const std::vector<OptionSpec>& specs) {
  std::ostringstream out;
  for (const auto& s : specs)
    out << "  " << s.name << " (default " << s.default_value << ", range [" << s.min << ", "
        << s.max << "]): " << s.description << "\n";
  return out.str();
}

}  // namespace t3d::depth
