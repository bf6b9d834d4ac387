#pragma once
// Shared helpers for benchmark cases: every case is registered once per available device, and
// GPU cases time with the host clock after a device synchronize (uploads/downloads included
// where the case name says "transfers").
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/device.h"
#include "kernels/matting/block_matting.h"

namespace t3d::bench {

// Registers fn(state, device) as "<name>/<device>" for every available device.
template <class F>
void register_on_devices(const std::string& name, F fn) {
  for (Device d : available_devices()) {
    benchmark::RegisterBenchmark((name + "/" + to_string(d)).c_str(),
                                 [fn, d](benchmark::State& s) { fn(s, d); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

// The CUDA CG launch shapes that the matting sweeps time: one launch for all blocks (512 threads:
// one block per multiprocessor at the kernel's 128 registers; 256 or 128: two or three); the largest
// blocks in a concurrent launch of their own; and those blocks each on a cluster of 4 or 8
// thread blocks; each with factored window records (the default) and some with the dense ones;
// and p, A p in global memory for every block (shared_vars 0: native global double atomics
// instead of the shared-memory compare-and-swap loops) (CudaCgLaunch's fields in order).
inline void cg_launch_sweep(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "shared_vars", "big_blocks", "big_threads", "cluster", "factored"});
  const std::vector<std::vector<std::int64_t>> shapes = {
      {512, 4608, 0, 1024, 0, 0}, {512, 4608, 0, 1024, 0, 1}, {256, 4608, 0, 1024, 0, 1},
      {128, 4608, 0, 1024, 0, 1}, {256, 2304, 0, 1024, 0, 1}, {512, 7168, 0, 1024, 0, 1},
      {512, 4608, 8, 1024, 0, 1}, {512, 4608, 32, 512, 4, 1}, {512, 4608, 32, 512, 4, 0},
      {512, 0, 0, 1024, 0, 1}, {512, 4608, 16, 512, 4, 1}, {512, 4608, 8, 512, 8, 1},
      {512, 4608, 4, 512, 8, 1},
      // clusters with p and A p in global memory (the default since eb2253e)
      {512, 0, 1, 512, 8, 1}, {512, 0, 2, 512, 8, 1}, {512, 0, 4, 512, 8, 1}, {512, 0, 8, 512, 4, 1},
      {512, 0, 16, 512, 4, 1}};
  for (const auto& a : shapes) b->Args(a);
}
inline CudaCgLaunch cg_launch(const benchmark::State& s) {
  return {int(s.range(0)), int(s.range(1)), int(s.range(2)), int(s.range(3)), int(s.range(4)), s.range(5) != 0};
}

}  // namespace t3d::bench

// Runs `body` at static-initialisation time (registration of benchmark cases).
#define T3D_BENCH_REGISTER(id) static const bool t3d_bench_registered_##id = []
