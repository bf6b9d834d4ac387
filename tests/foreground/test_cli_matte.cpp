// tele3d matte / eval masks from the command line: outputs of a small box sequence, and exit
// code 3 with a clear message for too few frames and for colour/depth of different sizes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/image_io.h"
#include "io/sequence_writer.h"
#include "scenes.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

std::string bin() {
  const char* b = std::getenv("TELE3D_BIN");
  return b ? b : "tele3d";
}

// Runs a command; returns its exit code and fills `err` with its stderr.
int run(const std::string& args, std::string* err = nullptr) {
  const fs::path log = fs::temp_directory_path() / ("t3d_fg_cli_" + std::to_string(::getpid()) + ".log");
  const int rc = std::system((bin() + " -q " + args + " 2> " + log.string()).c_str());
  if (err) {
    std::ifstream f(log);
    std::stringstream ss;
    ss << f.rdbuf();
    *err = ss.str();
  }
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

fs::path make_seq(const std::string& name, int frames, int bg) {
  const fs::path p = fs::temp_directory_path() / ("t3d_fg_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  test::BoxScene s;
  io::SequenceWriter w(p, s.info(frames, bg), true);
  for (int t = 0; t < frames; ++t) w.write(s.frame(t, t >= bg, t >= bg ? t - bg : 0));
  w.commit();
  return p;
}

class CliMatte : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("TELE3D_BIN")) GTEST_SKIP() << "TELE3D_BIN not set (run through ctest)";
  }
};

}  // namespace

TEST_F(CliMatte, WritesEveryOutputOfEveryFrame) {
  const auto seq = make_seq("ok", 12, 6);
  const auto out = seq.string() + "_out";
  fs::remove_all(out);
  std::string err;
  ASSERT_EQ(run("matte --stages trimap --in " + seq.string() + " --out " + out, &err), 0) << err;
  for (const char* d : {"mask_color", "mask_depth", "mask", "trimap", "depth_filled", "nmd_class"})
    for (int i = 0; i < 12; ++i)
      ASSERT_TRUE(fs::exists(fs::path(out) / d / (io::frame_name(i) + ".png"))) << d << " " << i;
  const auto tri = io::read_u8(fs::path(out) / "trimap" / "000011.png");
  int fg = 0;
  for (std::size_t i = 0; i < tri.size(); ++i) {
    const int v = tri.data()[i];
    ASSERT_TRUE(v == 0 || v == 128 || v == 255) << v;
    fg += v == 255;
  }
  ASSERT_GT(fg, 0);
  // Existing output without --force: refused, the folder is left as it was.
  EXPECT_NE(run("matte --in " + seq.string() + " --out " + out), 0);
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --fusion union"), 0);
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --fusion nonsense"), 2);
  // A matting method without stage 4 would be ignored: a usage error that names the option.
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --method closed-form", &err), 2);
  EXPECT_NE(err.find("--stages all"), std::string::npos) << err;
  // The thesis' boundary kernel runs and is recorded; an unknown kernel name is a usage error that
  // names the option and leaves the folder as it was.
  ASSERT_EQ(run("matte --stages trimap --in " + seq.string() + " --out " + out + " --force --boundary-kernel thesis",
                &err),
            0)
      << err;
  {
    std::ifstream f(fs::path(out) / "matte.json");
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_NE(ss.str().find("\"boundary_kernel\": \"thesis\""), std::string::npos) << ss.str();
  }
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --boundary-kernel diagonal", &err), 2);
  EXPECT_NE(err.find("--boundary-kernel"), std::string::npos) << err;
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --background-shadow-min-px 17", &err), 2);
  EXPECT_NE(err.find("background_shadow_min_px"), std::string::npos) << err;
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out + " --force --temporal-range-steps -1", &err), 2);
  EXPECT_NE(err.find("temporal_range_steps"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "trimap" / "000011.png"));
  fs::remove_all(out);
  fs::remove_all(seq);
}

TEST_F(CliMatte, FewerFramesThanBackgroundFramesIsBadInput) {
  const auto seq = make_seq("short", 5, 8);
  const auto out = seq.string() + "_out";
  std::string err;
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out, &err), 3);
  EXPECT_NE(err.find("background"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(seq);
}

TEST_F(CliMatte, ColourAndDepthOfDifferentSizesIsBadInput) {
  const auto seq = make_seq("mismatch", 10, 4);
  // Replace one depth image by a smaller one.
  io::write_u16(seq / "depth" / "000007.png", Image<std::uint16_t>(80, 60, std::uint16_t(1500)));
  const auto out = seq.string() + "_out";
  std::string err;
  EXPECT_EQ(run("matte --in " + seq.string() + " --out " + out, &err), 3);
  EXPECT_NE(err.find("000007"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run("eval masks --in " + seq.string() + " --json " + out + ".json", &err), 3);
  EXPECT_FALSE(fs::exists(out + ".json"));
  EXPECT_EQ(run("eval masks --in " + seq.string() + " --fusion union,adaptive,union --json " + out + ".json", &err), 2);
  EXPECT_NE(err.find("--fusion lists 'union' twice"), std::string::npos) << err;
  EXPECT_EQ(run("eval masks --in " + seq.string() + " --in " + seq.string() + " --json " + out + ".json", &err), 2);
  EXPECT_NE(err.find("--in lists"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out + ".json"));
  fs::remove_all(seq);
}

TEST_F(CliMatte, SilhouetteRefinementOptionsOutOfRangeAreUsageErrors) {
  const auto seq = make_seq("silhouette", 10, 4);
  const auto out = seq.string() + "_out";
  for (const std::string bad : {"--silhouette-grow 9", "--silhouette-shrink -1", "--silhouette-chroma 300",
                                "--silhouette-chroma-relative 2", "--silhouette-plate 256"}) {
    std::string err;
    EXPECT_EQ(run("matte --stages trimap --in " + seq.string() + " --out " + out + " " + bad, &err), 2) << bad;
    EXPECT_NE(err.find("silhouette"), std::string::npos) << bad << ": " << err;
    EXPECT_FALSE(fs::exists(out)) << bad;
    EXPECT_EQ(run("eval masks --in " + seq.string() + " --json " + out + ".json " + bad), 2) << bad;
    EXPECT_FALSE(fs::exists(out + ".json")) << bad;
  }
  // In range they run (the off setting and the defaults).
  EXPECT_EQ(run("matte --stages trimap --in " + seq.string() + " --out " + out + " --silhouette-grow 0"), 0);
  EXPECT_TRUE(fs::exists(out));
  fs::remove_all(out);
  fs::remove_all(seq);
}
