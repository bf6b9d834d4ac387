#pragma once
// Parameterises a kernel test over the devices: every TEST_P of a suite derived from DeviceTest
// runs once on the CPU and once on CUDA; the CUDA case skips where no GPU is present (as in CI).
//   class MyKernel : public t3d::test::DeviceTest {};
//   TEST_P(MyKernel, Matches) { auto d = device(); ... }
//   T3D_INSTANTIATE_DEVICE_TEST(MyKernel);
#include <gtest/gtest.h>

#include "core/device.h"
#include "core/image.h"

namespace t3d::test {

class DeviceTest : public ::testing::TestWithParam<Device> {
 protected:
  void SetUp() override {
    if (GetParam() == Device::CUDA && !cuda_available())
      GTEST_SKIP() << (built_with_cuda() ? "no CUDA device present" : "built without CUDA");
  }
  Device device() const { return GetParam(); }
  // A copy of a CPU image on the test's device, and back.
  template <class T>
  Image<T> on_device(const Image<T>& host) const { return host.to(device()); }
};

inline std::string device_param_name(const ::testing::TestParamInfo<Device>& info) {
  return to_string(info.param);
}

}  // namespace t3d::test

#define T3D_INSTANTIATE_DEVICE_TEST(Suite)                                              \
  INSTANTIATE_TEST_SUITE_P(Devices, Suite,                                              \
                           ::testing::Values(::t3d::Device::CPU, ::t3d::Device::CUDA), \
                           ::t3d::test::device_param_name)
