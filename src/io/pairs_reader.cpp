// Folders of colour/depth file pairs: how the files pair up, which format they are, and the
// reader for them (through make_file_list_reader).
//   - subfolders: color/ | rgb/ | image/  beside  depth/, paired by file stem (ICL, SUN layout);
//   - files side by side: <stem>_color|_rgb|_image.<ext> with <stem>_depth.<ext>
//     (TUM_color.png + TUM_depth.png, NYU_color.ppm + NYU_depth.pgm, frame_..._rgb.tiff + frame_..._depth.tiff).
// A path to one file of a pair reads that one frame.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/errors.h"
#include "io/image_io.h"
#include "io/readers.h"

namespace fs = std::filesystem;

namespace t3d::io::detail {
namespace {

const char* const kColorDirs[] = {"color", "rgb", "image"};
const char* const kColorTokens[] = {"_color", "_rgb", "_image"};
const char* const kImageExt[] = {".png", ".jpg", ".jpeg", ".ppm", ".pgm", ".tif", ".tiff", ".bmp"};

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower((unsigned char)c));
  return s;
}
bool is_image(const fs::path& p) {
  const std::string e = lower(p.extension().string());
  return std::find(std::begin(kImageExt), std::end(kImageExt), e) != std::end(kImageExt);
}
std::vector<fs::path> sorted_images(const fs::path& dir) {
  std::vector<fs::path> v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_image(e.path())) v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

struct Layout {
  std::vector<FrameFiles> files;
  fs::path folder;
};

// PCL grabber names: frame_YYYYMMDDTHHMMSS.ffffff_depth.tiff -> seconds of the day.
double pcl_timestamp(const std::string& stem) {
  int H = 0, M = 0;
  double S = 0;
  const auto t = stem.find('T');
  if (t == std::string::npos || std::sscanf(stem.c_str() + t + 1, "%2d%2d%lf", &H, &M, &S) != 3) return -1;
  return H * 3600.0 + M * 60.0 + S;
}

Layout find_pairs(const fs::path& path) {
  std::error_code ec;
  Layout L;
  fs::path only;  // a single file asked for
  L.folder = path;
  if (!fs::is_directory(path, ec)) {
    require_file(path);
    only = path;
    L.folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  }
  // Layout 1: colour and depth subfolders, paired by stem.
  if (fs::is_directory(L.folder / "depth")) {
    for (const char* cd : kColorDirs) {
      if (!fs::is_directory(L.folder / cd)) continue;
      std::map<std::string, fs::path> colors;
      for (const auto& c : sorted_images(L.folder / cd)) colors[c.stem().string()] = c;
      const auto depths = sorted_images(L.folder / "depth");
      for (const auto& d : depths) {
        const auto it = colors.find(d.stem().string());
        if (it == colors.end())
          throw InputError(d.string(), std::string("depth frame has no colour image in ") + cd + "/");
        L.files.push_back({it->second, d, -1});
        colors.erase(it);
      }
      if (!colors.empty())
        throw InputError(colors.begin()->second.string(), "colour frame has no depth image in depth/");
      return L;
    }
  }
  // Layout 2: <stem>_color.<ext> beside <stem>_depth.<ext> in one folder.
  std::map<std::string, fs::path> colors, depths;
  for (const auto& f : sorted_images(L.folder)) {
    const std::string stem = f.stem().string(), ls = lower(stem);
    if (ls.size() > 6 && ls.compare(ls.size() - 6, 6, "_depth") == 0) {
      depths[stem.substr(0, stem.size() - 6)] = f;
      continue;
    }
    for (const char* tok : kColorTokens) {
      const std::size_t n = std::char_traits<char>::length(tok);
      if (ls.size() > n && ls.compare(ls.size() - n, n, tok) == 0) {
        colors[stem.substr(0, stem.size() - n)] = f;
        break;
      }
    }
  }
  for (const auto& [key, d] : depths) {
    const auto it = colors.find(key);
    if (it == colors.end()) throw InputError(d.string(), "depth frame has no colour image (" + key + "_color.*)");
    if (!only.empty() && fs::weakly_canonical(only) != fs::weakly_canonical(d) &&
        fs::weakly_canonical(only) != fs::weakly_canonical(it->second))
      continue;
    L.files.push_back({it->second, d, pcl_timestamp(key)});
    colors.erase(it);
  }
  if (only.empty() && !colors.empty())
    throw InputError(colors.begin()->second.string(), "colour frame has no depth image (<stem>_depth.*)");
  if (!only.empty() && L.files.empty())
    throw InputError(only.string(), "not one of a colour/depth pair (<stem>_color.* + <stem>_depth.*)");
  if (L.files.empty())
    throw InputError(path.string(), "no RGB-D sequence found (no sequence.json, rgb.txt/depth.txt, "
                                    "associations.txt, color|rgb|image/ + depth/ folders or "
                                    "<stem>_color.* + <stem>_depth.* pairs)");
  return L;
}

bool name_has(const fs::path& p, const char* token) {
  return lower(p.filename().string()).find(token) != std::string::npos;
}

// SUN RGB-D's intrinsics.txt: the 3x3 camera matrix, row by row.
std::optional<Intrinsics> read_sun_intrinsics(const fs::path& file) {
  std::ifstream in(file);
  double k[9];
  for (double& v : k)
    if (!(in >> v)) throw InputError(file.string(), "expected 9 numbers (3x3 camera matrix)");
  return Intrinsics{float(k[0]), float(k[4]), float(k[2]), float(k[5])};
}

}  // namespace

std::string detect_pairs_format(const fs::path& path) {
  const Layout L = find_pairs(path);
  const FrameFiles& f = L.files.front();
  const std::string dext = lower(f.depth.extension().string());
  if (dext == ".pgm") return "nyu";
  if (dext == ".tif" || dext == ".tiff") return "pcl";
  for (const fs::path& p : {f.depth, f.color, L.folder}) {
    if (name_has(p, "tum")) return "tum";
    if (name_has(p, "nyu")) return "nyu";
    if (name_has(p, "sun")) return "sun";
    if (name_has(p, "icl")) return "icl";
  }
  if (fs::exists(L.folder / "intrinsics.txt") && fs::is_directory(L.folder / "image")) return "sun";
  if (fs::exists(L.folder / "trajectory.log") && fs::is_directory(L.folder / "image")) return "icl";
  return "pairs";
}

std::unique_ptr<SequenceReader> open_pairs(const std::string& path, const std::string& format,
                                           const ReaderOptions& o) {
  Layout L = find_pairs(path);
  const FormatDefaults d = format_defaults(format);
  std::vector<std::string> notes;
  SequenceInfo info;
  info.format = format;
  info.path = path;
  info.fps = 30.0;
  info.sensor = d.sensor;
  info.depth_scale = d.depth_scale;
  info.intrinsics = d.intrinsics;
  if (format == "sun" && fs::exists(L.folder / "intrinsics.txt"))
    info.intrinsics = *read_sun_intrinsics(L.folder / "intrinsics.txt");
  if (o.depth_scale > 0) {
    if (d.encoding != DepthEncoding::kRaw16 && d.encoding != DepthEncoding::kTum16)
      throw UsageError("--depth-scale does not apply to " + format + " (its depth encoding is fixed)");
    info.depth_scale = o.depth_scale;
  }
  if (format == "pairs" && o.depth_scale <= 0)
    notes.push_back("depth scale not given: assumed 1000 units per metre (millimetres)");
  if (o.intrinsics) info.intrinsics = *o.intrinsics;
  if (format == "nyu")
    notes.push_back("NYU raw frames: colour and depth come from two cameras and are not registered");
  return make_file_list_reader(std::move(info), std::move(L.files), d.encoding, std::move(notes));
}

}  // namespace t3d::io::detail
