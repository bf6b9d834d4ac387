#pragma once
// `tele3d reproduce matte`: thesis chapter 4 (sec. 4.6) from generated data alone:
//  * metrics.json / metrics.csv / metrics.md: tele3d eval matte (matte_eval.h) over actor-1..7 and
//    two composites (quick: actor-1 and one composite), every method; protocol "windows" (default:
//    the presets as they are, 4 windows of 6 frames over each whole sequence) or "entry" (the
//    person's walk-in at twice the preset's speed; sessions 1-14);
//  * table_4_1.md/json: ms and fps per stage (background modelling, preprocessing, trimap,
//    matting) measured on the CPU in this run; CUDA columns from Google Benchmark JSON files
//    (entries */cuda) in --gpu-results, else "not measured on this machine". Matting on CUDA is
//    given on actor-1 frames (as the CPU row) and on the lighter synthetic ellipse band, with an
//    online total for each;
//  * fig_4_7.png (foregrounds composited over a new background with the F estimate),
//    fig_4_8.png (ours vs bgsub, closed-form, freecam: boundary zoom-ins, three consecutive
//    frames), fig_4_9.png (fusion ablation: trimaps and mattes for intersection/union/adaptive);
//  * summary.md with the target checks.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace t3d::eval {

struct ReproduceMatteOptions {
  std::filesystem::path out;
  std::filesystem::path gpu_results;  // default: <out>/../gpu
  std::string data_dir;               // default: $TELE3D_DATA or ../shared/data
  bool quick = false;                 // actor-1 and one composite, fewer frames
  int scored_frames = 0;              // person frames scored per video (0: windows 24, entry 12; quick 8)
  // "windows": the presets as they are, scored in windows over the whole sequence; "entry": the
  // person's entry at twice the preset's speed (the protocol of sessions 1-14). matte_reproduce.cpp.
  std::string protocol = "windows";
  // Variant studies: the methods of the metric table (empty: the default list) and, with
  // metrics_only, no Table 4.1 / figures; summary.md then lists each method's ratios to
  // closed-form (closed-form is added when missing).
  std::vector<std::string> methods;
  bool metrics_only = false;
};

// Writes everything under opt.out (replaced atomically); returns the summary JSON.
nlohmann::json reproduce_matte(const ReproduceMatteOptions& opt);

}  // namespace t3d::eval
