// The reader shared by every format stored as listed colour/depth files (TUM, NYU, SUN, PCL, ICL,
// pairs), the depth decoders and the per-format defaults.
#include <cmath>
#include <fstream>
#include <iterator>

#include "core/errors.h"
#include "io/image_io.h"
#include "io/readers.h"

namespace fs = std::filesystem;

namespace t3d::io::detail {

FormatDefaults format_defaults(const std::string& format) {
  // Intrinsics: data README / the datasets' toolboxes. fx == 0 means "derive from the size".
  if (format == "tum") return {5000.f, {517.3f, 516.5f, 318.6f, 255.3f}, "kinect-v1 (TUM fr1)", DepthEncoding::kTum16};
  if (format == "nyu") return {1000.f, {582.6f, 582.7f, 313.0f, 238.4f}, "kinect-v1 (NYU Depth v2 raw)", DepthEncoding::kNyuDisparity};
  if (format == "sun") return {1000.f, {518.9f, 519.5f, 325.6f, 253.7f}, "kinect-v1 (SUN RGB-D)", DepthEncoding::kSunRotated};
  if (format == "pcl") return {1000.f, {525.f, 525.f, 320.f, 240.f}, "primesense (PCL grabber)", DepthEncoding::kRaw16};
  if (format == "icl") return {1000.f, {481.2f, 480.0f, 319.5f, 239.5f}, "icl-nuim (rendered)", DepthEncoding::kRaw16};
  return {1000.f, {0, 0, 0, 0}, "unknown", DepthEncoding::kRaw16};  // pairs
}

std::uint16_t nyu_disparity_to_mm(std::uint16_t d) {
  if (d >= 2047) return 0;  // the Kinect's "no measurement" code
  const double z = 351.3 / (1092.5 - double(d));  // metres (NYU toolbox depth_rel2depth_abs)
  const double mm = std::round(z * 1000.0);
  if (!(z > 0) || mm < 1 || mm > 65535) return 0;  // behind the camera or not representable
  return std::uint16_t(mm);
}

Image<std::uint16_t> read_nyu_disparity_pgm(const fs::path& path, Image<std::uint16_t>* raw_out) {
  require_file(path);
  std::ifstream f(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // PGM header: "P5" w h maxval, separated by whitespace, '#' comments, one whitespace byte after.
  std::size_t pos = 0;
  auto token = [&]() {
    for (;;) {
      while (pos < bytes.size() && std::isspace((unsigned char)bytes[pos])) ++pos;
      if (pos < bytes.size() && bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace((unsigned char)bytes[pos])) ++pos;
    return bytes.substr(start, pos - start);
  };
  if (token() != "P5") throw InputError(path.string(), "not a binary PGM (P5) file");
  long w = 0, h = 0, maxval = 0;
  try {
    w = std::stol(token());
    h = std::stol(token());
    maxval = std::stol(token());
  } catch (const std::exception&) {
    throw InputError(path.string(), "corrupt PGM header");
  }
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000 || maxval <= 0 || maxval > 65535)
    throw InputError(path.string(), "corrupt PGM header");
  if (maxval < 256) throw InputError(path.string(), "PGM is 8-bit, expected 16-bit raw disparity");
  ++pos;  // the single whitespace byte ending the header
  const std::size_t need = std::size_t(w) * std::size_t(h) * 2;
  if (bytes.size() < pos + need)
    throw InputError(path.string(), "truncated PGM: " + std::to_string(bytes.size() - std::min(pos, bytes.size())) +
                                        " data bytes, expected " + std::to_string(need));
  // PGM stores 16-bit samples big-endian, but the NYU dumps are little-endian (the NYU toolbox
  // calls swapbytes after imread). Raw disparity is 11-bit (<= 2047): take the byte order under
  // which every sample fits, preferring the NYU one; neither fitting means this is not NYU raw data.
  Image<std::uint16_t> raw{int(w), int(h)};
  const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
  bool le_ok = true, be_ok = true;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const unsigned le = p[2 * i] | (p[2 * i + 1] << 8), be = (p[2 * i] << 8) | p[2 * i + 1];
    le_ok = le_ok && le <= 2047;
    be_ok = be_ok && be <= 2047;
  }
  if (!le_ok && !be_ok)
    throw InputError(path.string(), "not NYU raw disparity: samples above 2047 in either byte order");
  for (std::size_t i = 0; i < raw.size(); ++i)
    raw.data()[i] = le_ok ? std::uint16_t(p[2 * i] | (p[2 * i + 1] << 8))
                          : std::uint16_t((p[2 * i] << 8) | p[2 * i + 1]);
  Image<std::uint16_t> mm(raw.width(), raw.height());
  for (std::size_t i = 0; i < raw.size(); ++i) mm.data()[i] = nyu_disparity_to_mm(raw.data()[i]);
  if (raw_out) *raw_out = std::move(raw);
  return mm;
}

namespace {

class FileListReader : public SequenceReader {
 public:
  FileListReader(SequenceInfo info, std::vector<FrameFiles> files, DepthEncoding encoding,
                 std::vector<std::string> notes)
      : info_(std::move(info)), files_(std::move(files)), encoding_(encoding), notes_(std::move(notes)) {
    if (files_.empty()) throw InputError(info_.path, "no frames found (empty sequence)");
    for (std::size_t i = 0; i < files_.size(); ++i) {
      for (const fs::path* p : {&files_[i].color, &files_[i].depth}) {
        std::error_code ec;
        if (!fs::exists(*p, ec))
          throw InputError(p->string(), "frame " + std::to_string(i) + " is listed but the file is missing");
      }
    }
    info_.frames = int(files_.size());
    // The first frame fixes the resolution (and checks that the sequence is readable at all).
    first_ = decode(0);
    info_.width = first_.width();
    info_.height = first_.height();
    if (info_.intrinsics.fx == 0) {
      info_.intrinsics = {525.f, 525.f, (info_.width - 1) / 2.f, (info_.height - 1) / 2.f};
      notes_.push_back("intrinsics unknown: assumed 525 525 (w-1)/2 (h-1)/2 (pass --intrinsics)");
    }
    info_.intrinsics.validate(info_.path);
  }

  const SequenceInfo& info() const override { return info_; }
  std::vector<std::string> notes() const override { return notes_; }

  Frame read(int index) override {
    if (index < 0 || index >= info_.frames)
      throw std::out_of_range("frame " + std::to_string(index) + " out of range");
    if (index == 0 && !first_.depth.empty()) return first_.clone();
    Frame f = decode(index);
    if (f.width() != info_.width || f.height() != info_.height)
      throw InputError(files_[index].depth.string(),
                       "frame " + std::to_string(index) + " is " + std::to_string(f.width()) + "x" +
                           std::to_string(f.height()) + ", the first frame is " +
                           std::to_string(info_.width) + "x" + std::to_string(info_.height));
    return f;
  }

 private:
  Frame decode(int index) const {
    const FrameFiles& ff = files_[index];
    Frame f;
    f.color = read_color(ff.color);
    switch (encoding_) {
      case DepthEncoding::kRaw16: f.depth = read_u16(ff.depth); break;
      case DepthEncoding::kTum16:
        f.depth = read_u16(ff.depth);
        for (std::size_t i = 0; i < f.depth.size(); ++i)
          if (f.depth.data()[i] == 65535) f.depth.data()[i] = 0;
        break;
      case DepthEncoding::kSunRotated:
        f.depth = read_u16(ff.depth);
        for (std::size_t i = 0; i < f.depth.size(); ++i) f.depth.data()[i] = sun_to_mm(f.depth.data()[i]);
        break;
      case DepthEncoding::kNyuDisparity: f.depth = read_nyu_disparity_pgm(ff.depth); break;
    }
    if (f.color.width() != f.depth.width() || f.color.height() != f.depth.height())
      throw InputError(ff.color.string(), "colour is " + std::to_string(f.color.width()) + "x" +
                                              std::to_string(f.color.height()) + " but depth " +
                                              ff.depth.string() + " is " + std::to_string(f.depth.width()) +
                                              "x" + std::to_string(f.depth.height()));
    f.depth_scale = info_.depth_scale;
    f.index = index;
    f.timestamp = ff.timestamp >= 0 ? ff.timestamp : index / info_.fps;
    return f;
  }

  SequenceInfo info_;
  std::vector<FrameFiles> files_;
  DepthEncoding encoding_;
  std::vector<std::string> notes_;
  Frame first_;
};

}  // namespace

std::unique_ptr<SequenceReader> make_file_list_reader(SequenceInfo info, std::vector<FrameFiles> files,
                                                      DepthEncoding encoding,
                                                      std::vector<std::string> notes) {
  return std::make_unique<FileListReader>(std::move(info), std::move(files), encoding, std::move(notes));
}

}  // namespace t3d::io::detail
