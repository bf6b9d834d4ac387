#pragma once
// The build configuration (version, commit, CUDA on/off, architectures) and the run
// environment (CPU, GPU), stored with every result file.
#include <string>

namespace t3d {

struct BuildInfo {
  std::string version, commit, build_type, cuda_architectures, cxx_compiler, cuda_compiler;
  bool cuda = false;
};
BuildInfo build_info();
std::string build_summary();  // one line for --version
std::string cpu_model_name();  // from /proc/cpuinfo, "" when unknown
int hardware_threads();

}  // namespace t3d
