#include "io/sequence_writer.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/errors.h"
#include "io/image_io.h"

namespace fs = std::filesystem;

namespace t3d::io {

std::string frame_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06d", index);
  return buf;
}

nlohmann::json sequence_json(const SequenceInfo& info) {
  return {{"format", "tele3d-sequence"},
          {"version", 1},
          {"width", info.width},
          {"height", info.height},
          {"fps", info.fps},
          {"depth_scale", info.depth_scale},
          {"intrinsics",
           {{"fx", info.intrinsics.fx}, {"fy", info.intrinsics.fy}, {"cx", info.intrinsics.cx},
            {"cy", info.intrinsics.cy}}},
          {"frames", info.frames},
          {"background_frames", info.background_frames},
          {"sensor", info.sensor},
          // Structured-light geometry: quantization steps and shadow widths derive from these.
          {"baseline_m", info.baseline_m},
          {"disparity_subpixel", info.disparity_subpixel}};
}

SequenceWriter::SequenceWriter(const fs::path& out, SequenceInfo info, bool force)
    : dir_(out, force), info_(std::move(info)) {
  info_.intrinsics.validate(out.string() + " (intrinsics to write)");
  if (!(info_.depth_scale > 0) || !std::isfinite(info_.depth_scale))
    throw InputError(out.string(), "depth scale must be positive");
  fs::create_directories(dir_ / "color");
  fs::create_directories(dir_ / "depth");
}

namespace {
template <typename T>
void check_size(const Image<T>& im, const SequenceInfo& info, const char* what, int index) {
  if (im.width() != info.width || im.height() != info.height)
    throw InputError(what, "frame " + std::to_string(index) + " is " + std::to_string(im.width()) +
                               "x" + std::to_string(im.height()) + ", the sequence is " +
                               std::to_string(info.width) + "x" + std::to_string(info.height));
}
}  // namespace

void SequenceWriter::write(const Frame& frame, const GroundTruthFrame* gt) {
  if (info_.width == 0 && info_.height == 0) {
    info_.width = frame.width();
    info_.height = frame.height();
  }
  check_size(frame.depth, info_, "depth", frames_);
  check_size(frame.color, info_, "colour", frames_);
  const std::string name = frame_name(frames_);
  write_color(dir_ / ("color/" + name + ".png"), frame.color);
  write_u16(dir_ / ("depth/" + name + ".png"), frame.depth);
  if (gt) {
    auto sub = [&](const char* folder) {
      const fs::path d = dir_ / "gt" / folder;
      fs::create_directories(d);
      return d;
    };
    if (!gt->depth.empty()) {
      check_size(gt->depth, info_, "gt depth", frames_);
      write_exr(sub("depth") / (name + ".exr"), gt->depth, "Z");
    }
    if (!gt->alpha.empty()) {
      check_size(gt->alpha, info_, "gt alpha", frames_);
      Image<std::uint16_t> a(gt->alpha.width(), gt->alpha.height());
      for (std::size_t i = 0; i < a.size(); ++i) {
        const float v = gt->alpha.data()[i];
        const float c = v < 0.f ? 0.f : (v > 1.f ? 1.f : v);  // NaN -> 0 via the comparisons below
        a.data()[i] = (v == v) ? std::uint16_t(std::lround(c * 65535.f)) : 0;
      }
      write_u16(sub("alpha") / (name + ".png"), a);
    }
    if (!gt->foreground.empty()) {
      check_size(gt->foreground, info_, "gt foreground", frames_);
      write_color(sub("foreground") / (name + ".png"), gt->foreground);
    }
    if (!gt->nmd_label.empty()) {
      check_size(gt->nmd_label, info_, "gt nmd", frames_);
      write_u8(sub("nmd") / (name + ".png"), gt->nmd_label);
    }
    if (!gt->object_id.empty()) {
      check_size(gt->object_id, info_, "gt object_id", frames_);
      write_u16(sub("object_id") / (name + ".png"), gt->object_id);
    }
  }
  ++frames_;
}

void SequenceWriter::set_meta(const nlohmann::json& meta) { meta_ = meta; }

void SequenceWriter::commit() {
  if (frames_ == 0) throw InputError(dir_.final_path().string(), "no frames to write (empty sequence)");
  SequenceInfo info = info_;
  info.frames = frames_;
  {
    std::ofstream f(dir_ / "sequence.json");
    f << sequence_json(info).dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + (dir_ / "sequence.json").string());
  }
  if (!meta_.is_null()) {
    fs::create_directories(dir_ / "gt");
    std::ofstream f(dir_ / "gt/meta.json");
    f << meta_.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + (dir_ / "gt/meta.json").string());
  }
  dir_.commit();
}

}  // namespace t3d::io
