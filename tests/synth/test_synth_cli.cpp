// `tele3d synth` on the command line: exit codes, messages, and what it writes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "datasets/generator.h"

namespace fs = std::filesystem;
namespace {

struct Result {
  int code;
  std::string output;
};

Result run(const std::string& args) {
  const char* bin = std::getenv("TELE3D_BIN");
  if (!bin) return {-1, "TELE3D_BIN not set"};
  const std::string cmd = std::string(bin) + " synth " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

class SynthCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("TELE3D_BIN")) GTEST_SKIP() << "TELE3D_BIN is not set";
    dir_ = fs::temp_directory_path() / ("t3d_synth_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(SynthCli, ListsEveryPresetWithItsParameters) {
  const Result r = run("--list");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const auto& p : t3d::synth::presets()) {
    EXPECT_NE(r.output.find(p.name), std::string::npos) << p.name;
    for (const auto& s : p.params) EXPECT_NE(r.output.find(s.name), std::string::npos) << s.name;
  }
}

TEST_F(SynthCli, BadParametersExitWithCode2AndSayWhy) {
  const std::string out = (dir_ / "seq").string();
  struct Case {
    std::string args, must_mention;
  } cases[] = {
      {"--scene wall --param distance=-1", "distance"},
      {"--scene no-such-scene", "no-such-scene"},
      {"--scene wall --param no_such=1", "no_such"},
      {"--scene wall --frames 0", "--frames"},
      {"--scene wall --param distance=far", "distance"},
      {"--scene wall --param distance", "distance"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args + " --out " + out + " --width 32 --height 24");
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.must_mention), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << "no partial output for " << c.args;
  }
}

TEST_F(SynthCli, WritesANativeSequenceWithGroundTruth) {
  const fs::path out = dir_ / "wall";
  const Result r = run("--scene wall --frames 3 --width 64 --height 48 --seed 5 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto seq = nlohmann::json::parse(slurp(out / "sequence.json"));
  EXPECT_EQ(seq["frames"], 3);
  EXPECT_EQ(seq["width"], 64);
  EXPECT_EQ(seq["height"], 48);
  for (int i = 0; i < 3; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", i);
    EXPECT_TRUE(fs::exists(out / "color" / name));
    EXPECT_TRUE(fs::exists(out / "depth" / name));
    EXPECT_TRUE(fs::exists(out / "gt" / "alpha" / name));
  }
  const auto meta = nlohmann::json::parse(slurp(out / "gt" / "meta.json"));
  ASSERT_EQ(meta["planes"].size(), 1u);
  // The wall at 1.5 m facing the camera: n . X = offset with |offset| = 1.5.
  EXPECT_NEAR(std::fabs(meta["planes"][0]["offset"].get<double>()), 1.5, 1e-4);
  EXPECT_TRUE(meta.contains("camera_pose"));
}

TEST_F(SynthCli, SameSeedSameBytesDifferentSeedDifferentBytes) {
  auto make = [&](const std::string& name, int seed) {
    const fs::path out = dir_ / name;
    const Result r = run("--scene actor-1 --frames 8 --width 96 --height 72 --param background_frames=0 --param speed=10 --seed " +
                         std::to_string(seed) + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    return out;
  };
  const fs::path a = make("a", 3), b = make("b", 3), c = make("c", 4);
  for (const char* f : {"depth/000007.png", "color/000007.png", "gt/alpha/000007.png", "gt/meta.json"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  EXPECT_NE(slurp(a / "depth/000007.png"), slurp(c / "depth/000007.png"));
  EXPECT_NE(slurp(a / "color/000007.png"), slurp(c / "color/000007.png"));
  // The person is in view in the last frame: its alpha is not empty.
  EXPECT_NE(slurp(a / "gt/alpha/000007.png"), slurp(a / "gt/alpha/000000.png"));
}

}  // namespace
