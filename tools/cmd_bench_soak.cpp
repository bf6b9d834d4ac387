// tele3d bench soak: the whole foreground pipeline (stages 1-3, ForegroundPipeline, and stage 4,
// a matting method of eval/matte_methods.h) over a long video in one process (thesis 4.6.6: two
// hours). The frames of a sequence are held in memory and replayed back and forth with
// increasing frame indices and timestamps; the windows and the summary (RSS growth after the
// warm-up, drift of the time per frame) are src/matting/soak.h's, written as JSON (--json) and
// CSV (--csv, one row per window). benchmarks/soak_main.cpp (tele3d_soak) is the GPU machine's
// variant (generated video, temporal matting, light layers only).
// The CPU cannot run 20,000 frames at 640x480 in minutes: pass a sequence generated at a reduced
// resolution (tele3d synth --width/--height) and say so.
#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "command_registry.h"
#include "core/errors.h"
#include "eval/matte_methods.h"
#include "eval/report.h"
#include "io/output_dir.h"
#include "io/sequence_reader.h"
#include "matting/foreground_pipeline.h"
#include "matting/soak.h"
#include "progress.h"

namespace {
using namespace t3d;

struct SoakArgs {
  std::string in, json, csv, backend = "cpu", method = "temporal";
  int frames = 1000, every = 0;  // 0: one replay period, so every window holds the same content
  double warmup = 0.1;
  bool force = false;
};

Frame copy_frame(const Frame& f, int index, double timestamp) {
  Frame c;
  c.color = f.color.clone();
  c.depth = f.depth.clone();
  c.depth_scale = f.depth_scale;
  c.index = index;
  c.timestamp = timestamp;
  return c;
}

void run_soak(const SoakArgs& a) {
  if (a.frames < 1) throw UsageError("--frames must be >= 1");
  if (a.every < 0) throw UsageError("--every must be >= 0");
  if (!(a.warmup >= 0 && a.warmup < 1)) throw UsageError("--warmup must be in [0, 1)");
  if (a.json.empty() && a.csv.empty()) throw UsageError("give --json and/or --csv");
  const Device device = device_from_string(a.backend);
  require_device(device);
  eval::make_matte_method(a.method, device);  // UsageError early
  auto reader = io::open_sequence(a.in);
  if (a.json == a.csv) throw UsageError("--json and --csv name the same file");
  for (const std::string& f : {a.json, a.csv})  // before the run, not only when writing
    if (!f.empty()) io::check_output_path(f, a.force);
  const SequenceInfo info = reader->info();
  if (info.frames < 2) throw InputError(info.path, "needs at least 2 frames to replay");
  std::vector<Frame> video;
  for (int i = 0; i < info.frames; ++i) video.push_back(reader->read(i));
  const double dt = info.fps > 0 ? 1.0 / info.fps : 1.0 / 30.0;

  matting::ForegroundOptions fo;
  fo.device = device;
  matting::ForegroundPipeline pipeline(info, fo);
  auto method = eval::make_matte_method(a.method, device);
  std::map<int, Frame> raw;  // input frames awaiting their stage 1-3 result
  tools::Progress progress("bench soak", a.frames);
  int done = 0;  // alphas produced
  auto consume = [&](const std::vector<eval::MatteOutput>& outs) {
    for (const auto& o : outs) {
      raw.erase(raw.begin(), raw.upper_bound(o.index - 2));  // temporal keeps t-1
      ++done;
    }
  };
  auto push_result = [&](const matting::ForegroundResult& dev) {
    const matting::ForegroundResult r = dev.to(Device::CPU);
    consume(method->push(raw.at(r.index), r));
  };
  const int every = a.every > 0 ? a.every : 2 * (info.frames - 1);
  SoakRecorder rec(every);
  for (int i = 0; i < a.frames; ++i) {
    const int src = replay_source(i, info.frames);
    raw.emplace(i, copy_frame(video[src], i, i * dt));
    if (auto r = pipeline.push(copy_frame(video[src], i, i * dt))) push_result(*r);
    const bool last = i + 1 == a.frames;
    if (last) {
      if (auto r = pipeline.flush()) push_result(*r);
      consume(method->flush());
    }
    rec.frame_done(i, last);
    if ((i + 1) % every == 0 || last) progress.update(i + 1);
  }
  progress.finish();
  // Warm-up: the first `warmup` fraction of the frames (at least one window), and the
  // background-learning frames.
  const SoakSummary s = rec.summarize(a.warmup, pipeline.background_frames());
  const std::vector<SoakWindow>& windows = rec.windows();

  nlohmann::json j = soak_json(s, windows, a.frames, done);
  j["task"] = "bench_soak";
  j["sequence"] = info.path;
  j["width"] = info.width;
  j["height"] = info.height;
  j["loop_frames"] = info.frames;
  j["method"] = a.method;
  j["backend"] = a.backend;
  j["every"] = every;
  if (!a.csv.empty()) {
    io::OutputFile out(a.csv, a.force);
    std::ofstream f(out.path());
    f << "end_frame,ms_per_frame,rss_mib\n";
    for (const SoakWindow& w : windows) f << w.end_frame << ',' << w.ms_per_frame << ',' << w.rss_mib << '\n';
    f.close();
    if (!f) throw InputError(a.csv, "could not be written");
    out.commit();
  }
  if (!a.json.empty()) eval::write_result_json(a.json, j, a.force);
  tools::info("bench soak: " + std::to_string(a.frames) + " frames, " +
              std::to_string(s.ms_per_frame_mean) + " ms/frame after warm-up, RSS " +
              std::to_string(s.rss_warm) + " -> " + std::to_string(s.rss_end) + " MiB (" +
              std::to_string(s.rss_growth * 100) + " %), drift " + std::to_string(s.drift * 100) + " %");
}

void setup_soak(CLI::App& sub) {
  auto a = std::make_shared<SoakArgs>();
  sub.add_option("--in", a->in, "sequence replayed back and forth (held in memory)")->required();
  sub.add_option("--frames", a->frames, "frames to run (default 1000)");
  sub.add_option("--backend", a->backend, "cpu | cuda");
  sub.add_option("--method", a->method, "stage-4 matting method (default temporal)");
  sub.add_option("--every", a->every, "frames per reported window (default 0: one replay period, 2*(n-1))");
  sub.add_option("--warmup", a->warmup, "fraction of the frames excluded as warm-up (default 0.1)");
  sub.add_option("--json", a->json, "result file");
  sub.add_option("--csv", a->csv, "per-window rows (end_frame, ms_per_frame, rss_mib)");
  sub.add_flag("--force", a->force, "replace existing result files");
  sub.callback([a] { run_soak(*a); });
}

T3D_REGISTER_SUBCOMMAND(bench, soak, "whole foreground pipeline over a long replayed video: RSS and "
                        "time per frame over the run", setup_soak);
}  // namespace
