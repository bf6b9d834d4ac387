// tele3d info PATH: what a sequence is (format, frames, resolution, intrinsics, depth scale) and
// what its depth looks like (range and median in metres, valid fraction) in the first frame or,
// with --all, in every frame.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "io/cli_options.h"
#include "io/depth_stats.h"
#include "io/sequence_reader.h"
#include "progress.h"

namespace {

struct InfoArgs {
  std::string path;
  t3d::io::InputOptions input;
  bool json = false;
  bool all = false;
};

void run_info(const InfoArgs& a) {
  using namespace t3d;
  auto reader = io::open_sequence(a.path, a.input.reader());
  const SequenceInfo& s = reader->info();
  io::DepthHistogram hist;
  const int n = a.all ? s.frames : 1;
  tools::Progress progress("info", n);
  for (int i = 0; i < n; ++i) {
    hist.add(reader->read(i));
    progress.update(i + 1);
  }
  progress.finish();
  const io::DepthStats d = hist.stats();
  const bool gt = reader->ground_truth(0).has_value();
  if (a.json) {
    nlohmann::json j = {
        {"path", a.path},
        {"format", s.format},
        {"frames", s.frames},
        {"width", s.width},
        {"height", s.height},
        {"fps", s.fps},
        {"depth_scale", s.depth_scale},
        {"intrinsics", {{"fx", s.intrinsics.fx}, {"fy", s.intrinsics.fy}, {"cx", s.intrinsics.cx}, {"cy", s.intrinsics.cy}}},
        {"sensor", s.sensor},
        {"background_frames", s.background_frames},
        {"ground_truth", gt},
        {"depth", {{"frames_measured", n}, {"min_m", d.min_m}, {"max_m", d.max_m}, {"median_m", d.median_m},
                   {"valid_fraction", d.valid_fraction()}}},
        {"notes", reader->notes()}};
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::printf("path          %s\n", a.path.c_str());
  std::printf("format        %s\n", s.format.c_str());
  std::printf("sensor        %s\n", s.sensor.c_str());
  std::printf("frames        %d (background %d)%s\n", s.frames, s.background_frames, gt ? ", with ground truth" : "");
  std::printf("resolution    %d x %d at %.3g fps\n", s.width, s.height, s.fps);
  std::printf("intrinsics    fx %.6g  fy %.6g  cx %.6g  cy %.6g\n", s.intrinsics.fx, s.intrinsics.fy,
              s.intrinsics.cx, s.intrinsics.cy);
  std::printf("depth scale   %.6g units per metre\n", s.depth_scale);
  std::printf("depth         %s: min %.4f m, max %.4f m, median %.4f m over valid pixels\n",
              a.all ? "all frames" : "first frame", d.min_m, d.max_m, d.median_m);
  std::printf("valid         %.4f of %llu pixels\n", d.valid_fraction(), (unsigned long long)d.pixels);
  for (const auto& note : reader->notes()) std::printf("note          %s\n", note.c_str());
}

void setup_info(CLI::App& sub) {
  auto a = std::make_shared<InfoArgs>();
  sub.add_option("path", a->path, "sequence folder or file (native, TUM, NYU, SUN, PCL, ICL, pairs)")->required();
  t3d::io::add_input_options(sub, a->input, false);
  sub.add_flag("--json", a->json, "print JSON instead of text");
  sub.add_flag("--all", a->all, "depth statistics over all frames (default: the first frame)");
  sub.callback([a] { run_info(*a); });
}

}  // namespace

T3D_REGISTER_COMMAND(info, "describe a sequence: format, frames, resolution, intrinsics, depth range", setup_info);
