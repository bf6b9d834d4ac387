// TUM RGB-D folders: rgb.txt + depth.txt associated by nearest timestamp (TUM's associate.py:
// greedy over all pairs closer than 0.02 s, closest first), or an associations.txt
// ("t path t path" per line). Depth: 16-bit PNG, 5000 units per metre.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "io/image_io.h"
#include "io/readers.h"

namespace fs = std::filesystem;

namespace t3d::io::detail {
namespace {

struct Entry {
  double t;
  std::string file;
};

std::vector<std::vector<std::string>> read_rows(const fs::path& file, std::size_t columns) {
  require_file(file);
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';  // associate.py accepts these separators
    std::istringstream s(line);
    std::vector<std::string> row;
    for (std::string w; s >> w;) row.push_back(w);
    if (row.empty() || row[0][0] == '#') continue;
    if (row.size() < columns)
      throw InputError(file.string(), "line " + std::to_string(n) + ": expected " +
                                          std::to_string(columns) + " columns");
    rows.push_back(row);
  }
  return rows;
}

double parse_time(const std::string& s, const fs::path& file) {
  try {
    std::size_t used = 0;
    const double t = std::stod(s, &used);
    if (used == s.size() && std::isfinite(t)) return t;
  } catch (const std::exception&) {
  }
  throw InputError(file.string(), "bad timestamp \"" + s + "\"");
}

std::vector<Entry> read_list(const fs::path& file) {
  std::vector<Entry> v;
  for (const auto& r : read_rows(file, 2)) v.push_back({parse_time(r[0], file), r[1]});
  return v;
}

// associate.py with offset 0 and max_difference 0.02 s.
std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<Entry>& first,
                                                           const std::vector<Entry>& second,
                                                           double max_difference = 0.02) {
  std::vector<std::size_t> order(second.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return second[a].t < second[b].t; });
  struct Cand {
    double diff;
    std::size_t a, b;
  };
  std::vector<Cand> cand;
  for (std::size_t a = 0; a < first.size(); ++a) {
    auto lo = std::lower_bound(order.begin(), order.end(), first[a].t - max_difference,
                               [&](std::size_t i, double t) { return second[i].t < t; });
    for (auto it = lo; it != order.end() && second[*it].t <= first[a].t + max_difference; ++it) {
      const double diff = std::abs(first[a].t - second[*it].t);
      if (diff < max_difference) cand.push_back({diff, a, *it});
    }
  }
  std::sort(cand.begin(), cand.end(), [&](const Cand& x, const Cand& y) {
    // associate.py sorts (diff, a, b) tuples: ties by timestamp.
    if (x.diff != y.diff) return x.diff < y.diff;
    if (first[x.a].t != first[y.a].t) return first[x.a].t < first[y.a].t;
    return second[x.b].t < second[y.b].t;
  });
  std::vector<bool> used_a(first.size()), used_b(second.size());
  std::vector<std::pair<std::size_t, std::size_t>> m;
  for (const Cand& c : cand)
    if (!used_a[c.a] && !used_b[c.b]) {
      used_a[c.a] = used_b[c.b] = true;
      m.push_back({c.a, c.b});
    }
  std::sort(m.begin(), m.end(), [&](auto x, auto y) { return first[x.first].t < first[y.first].t; });
  return m;
}

bool looks_like_depth(const std::string& rel) { return rel.find("depth") != std::string::npos; }

}  // namespace

std::unique_ptr<SequenceReader> open_tum(const std::string& path, const ReaderOptions& o) {
  fs::path root(path), list;
  if (!fs::is_directory(root)) {
    list = root;
    root = root.has_parent_path() ? root.parent_path() : fs::path(".");
  }
  std::vector<FrameFiles> files;
  std::vector<std::string> notes;
  const bool use_pairs = list.empty() ? fs::exists(root / "rgb.txt") && fs::exists(root / "depth.txt")
                                      : list.filename() == "rgb.txt" || list.filename() == "depth.txt";
  std::string source;
  if (use_pairs) {
    const auto rgb = read_list(root / "rgb.txt");
    const auto depth = read_list(root / "depth.txt");
    for (auto [a, b] : associate(rgb, depth))
      files.push_back({root / rgb[a].file, root / depth[b].file, rgb[a].t});
    source = (root / "rgb.txt").string();
    if (files.empty() && !rgb.empty() && !depth.empty())
      throw InputError(source, "no colour frame within 0.02 s of a depth frame (depth.txt)");
  } else {
    if (list.empty()) list = root / "associations.txt";
    if (!fs::exists(list)) throw InputError(root.string(), "TUM folder without rgb.txt + depth.txt or associations.txt");
    source = list.string();
    // Columns: t path t path. associate.py writes the first list first; which one is depth is
    // told by the path (depth/...), else the TUM tools' order rgb, depth.
    for (const auto& r : read_rows(list, 4)) {
      const bool depth_first = looks_like_depth(r[1]) && !looks_like_depth(r[3]);
      const std::size_t c = depth_first ? 2 : 0, d = depth_first ? 0 : 2;
      files.push_back({root / r[c + 1], root / r[d + 1], parse_time(r[c], list)});
    }
  }
  if (files.empty()) throw InputError(source, "no frames listed (empty sequence)");
  // A copy of a longer recording often keeps the full lists: when the files stop existing after
  // some frames and none reappears, read the frames present and say so. A gap (a missing frame
  // followed by present ones) is an error.
  auto present = [](const FrameFiles& f) { return fs::exists(f.color) && fs::exists(f.depth); };
  std::size_t n = 0;
  while (n < files.size() && present(files[n])) ++n;
  if (n < files.size()) {
    const bool later = std::any_of(files.begin() + n, files.end(), present);
    if (n == 0 || later) {
      const FrameFiles& f = files[n];
      throw InputError((fs::exists(f.color) ? f.depth : f.color).string(),
                       "frame " + std::to_string(n) + " is listed in " + source + " but the file is missing");
    }
    notes.push_back(source + (use_pairs ? " + depth.txt pair " : " lists ") + std::to_string(files.size()) +
                    " frames, only the first " + std::to_string(n) + " have files: reading those");
    files.resize(n);
  }

  const FormatDefaults d = format_defaults("tum");
  SequenceInfo info;
  info.format = "tum";
  info.path = path;
  info.fps = 30.0;
  info.depth_scale = o.depth_scale > 0 ? o.depth_scale : d.depth_scale;
  // Genuine TUM downloads carry groundtruth.txt / accelerometer.txt and name the camera
  // (freiburg1/2/3); other TUM-style folders come from an unknown sensor: ROS defaults.
  const std::string name = fs::weakly_canonical(root).filename().string();
  const bool genuine = fs::exists(root / "groundtruth.txt") || fs::exists(root / "accelerometer.txt");
  if (genuine && name.find("freiburg2") != std::string::npos) {
    info.intrinsics = {520.9f, 521.0f, 325.1f, 249.7f};
    info.sensor = "kinect-v1 (TUM fr2)";
  } else if (genuine && name.find("freiburg3") != std::string::npos) {
    info.intrinsics = {535.4f, 539.2f, 320.1f, 247.6f};
    info.sensor = "asus-xtion (TUM fr3)";
  } else if (genuine) {
    info.intrinsics = d.intrinsics;
    info.sensor = d.sensor;
  } else {
    info.intrinsics = {525.f, 525.f, 319.5f, 239.5f};
    info.sensor = "unknown (TUM-style folder)";
    if (!o.intrinsics)
      notes.push_back("TUM-style folder without groundtruth.txt/accelerometer.txt: sensor unknown, "
                      "assumed intrinsics 525 525 319.5 239.5 (pass --intrinsics)");
  }
  if (o.intrinsics) info.intrinsics = *o.intrinsics;
  return make_file_list_reader(std::move(info), std::move(files), d.encoding, std::move(notes));
}

}  // namespace t3d::io::detail
