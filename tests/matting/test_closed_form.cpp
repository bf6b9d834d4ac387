// Closed-form matting reproduces the alpha of the colour-line model (a blend of two constant
// colours), with the exact global solve and with the block solver on every device.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "device_test.h"
#include "matting/closed_form.h"
#include "matting/closed_form_foreground.h"
#include "synthetic_matte.h"

using namespace t3d;

TEST(ClosedForm, GlobalSolveReproducesLinearRamp) {
  const test::SyntheticMatte s = test::linear_ramp(60, 20, 20, 40);
  const Image<float> a = closed_form_matte(s.color, s.trimap);
  // 8-bit colours put the blend off the colour line by up to half a level: a small error.
  EXPECT_LT(test::max_abs_diff_unknown(a, s.alpha, s.trimap), 0.02f);
}

TEST(ClosedForm, GlobalSolveReproducesSoftDisk) {
  const test::SyntheticMatte s = test::soft_disk(64, 48, 14.f, 4.f, 4.f);
  const Image<float> a = closed_form_matte(s.color, s.trimap);
  EXPECT_LT(test::max_abs_diff_unknown(a, s.alpha, s.trimap), 0.03f);
}

TEST(ClosedForm, GlobalSolverOnCudaIsAUsageError) {
  const test::SyntheticMatte s = test::linear_ramp(20, 8, 8, 12);
  EXPECT_THROW(closed_form_matte(s.color, s.trimap, {}, Device::CUDA), std::exception);
  ClosedFormOptions o;
  o.lambda = -1;
  EXPECT_THROW(closed_form_matte(s.color, s.trimap, o), UsageError);
}

class ClosedFormBlocks : public test::DeviceTest {};

TEST_P(ClosedFormBlocks, BlockSolveMatchesGroundTruthAndGlobal) {
  const test::SyntheticMatte s = test::soft_disk(96, 72, 22.f, 4.f, 4.f, 0.f);
  ClosedFormOptions o;
  o.solver = ClosedFormSolver::Blocks;
  const Image<float> a = closed_form_matte(on_device(s.color), on_device(s.trimap), o, device())
                             .to(Device::CPU);
  EXPECT_LT(test::max_abs_diff_unknown(a, s.alpha, s.trimap), 0.03f);
  const Image<float> g = closed_form_matte(s.color, s.trimap);
  EXPECT_LT(test::max_abs_diff_unknown(a, g, s.trimap), 0.02f);
}

T3D_INSTANTIATE_DEVICE_TEST(ClosedFormBlocks);

TEST(Foreground, RecoversBothColoursOfABlend) {
  const test::SyntheticMatte s = test::linear_ramp(60, 12, 20, 40);
  const ForegroundEstimate fb = estimate_foreground(s.color, s.alpha);
  // Inside the ramp (alpha in [0.2, 0.8]) F and B must be the two source colours, not I.
  for (int x = 24; x <= 36; ++x) {
    const Vec3f F = fb.foreground(x, 6), B = fb.background(x, 6);
    EXPECT_NEAR(F.x * 255, 200, 4) << x;
    EXPECT_NEAR(F.y * 255, 60, 4) << x;
    EXPECT_NEAR(F.z * 255, 30, 4) << x;
    EXPECT_NEAR(B.x * 255, 20, 4) << x;
    EXPECT_NEAR(B.z * 255, 220, 4) << x;
  }
}
