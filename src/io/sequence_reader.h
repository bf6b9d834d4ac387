#pragma once
// Reading recorded RGB-D sequences in any supported format, frame by frame.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/frame.h"
#include "core/ground_truth.h"
#include "core/sequence_info.h"

namespace t3d::io {

struct ReaderOptions {
  std::string format = "auto";  // auto | tele3d | tum | nyu | sun | pcl | icl | pairs
  float depth_scale = 0.f;      // override, units per metre of the stored values (raw-16 formats);
                                // pairs: 0 -> 1000 (millimetres)
  std::optional<Intrinsics> intrinsics;  // override the format's default intrinsics
};

class SequenceReader {
 public:
  virtual ~SequenceReader() = default;
  virtual const SequenceInfo& info() const = 0;
  int size() const { return info().frames; }
  // Frame `index` (0-based) on the CPU. Throws InputError naming the file on bad data.
  virtual Frame read(int index) = 0;
  // Ground truth of frame `index`, when the sequence has it (native synthetic sequences).
  virtual std::optional<GroundTruthFrame> ground_truth(int /*index*/) { return std::nullopt; }
  // Scene-level ground truth (gt/meta.json); null when absent.
  virtual nlohmann::json meta() const { return nullptr; }
  // Assumptions the reader made (default intrinsics of an unknown sensor, a list longer than the
  // files present, ...), for `tele3d info` and logs.
  virtual std::vector<std::string> notes() const { return {}; }
};

// Opens `path` with the reader for `options.format` (detected from the path when "auto").
// Throws InputError for a missing path, an unknown layout or inconsistent metadata.
std::unique_ptr<SequenceReader> open_sequence(const std::string& path,
                                              const ReaderOptions& options = {});

// The format open_sequence() would pick for `path` with format "auto".
std::string detect_format(const std::string& path);

}  // namespace t3d::io
