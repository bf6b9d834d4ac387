// Matting Laplacian properties (Levin et al. 2008) for the 3x3 windows and the thesis' KNN
// windows: symmetric, PSD, constants in the null space (rows sum to zero).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "kernels/matting/matting_impl.h"
#include "matting/closed_form_laplacian.h"

using namespace t3d;
using namespace t3d::kernels::matting;

namespace {
Image<Rgb8> random_image(int w, int h, unsigned seed) {
  Image<Rgb8> img(w, h, Device::CPU);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  for (std::size_t i = 0; i < img.size(); ++i)
    img.data()[i] = {std::uint8_t(u(rng)), std::uint8_t(u(rng)), std::uint8_t(u(rng))};
  return img;
}
}  // namespace

TEST(MattingLaplacian, SymmetricPsdConstantNullSpace) {
  for (double eps : {1e-7, 1e-3}) {
    const Image<Rgb8> img = random_image(7, 6, 3);
    const Eigen::MatrixXd L = Eigen::MatrixXd(matting_laplacian(img, eps));
    EXPECT_LT((L - L.transpose()).cwiseAbs().maxCoeff(), 1e-9);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(L.rows());
    EXPECT_LT((L * ones).cwiseAbs().maxCoeff(), 1e-8) << "row sums must be 0";
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-8 * es.eigenvalues().maxCoeff());
  }
}

TEST(MattingLaplacian, WindowMatchesLevinDefinition) {
  // Oracle: the definition evaluated with Eigen in double, independent of the closed-form
  // adjugate inverse of window_laplacian.
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  float col[kWin][3];
  Eigen::Matrix<double, 9, 3> I;
  for (int i = 0; i < kWin; ++i)
    for (int c = 0; c < 3; ++c) I(i, c) = col[i][c] = u(rng);
  const double eps = 1e-3;
  double coef[kWinCoef];
  window_laplacian(col, kWin, eps, coef);
  const Eigen::RowVector3d mu = I.colwise().mean();
  const Eigen::Matrix<double, 9, 3> D = I.rowwise() - mu;
  const Eigen::Matrix3d S = D.transpose() * D / 9.0 + eps / 9.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix<double, 9, 9> ref =
      Eigen::Matrix<double, 9, 9>::Identity() -
      (Eigen::Matrix<double, 9, 9>::Ones() + D * S.inverse() * D.transpose()) / 9.0;
  for (int i = 0; i < kWin; ++i)
    for (int j = 0; j < kWin; ++j) EXPECT_NEAR(coef[tri_index(i, j)], ref(i, j), 1e-9);
}

TEST(MattingLaplacian, KnnWindowKeepsZeroRowSums) {
  // A 3-frame block of random colour: every KNN window's weighted Laplacian is symmetric with
  // zero row sums, and MK weights shrink the magnitude of each off-diagonal affinity.
  Image<Rgb8> c0 = random_image(12, 10, 11), c1 = random_image(12, 10, 12), c2 = random_image(12, 10, 13);
  Image<std::uint8_t> tri(12, 10, std::uint8_t(128));
  Frames f{};
  f.color[0] = c0.cview(), f.color[1] = c1.cview(), f.color[2] = c2.cview();
  for (int t = 0; t < 3; ++t) f.trimap[t] = tri.cview();
  f.count = 3;
  f.current = 1;
  SolveParams p;
  for (int d2 = 0; d2 < kMkTable; ++d2) p.mk[d2] = float(std::exp(-d2 / 4.0));
  const BlockDesc b{0, 0, 12, 10, 0, 0, 12, 10, 0, 0, 0};
  for (int y = 2; y < 8; y += 3)
    for (int x = 2; x < 10; x += 3) {
      int idx[kWin];
      double rec[kWinCoef], coef[kWinCoef];
      build_window(WindowDesc{0, 1, x, y, kKnn}, b, f, p, idx, rec);
      window_coefficients(rec, window_is_dense(kKnn, p), coef);
      for (int i = 0; i < kWin; ++i) {
        ASSERT_GE(idx[i], 0);
        double s = 0;
        for (int j = 0; j < kWin; ++j) s += coef[tri_index(i, j)];
        EXPECT_NEAR(s, 0.0, 1e-9);
      }
      EXPECT_EQ(idx[0], 1 * 120 + y * 12 + x);  // the window's own pixel comes first
      for (int i = 1; i < kWin; ++i) EXPECT_NE(idx[i], idx[0]);
    }
}

TEST(MattingLaplacian, KnnFindsIdenticalPatchInOtherFrame) {
  // Frames 0 and 2 are copies of frame 1 shifted by (+1, 0): the best match of (x, y) in frame 1
  // is (x + 1, y) in frames 0 and 2 (patch distance 0).
  Image<Rgb8> c1 = random_image(20, 16, 21);
  Image<Rgb8> c0(20, 16, Device::CPU);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 20; ++x) c0(x, y) = c1(std::max(0, x - 1), y);
  Image<std::uint8_t> tri(20, 16, std::uint8_t(128));
  Frames f{};
  f.color[0] = c0.cview(), f.color[1] = c1.cview(), f.color[2] = c0.cview();
  for (int t = 0; t < 3; ++t) f.trimap[t] = tri.cview();
  f.count = 3;
  f.current = 1;
  SolveParams p;
  for (int d2 = 0; d2 < kMkTable; ++d2) p.mk[d2] = float(std::exp(-d2 / 4.0));
  const BlockDesc b{0, 0, 20, 16, 0, 0, 20, 16, 0, 0, 0};
  int idx[kWin];
  double coef[kWinCoef];
  build_window(WindowDesc{0, 1, 9, 8, kKnn}, b, f, p, idx, coef);
  EXPECT_EQ(idx[1], 0 * 320 + 8 * 20 + 10);
  EXPECT_EQ(idx[2], 2 * 320 + 8 * 20 + 10);
}

TEST(MattingLaplacian, WeightedWindowIsTheWeightedColourLineFit) {
  // Oracle: the quadratic form of min_{a,b} sum_i w_i (alpha_i - a^T I_i - b)^2 + eps |a|^2,
  // eliminated with dense Eigen: L = W - W X (X^T W X + E)^-1 X^T W, X = [I 1], E = diag(eps,
  // eps, eps, 0). Independent of window_laplacian's mean/covariance/adjugate route.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  float col[kWin][3];
  double w[kWin];
  Eigen::Matrix<double, 9, 4> X;
  Eigen::Matrix<double, 9, 9> Wd = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < kWin; ++i) {
    for (int c = 0; c < 3; ++c) X(i, c) = col[i][c] = u(rng);
    X(i, 3) = 1.0;
    Wd(i, i) = w[i] = 0.2 + u(rng);
  }
  for (double eps : {1e-7, 1e-3, 1e-1}) {
    double coef[kWinCoef];
    window_laplacian(col, kWin, eps, coef, w);
    Eigen::Matrix4d E = Eigen::Matrix4d::Zero();
    E(0, 0) = E(1, 1) = E(2, 2) = eps;
    const Eigen::Matrix<double, 9, 9> ref =
        Wd - Wd * X * (X.transpose() * Wd * X + E).inverse() * X.transpose() * Wd;
    for (int i = 0; i < kWin; ++i)
      for (int j = 0; j < kWin; ++j) EXPECT_NEAR(coef[tri_index(i, j)], ref(i, j), 1e-7) << eps;
  }
}

TEST(MattingLaplacian, FactoredWindowIsTheDenseLaplacian) {
  // The record the block CG streams (WindowFactor) against the dense triangle of window_laplacian
  // (checked against the definitions above): every entry, and the product with a vector in which
  // some pixels are absent (idx -1), for full and short windows, unit and MK-like weights, a
  // near-flat window (the ill-conditioned case of eps 1e-7) and a scaled one.
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> byte(0, 255), level(100, 102);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = trial % 3 == 2 ? 6 : kWin;
    const bool flat = trial % 4 == 3, weighted = trial % 2 == 1;
    const double eps = trial < 6 ? 1e-7 : 1e-3, scale = trial % 5 == 4 ? 2.5 : 1.0;
    Rgb8 px[kWin];
    float col[kWin][3];
    double w[kWin];
    for (int i = 0; i < n; ++i) {
      px[i] = flat ? Rgb8{std::uint8_t(level(rng)), std::uint8_t(level(rng)), std::uint8_t(level(rng))}
                   : Rgb8{std::uint8_t(byte(rng)), std::uint8_t(byte(rng)), std::uint8_t(byte(rng))};
      col[i][0] = to_unit(px[i].r), col[i][1] = to_unit(px[i].g), col[i][2] = to_unit(px[i].b);
      w[i] = i == 0 ? 1.0 : double(float(0.1 + 0.9 * u(rng)));  // exact as float, as MK is
    }
    double dense[kWinCoef];
    window_laplacian(col, n, eps, dense, weighted ? w : nullptr);
    for (double& c : dense) c *= scale;
    WindowFactor r;
    window_factor(px, n, eps, weighted ? w : nullptr, scale, r);
    double big = 0;
    for (double c : dense) big = std::max(big, std::abs(c));
    for (int i = 0; i < kWin; ++i)
      for (int j = i; j < kWin; ++j)
        EXPECT_NEAR(factor_entry(r, i, j), dense[tri_index(i, j)], 1e-9 * big) << trial << " " << i << j;
    double x[kWin];
    int idx[kWin];
    for (int i = 0; i < kWin; ++i) {
      x[i] = u(rng);
      idx[i] = i >= n || (trial % 3 == 1 && i % 4 == 1) ? -1 : i;
    }
    double y_dense[kWin] = {}, y_factor[kWin] = {};
    apply_window(idx, dense, x, [&](int k, double v) { y_dense[k] += v; });
    apply_window_factor(idx, r, x, [&](int k, double v) { y_factor[k] += v; });
    for (int i = 0; i < kWin; ++i) EXPECT_NEAR(y_factor[i], y_dense[i], 1e-9 * big * kWin) << trial << " " << i;
  }
}

// knn_cache_valid's claim: where the image-wide neighbours of a pixel all lie in a smaller
// search rectangle, the search in that rectangle returns exactly them (same order, ties
// included). Checked against the direct search on random rectangles, with few grey levels so
// that equal distances (the tie rule) are common.
TEST(MattingLaplacian, CachedNeighboursEqualTheSearchInACutRectangle) {
  const int W = 24, H = 20;
  Image<Rgb8> c[3];
  for (int t = 0; t < 3; ++t) {
    c[t] = random_image(W, H, 40 + t);
    for (std::size_t i = 0; i < c[t].size(); ++i) {
      Rgb8& v = c[t].data()[i];
      v = {std::uint8_t(v.r % 3), std::uint8_t(v.g % 2), std::uint8_t(v.b % 2)};
    }
  }
  Frames f{};
  for (int t = 0; t < 3; ++t) f.color[t] = c[t].cview();
  f.count = 3;
  f.current = 1;
  SolveParams p;
  p.knn = 8;
  p.search_radius = 3;
  std::mt19937 rng(7);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const int t = int(rng() % 3), x = int(rng() % W), y = int(rng() % H);
    int x0, x1, y0, y1;
    knn_rect(p, nullptr, W, H, x, y, x0, x1, y0, y1);
    KnnHits full{};
    knn_search(f, p, t, x, y, x0, x1, y0, y1, full);
    // A random sub-rectangle that still holds the pixel.
    const int cx0 = x0 + int(rng() % (x - x0 + 1)), cx1 = x + int(rng() % (x1 - x + 1));
    const int cy0 = y0 + int(rng() % (y - y0 + 1)), cy1 = y + int(rng() % (y1 - y + 1));
    if (!knn_cache_valid(full, cx0, cx1, cy0, cy1)) {
      ++invalid;
      continue;
    }
    ++valid;
    KnnHits cut{};
    knn_search(f, p, t, x, y, cx0, cx1, cy0, cy1, cut);
    ASSERT_EQ(cut.count, full.count) << trial;
    for (int i = 0; i < full.count; ++i) {
      ASSERT_EQ(cut.x[i], full.x[i]) << trial << " #" << i;
      ASSERT_EQ(cut.y[i], full.y[i]) << trial << " #" << i;
      ASSERT_EQ(cut.t[i], full.t[i]) << trial << " #" << i;
    }
  }
  EXPECT_GT(valid, 100);    // both cases occur, so the check above ran
  EXPECT_GT(invalid, 100);
}
