#include "core/build_info.h"

#include <fstream>
#include <thread>

#include "core/build_commit_generated.h"
#include "core/build_info_generated.h"
#include "core/device.h"

namespace t3d {

BuildInfo build_info() {
  BuildInfo b;
  b.version = TELE3D_VERSION;
  b.commit = TELE3D_GIT_COMMIT;
  b.build_type = TELE3D_BUILD_TYPE;
  b.cuda = built_with_cuda();
  b.cuda_architectures = b.cuda ? TELE3D_CUDA_ARCHITECTURES : "";
  b.cxx_compiler = TELE3D_CXX_COMPILER;
  b.cuda_compiler = b.cuda ? TELE3D_CUDA_COMPILER : "";
  return b;
}

std::string build_summary() {
  const BuildInfo b = build_info();
  std::string s = "tele3d " + b.version + " (commit " + b.commit + ", " + b.build_type + ", CUDA ";
  s += b.cuda ? "on, architectures " + b.cuda_architectures + ", nvcc " + b.cuda_compiler : "off";
  s += ", " + b.cxx_compiler + ")";
  return s;
}

std::string cpu_model_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "";
}

int hardware_threads() { return int(std::thread::hardware_concurrency()); }

}  // namespace t3d
