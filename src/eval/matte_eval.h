#pragma once
// `tele3d eval matte`: runs stages 1-3 (ForegroundPipeline) once on a sequence with ground-truth
// alpha and every requested matting method (matte_methods.h) on the same trimaps, and measures
// each against the ground truth (matte_metrics.h), averaged over the frames after the
// background-learning ones (dtSSD / MESSDdt over consecutive evaluated frames).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/sequence_reader.h"
#include "matting/foreground_pipeline.h"

namespace t3d::eval {

struct MatteEvalOptions {
  std::vector<std::string> methods;      // default (empty): every method
  matting::ForegroundOptions foreground;  // stages 1-3 (device: also the matting backend)
  int max_frames = 0;                     // 0: every frame; else the first max_frames
  // Scored frame ranges [first, last] (empty: every frame after the background ones). Stages 1-3
  // run on every frame; the methods get the background frames and each window from `warmup`
  // frames before it to one frame after it (temporal matting's next frame), then start afresh
  // (flush) before the next window. dtSSD pairs lie within a window.
  std::vector<std::pair<int, int>> windows;
  int warmup = 2;
};

// {"task":"matte","sequence":..,"frames":..,"evaluated_frames":..,"methods":{"<name>":{"mad",
//  "mse","grad","conn","dtssd","messddt","sad_unknown","mse_unknown","f_measure","recall",
//  "precision","pwc","ms_per_frame"}}} (ms per matted frame after the background ones, warm-up
//  frames included). Throws InputError without ground-truth alpha.
nlohmann::json evaluate_matte(io::SequenceReader& reader, const MatteEvalOptions& options,
                              const std::function<void(int)>& progress = {});

}  // namespace t3d::eval
