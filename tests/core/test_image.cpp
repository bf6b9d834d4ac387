// Image<T> ownership, copies between devices and the device helpers.
#include <gtest/gtest.h>

#include "core/device.h"
#include "core/errors.h"
#include "core/image.h"
#include "core/intrinsics.h"
#include "core/memory.h"
#include "device_test.h"

using namespace t3d;

class ImageOnDevice : public test::DeviceTest {};

TEST_P(ImageOnDevice, RoundTripPreservesEveryByte) {
  Image<std::uint16_t> host(33, 17, Device::CPU);
  for (std::size_t i = 0; i < host.size(); ++i) host.data()[i] = std::uint16_t(i * 7919u);
  const auto back = host.to(device()).to(Device::CPU);
  ASSERT_EQ(back.width(), 33);
  ASSERT_EQ(back.height(), 17);
  for (std::size_t i = 0; i < host.size(); ++i) ASSERT_EQ(back.data()[i], host.data()[i]);
}

TEST_P(ImageOnDevice, FillAndZero) {
  Image<float> img(8, 5, device());
  img.fill(2.5f);
  auto h = img.to(Device::CPU);
  for (std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(h.data()[i], 2.5f);
  img.set_zero();
  h = img.to(Device::CPU);
  for (std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(h.data()[i], 0.f);
}

// The reused host buffer (page-locked where CUDA runs) receives a device image byte for byte
// while it grows, and keeps its memory when asked for less.
TEST_P(ImageOnDevice, PinnedHostBufferReceivesDownloadsAsItGrows) {
  PinnedHostBuffer buf;
  void* first = nullptr;
  for (int w : {40, 16, 300}) {
    Image<std::uint16_t> host(w, 9, Device::CPU);
    for (std::size_t i = 0; i < host.size(); ++i) host.data()[i] = std::uint16_t(i * 40503u + w);
    const Image<std::uint16_t> dev = host.to(device());
    auto* p = static_cast<std::uint16_t*>(buf.reserve(host.size() * sizeof(std::uint16_t)));
    if (w == 40) first = p;
    if (w == 16) {
      EXPECT_EQ(p, first);  // smaller: same memory
    }
    device_memcpy_2d(p, std::size_t(w) * sizeof(std::uint16_t), Device::CPU, dev.cview().data,
                     std::size_t(dev.cview().stride) * sizeof(std::uint16_t), device(), std::size_t(w) * sizeof(std::uint16_t), 9);
    for (std::size_t i = 0; i < host.size(); ++i) ASSERT_EQ(p[i], host.data()[i]) << "w " << w << " i " << i;
  }
}

T3D_INSTANTIATE_DEVICE_TEST(ImageOnDevice);

TEST(Image, MoveLeavesSourceEmpty) {
  Image<int> a(4, 4, 1);
  Image<int> b = std::move(a);
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(b.size(), 16u);
  EXPECT_EQ(b(3, 3), 1);
}

TEST(Device, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(device_from_string("cpu"), Device::CPU);
  EXPECT_EQ(device_from_string("cuda"), Device::CUDA);
  EXPECT_THROW(device_from_string("opencl"), UsageError);
}

TEST(Device, CudaWithoutBackendIsAClearError) {
  if (cuda_available()) GTEST_SKIP() << "a GPU is present";
  try {
    Image<float> img(4, 4, Device::CUDA);
    FAIL() << "allocation on an absent backend must throw";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("CUDA"), std::string::npos);
  }
}

TEST(Intrinsics, ValidateRejectsNonPositiveAndNaN) {
  EXPECT_NO_THROW((Intrinsics{525, 525, 319.5, 239.5}.validate("x")));
  EXPECT_THROW((Intrinsics{0, 525, 319.5, 239.5}.validate("x")), InputError);
  EXPECT_THROW((Intrinsics{525, -1, 319.5, 239.5}.validate("x")), InputError);
  EXPECT_THROW((Intrinsics{525, 525, NAN, 239.5}.validate("seq.json")), InputError);
}
