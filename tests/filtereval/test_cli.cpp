// `tele3d eval filter` as a user runs it: exit codes for bad options and inputs, and a JSON with
// the documented fields on a small native sequence written here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "analytic_scene.h"
#include "eval/filter_eval.h"
#include "io/sequence_reader.h"
#include "io/sequence_writer.h"

namespace fs = std::filesystem;

namespace {

std::string bin() {
  const char* b = std::getenv("TELE3D_BIN");
  return b ? b : "";
}

int run(const std::string& args) {
  const int rc = std::system((bin() + " -q " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class EvalFilterCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (bin().empty() || !fs::exists(bin())) GTEST_SKIP() << "TELE3D_BIN not set or missing";
    dir_ = fs::temp_directory_path() / ("t3d_filtereval_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    t3d::test::AnalyticScene s;
    s.box = true;
    t3d::io::SequenceWriter w(dir_ / "seq", s.info(1), false);
    const auto f = s.frame();
    const auto g = s.ground_truth();
    w.write(f, &g);
    w.commit();
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(EvalFilterCli, WritesDocumentedJson) {
  const auto json = dir_ / "r.json";
  ASSERT_EQ(run("eval filter --in " + (dir_ / "seq").string() + " --methods none --json " +
                json.string() + " --out " + (dir_ / "figs").string()),
            0);
  std::ifstream f(json);
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["task"], "filter");
  EXPECT_EQ(j["surface"], "plane");
  EXPECT_TRUE(j.contains("env"));
  const auto& m = j["methods"]["none"];
  for (const char* k : {"rmse_mm", "mae_mm", "p95_mm", "rmse_steps", "within_half_step",
                        "valid_fraction", "edge_rmse_mm", "ms_per_frame"})
    EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_TRUE(m["edge_rmse_mm"].is_number());  // the box makes depth edges
  // The figures are the library's for the same sequence and method (evaluate_filters, whose
  // values test_filter_eval.cpp checks against the exact plane): the command adds no error.
  auto reader = t3d::io::open_sequence((dir_ / "seq").string());
  t3d::eval::FilterEvalOptions o;
  o.methods = {"none"};
  o.write_meshes = false;
  const auto lib = t3d::eval::evaluate_filters(*reader, t3d::eval::default_method_factory(), o);
  for (const char* k : {"rmse_mm", "mae_mm", "p95_mm", "rmse_steps", "within_half_step", "valid_fraction",
                        "edge_rmse_mm"})
    EXPECT_DOUBLE_EQ(m[k].get<double>(), lib["methods"]["none"][k].get<double>()) << k;
  EXPECT_TRUE(fs::exists(dir_ / "figs" / "hist_fit.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "figs" / "profile.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "figs" / "mesh.png"));
}

TEST_F(EvalFilterCli, ExitCodes) {
  const std::string seq = (dir_ / "seq").string(), out = (dir_ / "x.json").string();
  EXPECT_EQ(run("eval filter --in " + seq + " --methods no-such-method --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods none --backend gpu --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods none --roi '1,2;3' --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods none"), 2);  // --json missing
  EXPECT_EQ(run("eval filter --in " + (dir_ / "missing").string() + " --methods none --json " + out), 3);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods none --roi /nonexistent.png --json " + out), 3);
  EXPECT_FALSE(fs::exists(out));  // no partial output from failed runs
}

// Method aliases "method:k=v" are accepted (each evaluated under its own name); malformed aliases
// and unknown options are usage errors.
TEST_F(EvalFilterCli, AcceptsMethodAliases) {
  const std::string seq = (dir_ / "seq").string();
  const auto json = dir_ / "alias.json";
  ASSERT_EQ(run("eval filter --in " + seq + " --methods msda,msda:direction=0:slope=0 --json " +
                json.string()),
            0);
  std::ifstream f(json);
  const auto j = nlohmann::json::parse(f);
  ASSERT_TRUE(j["methods"].contains("msda:direction=0:slope=0"));
  EXPECT_TRUE(j["methods"]["msda:direction=0:slope=0"]["rmse_mm"].is_number());
  const std::string out = (dir_ / "bad.json").string();
  EXPECT_EQ(run("eval filter --in " + seq + " --methods msda:no_such_option=1 --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods msda:direction --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods msda:direction=7 --json " + out), 2);
  EXPECT_EQ(run("eval filter --in " + seq + " --methods none:x=1 --json " + out), 2);
  EXPECT_FALSE(fs::exists(out));
}
