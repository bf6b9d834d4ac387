#pragma once
// State handling shared by the frame stages of foreground extraction: a stage remembers the
// resolution and device it last ran at and resets its history (mixtures, buffers) when either
// changes, so no stage pastes this check into its own process().
#include "core/device.h"

namespace t3d::matting {

class FrameStage {
 public:
  virtual ~FrameStage() = default;
  // Forgets all history; the next frame starts afresh.
  void reset() {
    width_ = height_ = -1;
    on_reset();
  }

 protected:
  // Call first in process(): resets when the frame's size or device differs from the last one.
  // Returns true when the stage (re)starts.
  bool bind(int width, int height, Device device) {
    if (width == width_ && height == height_ && device == device_) return false;
    width_ = width;
    height_ = height;
    device_ = device;
    on_reset();
    return true;
  }
  virtual void on_reset() = 0;
  int width_ = -1, height_ = -1;
  Device device_ = Device::CPU;
};

}  // namespace t3d::matting
