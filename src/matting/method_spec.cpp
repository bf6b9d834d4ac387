#include "matting/method_spec.h"

#include <cmath>
#include <stdexcept>

#include "core/errors.h"

namespace t3d {

double MethodOption::number() const {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("matting method '" + spec + "': '" + text + "' is not a number");
}

int MethodOption::whole() const {
  const double v = number();
  if (!(v == std::floor(v) && std::abs(v) < 1e9))
    throw UsageError("matting method '" + spec + "': " + key + " must be a whole number, got '" + text + "'");
  return int(v);
}

void for_each_method_option(const std::string& spec, const std::string& name,
                            const std::function<void(const MethodOption&)>& set) {
  if (spec != name && spec.rfind(name + ":", 0) != 0)
    throw UsageError("matting method '" + spec + "': expected " + name + " or " + name + ":key=value:...");
  std::size_t pos = spec.find(':');
  while (pos != std::string::npos) {
    const std::size_t next = spec.find(':', pos + 1);
    const std::string kv = spec.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) throw UsageError("matting method '" + spec + "': expected key=value, got '" + kv + "'");
    set(MethodOption{spec, kv.substr(0, eq), kv.substr(eq + 1)});
    pos = next;
  }
}

}  // namespace t3d
