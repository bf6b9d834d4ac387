// Foreground extraction stages 1-3 at 640x480 (thesis 4.2-4.4), per stage and in total, on every
// device. Stage cases use device-resident data; the "total_with_transfers" case uploads the
// frame, runs all three stages and downloads every output, as `tele3d matte` does.
#include <cmath>
#include <cstdint>

#include "bench_util.h"
#include "core/frame.h"
#include "matting/foreground_pipeline.h"

namespace {
using namespace t3d;

constexpr int kW = 640, kH = 480;

// A person-sized box 1.5 m in front of a wall at 3 m, with its occlusion shadow, colour noise
// and sparse dropouts; the box shifts with `t`.
Frame scene(int t, bool with_box) {
  Frame f;
  f.index = t;
  f.color = Image<Rgb8>(kW, kH, Device::CPU);
  f.depth = Image<std::uint16_t>(kW, kH, Device::CPU);
  const int x0 = 200 + (t % 40), x1 = x0 + 160, y0 = 80, y1 = 460;
  const int shadow = int(580 * 0.075 * (1 / 1.5 - 1 / 3.0));
  std::uint32_t h = 12345u + unsigned(t);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      h = h * 1664525u + 1013904223u;
      const int n = int(h >> 29) - 4;
      const bool box = with_box && x >= x0 && x < x1 && y >= y0 && y < y1;
      const bool sh = with_box && x >= x1 && x < x1 + shadow && y >= y0 && y < y1;
      const int base = box ? 70 : 190;
      f.color(x, y) = {std::uint8_t(base + n), std::uint8_t(base + 10 + n), std::uint8_t(base - 20 + n)};
      f.depth(x, y) = sh || ((h >> 8) % 500 == 0) ? 0 : std::uint16_t(box ? 1500 : 3000);
    }
  return f;
}

SequenceInfo info() {
  SequenceInfo s;
  s.width = kW;
  s.height = kH;
  s.intrinsics = {580, 580, 319.5f, 239.5f};
  s.frames = 1000;
  s.background_frames = 30;
  return s;
}

Frame to(const Frame& f, Device d) {
  Frame o;
  o.color = f.color.to(d);
  o.depth = f.depth.to(d);
  o.index = f.index;
  return o;
}

void stage(benchmark::State& state, Device d, int which) {
  const Frame a = to(scene(0, true), d), b = to(scene(1, true), d), c = to(scene(2, true), d);
  matting::Preprocessor pre;
  matting::BackgroundModel bg;
  matting::TrimapGenerator tri;
  const matting::ShadowGeometry g{580.f, 0.075f, 1000.f};
  const DepthToDisparity disp = g.disparity();
  Image<std::uint16_t> filled;
  Image<std::uint8_t> cls, mc, md, ahead, deviation, chroma, mask, trimap;
  // The depth-gated colour shadow test reads the NMD classes: all valid while learning.
  const Image<std::uint8_t> all_valid = Image<std::uint8_t>(kW, kH, std::uint8_t(0)).to(d);
  for (int t = 0; t < 30; ++t) {  // learn a background first
    const Frame f = to(scene(t, false), d);
    bg.process(f.color, f.depth, disp, mc, md, &all_valid, &ahead);
  }
  // The preprocessing reads the learned depth model (its background rule), as in the pipeline.
  const matting::DepthBackground model{&bg.depth_model(), bg.options().depth.nmixtures};
  pre.process(&a, b, &c, g, filled, cls, model);
  // As the pipeline's stage 1: the masks, then the chroma map of the silhouette refinement.
  const matting::TrimapOptions& topt = tri.options();
  auto background = [&] {
    bg.process(b.color, filled, disp, mc, md, &cls, &ahead, &deviation);
    bg.chroma_foreground(b.color, topt.silhouette_chroma, topt.silhouette_chroma_relative, chroma);
  };
  background();
  synchronize(d);
  for (auto _ : state) {
    if (which == 0) pre.process(&a, b, &c, g, filled, cls, model);
    if (which == 1) background();
    if (which == 2) tri.process(mc, md, mask, trimap, {&ahead, &cls, &deviation, nullptr, 0, &chroma});
    synchronize(d);
  }
}

void total(benchmark::State& state, Device d) {
  matting::ForegroundOptions o;
  o.device = d;
  matting::ForegroundPipeline p(info(), o);
  Frame frames[4];
  for (int i = 0; i < 4; ++i) frames[i] = scene(i, true);
  for (int t = 0; t < 32; ++t) p.push(scene(t, false));
  int t = 0;
  for (auto _ : state) {
    auto r = p.push(frames[t++ % 4]);
    if (r) {
      auto host = r->to(Device::CPU);
      benchmark::DoNotOptimize(host.trimap.data());
    }
  }
}

T3D_BENCH_REGISTER(foreground)() {
  bench::register_on_devices("foreground/preprocess_640x480",
                             [](benchmark::State& s, Device d) { stage(s, d, 0); });
  bench::register_on_devices("foreground/background_640x480",
                             [](benchmark::State& s, Device d) { stage(s, d, 1); });
  bench::register_on_devices("foreground/trimap_640x480",
                             [](benchmark::State& s, Device d) { stage(s, d, 2); });
  bench::register_on_devices("foreground/total_with_transfers_640x480", total);
  return true;
}();
}  // namespace
