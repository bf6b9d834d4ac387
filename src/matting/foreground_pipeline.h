#pragma once
// Foreground extraction stages 1-3 (thesis Fig. 4.1): preprocessing (hole-filled depth),
// background modelling/subtraction (colour and depth masks), trimap generation. Frames go in
// one at a time; because hole filling looks at frame t+1, the result of frame t comes out when
// frame t+1 is pushed (one frame of latency), and flush() gives the last frame's.
#include <array>
#include <cstdint>
#include <optional>

#include "core/frame.h"
#include "core/image.h"
#include "core/sequence_info.h"
#include "matting/background_model.h"
#include "matting/preprocess.h"
#include "matting/trimap.h"

namespace t3d::matting {

struct ForegroundOptions {
  BackgroundModelOptions background;
  PreprocessOptions preprocess;
  TrimapOptions trimap;
  int background_frames = -1;  // [-1, inf) background-only leading frames; -1: the sequence's
  Device device = Device::CPU;  // where the stages run (frames are uploaded there)
  bool time_stages = false;     // synchronise after each stage and accumulate its time
  bool keep_color = false;      // the result holds the frame's colour too (a device-side copy)
  // The result holds stage 1's clean-plate likeness (BackgroundModel::plate_likeness), for
  // temporal matting's plate prior; set by the callers whose matting uses it.
  bool plate_likeness = false;
  // Compute the adaptive fusion's evidence maps (colour deviation, chroma) whatever `trimap.fusion`
  // says: `eval masks` runs the other fusion modes on one pipeline's result, and an adaptive mode
  // listed after a plain one needs them too.
  bool adaptive_evidence = false;
};

// Everything of one frame, on the pipeline's device.
struct ForegroundResult {
  int index = 0;                  // frame index in the sequence
  bool background_frame = false;  // one of the background-learning frames
  Image<std::uint8_t> mask_color, mask_depth, mask, trimap;  // 0/255; trimap 0/128/255
  Image<std::uint8_t> mask_ahead;  // 0/255 depth ahead of the background; empty without the colour rescue
  Image<std::uint8_t> color_deviation;  // levels from the colour model; empty without the detail band
  Image<std::uint16_t> depth_filled;                          // raw units, NMD filled
  Image<std::uint8_t> nmd_class;                              // NmdClass per pixel
  Image<std::uint8_t> plate_likeness;  // 0-255, with ForegroundOptions::plate_likeness (else empty)
  Image<std::uint8_t> chroma;  // 0/255 chromatic foreground, for the adaptive fusion's silhouette grow (else empty)
  Image<Rgb8> color;  // the input colour, with ForegroundOptions::keep_color (else empty)
  ForegroundResult to(Device d) const;
};

// Accumulated stage times in milliseconds (with time_stages).
struct StageTimes {
  double upload = 0, preprocess = 0, background = 0, trimap = 0;
  int frames = 0;
};

class ForegroundPipeline {
 public:
  ForegroundPipeline(const SequenceInfo& info, ForegroundOptions options);
  // Pushes frame t (CPU or device); returns the result of frame t-1 when there is one.
  std::optional<ForegroundResult> push(const Frame& frame);
  // The result of the last pushed frame (no next frame), if not given yet.
  std::optional<ForegroundResult> flush();
  void reset();
  const StageTimes& times() const { return times_; }
  const ForegroundOptions& options() const { return opt_; }
  int background_frames() const { return background_frames_; }
  // Stage 1's model (its hole votes are final once the learning frames are through).
  const BackgroundModel& background() const { return background_; }
  // This stage's delay in frames (1: result t comes with frame t+1).
  static constexpr int kLatencyFrames = 1;

 private:
  ForegroundResult run(const Frame* prev, const Frame& cur, const Frame* next);
  ForegroundOptions opt_;
  SequenceInfo info_;
  int background_frames_;
  ShadowGeometry geometry_;
  BackgroundModel background_;
  Preprocessor preprocess_;
  TrimapGenerator trimap_;
  std::optional<Frame> prev_, cur_;
  // The previous frame's trimap: the background model's hold mask (selective update).
  Image<std::uint8_t> hold_;
  StageTimes times_;
};

}  // namespace t3d::matting
