#pragma once
// The online foreground pipeline of thesis Fig. 4.1 on one device: stages 1-3
// (ForegroundPipeline) and temporal matting of each frame with the stage 1-3 results of its
// previous and next frames. Frames go in one at a time; frame t's alpha needs frame t+1's
// trimap, and that one needs frame t+2 (hole filling looks one frame ahead), so pushing frame
// t completes frame t-2 (two frames of latency); flush() completes the rest. Alphas come back
// to the host. Used by the GPU soak (tele3d_soak) and the whole-pipeline benchmark.
#include <deque>
#include <vector>

#include "core/frame.h"
#include "core/image.h"
#include "core/sequence_info.h"
#include "matting/foreground_pipeline.h"
#include "matting/temporal_matting.h"

namespace t3d::matting {

struct OnlineAlpha {
  int index = 0;                  // frame index
  bool background_frame = false;  // one of the background-learning frames
  Image<float> alpha;             // on the host
  double matting_ms = 0;          // wall time of its temporal matting call and the download
  // Its matting call's parts (TemporalMatting::last_plan_ms, stats) and problem size.
  double plan_ms = 0;
  BlockSolveStats solve;
  int blocks = 0, vars = 0;
};

class OnlineMatting {
 public:
  OnlineMatting(const SequenceInfo& info, ForegroundOptions foreground,
                const TemporalMattingOptions& matting = {});
  // Pushes frame t (host or device); returns the alphas it completes (frame t-2's, none at first).
  std::vector<OnlineAlpha> push(const Frame& frame);
  // Completes every pushed frame not yet returned and starts a new sequence.
  std::vector<OnlineAlpha> flush();

  const ForegroundPipeline& foreground() const { return pipeline_; }
  const TemporalMatting& matting() const { return matting_; }
  void set_cuda_launch(const CudaCgLaunch& launch) { matting_.set_cuda_launch(launch); }

 private:
  void add(ForegroundResult&& r, std::vector<OnlineAlpha>& out);
  OnlineAlpha matte(const ForegroundResult* prev, const ForegroundResult& cur,
                    const ForegroundResult* next);

  Device device_;
  ForegroundPipeline pipeline_;
  TemporalMatting matting_;
  std::deque<ForegroundResult> pending_;  // stage 1-3 results of t-1, t (and t+1 while matting)
  bool started_ = false;                  // the first frame of the sequence has been matted
};

}  // namespace t3d::matting
