// `tele3d synth`: writes a synthetic Kinect-v1 sequence with ground truth (datasets/).
//   tele3d synth --scene actor-1 --out seq/ [--frames N] [--seed S] [--width W --height H]
//                [--param k=v]... [--force] [--no-gt]
//   tele3d synth --list
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command_registry.h"
#include "core/errors.h"
#include "datasets/generator.h"
#include "eval/synthetic_io.h"
#include "io/cli_options.h"
#include "io/image_io.h"
#include "io/sequence_reader.h"
#include "progress.h"

namespace {
using namespace t3d;

struct SynthOptions {
  std::string scene, out;
  int frames = 0, width = 640, height = 480;
  std::uint64_t seed = 1;
  std::vector<std::string> params;
  bool force = false, list = false, no_gt = false;
};

void print_list() {
  for (const auto& p : synth::presets()) {
    std::cout << p.name << "  (" << p.default_frames << " frames)\n    " << p.description << "\n";
    for (const auto& s : p.params) {
      std::cout << "    " << std::left << std::setw(20) << s.name << " ";
      if (s.is_text) std::cout << "default " << s.text;
      else std::cout << "default " << s.value << ", range [" << s.min << ", " << s.max << "]";
      std::cout << ": " << s.help << "\n";
    }
  }
}

// "$TELE3D_DATA/..." -> the data folder (env TELE3D_DATA, default ../shared/data).
std::string expand_data(const std::string& path) {
  const std::string key = "$TELE3D_DATA";
  if (path.rfind(key, 0) != 0) return path;
  const char* env = std::getenv("TELE3D_DATA");
  return std::string(env && *env ? env : "../shared/data") + path.substr(key.size());
}

// An alpha matte from an 8-bit, 16-bit or colour image (first channel), scaled to [0, 1].
Image<float> read_alpha(const std::string& path) {
  Image<float> a;
  try {
    const auto m = io::read_u8(path);
    a = Image<float>(m.width(), m.height(), 0.f);
    for (std::size_t i = 0; i < m.size(); ++i) a.data()[i] = m.data()[i] / 255.f;
    return a;
  } catch (const InputError&) {
  }
  try {
    const auto m = io::read_u16(path);
    a = Image<float>(m.width(), m.height(), 0.f);
    for (std::size_t i = 0; i < m.size(); ++i) a.data()[i] = m.data()[i] / 65535.f;
    return a;
  } catch (const InputError&) {
  }
  const auto c = io::read_color(path);
  a = Image<float>(c.width(), c.height(), 0.f);
  for (std::size_t i = 0; i < c.size(); ++i) a.data()[i] = c.data()[i].r / 255.f;
  return a;
}

std::unique_ptr<synth::SequenceGenerator> make_composite(const synth::GenOptions& o,
                                                         bool size_given) {
  const auto r = synth::resolve_params(*synth::find_preset("composite"), o.params);
  synth::CompositeInputs in;
  const std::string bg = expand_data(r.text.at("background"));
  auto reader = io::open_sequence(bg);
  const int index = int(r["background_frame"]);
  if (index >= reader->size())
    throw UsageError("background_frame " + std::to_string(index) + " is beyond the " +
                     std::to_string(reader->size()) + " frames of " + bg);
  in.background = reader->read(index);
  in.intrinsics = reader->info().intrinsics;
  in.foreground = io::read_color(expand_data(r.text.at("foreground")));
  const std::string ap = expand_data(r.text.at("alpha"));
  in.alpha = read_alpha(ap);
  if (in.alpha.width() != in.foreground.width() || in.alpha.height() != in.foreground.height())
    throw InputError(ap, "alpha size differs from the foreground image's");
  if (size_given && (o.width != in.background.width() || o.height != in.background.height()))
    throw UsageError("scene 'composite' takes the background's size (" +
                     std::to_string(in.background.width()) + "x" +
                     std::to_string(in.background.height()) + "); drop --width/--height");
  return synth::make_composite(std::move(in), o);
}

void setup_synth(CLI::App& sub) {
  auto opt = std::make_shared<SynthOptions>();
  sub.add_option("--scene", opt->scene, "preset name (see --list)");
  sub.add_option("--out", opt->out, "output sequence folder");
  auto* fr = sub.add_option("--frames", opt->frames, "number of frames (default: the preset's)");
  sub.add_option("--seed", opt->seed, "random seed (same seed, same bytes)");
  auto* w = sub.add_option("--width", opt->width, "image width (default 640)");
  auto* h = sub.add_option("--height", opt->height, "image height (default 480)");
  sub.add_option("--param", opt->params, "scene or sensor parameter k=v (repeatable)");
  sub.add_flag("--force", opt->force, "replace an existing output folder");
  sub.add_flag("--list", opt->list, "list the presets and their parameters");
  sub.add_flag("--no-gt", opt->no_gt, "write colour and depth only");
  sub.callback([opt, fr, w, h]() {
    if (opt->list) {
      print_list();
      return;
    }
    if (opt->scene.empty()) throw UsageError("--scene is required (see tele3d synth --list)");
    if (opt->out.empty()) throw UsageError("--out is required");
    if (fr->count() && opt->frames <= 0)
      throw UsageError("--frames must be at least 1, got " + std::to_string(opt->frames));
    synth::GenOptions o;
    o.frames = opt->frames;
    o.seed = opt->seed;
    o.width = opt->width;
    o.height = opt->height;
    o.params = io::parse_params(opt->params);
    if (!synth::find_preset(opt->scene)) synth::make_generator(opt->scene, o);  // throws the list
    auto gen = opt->scene == "composite" ? make_composite(o, w->count() || h->count())
                                         : synth::make_generator(opt->scene, o);
    const SequenceInfo& info = gen->info();
    tools::Progress progress("synth " + opt->scene, info.frames);
    eval::write_synthetic_sequence(*gen, opt->out, opt->force, !opt->no_gt,
                                   [&](int done) { progress.update(done); });
    progress.finish();
    tools::info("wrote " + std::to_string(info.frames) + " frames of '" + opt->scene + "' to " +
                opt->out);
  });
}

T3D_REGISTER_COMMAND(synth, "generate a synthetic Kinect-v1 RGB-D sequence with ground truth",
                     setup_synth);

}  // namespace
