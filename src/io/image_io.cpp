#include "io/image_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>

#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace t3d::io {

void require_file(const fs::path& path) {
  std::error_code ec;
  if (path.empty()) throw InputError("", "empty path");
  if (!fs::exists(path, ec)) throw InputError(path.string(), "file does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), "not a regular file");
  if (fs::file_size(path, ec) == 0) throw InputError(path.string(), "file is empty");
}

namespace {

std::string depth_name(int depth) {
  switch (depth) {
    case CV_8U: return "8-bit";
    case CV_8S: return "8-bit signed";
    case CV_16U: return "16-bit";
    case CV_16S: return "16-bit signed";
    case CV_32F: return "32-bit float";
    default: return "type " + std::to_string(depth);
  }
}

cv::Mat decode(const fs::path& path, int flags) {
  require_file(path);
  cv::Mat m;
  try {
    m = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    throw InputError(path.string(), std::string("cannot decode image: ") + e.what());
  }
  if (m.empty()) throw InputError(path.string(), "cannot decode image (truncated, corrupt or unknown format)");
  return m;
}

template <typename T>
Image<T> from_mat(const cv::Mat& m) {
  Image<T> out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y)
    std::memcpy(out.data() + std::size_t(y) * m.cols, m.ptr(y), std::size_t(m.cols) * sizeof(T));
  return out;
}

template <typename T>
cv::Mat to_mat(const Image<T>& image, int type) {
  if (image.device() != Device::CPU) throw std::invalid_argument("image writer: image is not on the CPU");
  // OpenCV does not modify the data when writing; the const_cast only satisfies its signature.
  return cv::Mat(image.height(), image.width(), type, const_cast<T*>(image.data()));
}

void encode(const fs::path& path, const cv::Mat& m) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), m, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

Image<Rgb8> read_color(const fs::path& path) {
  cv::Mat m = decode(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR);
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 256.0);
  if (m.depth() != CV_8U)
    throw InputError(path.string(), "colour image is " + depth_name(m.depth()) + ", expected 8-bit");
  cv::Mat rgb;
  cv::cvtColor(m, rgb, cv::COLOR_BGR2RGB);
  return from_mat<Rgb8>(rgb);
}

Image<std::uint16_t> read_u16(const fs::path& path) {
  const cv::Mat m = decode(path, cv::IMREAD_UNCHANGED);
  if (m.channels() != 1)
    throw InputError(path.string(), "depth image has " + std::to_string(m.channels()) +
                                        " channels, expected 1 (16-bit greyscale)");
  if (m.depth() != CV_16U)
    throw InputError(path.string(), "depth image is " + depth_name(m.depth()) + ", expected 16-bit");
  return from_mat<std::uint16_t>(m);
}

Image<std::uint8_t> read_u8(const fs::path& path) {
  const cv::Mat m = decode(path, cv::IMREAD_UNCHANGED);
  if (m.channels() != 1 || m.depth() != CV_8U)
    throw InputError(path.string(), "label image is not 8-bit single-channel");
  return from_mat<std::uint8_t>(m);
}

void write_color(const fs::path& path, const Image<Rgb8>& image) {
  cv::Mat bgr;
  cv::cvtColor(to_mat(image, CV_8UC3), bgr, cv::COLOR_RGB2BGR);
  encode(path, bgr);
}

void write_u16(const fs::path& path, const Image<std::uint16_t>& image) {
  encode(path, to_mat(image, CV_16UC1));
}

void write_u8(const fs::path& path, const Image<std::uint8_t>& image) {
  encode(path, to_mat(image, CV_8UC1));
}

void write_exr(const fs::path& path, const Image<float>& image, const char* channel) {
  if (image.device() != Device::CPU) throw std::invalid_argument("write_exr: image is not on the CPU");
  try {
    Imf::Header header(image.width(), image.height());
    header.compression() = Imf::ZIP_COMPRESSION;
    header.channels().insert(channel, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.string().c_str(), header);
    Imf::FrameBuffer fb;
    fb.insert(channel, Imf::Slice(Imf::FLOAT, (char*)image.data(), sizeof(float),
                                  sizeof(float) * std::size_t(image.width())));
    file.setFrameBuffer(fb);
    file.writePixels(image.height());
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.what());
  }
}

Image<float> read_exr(const fs::path& path) {
  require_file(path);
  try {
    Imf::InputFile file(path.string().c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    const Imf::ChannelList& channels = file.header().channels();
    std::string name;
    for (const char* c : {"Z", "Y", "R", "A"})
      if (channels.findChannel(c)) {
        name = c;
        break;
      }
    if (name.empty()) {
      int n = 0;
      for (auto it = channels.begin(); it != channels.end(); ++it, ++n) name = it.name();
      if (n != 1) throw InputError(path.string(), "EXR has no Z/Y/R channel and more than one channel");
    }
    Image<float> out(w, h);
    Imf::FrameBuffer fb;
    // The data window may not start at (0,0): shift the base pointer as OpenEXR expects.
    char* base = (char*)out.data() - (std::ptrdiff_t(dw.min.x) + std::ptrdiff_t(dw.min.y) * w) *
                                         std::ptrdiff_t(sizeof(float));
    fb.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * std::size_t(w)));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return out;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path.string(), std::string("cannot read EXR: ") + e.what());
  }
}

}  // namespace t3d::io
