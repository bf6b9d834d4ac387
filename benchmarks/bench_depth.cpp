// Depth filters at 640x480 on every device: msda per stage (device-resident data) and total
// (CPU frame in, CPU frame out: upload and download included on CUDA), bilateral-kinfu.
#include "bench_depth_scene.h"
#include "bench_util.h"
#include "depth/bench_names.h"
#include "depth/bilateral.h"
#include "depth/msda.h"

namespace {
using namespace t3d;

enum class Stage { MultiScale, Direction, Filter, All };

void msda_stage(benchmark::State& state, Device d, Stage stage) {
  const auto host = bench::depth_scene_640x480();
  const auto in = host.to(d);
  Image<std::uint16_t> out(640, 480, d);
  depth::MsdaPipeline p({}, d);
  p.run(in.view(), out.view(), 1000.f);
  synchronize(d);
  for (auto _ : state) {
    if (stage == Stage::MultiScale) p.multiscale(in.view(), 1000.f);
    if (stage == Stage::Direction) p.direction(in.view());
    if (stage == Stage::Filter) p.filter(in.view(), out.view(), 1000.f);
    if (stage == Stage::All) p.run(in.view(), out.view(), 1000.f);
    synchronize(d);
  }
}

void msda_total_transfers(benchmark::State& state, Device d) {
  Frame in, out;
  in.depth = bench::depth_scene_640x480();
  in.depth_scale = 1000.f;
  depth::MsdaFilter f({}, d);
  f.process(in, out);
  for (auto _ : state) {
    f.process(in, out);  // CPU frame in and out: upload + 3 stages + download on CUDA
    synchronize(d);
  }
}

void bilateral_transfers(benchmark::State& state, Device d) {
  Frame in, out;
  in.depth = bench::depth_scene_640x480();
  in.depth_scale = 1000.f;
  depth::BilateralKinfuFilter f("bilateral-kinfu", {}, d);
  f.process(in, out);
  for (auto _ : state) {
    f.process(in, out);
    synchronize(d);
  }
}

T3D_BENCH_REGISTER(depth)() {
  namespace n = depth::bench_names;
  bench::register_on_devices(n::kMsdaMultiscale,
                             [](benchmark::State& s, Device d) { msda_stage(s, d, Stage::MultiScale); });
  bench::register_on_devices(n::kMsdaDirection,
                             [](benchmark::State& s, Device d) { msda_stage(s, d, Stage::Direction); });
  bench::register_on_devices(n::kMsdaFilter,
                             [](benchmark::State& s, Device d) { msda_stage(s, d, Stage::Filter); });
  bench::register_on_devices(n::kMsdaStages,
                             [](benchmark::State& s, Device d) { msda_stage(s, d, Stage::All); });
  bench::register_on_devices(n::kMsdaTransfers, msda_total_transfers);
  bench::register_on_devices(n::kBilateralTransfers, bilateral_transfers);
  return true;
}();
}  // namespace
