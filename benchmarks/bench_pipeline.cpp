// The whole online pipeline on real-like frames: the generated actor-1 sequence at 640x480
// (stages 1-3 and temporal matting, src/matting/online_matting.h), per frame, transfers
// included: each iteration uploads one frame, runs stages 1-3 and the temporal matting of the
// frame two back, and downloads its alpha. The background is learned before the timing; the
// timed frames replay the frames with the person back and forth. Table 4.1 (reproduce matte)
// reports it beside the per-stage cases, whose inputs are simpler synthetic scenes. Also temporal
// matting alone on actor-1 trimaps, and its CUDA launch-shape sweep.
// T3D_BENCH_TEMPORAL="temporal:key=value:..." (the method spec of `tele3d eval matte --methods`)
// sets the temporal matting options of these cases, e.g. "temporal:band_union=0"; the spec is
// each case's label in the results.
#include <cstdlib>
#include <optional>

#include "bench_util.h"
#include "datasets/generator.h"
#include "matting/closed_form.h"
#include "matting/online_matting.h"
#include "matting/soak.h"
#include "matting/temporal_matting.h"
#include "matting/trimap_blocks.h"
#include "matting/trimap_blocks_plan.h"

namespace {
using namespace t3d;

// The temporal matting options of the actor-1 cases (T3D_BENCH_TEMPORAL, else the defaults).
const TemporalMattingOptions& bench_options() {
  static const TemporalMattingOptions o = [] {
    const char* spec = std::getenv("T3D_BENCH_TEMPORAL");
    return spec ? parse_temporal_options(spec) : TemporalMattingOptions{};
  }();
  return o;
}
void label_options(benchmark::State& state) {
  const char* spec = std::getenv("T3D_BENCH_TEMPORAL");
  state.SetLabel(spec ? spec : "temporal");
}

struct Video {
  SequenceInfo info;
  std::vector<Frame> frames;
};

// 120 frames of actor-1 (its 60 background frames and 60 with the person: the GPU soak's loop
// video), rendered once.
const Video& actor_video() {
  static const Video v = [] {
    synth::GenOptions go;
    go.frames = 120;
    auto gen = synth::make_generator("actor-1", go);
    Video r{gen->info(), std::vector<Frame>(gen->info().frames)};
    synth::RenderOptions ro;
    ro.ground_truth = false;
    for (int i = 0; i < r.info.frames; ++i) {
      synth::SynthFrame sf;
      gen->render(i, sf, ro);
      r.frames[i] = std::move(sf.frame);
    }
    return r;
  }();
  return v;
}

void online_actor(benchmark::State& state, Device d) {
  const SequenceInfo& info = actor_video().info;
  const std::vector<Frame>& video = actor_video().frames;
  matting::ForegroundOptions fo;
  fo.device = d;
  matting::OnlineMatting online(info, fo, bench_options());
  label_options(state);
  const int learn = online.foreground().background_frames();
  int index = 0;
  for (; index < learn; ++index) online.push(video[index]);  // learn the background
  const int loop = info.frames - learn;  // frames with the person, replayed back and forth
  // Host copies of those frames made before the timing (a camera hands over a new buffer; the
  // host-side clone of 1.5 MB per frame is not the pipeline's work); only the index changes.
  std::vector<Frame> person;
  for (int i = learn; i < info.frames; ++i) person.push_back(video[i].clone());
  double matting_ms = 0, windows_ms = 0, cg_ms = 0, vars = 0;
  int matted = 0;
  for (auto _ : state) {
    Frame& f = person[replay_source(index - learn, loop)];
    f.index = index++;
    for (const matting::OnlineAlpha& a : online.push(f)) {
      matting_ms += a.matting_ms, windows_ms += a.solve.windows_ms, cg_ms += a.solve.cg_ms;
      vars += a.vars, ++matted;
    }
  }
  const double n = std::max(1, matted);
  state.counters["matting_ms"] = matting_ms / n;  // matting call and alpha download
  state.counters["windows_ms"] = windows_ms / n;
  state.counters["cg_ms"] = cg_ms / n;
  state.counters["vars"] = vars / n;
}

// Colour and stage 1-3 trimap of the actor-1 frames with the person (CPU stages; the CUDA ones
// give the same trimaps, tests/foreground), computed once.
struct Clip {
  std::vector<Image<Rgb8>> color;
  std::vector<Image<std::uint8_t>> trimap;
};
const Clip& actor_clip() {
  static const Clip c = [] {
    const Video& v = actor_video();
    matting::ForegroundPipeline p(v.info, {});
    Clip r;
    auto keep = [&](std::optional<matting::ForegroundResult>&& res) {
      if (!res || res->background_frame) return;
      r.color.push_back(v.frames[res->index].color.clone());
      r.trimap.push_back(std::move(res->trimap));
    };
    for (const Frame& f : v.frames) keep(p.push(f));
    keep(p.flush());
    return r;
  }();
  return c;
}

// Temporal matting of actor-1 frames (device-resident inputs, alpha downloaded to the host; the
// real band of stages 1-3, unlike matting/temporal_640x480's ellipse), one frame per iteration
// in replay order, so the warm start and the pull towards the previous alpha see a true previous
// frame, as online.
// `launch`: the CUDA CG's launch shape.
// The replay goes back and forth over the clip's interior frames, so the mean over a case's
// iterations depends on how many it ran; the launch sweep runs two whole passes per shape so
// that every shape times the same frames (with min_time, a faster shape ran more of the
// person's later, costlier frames: 5.03 against 3.84 ms for two shapes whose CG took the same
// time per frame, H200, 71ca462). For the main case use --benchmark_min_time >= 2 (several passes).
constexpr int kActorClipFrames = 60;  // actor-1's frames with the person (120 - 60 background)
constexpr int kReplayPass = 2 * (kActorClipFrames - 2 - 1);

void temporal_actor(benchmark::State& state, Device d, const CudaCgLaunch& launch = {}) {
  const Clip& h = actor_clip();
  const int n = int(h.color.size());
  if (n != kActorClipFrames) {
    state.SkipWithError("the actor-1 clip changed length: update kActorClipFrames");
    return;
  }
  std::vector<Image<Rgb8>> raw, c;
  std::vector<Image<std::uint8_t>> t;
  for (int i = 0; i < n; ++i) raw.push_back(h.color[i].to(d)), t.push_back(h.trimap[i].to(d));
  TemporalMatting tm(bench_options());
  tm.set_cuda_launch(launch);
  // With denoise_frames > 0 the matting sees the clip denoised in sequence order (made here,
  // untimed); each iteration also denoises the frame that arrives (its cost; output discarded).
  const bool denoise = bench_options().denoise_frames > 0;
  for (int i = 0; i < n; ++i) c.push_back(denoise ? tm.input_colour(raw[i], d) : raw[i].clone());
  label_options(state);
  Image<float> host(c[0].width(), c[0].height(), Device::CPU);  // the alpha download is counted
  double windows_ms = 0, cg_ms = 0, plan_ms = 0, iter = 0, slowest_us = 0, slowest_vars = 0, slowest_iter = 0;
  int step = 0;
  for (auto _ : state) {
    const int k = 1 + replay_source(step++, n - 2);  // interior frames: both neighbours exist
    if (denoise) benchmark::DoNotOptimize(tm.input_colour(raw[k + 1], d));
    host.copy_from(tm.process({&c[k - 1], &t[k - 1]}, {&c[k], &t[k]}, {&c[k + 1], &t[k + 1]}, d));
    windows_ms += tm.stats().windows_ms, cg_ms += tm.stats().cg_ms, plan_ms += tm.last_plan_ms();
    iter += tm.stats().max_iterations;
    slowest_us += tm.stats().slowest_block_us, slowest_vars += tm.stats().slowest_block_vars;
    slowest_iter += tm.stats().slowest_block_iterations;
  }
  const double m = std::max(1, step);
  state.counters["blocks"] = double(tm.last_plan().blocks.size());
  state.counters["vars"] = double(tm.last_plan().num_vars);
  state.counters["max_cg_iter"] = iter / m;  // means over the iterations from here on
  state.counters["plan_ms"] = plan_ms / m;
  state.counters["windows_ms"] = windows_ms / m;
  state.counters["cg_ms"] = cg_ms / m;
  if (d == Device::CUDA) {  // the block whose CG took longest, means over the frames
    state.counters["slowest_us"] = slowest_us / m;
    state.counters["slowest_vars"] = slowest_vars / m;
    state.counters["slowest_iter"] = slowest_iter / m;
  }
}

// Per-frame closed-form matting of the same actor-1 frames (Levin's whole-image system by CG,
// solver=global-cg, or the thesis' blocks), device-resident inputs, alpha downloaded: the
// per-frame baseline beside matting/temporal_actor1_640x480.
void closed_form_actor(benchmark::State& state, Device d, ClosedFormSolver solver) {
  const Clip& h = actor_clip();
  const int n = int(h.color.size());
  std::vector<Image<Rgb8>> c;
  std::vector<Image<std::uint8_t>> t;
  for (int i = 0; i < n; ++i) c.push_back(h.color[i].to(d)), t.push_back(h.trimap[i].to(d));
  ClosedFormOptions o;
  o.solver = solver;
  Image<float> host(c[0].width(), c[0].height(), Device::CPU);
  int step = 0;
  for (auto _ : state) {
    const int k = 1 + replay_source(step++, n - 2);  // the frames temporal_actor mattes
    host.copy_from(closed_form_matte(c[k], t[k], o, d));
  }
}

// The host part of a CUDA temporal matting frame on actor-1 trimaps (the band union of the
// options, if any, made here on the CPU, outside the timing): partition and block plan without
// windows.
void temporal_plan_actor(benchmark::State& state) {
  const Clip& h = actor_clip();
  const int k = int(h.trimap.size()) / 2;
  const TemporalMattingOptions& o = bench_options();
  label_options(state);
  const ImageView<const std::uint8_t> others[2] = {h.trimap[k - 1].cview(), h.trimap[k + 1].cview()};
  Image<std::uint8_t> uni(h.trimap[k].width(), h.trimap[k].height(), Device::CPU);
  band_union(h.trimap[k].cview(), others, 2, uni.view(), Device::CPU);
  const bool cur_union = o.band_union != kBandUnionOff, all_union = o.band_union == kBandUnionAll;
  const ImageView<const std::uint8_t> tv[3] = {all_union ? uni.cview() : others[0],
                                               cur_union ? uni.cview() : h.trimap[k].cview(),
                                               all_union ? uni.cview() : others[1]};
  const PlanOptions po = plan_options(o, Device::CUDA);
  for (auto _ : state) benchmark::DoNotOptimize(build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, po));
}

T3D_BENCH_REGISTER(pipeline)() {
  benchmark::RegisterBenchmark("matting/temporal_plan_actor1/cpu", temporal_plan_actor)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  bench::register_on_devices("pipeline/online_actor1_640x480", online_actor);
  bench::register_on_devices("matting/temporal_actor1_640x480",
                             [](benchmark::State& s, Device d) { temporal_actor(s, d); });
  bench::register_on_devices("matting/closed_form_global_cg_actor1_640x480", [](benchmark::State& s, Device d) {
    closed_form_actor(s, d, ClosedFormSolver::GlobalCg);
  });
  bench::register_on_devices("matting/closed_form_blocks_actor1_640x480", [](benchmark::State& s, Device d) {
    closed_form_actor(s, d, ClosedFormSolver::Blocks);
  });
  if (cuda_available())
    benchmark::RegisterBenchmark("matting/temporal_actor1_cg_launch/cuda",
                                 [](benchmark::State& s) { temporal_actor(s, Device::CUDA, bench::cg_launch(s)); })
        ->Apply(bench::cg_launch_sweep)
        ->Iterations(2 * kReplayPass)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  return true;
}();
}  // namespace
