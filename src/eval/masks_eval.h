#pragma once
// Evaluation of foreground extraction stages 1-3 on one sequence with ground truth (synthetic
// actor-* / composite): runs ForegroundPipeline once and, for each requested fusion mode, a
// TrimapGenerator on the same colour and depth masks; accumulates the measures of
// masks_metrics.h over the frames after the background-learning ones.
#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/sequence_reader.h"
#include "matting/foreground_pipeline.h"

namespace t3d::eval {

struct MasksEvalOptions {
  std::vector<Fusion> fusions{Fusion::Adaptive, Fusion::Intersection, Fusion::Union};
  matting::ForegroundOptions foreground;  // its trimap.fusion is overridden per mode
  int max_frames = 0;                     // 0: every frame; else the first max_frames
};

// One video's figures: {"sequence", "frames", "evaluated_frames", "methods": {fusion: {...}},
// "color": {...}, "depth": {...}, "shadow": {...}, "holes": {...}, "stages_ms": {...}}.
// Throws InputError when the sequence has no ground truth or too few frames.
nlohmann::json evaluate_masks(io::SequenceReader& reader, const MasksEvalOptions& options,
                              const std::function<void(int)>& progress = {});

// Averages per-video results into the layout of `tele3d eval masks` (methods, shadow, holes,
// stages_ms averaged over the videos; "videos" lists each).
nlohmann::json summarize_masks(const std::vector<nlohmann::json>& videos);

}  // namespace t3d::eval
