// evaluate_filters on analytic scenes with hand-made methods whose effect is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_scene.h"
#include "core/errors.h"
#include "eval/filter_eval.h"

using namespace t3d;
using namespace t3d::eval;

namespace {

FilterMethod offset_method(const std::string& name, int offset_mm, int drop_every = 0) {
  FilterMethod m;
  m.name = name;
  m.reset = [] {};
  m.process = [=](const Frame& in, Frame& out) {
    out = in.clone();
    for (std::size_t i = 0; i < out.depth.size(); ++i) {
      auto& d = out.depth.data()[i];
      if (drop_every && i % drop_every == 0) d = 0;
      else if (d) d = std::uint16_t(d + offset_mm);
    }
  };
  return m;
}

MethodFactory test_factory() {
  return [](const std::string& name, Device) -> FilterMethod {
    if (name == "none") return offset_method("none", 0);
    if (name == "shift10") return offset_method("shift10", 10);
    if (name == "drop4") return offset_method("drop4", 0, 4);
    throw UsageError("unknown method " + name);
  };
}

}  // namespace

// Oracle: the exact plane is known, so the RMS orthogonal distance of the quantized points to it
// is computed here directly (independently of the evaluation's GT-normal estimate).
TEST(FilterEval, GroundTruthErrorOfQuantizedTiltedPlane) {
  test::AnalyticScene s;
  test::AnalyticReader seq(s, 1);
  FilterEvalOptions o;
  o.methods = {"none"};
  o.write_meshes = false;
  const auto r = evaluate_filters(seq, test_factory(), o);
  ASSERT_EQ(r["surface"], "plane");
  const auto& m = r["methods"]["none"];
  // Plane z = z0 + gx X  <=>  gx X - z + z0 = 0; unit normal n = (gx, 0, -1) / sqrt(gx^2 + 1).
  const double nn = std::sqrt(s.gx * s.gx + 1);
  double ss = 0;
  int n = 0;
  const Frame f = s.frame();
  for (int y = 0; y < s.h; ++y)
    for (int x = 0; x < s.w; ++x) {
      const double z = f.depth(x, y) / 1000.0, X = (x - s.K.cx) * z / s.K.fx;
      const double dist = (s.gx * X - z + s.z0) / nn;
      ss += dist * dist;
      ++n;
    }
  const double oracle_mm = 1000 * std::sqrt(ss / n);
  EXPECT_GT(oracle_mm, 0.3);  // quantization is visible
  // Border pixels have no GT normal (central differences) and are left out: allow 5 %.
  EXPECT_NEAR(m["gt_rmse_mm"].get<double>(), oracle_mm, 0.05 * oracle_mm);
  // The least-squares fit can only do better than the true plane, and not much better.
  EXPECT_LE(m["rmse_mm"].get<double>(), m["gt_rmse_mm"].get<double>() * 1.02);
  EXPECT_GT(m["rmse_mm"].get<double>(), 0.7 * oracle_mm);
  EXPECT_DOUBLE_EQ(m["valid_fraction"].get<double>(), 1.0);
  EXPECT_TRUE(m["edge_rmse_mm"].is_null());  // no depth edge in this scene
}

TEST(FilterEval, BiasShowsAgainstGroundTruthNotInFitResidual) {
  test::AnalyticScene s;
  s.quantize = false;
  s.gx = 0.0;  // fronto-parallel: a 10 mm depth bias is a 10 mm orthogonal offset
  test::AnalyticReader seq(s, 2);
  FilterEvalOptions o;
  o.methods = {"none", "shift10", "drop4"};
  o.write_meshes = false;
  const auto r = evaluate_filters(seq, test_factory(), o);
  const auto& none = r["methods"]["none"];
  const auto& shift = r["methods"]["shift10"];
  EXPECT_LT(shift["rmse_mm"].get<double>(), 0.5);  // still a perfect plane (mm rounding only)
  EXPECT_NEAR(shift["gt_rmse_mm"].get<double>(), 10.0, 0.6);
  EXPECT_NEAR(shift["mae_mm"].get<double>(), none["mae_mm"].get<double>(), 0.3);
  EXPECT_NEAR(r["methods"]["drop4"]["valid_fraction"].get<double>(), 0.75, 1e-9);
  EXPECT_EQ(r["frames"], 2);
}

TEST(FilterEval, EdgeMetricsOnBoxBeforePlane) {
  test::AnalyticScene s;
  s.box = true;
  s.quantize = false;
  s.gx = 0.0;
  test::AnalyticReader seq(s, 1);
  FilterEvalOptions o;
  o.methods = {"none"};
  o.write_meshes = false;
  const auto r = evaluate_filters(seq, test_factory(), o);
  const auto& m = r["methods"]["none"];
  // Raw = GT up to mm rounding: edge RMSE < 0.5 mm, no flying pixels.
  ASSERT_TRUE(m["edge_rmse_mm"].is_number());
  EXPECT_LT(m["edge_rmse_mm"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(m["flying_fraction"].get<double>(), 0.0);
  // The region is the largest GT object (the plane, id 1), not the box, eroded by band + 1 = 4 px
  // around the box's silhouette (the image border is not a silhouette).
  EXPECT_EQ(r["region"]["pixels"], s.w * s.h - 28 * 28);
}

TEST(FilterEval, UnknownMethodIsUsageError) {
  test::AnalyticReader seq(test::AnalyticScene{}, 1);
  FilterEvalOptions o;
  o.methods = {"none", "nope"};
  EXPECT_THROW(evaluate_filters(seq, test_factory(), o), UsageError);
}

TEST(RoiMask, PolygonAndErrors) {
  const auto m = roi_mask("2,2;7,2;7,7;2,7", 10, 10);
  EXPECT_EQ(m(4, 4), 255);
  EXPECT_EQ(m(0, 0), 0);
  EXPECT_EQ(m(9, 9), 0);
  EXPECT_THROW(roi_mask("1,1;2", 10, 10), UsageError);
  EXPECT_THROW(roi_mask("/nonexistent/mask.png", 10, 10), InputError);
}
