// Table 4.1 from hand-made stage times: the online totals are the sums of stages 2-4 (with stage 4
// on actor-1 frames or on the ellipse band), fps = 1000 / ms, each CUDA cell names its run, and a
// stage without a recorded GPU figure leaves its totals unmeasured instead of summing the rest.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "eval/table_4_1.h"

using nlohmann::json;
using t3d::eval::make_table_4_1;
using t3d::eval::Table41Cpu;

namespace {
Table41Cpu cpu_times() {
  Table41Cpu c;
  c.sequence = "actor-1";
  c.cpu = "test CPU";
  c.frames = 50;
  c.matted = 6;
  c.background_ms = 10, c.preprocess_ms = 2, c.trimap_ms = 3, c.temporal_ms = 1000, c.closed_form_ms = 200;
  return c;
}
json gpu_entries(bool with_trimap) {
  json g = {{"files", {"bench-x.json"}}, {"ms", json::object()}, {"commit", json::object()}};
  auto add = [&](const char* bench, double ms, const char* run) {
    g["ms"][bench] = ms;
    g["commit"][bench] = run;
  };
  add("foreground/background_640x480", 0.5, "card A, commit new");
  add("foreground/preprocess_640x480", 0.1, "card A, commit old");
  if (with_trimap) add("foreground/trimap_640x480", 0.2, "card A, commit old");
  add("matting/temporal_actor1_640x480", 3.0, "card A, commit old");
  add("matting/temporal_640x480", 1.0, "card A, commit old");
  add("pipeline/online_actor1_640x480", 4.0, "card A, commit new");
  return g;
}
}  // namespace

TEST(Table41, OnlineTotalsAreTheSumsOfStagesTwoToFour) {
  const auto t = make_table_4_1(cpu_times(), gpu_entries(true));
  EXPECT_DOUBLE_EQ(t.json["online_cpu_ms"].get<double>(), 2.0 + 3.0 + 1000.0);
  EXPECT_DOUBLE_EQ(t.json["online_cuda_ms"].get<double>(), 0.1 + 0.2 + 3.0);
  EXPECT_DOUBLE_EQ(t.json["online_cuda_ms_ellipse"].get<double>(), 0.1 + 0.2 + 1.0);
  EXPECT_DOUBLE_EQ(t.json["pipeline_cpu_ms"].get<double>(), 10.0 + 2.0 + 3.0 + 1000.0);
  EXPECT_DOUBLE_EQ(t.json["pipeline_cuda_ms"].get<double>(), 4.0);
  EXPECT_EQ(t.json["pipeline_cuda_run"], "card A, commit new");
  EXPECT_DOUBLE_EQ(t.json["closed_form_cpu_ms"].get<double>(), 200.0);
  ASSERT_EQ(t.json["stages"].size(), 5u);
  EXPECT_EQ(t.json["stages"][0]["cuda_run"], "card A, commit new");  // each stage names its own run
  EXPECT_EQ(t.json["stages"][3]["cuda_run"], "card A, commit old");
  EXPECT_TRUE(t.json["stages"][4]["cpu_ms"].is_null());  // the ellipse band is CUDA only
  // fps = 1000 / ms, 4 significant digits: 3.3 ms -> 303 fps, 1005 ms -> 0.995 fps, 1.3 ms -> 769.2.
  EXPECT_NE(t.markdown.find("| online total (stages 2-4), actor-1 frames | 1005 | 0.995 | 3.3 | 303 |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| online total (stages 2-4) with 4' | - | - | 1.3 | 769.2 |"), std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| 4'. temporal matting, synthetic ellipse band (CUDA only) | - | - | 1 | 1000 |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("- 1. background modeling: card A, commit new"), std::string::npos);
  EXPECT_NE(t.markdown.find("CPU: measured in this run on actor-1 (50 frames through stages 1-3, 6 matted), test CPU."),
            std::string::npos);
}

TEST(Table41, AStageWithoutAGpuFigureLeavesTheTotalsUnmeasured) {
  const auto t = make_table_4_1(cpu_times(), gpu_entries(false));
  EXPECT_TRUE(t.json["stages"][2]["cuda_ms"].is_null());
  EXPECT_TRUE(t.json["stages"][2]["cuda_run"].is_null());
  EXPECT_TRUE(t.json["online_cuda_ms"].is_null());
  EXPECT_TRUE(t.json["online_cuda_ms_ellipse"].is_null());
  EXPECT_DOUBLE_EQ(t.json["online_cpu_ms"].get<double>(), 1005.0);  // the CPU side is complete
  EXPECT_NE(t.markdown.find("| 3. trimap generation | 3 | 333.3 | not measured on this machine | - |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| online total (stages 2-4), actor-1 frames | 1005 | 0.995 | not measured on this machine | - |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("- 3. trimap generation: not measured"), std::string::npos);
}
