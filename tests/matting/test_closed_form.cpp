// Closed-form matting reproduces the alpha of the colour-line model (a blend of two constant
// colours), with the exact global solve and with the block solver on every device.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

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

// One overlapping Schwarz step (passes 2): with the context rings held to the first pass's
// alpha, a block solve with too little context (margin 2 px in a 14-px band of a noisy soft edge,
// so that many blocks hold no known pixel of one side) comes closer to Levin's exact solve.
TEST_P(ClosedFormBlocks, SecondPassApproachesTheGlobalSolve) {
  const test::SyntheticMatte s = test::soft_disk(128, 96, 30.f, 10.f, 2.f, 6.f);
  const Image<float> g = closed_form_matte(s.color, s.trimap);
  double dist[2] = {0, 0};
  int n = 0;
  for (int passes = 1; passes <= 2; ++passes) {
    ClosedFormOptions o;
    o.solver = ClosedFormSolver::Blocks;
    o.margin = o.max_margin = 2;
    o.passes = passes;
    const Image<float> a = closed_form_matte(on_device(s.color), on_device(s.trimap), o, device()).to(Device::CPU);
    n = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (s.trimap.data()[i] == 128) dist[passes - 1] += std::abs(a.data()[i] - g.data()[i]), ++n;
  }
  std::printf("mean |block - global| over %d unknowns: 1 pass %.4f, 2 passes %.4f\n", n, dist[0] / n, dist[1] / n);
  EXPECT_GT(dist[0] / n, 0.01);  // the case has a truncation error to remove
  EXPECT_LT(dist[1], 0.75 * dist[0]);
}

// solver=global-cg: Levin's system over the whole image by CG, on either backend. Against the
// Cholesky solve of the same system (an independent solver): converged hard, they agree to the
// CG's precision; at the defaults (tol_global 1e-9) to 1e-5; at a loose tol_global of 1e-6 only
// to a few 1e-4 (measured on the CPU: mean 1.2e-4, max 5.1e-4 over the unknowns).
// On CUDA also against the CPU's CG, which runs the same iteration.
TEST_P(ClosedFormBlocks, GlobalCgSolvesTheCholeskySystem) {
  const test::SyntheticMatte s = test::soft_disk(128, 96, 30.f, 10.f, 4.f, 6.f);
  const Image<float> g = closed_form_matte(s.color, s.trimap);
  const auto mean_and_max = [&](const Image<float>& a, const Image<float>& b) {
    double sum = 0, worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (s.trimap.data()[i] == 128) {
        const double e = std::abs(double(a.data()[i]) - b.data()[i]);
        sum += e, worst = std::max(worst, e), ++n;
      }
    return std::make_pair(sum / std::max(1, n), worst);
  };
  const auto solve = [&](double tol) {
    ClosedFormOptions o;
    o.solver = ClosedFormSolver::GlobalCg;
    if (tol > 0) o.tol_global = tol, o.max_iter_global = 100000;
    return closed_form_matte(on_device(s.color), on_device(s.trimap), o, device()).to(Device::CPU);
  };
  const Image<float> a = solve(0);  // the defaults
  const auto [mean_tight, max_tight] = mean_and_max(solve(1e-12), g);
  const auto [mean_d, max_d] = mean_and_max(a, g);
  const auto [mean_loose, max_loose] = mean_and_max(solve(1e-6), g);
  std::printf("|global-cg - Cholesky| over the unknowns (mean, max): tol 1e-12 %.1e %.1e, defaults %.1e %.1e, "
              "tol 1e-6 %.1e %.1e\n", mean_tight, max_tight, mean_d, max_d, mean_loose, max_loose);
  EXPECT_LT(max_tight, 1e-6);
  EXPECT_LT(max_d, 1e-5);
  EXPECT_LT(max_d, 0.1 * max_loose);  // the loose tolerance is visibly short of the solution
  EXPECT_LT(mean_loose, 5e-4);
  if (device() != Device::CPU) {
    const Image<float> c = closed_form_matte(s.color, s.trimap, [] {
      ClosedFormOptions o;
      o.solver = ClosedFormSolver::GlobalCg;
      return o;
    }(), Device::CPU);
    EXPECT_LT(mean_and_max(a, c).second, 1e-6);
  }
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

TEST(ClosedForm, GlobalSolveMatchesDenseLevinOracle) {
  // Checks the colour scale (colours / 255), epsilon (1e-7) and the constraint weighting
  // (lambda 100) end to end. Oracle built naively from Levin et al.'s definition with dense
  // matrices on a tiny noisy blend: L = sum over all 3x3 windows of the window Laplacian (Eigen
  // inverse of the window covariance), (L + lambda D) alpha = lambda beta solved densely. The
  // global solver drops windows of known pixels only, which barely moves the unknowns.
  const int W = 14, H = 11;
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> u(0, 255);
  Image<Rgb8> img(W, H, Device::CPU);
  Image<std::uint8_t> tri(W, H, Device::CPU);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double a = std::min(1.0, std::max(0.0, (x - 4.0) / 5.0));
      const int n = u(rng) % 41 - 20;
      auto ch = [&](int f, int b) { return std::uint8_t(std::min(255.0, std::max(0.0, a * f + (1 - a) * b + n))); };
      img(x, y) = {ch(220, 20), ch(u(rng) % 60 + 40, 120), ch(30, 200)};
      tri(x, y) = x < 3 ? 0 : (x > 10 ? 255 : 128);
    }
  const int N = W * H;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(N, N);
  const double eps = 1e-7;
  for (int cy = 1; cy + 1 < H; ++cy)
    for (int cx = 1; cx + 1 < W; ++cx) {
      Eigen::Matrix<double, 9, 3> I;
      int id[9], k = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx, ++k) {
          const Rgb8 c = img(cx + dx, cy + dy);
          I(k, 0) = c.r / 255.0, I(k, 1) = c.g / 255.0, I(k, 2) = c.b / 255.0;
          id[k] = (cy + dy) * W + cx + dx;
        }
      const Eigen::RowVector3d mu = I.colwise().mean();
      const Eigen::Matrix<double, 9, 3> D = I.rowwise() - mu;
      const Eigen::Matrix3d S = D.transpose() * D / 9.0 + eps / 9.0 * Eigen::Matrix3d::Identity();
      const Eigen::Matrix<double, 9, 9> Lw = Eigen::Matrix<double, 9, 9>::Identity() -
          (Eigen::Matrix<double, 9, 9>::Ones() + D * S.inverse() * D.transpose()) / 9.0;
      for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) L(id[i], id[j]) += Lw(i, j);
    }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N);
  for (int p = 0; p < N; ++p)
    if (tri.data()[p] != 128) {
      L(p, p) += 100.0;
      rhs[p] = tri.data()[p] == 255 ? 100.0 : 0.0;
    }
  const Eigen::VectorXd ref = L.ldlt().solve(rhs);
  const Image<float> a = closed_form_matte(img, tri);
  double worst = 0;
  for (int p = 0; p < N; ++p)
    if (tri.data()[p] == 128)
      worst = std::max(worst, std::abs(double(a.data()[p]) - std::min(1.0, std::max(0.0, ref[p]))));
  EXPECT_LT(worst, 2e-3);
}
