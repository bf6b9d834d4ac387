#pragma once
// Checked CUDA runtime calls: a failure throws DeviceError naming the call, file and line.
#include <cuda_runtime_api.h>

#include <string>

#include "core/errors.h"

namespace t3d {

inline void cuda_check(cudaError_t err, const char* what, const char* file, int line) {
  if (err != cudaSuccess)
    throw DeviceError(std::string("CUDA error in ") + what + " at " + file + ":" +
                      std::to_string(line) + ": " + cudaGetErrorString(err));
}

}  // namespace t3d

#define T3D_CUDA_CHECK(call) ::t3d::cuda_check((call), #call, __FILE__, __LINE__)
