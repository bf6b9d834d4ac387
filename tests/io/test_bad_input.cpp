// Bad input: every reader rejects it with InputError (exit code 3 in the tool) naming the file and
// the problem. The bad files are made here, in a temporary folder.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>

#include "core/errors.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

void png16(const fs::path& p, int w = 8, int h = 6, std::uint16_t v = 1500) {
  fs::create_directories(p.parent_path());
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(h, w, CV_16UC1, cv::Scalar(v))));
}
void png8c(const fs::path& p, int w = 8, int h = 6) {
  fs::create_directories(p.parent_path());
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(h, w, CV_8UC3, cv::Scalar(10, 20, 30))));
}
void truncate_file(const fs::path& p, double keep) {
  std::string b = test::read_bytes(p);
  b.resize(std::size_t(b.size() * keep));
  test::write_bytes(p, b);
}

// Opening and reading every frame throws InputError whose message contains `file` and `problem`.
void expect_bad(const fs::path& path, const std::string& file, const std::string& problem,
                const std::string& format = "auto") {
  io::ReaderOptions o;
  o.format = format;
  try {
    auto r = io::open_sequence(path.string(), o);
    for (int i = 0; i < r->size(); ++i) r->read(i);
    ADD_FAILURE() << path << ": no error (expected \"" << problem << "\")";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file), std::string::npos) << "message does not name " << file << ": " << msg;
    EXPECT_NE(msg.find(problem), std::string::npos) << "message does not say " << problem << ": " << msg;
  }
}

// A valid native sequence of two 8x6 frames.
void native(const fs::path& dir, int frames = 2) {
  SequenceInfo info;
  info.width = 8;
  info.height = 6;
  info.intrinsics = {500, 500, 3.5f, 2.5f};
  io::SequenceWriter w(dir, info, true);
  for (int i = 0; i < frames; ++i) {
    Frame f;
    f.color = Image<Rgb8>(8, 6, Rgb8{1, 2, 3});
    f.depth = Image<std::uint16_t>(8, 6, std::uint16_t(1000 + i));
    w.write(f);
  }
  w.commit();
}

void edit_json(const fs::path& file, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(test::read_bytes(file));
  edit(j);
  test::write_bytes(file, j.dump());
}

}  // namespace

TEST(BadInput, MissingOrEmptyPath) {
  test::TempDir tmp;
  expect_bad(tmp / "nothing", "nothing", "does not exist");
  EXPECT_THROW(io::open_sequence(""), InputError);
  fs::create_directories(tmp / "empty");
  expect_bad(tmp / "empty", "empty", "no RGB-D sequence found");
  test::write_bytes(tmp / "zero_depth.png", "");
  png8c(tmp / "zero_color.png");
  expect_bad(tmp / "zero_depth.png", "zero_depth.png", "file is empty");
}

TEST(BadInput, TruncatedAndCorruptPng) {
  test::TempDir tmp;
  png8c(tmp / "a/x_color.png", 64, 48);
  png16(tmp / "a/x_depth.png", 64, 48);
  // Make the depth incompressible so that truncation cuts image data, not just the end chunk.
  cv::Mat noise(48, 64, CV_16UC1);
  cv::randu(noise, 0, 65535);
  cv::imwrite((tmp / "a/x_depth.png").string(), noise);
  truncate_file(tmp / "a/x_depth.png", 0.5);
  expect_bad(tmp / "a", "x_depth.png", "cannot decode", "pairs");
  png8c(tmp / "b/x_color.png");
  test::write_bytes(tmp / "b/x_depth.png", "\x89PNG\r\n\x1a\n this is not a png at all");
  expect_bad(tmp / "b", "x_depth.png", "cannot decode", "pairs");
  png16(tmp / "c/x_depth.png");
  test::write_bytes(tmp / "c/x_color.png", "garbage");
  expect_bad(tmp / "c", "x_color.png", "cannot decode", "pairs");
}

TEST(BadInput, TruncatedTiff) {
  test::TempDir tmp;
  cv::Mat noise(48, 64, CV_16UC1);
  cv::randu(noise, 0, 65535);
  ASSERT_TRUE(cv::imwrite((tmp / "frame_20121214T142255.814212_depth.tiff").string(), noise));
  ASSERT_TRUE(cv::imwrite((tmp / "frame_20121214T142255.814212_rgb.tiff").string(),
                          cv::Mat(48, 64, CV_8UC3, cv::Scalar(1, 2, 3))));
  ASSERT_NO_THROW(io::open_sequence(tmp.path.string()));
  truncate_file(tmp / "frame_20121214T142255.814212_depth.tiff", 0.4);
  expect_bad(tmp.path, "_depth.tiff", "cannot decode");
}

TEST(BadInput, TruncatedOrWrongPgm) {
  test::TempDir tmp;
  png8c(tmp / "NYU_color.png", 4, 2);
  std::string pgm = "P5\n4 2\n65535\n";
  for (int i = 0; i < 8; ++i) pgm += std::string{char(0x20), char(0x03)};  // 800, little-endian
  test::write_bytes(tmp / "NYU_depth.pgm", pgm);
  {
    auto r = io::open_sequence(tmp.path.string());
    EXPECT_EQ(r->info().format, "nyu");
    EXPECT_EQ(r->read(0).depth(0, 0), std::uint16_t(std::lround(351.3 / (1092.5 - 800) * 1000)));
  }
  test::write_bytes(tmp / "NYU_depth.pgm", pgm.substr(0, pgm.size() - 3));
  expect_bad(tmp.path, "NYU_depth.pgm", "truncated PGM");
  test::write_bytes(tmp / "NYU_depth.pgm", "P5\n4 2\n255\n12345678");
  expect_bad(tmp.path, "NYU_depth.pgm", "8-bit");
  test::write_bytes(tmp / "NYU_depth.pgm", "P5\n4 x\n65535\n");
  expect_bad(tmp.path, "NYU_depth.pgm", "corrupt PGM header");
}

TEST(BadInput, DepthNot16Bit) {
  test::TempDir tmp;
  png8c(tmp / "color/000.png");
  fs::create_directories(tmp / "depth");
  cv::imwrite((tmp / "depth/000.png").string(), cv::Mat(6, 8, CV_8UC1, cv::Scalar(100)));
  expect_bad(tmp.path, "depth/000.png", "expected 16-bit", "pairs");
}

TEST(BadInput, ColourAndDepthSizesDiffer) {
  test::TempDir tmp;
  png8c(tmp / "color/000.png", 8, 6);
  png16(tmp / "depth/000.png", 10, 6);
  expect_bad(tmp.path, "000.png", "colour is 8x6 but depth", "pairs");
  // Native: an image that disagrees with sequence.json.
  native(tmp / "seq");
  png16(tmp / "seq/depth/000001.png", 9, 6);
  expect_bad(tmp / "seq", "depth/000001.png", "sequence.json says 8x6");
}

TEST(BadInput, FrameListedButMissing) {
  test::TempDir tmp;
  native(tmp / "seq", 3);
  fs::remove(tmp / "seq/depth/000001.png");
  expect_bad(tmp / "seq", "depth/000001.png", "listed but the file is missing");
  // TUM: three frames listed, the middle one missing (a gap, not a shorter copy).
  const fs::path t = tmp / "tum";
  std::string rgb = "# rgb\n", depth = "# depth\n";
  for (int i = 0; i < 3; ++i) {
    const std::string ts = std::to_string(100 + i) + ".000000";
    rgb += ts + " rgb/" + ts + ".png\n";
    depth += std::to_string(100 + i) + ".010000 depth/" + ts + ".png\n";
    png8c(t / ("rgb/" + ts + ".png"));
    png16(t / ("depth/" + ts + ".png"));
  }
  test::write_bytes(t / "rgb.txt", rgb);
  test::write_bytes(t / "depth.txt", depth);
  EXPECT_EQ(io::open_sequence(t.string())->size(), 3);
  fs::remove(t / "depth/101.000000.png");
  expect_bad(t, "depth/101.000000.png", "listed in");
}

TEST(BadInput, InvalidIntrinsics) {
  test::TempDir tmp;
  native(tmp / "seq");
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["intrinsics"]["fx"] = -525.0; });
  expect_bad(tmp / "seq", "sequence.json", "invalid intrinsics");
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["intrinsics"]["fx"] = 525.0; j["intrinsics"]["fy"] = nullptr; });
  expect_bad(tmp / "seq", "sequence.json", "invalid intrinsics");  // NaN is written as null
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["intrinsics"]["fy"] = 0.0; });
  expect_bad(tmp / "seq", "sequence.json", "invalid intrinsics");
  // An override given by the caller is checked too.
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["intrinsics"]["fy"] = 525.0; });
  io::ReaderOptions o;
  o.intrinsics = Intrinsics{NAN, 500, 3, 2};
  EXPECT_THROW(io::open_sequence((tmp / "seq").string(), o), InputError);
}

TEST(BadInput, OtherFormatOrVersion) {
  test::TempDir tmp;
  native(tmp / "seq");
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["version"] = 2; });
  expect_bad(tmp / "seq", "sequence.json", "version 2 is not supported");
  edit_json(tmp / "seq/sequence.json", [](auto& j) { j["version"] = 1; j["format"] = "open3d-rgbd"; });
  expect_bad(tmp / "seq", "sequence.json", "format is \"open3d-rgbd\"");
  test::write_bytes(tmp / "seq/sequence.json", "{\"format\": \"tele3d-sequence\", ");
  expect_bad(tmp / "seq", "sequence.json", "not valid JSON");
}
