#pragma once
// Options of a filter stage, as librealsense's processing blocks register theirs: every option
// has a name, a default (the thesis' value where it gives one), a range and a one-line description.
// User values arrive as `--param k=v` strings (ParamMap) and are checked here: an unknown name,
// a non-number or a value outside the range throws UsageError (exit code 2).
#include <map>
#include <string>
#include <vector>

namespace t3d::depth {

using ParamMap = std::map<std::string, std::string>;

struct OptionSpec {
  std::string name;
  double default_value;
  double min, max;  // inclusive range
  std::string description;
  bool integer = false;  // must be a whole number
};

// Parses "k=v" into `params` (UsageError on a malformed pair or a repeated key).
void add_param(ParamMap& params, const std::string& key_equals_value);
ParamMap parse_params(const std::vector<std::string>& key_equals_values);

// The checked values of a set of options: defaults overridden by `params`.
class OptionValues {
 public:
  // `method` names the filter in error messages. Throws UsageError for unknown keys or bad values.
  // Keys listed in `extra_keys` (non-numeric options such as lists) are accepted and left alone.
  OptionValues(const std::string& method, const std::vector<OptionSpec>& specs,
               const ParamMap& params, const std::vector<std::string>& extra_keys = {});
  double operator[](const std::string& name) const;  // throws std::logic_error if not a spec
  int integer(const std::string& name) const { return int((*this)[name]); }

 private:
  std::map<std::string, double> values_;
};

// "name (default, range): description" lines for --help texts and README tables.
std::string describe_options(const std::vector<OptionSpec>& specs);

}  // namespace t3d::depth
