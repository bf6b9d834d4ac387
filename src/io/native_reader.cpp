// Reader of the native tele3d sequence folder (DESIGN.md "Data on disk"), the inverse of
// SequenceWriter: returns exactly the frames, ground truth and meta.json that were written.
#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "io/image_io.h"
#include "io/readers.h"
#include "io/sequence_writer.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace t3d::io::detail {
namespace {

template <typename T>
T field(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key)) throw InputError(file, std::string("missing field \"") + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw InputError(file, std::string("field \"") + key + "\" has the wrong type");
  }
}

class NativeReader : public SequenceReader {
 public:
  NativeReader(const fs::path& root, const ReaderOptions& o) : root_(root) {
    const fs::path file = root / "sequence.json";
    const std::string fname = file.string();
    require_file(file);
    json j;
    try {
      std::ifstream in(file);
      j = json::parse(in);
    } catch (const json::exception& e) {
      throw InputError(fname, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) throw InputError(fname, "not a JSON object");
    const std::string format = field<std::string>(j, "format", fname);
    if (format != "tele3d-sequence")
      throw InputError(fname, "format is \"" + format + "\", expected \"tele3d-sequence\"");
    const int version = field<int>(j, "version", fname);
    if (version != 1)
      throw InputError(fname, "version " + std::to_string(version) + " is not supported (expected 1)");
    info_.format = "tele3d";
    info_.path = root.string();
    info_.width = field<int>(j, "width", fname);
    info_.height = field<int>(j, "height", fname);
    info_.fps = j.contains("fps") ? field<double>(j, "fps", fname) : 30.0;
    info_.depth_scale = field<float>(j, "depth_scale", fname);
    info_.frames = field<int>(j, "frames", fname);
    info_.background_frames = j.contains("background_frames") ? field<int>(j, "background_frames", fname) : 0;
    info_.sensor = j.contains("sensor") ? field<std::string>(j, "sensor", fname) : "";
    if (j.contains("baseline_m")) info_.baseline_m = field<float>(j, "baseline_m", fname);
    if (j.contains("disparity_subpixel"))
      info_.disparity_subpixel = field<float>(j, "disparity_subpixel", fname);
    if (!(info_.baseline_m > 0) || !(info_.disparity_subpixel > 0))
      throw InputError(fname, "baseline_m and disparity_subpixel must be positive");
    const json k = j.contains("intrinsics") ? j["intrinsics"] : json();
    if (!k.is_object()) throw InputError(fname, "missing object \"intrinsics\"");
    // NaN is not valid JSON; a null there (as some writers emit for NaN) reads as NaN and fails below.
    auto num = [&](const char* key) {
      if (!k.contains(key)) throw InputError(fname, std::string("missing intrinsics.") + key);
      return k[key].is_null() ? NAN : field<float>(k, key, fname);
    };
    info_.intrinsics = {num("fx"), num("fy"), num("cx"), num("cy")};
    if (o.intrinsics) info_.intrinsics = *o.intrinsics;
    info_.intrinsics.validate(fname);
    if (o.depth_scale > 0) info_.depth_scale = o.depth_scale;
    if (info_.width <= 0 || info_.height <= 0)
      throw InputError(fname, "width and height must be positive");
    if (!(info_.depth_scale > 0) || !std::isfinite(info_.depth_scale))
      throw InputError(fname, "depth_scale must be positive");
    if (info_.frames <= 0) throw InputError(fname, "sequence has no frames");
    if (!(info_.fps > 0)) throw InputError(fname, "fps must be positive");
    // Every listed frame must be there (cheap to check now; a convert then fails before writing).
    for (int i = 0; i < info_.frames; ++i)
      for (const char* sub : {"color", "depth"}) {
        const fs::path p = root / sub / (frame_name(i) + ".png");
        if (!fs::exists(p))
          throw InputError(p.string(), "frame " + std::to_string(i) + " of " + std::to_string(info_.frames) +
                                           " (sequence.json) is listed but the file is missing");
      }
    const fs::path meta = root / "gt/meta.json";
    if (fs::exists(meta)) {
      try {
        std::ifstream in(meta);
        meta_ = json::parse(in);
      } catch (const json::exception& e) {
        throw InputError(meta.string(), std::string("not valid JSON: ") + e.what());
      }
    }
  }

  const SequenceInfo& info() const override { return info_; }
  json meta() const override { return meta_; }

  Frame read(int index) override {
    check_index(index);
    const std::string name = frame_name(index);
    Frame f;
    f.color = read_color(root_ / "color" / (name + ".png"));
    f.depth = read_u16(root_ / "depth" / (name + ".png"));
    check_size(f.color, root_ / "color" / (name + ".png"));
    check_size(f.depth, root_ / "depth" / (name + ".png"));
    f.depth_scale = info_.depth_scale;
    f.index = index;
    f.timestamp = index / info_.fps;
    return f;
  }

  std::optional<GroundTruthFrame> ground_truth(int index) override {
    check_index(index);
    const fs::path gt = root_ / "gt";
    if (!fs::is_directory(gt)) return std::nullopt;
    const std::string name = frame_name(index);
    GroundTruthFrame g;
    bool any = false;
    auto have = [&](const fs::path& p) {
      const bool e = fs::exists(p);
      any = any || e;
      return e;
    };
    const fs::path depth = gt / "depth" / (name + ".exr");
    if (have(depth)) check_size(g.depth = read_exr(depth), depth);
    const fs::path alpha = gt / "alpha" / (name + ".png");
    if (have(alpha)) {
      const Image<std::uint16_t> a = read_u16(alpha);
      check_size(a, alpha);
      g.alpha = Image<float>(a.width(), a.height());
      for (std::size_t i = 0; i < a.size(); ++i) g.alpha.data()[i] = a.data()[i] / 65535.f;
    }
    const fs::path fg = gt / "foreground" / (name + ".png");
    if (have(fg)) check_size(g.foreground = read_color(fg), fg);
    const fs::path nmd = gt / "nmd" / (name + ".png");
    if (have(nmd)) check_size(g.nmd_label = read_u8(nmd), nmd);
    const fs::path oid = gt / "object_id" / (name + ".png");
    if (have(oid)) check_size(g.object_id = read_u16(oid), oid);
    if (!any) return std::nullopt;
    return g;
  }

 private:
  void check_index(int index) const {
    if (index < 0 || index >= info_.frames)
      throw std::out_of_range("frame " + std::to_string(index) + " out of range [0, " +
                              std::to_string(info_.frames) + ")");
  }
  template <typename T>
  void check_size(const Image<T>& im, const fs::path& file) const {
    if (im.width() != info_.width || im.height() != info_.height)
      throw InputError(file.string(), "image is " + std::to_string(im.width()) + "x" +
                                          std::to_string(im.height()) + " but sequence.json says " +
                                          std::to_string(info_.width) + "x" + std::to_string(info_.height));
  }

  fs::path root_;
  SequenceInfo info_;
  json meta_;
};

}  // namespace

std::unique_ptr<SequenceReader> open_native(const std::string& path, const ReaderOptions& o) {
  return std::make_unique<NativeReader>(path, o);
}

}  // namespace t3d::io::detail
