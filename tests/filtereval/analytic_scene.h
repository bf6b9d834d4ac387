#pragma once
// An analytic RGB-D scene for the evaluation tests: a plane n.X + d = 0 seen by a small pinhole
// camera, with Kinect-v1 depth quantization (disparity in 1/8 px, f b / z), optionally a box in
// front of it (a step edge), exact ground-truth depth and object ids (1 = plane, 2 = box).
#include <cmath>
#include <optional>

#include "core/frame.h"
#include "core/ground_truth.h"
#include "core/sequence_info.h"
#include "io/sequence_reader.h"

namespace t3d::test {

struct AnalyticScene {
  int w = 80, h = 60;
  Intrinsics K{80.f, 80.f, 39.5f, 29.5f};
  // Plane z = z0 + gx * X (a tilt about the vertical axis).
  double z0 = 1.2, gx = 0.5;
  bool box = false;             // a box face at z = 0.8 m over x in [30, 50), y in [20, 40)
  bool quantize = true;
  double baseline = 0.075, subpixel = 8;

  double exact_depth(int x, int y) const {
    if (box && x >= 30 && x < 50 && y >= 20 && y < 40) return 0.8;
    const double a = (x - K.cx) / K.fx;
    return z0 / (1.0 - gx * a);
  }
  int object(int x, int y) const { return box && x >= 30 && x < 50 && y >= 20 && y < 40 ? 2 : 1; }
  // Kinect-like: disparity f b / z rounded to 1/subpixel px, back to depth, then to mm.
  double measured_depth(int x, int y) const {
    const double z = exact_depth(x, y);
    if (!quantize) return z;
    const double fb = K.fx * baseline;
    const double disp = std::round(fb / z * subpixel) / subpixel;
    return fb / disp;
  }
  Frame frame() const {
    Frame f;
    f.color = Image<Rgb8>(w, h, Rgb8{128, 128, 128});
    f.depth = Image<std::uint16_t>(w, h, std::uint16_t(0));
    f.depth_scale = 1000.f;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) f.depth(x, y) = std::uint16_t(std::lround(1000 * measured_depth(x, y)));
    return f;
  }
  GroundTruthFrame ground_truth() const {
    GroundTruthFrame g;
    g.depth = Image<float>(w, h, 0.f);
    g.object_id = Image<std::uint16_t>(w, h, std::uint16_t(0));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        g.depth(x, y) = float(exact_depth(x, y));
        g.object_id(x, y) = std::uint16_t(object(x, y));
      }
    return g;
  }
  SequenceInfo info(int frames) const {
    SequenceInfo i;
    i.width = w;
    i.height = h;
    i.intrinsics = K;
    i.frames = frames;
    i.path = "analytic";
    return i;
  }
};

// In-memory reader of `frames` identical frames of a scene.
class AnalyticReader : public io::SequenceReader {
 public:
  AnalyticReader(AnalyticScene s, int frames) : s_(s), info_(s.info(frames)) {}
  const SequenceInfo& info() const override { return info_; }
  Frame read(int index) override {
    Frame f = s_.frame();
    f.index = index;
    return f;
  }
  std::optional<GroundTruthFrame> ground_truth(int) override { return s_.ground_truth(); }

 private:
  AnalyticScene s_;
  SequenceInfo info_;
};

}  // namespace t3d::test
