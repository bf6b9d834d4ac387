#pragma once
// Backend dispatch for the one-kernel-two-backends pattern. A kernel `name` has
// `cpu::name(...)` (in name_cpu.cpp) and, in CUDA builds, `cuda::name(...)` (in name_cuda.cu);
// T3D_DISPATCH(device, name, args...) checks the device and calls the matching one, throwing
// DeviceError ("built without CUDA") where that backend is absent.
#include "core/device.h"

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
