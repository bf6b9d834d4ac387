// tele3d bench soak: the whole foreground pipeline (stages 1-3, ForegroundPipeline, and stage 4,
// a matting method of eval/matte_methods.h) over a long video in one process (thesis 4.6.6: two
// hours). The frames of a sequence are held in memory and replayed back and forth (0..n-1,
// n-2..1, 0.., so the video has no cut), with increasing frame indices and timestamps. Every
// --every frames: the mean wall time per frame over the window and the resident set size
// (/proc/self/statm). At the end: RSS growth after the warm-up, and the least-squares slope of
// the time per frame (drift), written as JSON (--json) and CSV (--csv, one row per window).
// The CPU cannot run 20,000 frames at 640x480 in minutes: pass a sequence generated at a reduced
// resolution (tele3d synth --width/--height) and say so.
#include <unistd.h>

#include <chrono>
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
#include "progress.h"

namespace {
using namespace t3d;
using Clock = std::chrono::steady_clock;

struct SoakArgs {
  std::string in, json, csv, backend = "cpu", method = "temporal";
  int frames = 1000, every = 0;  // 0: one replay period, so every window holds the same content
  double warmup = 0.1;
  bool force = false;
};

double rss_mib() {
  std::ifstream f("/proc/self/statm");
  long size = 0, resident = 0;
  f >> size >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

Frame copy_frame(const Frame& f, int index, double timestamp) {
  Frame c;
  c.color = f.color.clone();
  c.depth = f.depth.clone();
  c.depth_scale = f.depth_scale;
  c.index = index;
  c.timestamp = timestamp;
  return c;
}

struct Window {
  int end_frame;
  double ms_per_frame, rss_mib;
};

// Least-squares slope of y over x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double d = n * sxx - sx * sx;
  return d > 0 ? (n * sxy - sx * sy) / d : 0.0;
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
  std::vector<Window> windows;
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
  const int period = 2 * (info.frames - 1);
  const int every = a.every > 0 ? a.every : period;
  Clock::time_point t0 = Clock::now();
  int window_start = 0;
  for (int i = 0; i < a.frames; ++i) {
    const int k = i % period, src = k < info.frames ? k : period - k;
    raw.emplace(i, copy_frame(video[src], i, i * dt));
    if (auto r = pipeline.push(copy_frame(video[src], i, i * dt))) push_result(*r);
    if ((i + 1) % every == 0 || i + 1 == a.frames) {
      if (i + 1 == a.frames) {
        if (auto r = pipeline.flush()) push_result(*r);
        consume(method->flush());
      }
      const Clock::time_point t1 = Clock::now();
      const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
      windows.push_back({i + 1, ms / double(i + 1 - window_start), rss_mib()});
      t0 = t1;
      window_start = i + 1;
      progress.update(i + 1);
    }
  }
  progress.finish();

  // Warm-up: the first `warmup` fraction of the frames (at least one window), and the
  // background-learning frames.
  const int warm_frames = std::max(int(a.warmup * a.frames), pipeline.background_frames());
  std::size_t w0 = 0;
  while (w0 + 1 < windows.size() && windows[w0].end_frame <= warm_frames) ++w0;
  std::vector<double> x, y;
  double mean = 0, rss_min = 1e300, rss_max = 0;
  for (std::size_t w = w0; w < windows.size(); ++w) {
    x.push_back(windows[w].end_frame);
    y.push_back(windows[w].ms_per_frame);
    mean += windows[w].ms_per_frame;
    rss_min = std::min(rss_min, windows[w].rss_mib);
    rss_max = std::max(rss_max, windows[w].rss_mib);
  }
  mean /= double(y.size());
  const double rss_warm = windows[w0].rss_mib, rss_end = windows.back().rss_mib;
  const double growth = (rss_end - rss_warm) / rss_warm;
  // Peak RSS of the second half of the post-warm-up windows against the first half's: the
  // allocator gives memory back between frames, so single samples swing with the content.
  double peak1 = 0, peak2 = 0;
  const std::size_t mid = w0 + (windows.size() - w0) / 2;
  for (std::size_t w = w0; w < windows.size(); ++w)
    (w < mid ? peak1 : peak2) = std::max(w < mid ? peak1 : peak2, windows[w].rss_mib);
  const double peak_growth = peak1 > 0 && peak2 > 0 ? (peak2 - peak1) / peak1 : 0.0;
  const double s = slope(x, y);  // ms per frame, per frame
  const double span = x.size() > 1 ? x.back() - x.front() : 0.0;
  const double drift = mean > 0 ? s * span / mean : 0.0;

  nlohmann::json j;
  j["task"] = "bench_soak";
  j["sequence"] = info.path;
  j["width"] = info.width;
  j["height"] = info.height;
  j["loop_frames"] = info.frames;
  j["frames"] = a.frames;
  j["alphas"] = done;
  j["method"] = a.method;
  j["backend"] = a.backend;
  j["every"] = every;
  j["warmup_frames"] = warm_frames;
  j["ms_per_frame_mean"] = mean;
  j["fps_mean"] = mean > 0 ? 1000.0 / mean : 0.0;
  j["time_slope_ms_per_1000_frames"] = s * 1000.0;
  j["time_drift_over_run"] = drift;  // slope x span / mean
  j["rss_mib_after_warmup"] = rss_warm;
  j["rss_mib_end"] = rss_end;
  j["rss_mib_min_max_after_warmup"] = {rss_min, rss_max};
  j["rss_growth_after_warmup"] = growth;
  j["rss_peak_growth_second_vs_first_half"] = peak_growth;
  j["checks"] = {{"rss_growth_below_5_percent", growth < 0.05 && peak_growth < 0.05},
                 {"time_drift_below_5_percent", std::fabs(drift) < 0.05},
                 {"every_frame_matted", done == a.frames}};
  nlohmann::json rows = nlohmann::json::array();
  for (const Window& w : windows) rows.push_back({w.end_frame, w.ms_per_frame, w.rss_mib});
  j["windows"] = {{"columns", {"end_frame", "ms_per_frame", "rss_mib"}}, {"rows", rows}};
  if (!a.csv.empty()) {
    io::OutputFile out(a.csv, a.force);
    std::ofstream f(out.path());
    f << "end_frame,ms_per_frame,rss_mib\n";
    for (const Window& w : windows) f << w.end_frame << ',' << w.ms_per_frame << ',' << w.rss_mib << '\n';
    f.close();
    if (!f) throw InputError(a.csv, "could not be written");
    out.commit();
  }
  if (!a.json.empty()) eval::write_result_json(a.json, j, a.force);
  tools::info("bench soak: " + std::to_string(a.frames) + " frames, " + std::to_string(mean) +
              " ms/frame after warm-up, RSS " + std::to_string(rss_warm) + " -> " +
              std::to_string(rss_end) + " MiB (" + std::to_string(growth * 100) + " %), drift " +
              std::to_string(drift * 100) + " %");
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
