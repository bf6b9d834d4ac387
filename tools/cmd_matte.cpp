// tele3d matte: foreground extraction of a sequence (thesis ch. 4). Stages 1-3 write the masks,
// the hole-filled depth, the NMD classes and the trimap of every frame:
//   OUT/mask_color/ mask_depth/ mask/ trimap/ (8-bit PNG, 0/255; trimap 0/128/255),
//   OUT/depth_filled/ (16-bit PNG, the input's depth units), OUT/nmd_class/ (0 valid, 1 shadow,
//   2 noise), OUT/matte.json (options and per-stage times).
// Stage 4 (`--stages all --method temporal|closed-form|bgsub|freecam|info-flow`): tools/matte_alpha.h
// writes OUT/alpha/ (16-bit) and OUT/foreground/ (F estimate).
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "core/errors.h"
#include "eval/matte_methods.h"
#include "io/image_io.h"
#include "io/output_dir.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "matting/foreground_pipeline.h"
#include "matte_alpha.h"  // stage 4 (matting2)
#include "foreground_cli.h"
#include "progress.h"

namespace {
using namespace t3d;

struct MatteArgs {
  std::string in, out, stages = "trimap", method = "temporal", backend = "cpu";
  std::string fusion = "adaptive";
  int background_frames = -1;
  matting::ForegroundOptions stage_opts;  // the stage options of foreground_cli.h
  bool force = false;
  bool method_given = false;  // --method on the command line (it needs --stages all)
};

void run_matte(const MatteArgs& a) {
  if (a.stages != "trimap" && a.stages != "all")
    throw UsageError("--stages must be trimap or all");
  if (a.method_given && a.stages != "all")
    throw UsageError("--method " + a.method + " needs --stages all (stages 1-3 have no matting method)");
  auto reader = io::open_sequence(a.in);
  const SequenceInfo& info = reader->info();
  tools::validate_stage_options(a.stage_opts);
  matting::ForegroundOptions fo = a.stage_opts;
  fo.device = device_from_string(a.backend);
  fo.trimap.fusion = matting::fusion_from_string(a.fusion);
  fo.background_frames = a.background_frames;
  fo.time_stages = true;
  fo.plate_likeness = a.stages == "all" && eval::matte_methods_use_plate({a.method});
  if (fo.background_frames < 0 && info.background_frames < 1)
    throw UsageError(info.path + " gives no background_frames; pass --background-frames");
  matting::ForegroundPipeline pipeline(info, fo);
  if (info.frames < pipeline.background_frames())
    throw InputError(info.path, "has " + std::to_string(info.frames) + " frames, fewer than its " +
                                    std::to_string(pipeline.background_frames()) +
                                    " background-learning frames");

  io::OutputDir out(a.out, a.force);
  std::unique_ptr<tools::MatteAlpha> stage4;  // matting2: alpha/ and foreground/ (matte_alpha.h)
  if (a.stages == "all") stage4 = std::make_unique<tools::MatteAlpha>(a.method, fo.device, out.path());
  for (const char* d : {"mask_color", "mask_depth", "mask", "trimap", "depth_filled", "nmd_class"})
    std::filesystem::create_directories(out / d);
  auto write = [&](const matting::ForegroundResult& dev) {
    const auto r = dev.to(Device::CPU);
    const std::string name = io::frame_name(r.index) + ".png";
    io::write_u8(out / "mask_color" / name, r.mask_color);
    io::write_u8(out / "mask_depth" / name, r.mask_depth);
    io::write_u8(out / "mask" / name, r.mask);
    io::write_u8(out / "trimap" / name, r.trimap);
    io::write_u16(out / "depth_filled" / name, r.depth_filled);
    io::write_u8(out / "nmd_class" / name, r.nmd_class);
    if (stage4) stage4->push(dev);
  };
  tools::Progress progress("matte", info.frames);
  for (int i = 0; i < info.frames; ++i) {
    Frame f = reader->read(i);
    f.index = i;
    if (f.color.width() != f.depth.width() || f.color.height() != f.depth.height())
      throw InputError(info.path, "frame " + std::to_string(i) + ": colour " +
                                      std::to_string(f.color.width()) + "x" +
                                      std::to_string(f.color.height()) + " and depth " +
                                      std::to_string(f.depth.width()) + "x" +
                                      std::to_string(f.depth.height()) + " differ in size");
    if (stage4) stage4->add_frame(f);
    if (auto r = pipeline.push(f)) write(*r);
    progress.update(i + 1);
  }
  if (auto r = pipeline.flush()) write(*r);
  if (stage4) stage4->finish();
  progress.finish();

  const auto& t = pipeline.times();
  const double n = std::max(1, t.frames);
  nlohmann::json meta = {{"sequence", info.path},
                         {"frames", info.frames},
                         {"background_frames", pipeline.background_frames()},
                         {"stages", a.stages},
                         {"fusion", a.fusion},
                         {"stage_options", tools::stage_options_json(a.stage_opts)},
                         {"backend", a.backend},
                         {"latency_frames", matting::ForegroundPipeline::kLatencyFrames},
                         {"stages_ms", {{"upload", t.upload / n},
                                        {"preprocess", t.preprocess / n},
                                        {"background", t.background / n},
                                        {"trimap", t.trimap / n}}}};
  if (stage4) meta["stages_ms"]["matting"] = stage4->ms_per_frame(), meta["method"] = a.method;
  std::ofstream(out / "matte.json") << meta.dump(2) << "\n";
  out.commit();
  tools::info("matte: wrote " + std::to_string(info.frames) + " frames to " + a.out);
}

void setup_matte(CLI::App& sub) {
  auto a = std::make_shared<MatteArgs>();
  sub.add_option("--in", a->in, "input sequence")->required();
  sub.add_option("--out", a->out, "output folder")->required();
  sub.add_option("--stages", a->stages, "trimap (stages 1-3) | all (with alpha matting)");
  CLI::Option* method = sub.add_option("--method", a->method, "alpha matting method for --stages all");
  sub.add_option("--backend", a->backend, "cpu | cuda");
  sub.add_option("--fusion", a->fusion, "colour/depth mask fusion: adaptive | intersection | union");
  sub.add_option("--background-frames", a->background_frames,
                 "background-only leading frames (default: the sequence's)");
  tools::add_stage_options(sub, a->stage_opts);
  sub.add_flag("--force", a->force, "replace an existing output folder");
  sub.callback([a, method] {
    a->method_given = method->count() > 0;
    run_matte(*a);
  });
}

T3D_REGISTER_COMMAND(matte, "foreground extraction: masks, hole-filled depth, trimap (thesis ch. 4)",
                     setup_matte);
}  // namespace
