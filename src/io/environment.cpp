#include "io/environment.h"

#include <ctime>

#include "core/build_info.h"
#include "core/device.h"

namespace t3d::io {

nlohmann::json environment_json() {
  const BuildInfo b = build_info();
  char when[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"version", b.version},
          {"commit", b.commit},
          {"build_type", b.build_type},
          {"cuda_built", b.cuda},
          {"cuda_architectures", b.cuda_architectures},
          {"cxx_compiler", b.cxx_compiler},
          {"cpu", cpu_model_name()},
          {"cpu_threads", hardware_threads()},
          {"gpu", cuda_device_name()},
          {"time_utc", when}};
}

}  // namespace t3d::io
