// The whole online pipeline on real-like frames: the generated actor-1 sequence at 640x480
// (stages 1-3 and temporal matting, src/matting/online_matting.h), per frame, transfers
// included: each iteration uploads one frame, runs stages 1-3 and the temporal matting of the
// frame two back, and downloads its alpha. The background is learned before the timing; the
// timed frames replay the frames with the person back and forth. Table 4.1 (reproduce matte)
// reports it beside the per-stage cases, whose inputs are simpler synthetic scenes.
#include "bench_util.h"
#include "datasets/generator.h"
#include "matting/online_matting.h"
#include "matting/soak.h"

namespace {
using namespace t3d;

struct Video {
  SequenceInfo info;
  std::vector<Frame> frames;
};

// 90 frames of actor-1 (its 60 background frames and 30 with the person), rendered once.
const Video& actor_video() {
  static const Video v = [] {
    synth::GenOptions go;
    go.frames = 90;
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
  matting::OnlineMatting online(info, fo);
  const int learn = online.foreground().background_frames();
  int index = 0;
  for (; index < learn; ++index) online.push(video[index]);  // learn the background
  const int loop = info.frames - learn;  // frames with the person, replayed back and forth
  double matting_ms = 0, windows_ms = 0, cg_ms = 0, vars = 0;
  int matted = 0;
  for (auto _ : state) {
    Frame f;
    const Frame& src = video[learn + replay_source(index - learn, loop)];
    f.color = src.color.clone();
    f.depth = src.depth.clone();
    f.depth_scale = src.depth_scale;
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

T3D_BENCH_REGISTER(pipeline)() {
  bench::register_on_devices("pipeline/online_actor1_640x480", online_actor);
  return true;
}();
}  // namespace
