// tele3d convert IN OUT: any readable sequence to the native tele3d folder (DESIGN.md), with an
// optional frame range. Atomic: OUT appears only when every frame was read and written; a bad
// input frame leaves no OUT. Ground truth and gt/meta.json of a native input are kept.
#include <filesystem>

#include "command_registry.h"
#include "core/errors.h"
#include "io/cli_options.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "progress.h"

namespace fs = std::filesystem;

namespace {

struct ConvertArgs {
  std::string in, out;
  t3d::io::InputOptions input;
  bool force = false;
};

void run_convert(const ConvertArgs& a) {
  using namespace t3d;
  if (a.out.empty()) throw UsageError("empty output path");
  auto reader = io::open_sequence(a.in, a.input.reader());  // the writer refuses an OUT that overlaps IN
  const auto [begin, end] = a.input.range(reader->size());
  SequenceInfo info = reader->info();
  info.background_frames = std::max(0, info.background_frames - begin);
  if (info.sensor.empty()) info.sensor = info.format;
  io::SequenceWriter writer(a.out, info, a.force);
  tools::Progress progress("convert", end - begin);
  for (int i = begin; i < end; ++i) {
    const Frame f = reader->read(i);
    const auto gt = reader->ground_truth(i);
    writer.write(f, gt ? &*gt : nullptr);
    progress.update(i - begin + 1);
  }
  progress.finish();
  const nlohmann::json meta = reader->meta();
  if (!meta.is_null()) writer.set_meta(meta);
  writer.commit();
  for (const auto& note : reader->notes()) tools::info("note: " + note);
  tools::info("wrote " + std::to_string(end - begin) + " frames (" + info.format + " -> tele3d) to " + a.out);
}

void setup_convert(CLI::App& sub) {
  auto a = std::make_shared<ConvertArgs>();
  sub.add_option("in", a->in, "input sequence (native, TUM, NYU, SUN, PCL, ICL, pairs)")->required();
  sub.add_option("out", a->out, "output folder (native tele3d sequence)")->required();
  t3d::io::add_input_options(sub, a->input, true);
  sub.add_flag("--force", a->force, "replace OUT if it exists");
  sub.callback([a] { run_convert(*a); });
}

}  // namespace

T3D_REGISTER_COMMAND(convert, "convert any readable sequence to the native tele3d folder", setup_convert);
