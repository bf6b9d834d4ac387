#pragma once
// Writes a native tele3d sequence folder (DESIGN.md "Data on disk") atomically via OutputDir:
// nothing appears at `out` until commit(); a writer destroyed before commit() leaves nothing.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "core/frame.h"
#include "core/ground_truth.h"
#include "core/sequence_info.h"
#include "io/output_dir.h"

namespace t3d::io {

class SequenceWriter {
 public:
  // `info` gives width, height, fps, depth_scale, intrinsics, background_frames, sensor; its
  // `frames` is ignored (the number written is stored). Intrinsics are validated here.
  SequenceWriter(const std::filesystem::path& out, SequenceInfo info, bool force);
  // Frames in order: color/NNNNNN.png (8-bit RGB), depth/NNNNNN.png (16-bit); when gt is given
  // and non-empty: gt/depth/NNNNNN.exr (float metres), gt/alpha/NNNNNN.png (16-bit, alpha*65535
  // rounded), gt/foreground/NNNNNN.png, gt/nmd/NNNNNN.png (8-bit labels), gt/object_id/NNNNNN.png
  // (16-bit). Empty gt images are skipped. Frame sizes must match info's width and height.
  void write(const Frame& frame, const GroundTruthFrame* gt = nullptr);
  void set_meta(const nlohmann::json& meta);  // written to gt/meta.json on commit
  void commit();  // writes sequence.json (frames = number written) and renames into place

  int frames_written() const { return frames_; }
  const std::filesystem::path& final_path() const { return dir_.final_path(); }
  // The temporary folder being written (for callers adding extra files before commit()).
  const std::filesystem::path& temp_path() const { return dir_.path(); }

 private:
  OutputDir dir_;
  SequenceInfo info_;
  nlohmann::json meta_;
  int frames_ = 0;
};

// "000042"
std::string frame_name(int index);
// The sequence.json object of `info` (with frames = info.frames).
nlohmann::json sequence_json(const SequenceInfo& info);

}  // namespace t3d::io
