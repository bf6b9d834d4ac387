// tele3d_soak: the online foreground pipeline (stages 1-3 and temporal matting) over a long video
// in one process, on the CPU or CUDA, built from the dependency-light layers only so that it runs
// on a bare GPU machine (`tele3d bench soak` needs the I/O and evaluation layers). The loop video
// is generated in memory (a synthetic preset) and replayed back and forth (src/matting/soak.h);
// each frame is uploaded, runs stages 1-3 and temporal matting (previous, current, next frame),
// and its alpha is downloaded. Writes the soak JSON of src/matting/soak.h.
//   tele3d_soak [--scene actor-1] [--loop-frames 120] [--frames 100000] [--backend cuda]
//               [--every N] [--warmup 0.1] [--width 640 --height 480] [--time-stages] --json FILE
// The JSON's "profile" gives where a frame's time goes (means over the matted frames after
// background learning): the matting call's wall time, its host plan / window / CG parts and the
// problem size; with --time-stages also stages 1-3 (each stage then synchronises the device,
// which the plain run does not).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "core/device.h"
#include "core/errors.h"
#include "datasets/generator.h"
#include "matting/online_matting.h"
#include "matting/soak.h"

namespace {
using namespace t3d;

struct Args {
  std::string scene = "actor-1", json, backend = "cuda", method = "temporal";
  int loop_frames = 120, frames = 100000, every = 0, width = 640, height = 480;
  double warmup = 0.1;
  bool time_stages = false;
  CudaCgLaunch launch;  // the CUDA CG's launch shape (defaults: the library's)
  TemporalMattingOptions matting;  // from `method`, parsed before the video is made
};

// Sums over the matted frames (after background learning) of the matting call's parts.
struct MattingProfile {
  double wall_ms = 0, plan_ms = 0, windows_ms = 0, cg_ms = 0, vars = 0, blocks = 0, iterations = 0;
  double slowest_block_us = 0, slowest_block_vars = 0;
  double block_vars_median = 0, block_vars_max = 0;
  int frames = 0, size_frames = 0;
  // Block sizes (variables of the 3-frame sub-volume) of the plan just solved.
  void add_sizes(const BlockPlan& plan, int frame_count) {
    std::vector<int> v;
    for (const auto& b : plan.blocks) v.push_back(frame_count * b.ew * b.eh);
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    block_vars_median += v[v.size() / 2], block_vars_max += v.back(), ++size_frames;
  }
  void add(const matting::OnlineAlpha& a) {
    if (a.background_frame) return;  // background-learning frames have nothing to matte
    wall_ms += a.matting_ms, plan_ms += a.plan_ms, windows_ms += a.solve.windows_ms;
    cg_ms += a.solve.cg_ms, vars += a.vars, blocks += a.blocks;
    iterations += a.solve.max_iterations, slowest_block_us += a.solve.slowest_block_us;
    slowest_block_vars += a.solve.slowest_block_vars;
    ++frames;
  }
  nlohmann::json json(const matting::StageTimes& stages) const {
    const double n = std::max(1, frames), ns = std::max(1, stages.frames);
    nlohmann::json j = {{"matted_frames", frames},        {"matting_wall_ms", wall_ms / n},
                        {"matting_plan_ms", plan_ms / n}, {"matting_windows_ms", windows_ms / n},
                        {"matting_cg_ms", cg_ms / n},     {"vars", vars / n},
                        {"blocks", blocks / n},           {"max_cg_iterations", iterations / n},
                        {"slowest_block_us", slowest_block_us / n},
                        {"slowest_block_vars", slowest_block_vars / n},
                        {"block_vars_median", block_vars_median / std::max(1, size_frames)},
                        {"block_vars_max", block_vars_max / std::max(1, size_frames)}};
    if (stages.frames > 0)
      j["stages_ms"] = {{"upload", stages.upload / ns}, {"background", stages.background / ns},
                        {"preprocess", stages.preprocess / ns}, {"trimap", stages.trimap / ns}};
    return j;
  }
};

int run(const Args& a) {
  const Device device = device_from_string(a.backend);
  require_device(device);
  if (a.frames < 1 || a.loop_frames < 2) throw UsageError("--frames >= 1 and --loop-frames >= 2");
  synth::GenOptions go;
  go.frames = a.loop_frames;
  go.width = a.width;
  go.height = a.height;
  auto gen = synth::make_generator(a.scene, go);
  const SequenceInfo info = gen->info();
  std::vector<Frame> video(info.frames);
  synth::RenderOptions ro;
  ro.ground_truth = false;
  for (int i = 0; i < info.frames; ++i) {
    synth::SynthFrame sf;
    gen->render(i, sf, ro);
    video[i] = std::move(sf.frame);
  }
  std::cerr << "tele3d_soak: " << info.frames << " loop frames of " << a.scene << " generated\n";
  matting::ForegroundOptions fo;
  fo.device = device;
  fo.time_stages = a.time_stages;
  matting::OnlineMatting online(info, fo, a.matting);
  online.set_cuda_launch(a.launch);
  const int every = a.every > 0 ? a.every : 2 * (info.frames - 1);
  SoakRecorder rec(every);
  int matted = 0;
  MattingProfile profile;
  auto count = [&](const std::vector<matting::OnlineAlpha>& alphas) {
    for (const auto& al : alphas) profile.add(al), ++matted;
  };
  const double dt = info.fps > 0 ? 1.0 / info.fps : 1.0 / 30.0;
  for (int i = 0; i < a.frames; ++i) {
    Frame f;
    const Frame& src = video[replay_source(i, info.frames)];
    f.color = src.color.clone();
    f.depth = src.depth.clone();
    f.depth_scale = src.depth_scale;
    f.index = i;
    f.timestamp = i * dt;
    const std::vector<matting::OnlineAlpha> got = online.push(f);
    if (got.size() == 1 && !got[0].background_frame) profile.add_sizes(online.matting().last_plan(), 3);
    count(got);
    const bool last = i + 1 == a.frames;
    if (last) count(online.flush());
    rec.frame_done(i, last);
    if ((i + 1) % (every * 20) == 0) std::cerr << "  " << i + 1 << " frames\n";
  }
  const SoakSummary s = rec.summarize(a.warmup, online.foreground().background_frames());
  nlohmann::json j = soak_json(s, rec.windows(), a.frames, matted);
  j["task"] = "bench_soak";
  j["tool"] = "tele3d_soak";
  j["sequence"] = a.scene + " (generated, " + std::to_string(info.frames) + " frames)";
  j["width"] = info.width;
  j["height"] = info.height;
  j["loop_frames"] = info.frames;
  j["method"] = a.method;
  j["backend"] = to_string(device);
  j["every"] = every;
  j["cg_launch"] = {{"threads", a.launch.threads}, {"shared_vars", a.launch.shared_vars},
                    {"big_blocks", a.launch.big_blocks}, {"big_threads", a.launch.big_threads},
                    {"cluster", a.launch.cluster}, {"factored_windows", a.launch.factored_windows}};
  j["profile"] = profile.json(online.foreground().times());
  if (!a.json.empty()) std::ofstream(a.json) << j.dump(2) << '\n';
  std::cout << "tele3d_soak: " << a.frames << " frames, " << s.ms_per_frame_mean
            << " ms/frame after warm-up, RSS " << s.rss_warm << " -> " << s.rss_end << " MiB ("
            << s.rss_growth * 100 << " %), drift " << s.drift * 100 << " %\n";
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tele3d_soak: online pipeline over a long generated video"};
  Args a;
  app.add_option("--scene", a.scene, "synthetic preset of the loop video (default actor-1)");
  app.add_option("--loop-frames", a.loop_frames, "frames of the loop video (default 120)");
  app.add_option("--frames", a.frames, "frames to run (default 100000)");
  app.add_option("--backend", a.backend, "cpu | cuda (default cuda)");
  app.add_option("--method", a.method, "temporal matting spec, e.g. temporal:band_union=0 (default temporal)");
  app.add_option("--every", a.every, "frames per window (default one replay period)");
  app.add_option("--warmup", a.warmup, "fraction of frames excluded as warm-up (default 0.1)");
  app.add_option("--width", a.width, "frame width (default 640)");
  app.add_option("--height", a.height, "frame height (default 480)");
  app.add_flag("--time-stages", a.time_stages, "time stages 1-3 too (synchronises after each)");
  app.add_option("--cg-big-blocks", a.launch.big_blocks, "CUDA CG: largest blocks in a launch of their own (default 0)");
  app.add_option("--cg-big-threads", a.launch.big_threads, "CUDA CG: threads per thread block of that launch");
  app.add_option("--cg-cluster", a.launch.cluster, "CUDA CG: thread blocks per cluster of that launch (0: none)");
  bool dense_windows = false;
  app.add_flag("--cg-dense-windows", dense_windows, "CUDA CG: dense window records (the CPU's) instead of factored");
  app.add_option("--json", a.json, "result file");
  CLI11_PARSE(app, argc, argv);
  a.launch.factored_windows = !dense_windows;
  try {  // a launch shape the kernels cannot run is a usage error, found before the video is made
    BlockMattingSolver().set_cuda_launch(a.launch);
  } catch (const std::invalid_argument& e) {
    std::cerr << "tele3d_soak: " << e.what() << '\n';
    return 2;
  }
  try {  // and so is a bad method spec
    a.matting = parse_temporal_options(a.method);
  } catch (const UsageError& e) {
    std::cerr << "tele3d_soak: " << e.what() << '\n';
    return 2;
  }
  try {
    return run(a);
  } catch (const UsageError& e) {
    std::cerr << "tele3d_soak: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tele3d_soak: " << e.what() << '\n';
    return 1;
  }
}
