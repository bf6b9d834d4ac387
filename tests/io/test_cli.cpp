// `tele3d info` and `tele3d convert` through the built executable (TELE3D_BIN): exit codes of
// DESIGN.md (0 ok, 2 usage, 3 bad input), atomic output, frame ranges.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <algorithm>
#include <cstring>
#include <iterator>
#include <map>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/device.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

// TELE3D_BIN, else the tool built beside these tests.
std::string bin() {
  const char* b = std::getenv("TELE3D_BIN");
  if (b && *b) return fs::exists(b) ? b : "";
#ifdef TELE3D_DEFAULT_BIN
  if (fs::exists(TELE3D_DEFAULT_BIN)) return TELE3D_DEFAULT_BIN;
#endif
  return "";
}

#define T3D_REQUIRE_BIN()                                           \
  if (bin().empty()) GTEST_SKIP() << "TELE3D_BIN not set: build the tele3d tool and set it to run CLI tests"

// Runs tele3d with `args`; returns the exit code, stdout in *out.
int run(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = "'" + bin() + "' --quiet " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A pairs folder (color/ + depth/) of n frames, frame i with depth 1000 + i.
void pairs(const fs::path& dir, int n) {
  fs::create_directories(dir / "color");
  fs::create_directories(dir / "depth");
  for (int i = 0; i < n; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%03d.png", i);
    cv::Mat c(6, 8, CV_8UC3, cv::Scalar(i, 2 * i, 3 * i));
    cv::Mat d(6, 8, CV_16UC1, cv::Scalar(1000 + i));
    d.at<std::uint16_t>(0, 0) = 0;
    cv::imwrite((dir / "color" / name).string(), c);
    cv::imwrite((dir / "depth" / name).string(), d);
  }
}

bool only_entries(const fs::path& dir, std::initializer_list<std::string> names) {
  std::size_t n = 0;
  for (auto& e : fs::directory_iterator(dir)) {
    ++n;
    if (std::find(names.begin(), names.end(), e.path().filename().string()) == names.end()) return false;
  }
  return n == names.size();
}

}  // namespace

TEST(Cli, InfoTextAndJson) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  pairs(tmp / "p", 3);
  std::string out;
  ASSERT_EQ(run("info " + q(tmp / "p") + " --depth-scale 2000 --intrinsics 500,501,3.5,2.5 --json", &out), 0);
  const auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["format"], "pairs");
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["width"], 8);
  EXPECT_EQ(j["height"], 6);
  EXPECT_EQ(j["depth_scale"], 2000.0);
  EXPECT_EQ(j["intrinsics"]["fy"], 501.0);
  // First frame: 47 of 48 pixels valid at 1000 units = 0.5 m.
  EXPECT_DOUBLE_EQ(j["depth"]["valid_fraction"].get<double>(), 47.0 / 48.0);
  EXPECT_DOUBLE_EQ(j["depth"]["min_m"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["depth"]["median_m"].get<double>(), 0.5);
  ASSERT_EQ(run("info " + q(tmp / "p") + " --depth-scale 2000 --all --json", &out), 0);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(out)["depth"]["max_m"].get<double>(), 1002 / 2000.0);
  ASSERT_EQ(run("info " + q(tmp / "p"), &out), 0);
  EXPECT_NE(out.find("8 x 6"), std::string::npos) << out;
}

TEST(Cli, InfoExitCodes) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  EXPECT_EQ(run("info " + q(tmp / "missing")), 3);
  EXPECT_EQ(run("info ''"), 3);
  pairs(tmp / "p", 1);
  EXPECT_EQ(run("info " + q(tmp / "p") + " --format nonsense"), 2);
  EXPECT_EQ(run("info " + q(tmp / "p") + " --intrinsics 1,2,3"), 2);
  EXPECT_EQ(run("info " + q(tmp / "p") + " --intrinsics nan,2,3,4"), 2);
  EXPECT_EQ(run("info"), 2);
  // Data problems are exit 3 whatever the reader.
  cv::imwrite((tmp / "p/depth/000.png").string(), cv::Mat(6, 8, CV_8UC1, cv::Scalar(1)));
  EXPECT_EQ(run("info " + q(tmp / "p")), 3);
}

TEST(Cli, ConvertRoundTripAndRange) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  pairs(tmp / "p", 4);
  ASSERT_EQ(run("convert " + q(tmp / "p") + " " + q(tmp / "out") + " --intrinsics 500,500,3.5,2.5"), 0);
  auto src = io::open_sequence((tmp / "p").string());
  auto dst = io::open_sequence((tmp / "out").string());
  EXPECT_EQ(dst->info().format, "tele3d");
  ASSERT_EQ(dst->size(), 4);
  EXPECT_EQ(dst->info().intrinsics.fx, 500.f);
  for (int i = 0; i < 4; ++i) {
    const Frame a = src->read(i), b = dst->read(i);
    EXPECT_EQ(std::memcmp(a.depth.data(), b.depth.data(), a.depth.bytes()), 0) << i;
    EXPECT_EQ(std::memcmp(a.color.data(), b.color.data(), a.color.bytes()), 0) << i;
  }
  // Native -> native with a range keeps the frames asked for.
  ASSERT_EQ(run("convert " + q(tmp / "out") + " " + q(tmp / "mid") + " --first 1 --last 2"), 0);
  auto mid = io::open_sequence((tmp / "mid").string());
  ASSERT_EQ(mid->size(), 2);
  EXPECT_EQ(mid->read(0).depth(1, 1), 1001);
  EXPECT_EQ(mid->read(1).depth(1, 1), 1002);
  EXPECT_EQ(run("convert " + q(tmp / "out") + " " + q(tmp / "r2") + " --first 5"), 2);
  EXPECT_EQ(run("convert " + q(tmp / "out") + " " + q(tmp / "r3") + " --first 2 --last 1"), 2);
  EXPECT_FALSE(fs::exists(tmp / "r2"));
  EXPECT_FALSE(fs::exists(tmp / "r3"));
}

TEST(Cli, ConvertExistingOutputNeedsForce) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  pairs(tmp / "p", 2);
  fs::create_directories(tmp / "out");
  test::write_bytes(tmp / "out/keep.txt", "x");
  EXPECT_EQ(run("convert " + q(tmp / "p") + " " + q(tmp / "out")), 2);
  EXPECT_TRUE(fs::exists(tmp / "out/keep.txt"));
  EXPECT_EQ(run("convert " + q(tmp / "p") + " " + q(tmp / "out") + " --force"), 0);
  EXPECT_FALSE(fs::exists(tmp / "out/keep.txt"));
  EXPECT_EQ(io::open_sequence((tmp / "out").string())->size(), 2);
  // The input itself is never a valid output.
  EXPECT_EQ(run("convert " + q(tmp / "out") + " " + q(tmp / "out") + " --force"), 2);
  EXPECT_EQ(io::open_sequence((tmp / "out").string())->size(), 2);
}

// Every file below `dir` with its bytes, to compare a folder before and after a run.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::ifstream f(e.path(), std::ios::binary);
      files[fs::relative(e.path(), dir).string()] = std::string(std::istreambuf_iterator<char>(f), {});
    }
  return files;
}

// An output that is the input, lies inside it or holds it is refused (exit 2) even with
// --force, for folders and single result files alike, and the input keeps every byte.
TEST(Cli, OutputThatOverlapsTheInputIsRefused) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  pairs(tmp / "p", 2);
  const auto before = snapshot(tmp / "p");
  for (const std::string out : {"p", "p/", "p/.", "p/color", "."}) {
    EXPECT_EQ(run("filter --in " + q(tmp / "p") + " --out " + q(tmp / out) + " --method none --force"), 2) << out;
    EXPECT_EQ(snapshot(tmp / "p"), before) << out;
  }
  EXPECT_EQ(run("eval filter --in " + q(tmp / "p") + " --methods none --json " + q(tmp / "p/color/000.png") +
                " --force"),
            2);
  EXPECT_EQ(snapshot(tmp / "p"), before);
  // A trailing separator names the folder itself.
  EXPECT_EQ(run("filter --in " + q(tmp / "p") + " --out " + q(tmp / "new/") + " --method none"), 0);
  EXPECT_EQ(io::open_sequence((tmp / "new").string())->size(), 2);
}

// --backend cuda where CUDA cannot run is an option the tool cannot honour: exit 2 (usage), with
// the reason, and no output; not an internal error.
TEST(Cli, CudaBackendWhereItCannotRunIsAUsageError) {
  T3D_REQUIRE_BIN();
  if (cuda_available()) GTEST_SKIP() << "a GPU is present: the CUDA backend runs here";
  test::TempDir tmp;
  pairs(tmp / "p", 2);
  EXPECT_EQ(run("filter --in " + q(tmp / "p") + " --out " + q(tmp / "o") + " --method msda --backend cuda"), 2);
  EXPECT_FALSE(fs::exists(tmp / "o"));
}

TEST(Cli, ConvertOfBadInputLeavesNoOutput) {
  T3D_REQUIRE_BIN();
  test::TempDir tmp;
  // A corrupt last frame: discovered only after frames were written to the temporary folder.
  pairs(tmp / "p", 3);
  test::write_bytes(tmp / "p/depth/002.png", "\x89PNG\r\n\x1a\nbroken");
  EXPECT_EQ(run("convert " + q(tmp / "p") + " " + q(tmp / "out")), 3);
  EXPECT_TRUE(only_entries(tmp.path, {"p"})) << "output or temporary folder left behind";
  // Also when the output's parent folders had to be created.
  EXPECT_EQ(run("convert " + q(tmp / "p") + " " + q(tmp / "new/deeper/out")), 3);
  EXPECT_TRUE(only_entries(tmp.path, {"p"})) << "created parent folders left behind";
  // Colour and depth of different sizes.
  pairs(tmp / "s", 2);
  cv::imwrite((tmp / "s/color/001.png").string(), cv::Mat(6, 9, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_EQ(run("convert " + q(tmp / "s") + " " + q(tmp / "out")), 3);
  EXPECT_EQ(run("convert " + q(tmp / "missing") + " " + q(tmp / "out")), 3);
  EXPECT_TRUE(only_entries(tmp.path, {"p", "s"})) << "output or temporary folder left behind";
}

TEST(Cli, ConvertRealTum) {
  T3D_REQUIRE_BIN();
  T3D_REQUIRE_DATA(data);
  test::TempDir tmp;
  ASSERT_EQ(run("convert " + q(data / "real/tum_office") + " " + q(tmp / "tum")), 0);
  auto r = io::open_sequence((tmp / "tum").string());
  EXPECT_EQ(r->info().depth_scale, 5000.f);
  EXPECT_FLOAT_EQ(r->info().intrinsics.fx, 517.3f);
  const cv::Mat d = cv::imread((data / "real/tum_office/TUM_depth.png").string(), cv::IMREAD_UNCHANGED);
  const Frame f = r->read(0);
  EXPECT_EQ(f.depth(320, 240), d.at<std::uint16_t>(240, 320));
}
