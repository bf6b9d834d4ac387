#include "core/device.h"

#include "core/errors.h"

#ifdef TELE3D_WITH_CUDA
#include "core/cuda_check.h"
#endif

namespace t3d {

std::string to_string(Device d) { return d == Device::CPU ? "cpu" : "cuda"; }

Device device_from_string(const std::string& name) {
  if (name == "cpu") return Device::CPU;
  if (name == "cuda" || name == "gpu") return Device::CUDA;
  throw UsageError("unknown backend '" + name + "' (expected cpu or cuda)");
}

bool built_with_cuda() {
#ifdef TELE3D_WITH_CUDA
  return true;
#else
  return false;
#endif
}

bool cuda_available() {
#ifdef TELE3D_WITH_CUDA
  static const bool available = [] {
    int n = 0;
    return cudaGetDeviceCount(&n) == cudaSuccess && n > 0;
  }();
  return available;
#else
  return false;
#endif
}

std::string cuda_device_name() {
#ifdef TELE3D_WITH_CUDA
  if (!cuda_available()) return "";
  cudaDeviceProp prop{};
  int dev = 0;
  if (cudaGetDevice(&dev) != cudaSuccess || cudaGetDeviceProperties(&prop, dev) != cudaSuccess)
    return "";
  return prop.name;
#else
  return "";
#endif
}

std::vector<Device> available_devices() {
  std::vector<Device> out{Device::CPU};
  if (cuda_available()) out.push_back(Device::CUDA);
  return out;
}

void require_device(Device d) {
  if (d == Device::CPU) return;
  if (!built_with_cuda())
    throw BackendUnavailableError("the CUDA backend was requested but tele3d was built without CUDA");
  if (!cuda_available()) throw BackendUnavailableError("the CUDA backend was requested but no GPU is present");
}

void synchronize(Device d) {
#ifdef TELE3D_WITH_CUDA
  if (d == Device::CUDA) T3D_CUDA_CHECK(cudaDeviceSynchronize());
#else
  (void)d;
#endif
}

}  // namespace t3d
