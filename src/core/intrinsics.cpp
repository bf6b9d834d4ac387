#include "core/intrinsics.h"

#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace t3d {

void Intrinsics::validate(const std::string& source) const {
  const bool finite = std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy);
  if (!finite || fx <= 0 || fy <= 0) {
    std::ostringstream s;
    s << "invalid intrinsics (fx=" << fx << ", fy=" << fy << ", cx=" << cx << ", cy=" << cy
      << "): focal lengths must be positive and all values finite";
    throw InputError(source, s.str());
  }
}

}  // namespace t3d
