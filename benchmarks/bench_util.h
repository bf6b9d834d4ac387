#pragma once
// Shared helpers for benchmark cases: every case is registered once per available device, and
// GPU cases time with the host clock after a device synchronize (uploads/downloads included
// where the case name says "transfers").
#include <benchmark/benchmark.h>

#include <string>

#include "core/device.h"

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

}  // namespace t3d::bench

// Runs `body` at static-initialisation time (registration of benchmark cases).
#define T3D_BENCH_REGISTER(id) static const bool t3d_bench_registered_##id = []
