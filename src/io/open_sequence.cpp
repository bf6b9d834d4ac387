// open_sequence(): picks the reader from ReaderOptions.format, or detects it from the path.
#include <algorithm>

#include "core/errors.h"
#include "io/output_dir.h"
#include "io/image_io.h"
#include "io/readers.h"

namespace fs = std::filesystem;

namespace t3d::io {

namespace {
const char* const kFormats[] = {"tele3d", "tum", "nyu", "sun", "pcl", "icl", "pairs"};
}

std::string detect_format(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty()) throw InputError("", "empty input path");
  if (!fs::exists(p, ec)) throw InputError(path, "does not exist");
  if (fs::is_directory(p, ec)) {
    if (fs::exists(p / "sequence.json")) return "tele3d";
    if (fs::exists(p / "associations.txt") || fs::exists(p / "rgb.txt") || fs::exists(p / "depth.txt"))
      return "tum";
    return detail::detect_pairs_format(p);
  }
  if (p.filename() == "sequence.json") return "tele3d";
  if (p.filename() == "associations.txt" || p.filename() == "rgb.txt" || p.filename() == "depth.txt")
    return "tum";
  return detail::detect_pairs_format(p);
}

std::unique_ptr<SequenceReader> open_sequence(const std::string& path, const ReaderOptions& options) {
  if (path.empty()) throw InputError("", "empty input path");
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "does not exist");
  protect_input(path);  // no output of this process may replace or write into it
  std::string format = options.format.empty() ? "auto" : options.format;
  if (format == "auto") format = detect_format(path);
  if (std::find(std::begin(kFormats), std::end(kFormats), format) == std::end(kFormats))
    throw UsageError("unknown input format \"" + format +
                     "\" (expected auto, tele3d, tum, nyu, sun, pcl, icl or pairs)");
  if (options.intrinsics) options.intrinsics->validate(path + " (intrinsics override)");
  fs::path p(path);
  if (format == "tele3d") {
    if (p.filename() == "sequence.json") p = p.parent_path();
    return detail::open_native(p.string(), options);
  }
  if (format == "tum") {  // falls through to the pair reader for the single-frame layout
    // The list files (rgb.txt, depth.txt, associations.txt), or a folder holding them; else the
    // single-frame layout (X_color.png + X_depth.png) of a TUM frame.
    const bool list = fs::is_directory(p) ? fs::exists(p / "rgb.txt") || fs::exists(p / "associations.txt")
                                          : p.extension() == ".txt";
    if (list) return detail::open_tum(p.string(), options);
  }
  return detail::open_pairs(p.string(), format, options);
}

}  // namespace t3d::io
