// tele3d_host_bench: CPU msda against OpenCV's cv::bilateralFilter (d = 11, 32F) in the same
// run, for the ratio the thesis' comparison needs (aim: msda <= 3x the OpenCV bilateral).
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "bench_depth_scene.h"
#include "depth/bilateral.h"
#include "depth/msda.h"

namespace {
using namespace t3d;

void BM_msda_cpu(benchmark::State& state) {
  Frame in, out;
  in.depth = bench::depth_scene_640x480();
  in.depth_scale = 1000.f;
  depth::MsdaFilter f({}, Device::CPU);
  for (auto _ : state) f.process(in, out);
}
// Per stage on the CPU (stage 1 includes its integral image, stage 2 the DoG and tensor integral).
void BM_msda_cpu_stage(benchmark::State& state) {
  const auto in = bench::depth_scene_640x480();
  Image<std::uint16_t> out(640, 480, Device::CPU);
  depth::MsdaPipeline p({}, Device::CPU);
  p.run(in.view(), out.view(), 1000.f);
  for (auto _ : state) {
    if (state.range(0) == 1) p.multiscale(in.view(), 1000.f);
    if (state.range(0) == 2) p.direction(in.view());
    if (state.range(0) == 3) p.filter(in.view(), out.view(), 1000.f);
  }
}
void BM_bilateral_kinfu_cpu(benchmark::State& state) {
  Frame in, out;
  in.depth = bench::depth_scene_640x480();
  in.depth_scale = 1000.f;
  depth::BilateralKinfuFilter f("bilateral-kinfu", {}, Device::CPU);
  for (auto _ : state) f.process(in, out);
}
void BM_opencv_bilateral_d11(benchmark::State& state) {
  const auto d = bench::depth_scene_640x480();
  cv::Mat m(480, 640, CV_16UC1, const_cast<std::uint16_t*>(d.data())), f, o;
  for (auto _ : state) {
    m.convertTo(f, CV_32F);  // bilateralFilter takes 8U or 32F
    cv::bilateralFilter(f, o, 11, 30.0, 4.5);
    benchmark::DoNotOptimize(o.data);
  }
}
BENCHMARK(BM_msda_cpu)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_msda_cpu_stage)->DenseRange(1, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_bilateral_kinfu_cpu)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_opencv_bilateral_d11)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
