// Closed-form (block solver) and temporal matting per 640x480 frame with an ellipse trimap band
// ~8 px wide, device-resident inputs, on each device; plus the global closed form: Eigen LDLT on
// the CPU, and the same system by CG (solver=global-cg) on each device; the temporal colour
// denoising of one frame on each device.
#include <cmath>

#include "bench_util.h"
#include "core/image.h"
#include "matting/closed_form.h"
#include "matting/colour_denoiser.h"
#include "matting/still_alpha.h"
#include "matting/temporal_matting.h"

namespace {
using namespace t3d;

struct Scene {
  Image<Rgb8> color[3];
  Image<std::uint8_t> trimap[3];
};

Scene make_scene() {
  Scene s;
  for (int t = 0; t < 3; ++t) {
    s.color[t] = Image<Rgb8>(640, 480, Device::CPU);
    s.trimap[t] = Image<std::uint8_t>(640, 480, Device::CPU);
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x) {
        const double u = (x - 320.0 - t) / 150.0, v = (y - 240.0) / 190.0;
        const double d = (std::sqrt(u * u + v * v) - 1.0) * 170.0;  // ~px from the ellipse
        const double a = std::fmin(1.0, std::fmax(0.0, 0.5 - d / 3.0));
        const int tex = ((x / 7 + y / 5) % 3) * 12 + (x * 13 + y * 7 + t * 5) % 9;
        s.color[t](x, y) = {std::uint8_t(a * 200 + (1 - a) * 40 + tex), std::uint8_t(a * 150 + (1 - a) * 90),
                            std::uint8_t(a * 60 + (1 - a) * 180 + tex / 2)};
        s.trimap[t](x, y) = std::fabs(d) < 4 ? 128 : (d < 0 ? 255 : 0);
      }
  }
  return s;
}

// Per-frame closed form on device d: the thesis' blocks or Levin's whole-image system by CG.
void closed_form(benchmark::State& state, Device d, ClosedFormSolver solver) {
  const Scene h = make_scene();
  const Image<Rgb8> c = h.color[1].to(d);
  const Image<std::uint8_t> t = h.trimap[1].to(d);
  ClosedFormOptions o;
  o.solver = solver;
  for (auto _ : state) benchmark::DoNotOptimize(closed_form_matte(c, t, o, d));
}

// Temporal matting per frame, alpha downloaded to the host (Table 4.1 counts the transfers);
// `launch`: the CUDA CG's launch shape (the sweep sets it).
void temporal(benchmark::State& state, Device d, const CudaCgLaunch& launch = {}) {
  const Scene h = make_scene();
  Image<Rgb8> c[3];
  Image<std::uint8_t> t[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = h.color[i].to(d);
    t[i] = h.trimap[i].to(d);
  }
  TemporalMatting tm;
  tm.set_cuda_launch(launch);
  Image<float> host(c[1].width(), c[1].height(), Device::CPU);  // the alpha download is counted
  for (auto _ : state) host.copy_from(tm.process({&c[0], &t[0]}, {&c[1], &t[1]}, {&c[2], &t[2]}, d));
  // Size of the work, to read the time against (the slowest block's CG sets the GPU time).
  state.counters["blocks"] = double(tm.last_plan().blocks.size());
  state.counters["windows"] = double(tm.last_plan().windows.size());
  state.counters["vars"] = double(tm.last_plan().num_vars);
  state.counters["max_cg_iter"] = double(tm.stats().max_iterations);
  // Where the time goes (last iteration): host plan, window building and CG (device time on CUDA).
  state.counters["plan_ms"] = tm.last_plan_ms();
  state.counters["windows_ms"] = tm.stats().windows_ms;
  state.counters["cg_ms"] = tm.stats().cg_ms;
  if (d == Device::CUDA) {
    state.counters["slowest_us"] = tm.stats().slowest_block_us;
    state.counters["slowest_vars"] = tm.stats().slowest_block_vars;
    state.counters["slowest_iter"] = tm.stats().slowest_block_iterations;
  }
}

// The host part of a temporal matting frame: partition of the trimap and the block plan, with the
// options of `d`'s backend (CPU: with the host windows; CUDA: blocks only, the windows are built on
// the device).
void temporal_plan(benchmark::State& state, Device d) {
  const Scene h = make_scene();
  const ImageView<const std::uint8_t> tv[3] = {h.trimap[0].cview(), h.trimap[1].cview(), h.trimap[2].cview()};
  const TemporalMattingOptions o;
  const PlanOptions po = plan_options(o, d);
  for (auto _ : state) benchmark::DoNotOptimize(build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, po));
}

// Temporal colour denoising of one frame (temporal:denoise_frames=8), device-resident input and
// output: the cost the option adds in front of the matting.
void colour_denoise(benchmark::State& state, Device d) {
  const Scene h = make_scene();
  Image<Rgb8> c[3];
  for (int i = 0; i < 3; ++i) c[i] = h.color[i].to(d);
  ColourDenoiser dn(8, 6);
  int k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dn.apply(c[k++ % 3], d));
    synchronize(d);  // the kernel is asynchronous on CUDA
  }
}

// The still alpha after the solve (temporal:alpha_frames=8) of one frame, device-resident: the
// cost the option adds behind the matting (its own colour run, then the 3x3 test and the mean).
void still_alpha(benchmark::State& state, Device d) {
  const Scene h = make_scene();
  Image<Rgb8> c[3];
  Image<std::uint8_t> t[3];
  for (int i = 0; i < 3; ++i) c[i] = h.color[i].to(d), t[i] = h.trimap[i].to(d);
  Image<float> alpha(c[0].width(), c[0].height(), d);
  alpha.set_zero();
  StillAlpha still(8, 6);
  int k = 0;
  for (auto _ : state) {
    still.apply(c[k % 3], t[k % 3].cview(), alpha, d);
    ++k;
    synchronize(d);
  }
}

void closed_form_global(benchmark::State& state) {
  const Scene h = make_scene();
  for (auto _ : state) benchmark::DoNotOptimize(closed_form_matte(h.color[1], h.trimap[1]));
}

T3D_BENCH_REGISTER(matting)() {
  bench::register_on_devices("matting/closed_form_blocks_640x480", [](benchmark::State& s, Device d) {
    closed_form(s, d, ClosedFormSolver::Blocks);
  });
  bench::register_on_devices("matting/closed_form_global_cg_640x480", [](benchmark::State& s, Device d) {
    closed_form(s, d, ClosedFormSolver::GlobalCg);
  });
  bench::register_on_devices("matting/temporal_640x480", [](benchmark::State& s, Device d) { temporal(s, d); });
  bench::register_on_devices("matting/colour_denoise_640x480", colour_denoise);
  bench::register_on_devices("matting/still_alpha_640x480", still_alpha);
  if (cuda_available())
    benchmark::RegisterBenchmark("matting/temporal_cg_launch_640x480/cuda",
                                 [](benchmark::State& s) { temporal(s, Device::CUDA, bench::cg_launch(s)); })
        ->Apply(bench::cg_launch_sweep)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("matting/temporal_plan_640x480/cpu", [](benchmark::State& s) { temporal_plan(s, Device::CPU); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("matting/temporal_plan_blocks_640x480/cpu",
                               [](benchmark::State& s) { temporal_plan(s, Device::CUDA); })
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("matting/closed_form_global_640x480/cpu", closed_form_global)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  return true;
}();
}  // namespace
