#pragma once
// Where a buffer lives and where a kernel runs.
#include <string>
#include <vector>

namespace t3d {

enum class Device { CPU, CUDA };

std::string to_string(Device d);
Device device_from_string(const std::string& name);  // "cpu" | "cuda"; throws UsageError

bool built_with_cuda();          // compiled with the CUDA backend
bool cuda_available();           // built with CUDA and a usable GPU is present
std::string cuda_device_name();  // "" when none
std::vector<Device> available_devices();  // CPU first, then CUDA when available

// Throws DeviceError("... built without CUDA") when d is CUDA and the backend is absent.
void require_device(Device d);

// Block until all device work is done (no-op on CPU).
void synchronize(Device d);

}  // namespace t3d
