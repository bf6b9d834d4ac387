#pragma once
// Names of the depth-filter benchmarks (benchmarks/bench_depth.cpp registers "<name>/<device>",
// Google Benchmark may append "/real_time"); `tele3d reproduce filter` reads GPU timings from
// their JSON output by these names, so the two cannot drift apart.
namespace t3d::depth::bench_names {
constexpr const char* kMsdaMultiscale = "depth/msda_multiscale_640x480";
constexpr const char* kMsdaDirection = "depth/msda_direction_640x480";
constexpr const char* kMsdaFilter = "depth/msda_filter_640x480";
constexpr const char* kMsdaStages = "depth/msda_stages_640x480";  // 3 stages, device-resident
constexpr const char* kMsdaTransfers = "depth/msda_total_transfers_640x480";
constexpr const char* kBilateralTransfers = "depth/bilateral_kinfu_transfers_640x480";
}  // namespace t3d::depth::bench_names
