#pragma once
// Method specs "name:key=value:key=value" (':' separates the options, since ',' separates the
// methods of --methods). Shared by the temporal and closed-form option parsers.
#include <functional>
#include <string>

namespace t3d {

// One option of a spec. number() and whole() throw a UsageError naming the spec unless the
// value is a number (whole: a whole number; 8.5 is an error, not 8).
struct MethodOption {
  std::string spec, key, text;
  double number() const;
  int whole() const;
};

// Calls `set` for each key=value after `name` in `spec`. UsageError (naming the spec) where the
// spec is not `name` or `name:...` or an option is not key=value; `set` throws its own
// UsageError for unknown keys.
void for_each_method_option(const std::string& spec, const std::string& name,
                            const std::function<void(const MethodOption&)>& set);

}  // namespace t3d
