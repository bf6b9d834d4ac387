#pragma once
// Internal: the concrete readers behind open_sequence() (sequence_reader.h).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/sequence_reader.h"

namespace t3d::io::detail {

std::unique_ptr<SequenceReader> open_native(const std::string& path, const ReaderOptions& o);
// TUM RGB-D folder (rgb.txt + depth.txt, or associations.txt); `path` may also name the list file.
std::unique_ptr<SequenceReader> open_tum(const std::string& path, const ReaderOptions& o);
// Folders of colour/depth file pairs (or one file of a pair): nyu, sun, pcl, icl, pairs, and the
// single-frame TUM layout (X_color.png + X_depth.png).
std::unique_ptr<SequenceReader> open_pairs(const std::string& path, const std::string& format,
                                           const ReaderOptions& o);
// The pair-folder format of a folder or single file (nyu, sun, pcl, icl, tum, pairs); throws
// InputError when nothing readable is there.
std::string detect_pairs_format(const std::filesystem::path& path);

// How the stored depth values map to the decoded uint16 depth.
enum class DepthEncoding {
  kRaw16,         // stored = depth in depth_scale units (PCL/ICL/pairs mm)
  kTum16,         // as kRaw16 (TUM 5000/m), but 65535 (13.1 m, beyond any Kinect) is saturation:
                  // no measurement (0). TUM-style recordings of other sensors do saturate there.
  kNyuDisparity,  // NYU raw PGM: Kinect disparity, depth_m = 351.3 / (1092.5 - d), d >= 2047 invalid
  kSunRotated,    // SUN RGB-D: mm = (d >> 3) | (d << 13) in 16 bits
};

// The defaults of each format (README of the shared data; the datasets' own toolboxes).
struct FormatDefaults {
  float depth_scale;      // units per metre of the decoded depth
  Intrinsics intrinsics;  // when fx == 0: derived from the image size
  const char* sensor;
  DepthEncoding encoding;
};
FormatDefaults format_defaults(const std::string& format);

struct FrameFiles {
  std::filesystem::path color, depth;
  double timestamp = 0;  // seconds; < 0: index / fps
};

// The common reader of listed colour/depth files. `info` has format, path, fps, depth_scale,
// intrinsics (fx == 0: 525 525 (w-1)/2 (h-1)/2 after the first frame) and sensor; width, height
// and frames are filled from the first frame and the list. Options are already applied.
std::unique_ptr<SequenceReader> make_file_list_reader(SequenceInfo info, std::vector<FrameFiles> files,
                                                      DepthEncoding encoding,
                                                      std::vector<std::string> notes);

// Decoders (exposed for tests): NYU raw PGM -> uint16 mm; SUN rotated PNG value -> mm.
Image<std::uint16_t> read_nyu_disparity_pgm(const std::filesystem::path& path, Image<std::uint16_t>* raw = nullptr);
inline std::uint16_t sun_to_mm(std::uint16_t d) { return std::uint16_t((d >> 3) | (d << 13)); }
// depth in mm from a raw NYU disparity, 0 when invalid (d >= 2047, or not representable).
std::uint16_t nyu_disparity_to_mm(std::uint16_t d);

}  // namespace t3d::io::detail
