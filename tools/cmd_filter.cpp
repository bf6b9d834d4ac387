// tele3d filter --in SEQ --out DIR --method NAME [--backend cpu|cuda] [--param k=v]... [--debug]
// Filters every frame's depth with one method and writes a native sequence (colour copied).
// With --debug (msda) also debug/scale/NNNNNN.png (window side, 8-bit), debug/labels/NNNNNN.png
// (colour: hole black, noise red, boundary yellow, region grey, filled blue) and
// debug/eigen/NNNNNN.png (hue = e1 orientation, black = no dominant direction).
#include <cmath>
#include <filesystem>

#include "baselines/filter_methods.h"
#include "command_registry.h"
#include "core/errors.h"
#include "io/cli_options.h"
#include "io/image_io.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "progress.h"

namespace {
using namespace t3d;

struct FilterArgs {
  std::string in, out, method = "msda", backend = "cpu";
  std::vector<std::string> params;
  io::InputOptions input;
  bool debug = false, force = false;
};

Rgb8 hue(float deg) {  // HSV (deg, 1, 1) -> RGB
  const float h = std::fmod(deg, 360.f) / 60.f;
  const float f = h - std::floor(h);
  const auto c = [](float v) { return std::uint8_t(std::lround(255.f * v)); };
  switch (int(h) % 6) {
    case 0: return {255, c(f), 0};
    case 1: return {c(1 - f), 255, 0};
    case 2: return {0, 255, c(f)};
    case 3: return {0, c(1 - f), 255};
    case 4: return {c(f), 0, 255};
    default: return {255, 0, c(1 - f)};
  }
}

void write_debug(const std::filesystem::path& dir, int index, const depth::DebugMaps& m) {
  const std::string name = io::frame_name(index) + ".png";
  Image<std::uint8_t> scale(m.scale.width(), m.scale.height(), Device::CPU);
  for (std::size_t i = 0; i < scale.size(); ++i)
    scale.data()[i] = std::uint8_t(std::min(255, m.scale.data()[i] * 5));  // side 51 -> 255
  io::write_u8(dir / "scale" / name, scale);
  static const Rgb8 palette[5] = {{0, 0, 0}, {230, 30, 30}, {240, 220, 40}, {150, 150, 150},
                                  {40, 90, 230}};
  Image<Rgb8> labels(m.labels.width(), m.labels.height(), Device::CPU);
  for (std::size_t i = 0; i < labels.size(); ++i) labels.data()[i] = palette[m.labels.data()[i] % 5];
  io::write_color(dir / "labels" / name, labels);
  Image<Rgb8> eig(m.e1.width(), m.e1.height(), Device::CPU);
  for (std::size_t i = 0; i < eig.size(); ++i) {
    const Vec2f e = m.e1.data()[i];
    if (e.x == 0.f && e.y == 0.f) {
      eig.data()[i] = {0, 0, 0};
      continue;
    }
    float a = std::atan2(e.y, e.x) * 180.f / 3.14159265f;  // orientation, mod 180
    if (a < 0) a += 180.f;
    eig.data()[i] = hue(2.f * a);
  }
  io::write_color(dir / "eigen" / name, eig);
}

void run_filter(const FilterArgs& a) {
  const Device backend = device_from_string(a.backend);
  const auto params = depth::parse_params(a.params);
  auto filter = baselines::make_filter(a.method, params, backend);  // UsageError before any I/O
  filter->set_debug(a.debug);
  auto reader = io::open_sequence(a.in, a.input.reader());
  const auto [begin, end] = a.input.range(reader->size());
  SequenceInfo info = reader->info();
  io::SequenceWriter writer(a.out, info, a.force);
  const std::filesystem::path dbg = writer.temp_path() / "debug";
  if (a.debug) {
    for (const char* sub : {"scale", "labels", "eigen"})
      std::filesystem::create_directories(dbg / sub);
  }
  if (filter->device() != backend)
    tools::info(a.method + " has no " + to_string(backend) + " backend: running on the CPU");
  tools::Progress progress("filter " + a.method, end - begin);
  Frame out;
  for (int i = begin; i < end; ++i) {
    const Frame in = reader->read(i);
    filter->process(in, out);
    out.index = i - begin;
    writer.write(out);
    if (a.debug)
      if (const auto* maps = filter->debug_maps()) write_debug(dbg, i - begin, *maps);
    progress.update(i - begin + 1);
  }
  progress.finish();
  writer.commit();
  tools::info("wrote " + std::to_string(end - begin) + " frames to " + a.out);
}

void setup_filter(CLI::App& sub) {
  auto a = std::make_shared<FilterArgs>();
  sub.add_option("--in", a->in, "input sequence (any supported format)")->required();
  sub.add_option("--out", a->out, "output folder (native sequence)")->required();
  std::string names;
  for (const auto& n : baselines::filter_method_names()) names += (names.empty() ? "" : ", ") + n;
  sub.add_option("--method", a->method, "filter method: " + names)->capture_default_str();
  sub.add_option("--backend", a->backend, "cpu | cuda")->capture_default_str();
  sub.add_option("--param", a->params, "method option key=value (repeatable); see src/depth/README.md");
  sub.add_flag("--debug", a->debug, "msda: also write scale map, labels and eigenvector map PNGs");
  sub.add_flag("--force", a->force, "replace an existing output folder");
  io::add_input_options(sub, a->input);
  sub.callback([a] { run_filter(*a); });
}

}  // namespace

T3D_REGISTER_COMMAND(filter, "filter the depth of a sequence (msda and baselines)", setup_filter);
