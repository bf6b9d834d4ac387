// Synthetic sequence generation (datasets/, CPU only) at 640x480: frames per second with and
// without ground truth, on actor-1 (room + person with hair) and on the thesis wall.
#include "bench_util.h"
#include "datasets/generator.h"

namespace {
using namespace t3d;

void generate(benchmark::State& state, const std::string& scene, bool gt) {
  synth::GenOptions o;
  o.frames = 500;
  o.seed = 1;
  o.params = {};
  auto g = synth::make_generator(scene, o);
  synth::SynthFrame f;
  synth::RenderOptions ro;
  ro.ground_truth = gt;
  // Frames with the person in view (after the 60 empty background frames).
  int i = 150;
  for (auto _ : state) {
    g->render(i, f, ro);
    benchmark::DoNotOptimize(f.frame.depth.data());
    i = i + 1 < 500 ? i + 1 : 150;
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

T3D_BENCH_REGISTER(synth)() {
  for (const char* scene : {"actor-1", "thesis-wall-1.0"})
    for (bool gt : {true, false})
      benchmark::RegisterBenchmark(
          (std::string("synth/") + scene + (gt ? "_gt" : "_nogt") + "_640x480/CPU").c_str(),
          [scene, gt](benchmark::State& s) { generate(s, scene, gt); })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  return true;
}();
}  // namespace
