#pragma once
// What a sequence is: the fields of sequence.json (DESIGN.md) plus where it came from.
#include <string>

#include "core/intrinsics.h"

namespace t3d {

struct SequenceInfo {
  std::string format = "tele3d";  // reader that produced it: tele3d, tum, nyu, sun, pcl, pairs
  std::string path;               // the path it was opened from
  int width = 0, height = 0;
  double fps = 30.0;
  float depth_scale = 1000.f;  // units per metre in the decoded uint16 depth
  Intrinsics intrinsics;
  int frames = 0;
  int background_frames = 0;  // leading frames without foreground (matting), 0 if unknown
  std::string sensor;         // free text, e.g. "kinect-v1-sim"
  // Kinect-v1 structured-light geometry used to derive quantization steps and shadow widths.
  float baseline_m = 0.075f;
  float disparity_subpixel = 8.f;  // disparity quantized to 1/8 pixel
};

}  // namespace t3d
