#pragma once
// Backend dispatch for the one-kernel-two-backends pattern. A kernel `name` has
// `cpu::name(...)` (in name_cpu.cpp) and, in CUDA builds, `cuda::name(...)` (in name_cuda.cu);
// T3D_DISPATCH(device, name, args...) checks the device and calls the matching one, throwing
// DeviceError ("built without CUDA") where that backend is absent.
#include <stdexcept>
#include <string>

#include "core/device.h"

namespace t3d {
// Dispatchers check that the views they pass to a kernel cover the same grid.
template <class A, class B>
void require_same_size(const A& a, const B& b, const char* what) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(what) + ": image sizes differ");
}
}  // namespace t3d

#ifdef TELE3D_WITH_CUDA
#define T3D_DISPATCH(device, name, ...)          \
  do {                                           \
    ::t3d::require_device(device);               \
    if ((device) == ::t3d::Device::CPU)          \
      cpu::name(__VA_ARGS__);                    \
    else                                         \
      cuda::name(__VA_ARGS__);                   \
  } while (0)
#else
#define T3D_DISPATCH(device, name, ...) \
  do {                                  \
    ::t3d::require_device(device);      \
    cpu::name(__VA_ARGS__);             \
  } while (0)
#endif
