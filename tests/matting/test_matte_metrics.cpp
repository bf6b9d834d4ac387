// Matte metrics on small hand-computed cases, and closed-form matting on the alphamatting.com
// training stills (skipped when the data are absent).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "baselines/matting_info_flow.h"
#include "eval/matte_metrics.h"
#include "matting/closed_form.h"

using namespace t3d;
using namespace t3d::eval;

TEST(MatteMetrics, MadMseByHand) {
  cv::Mat a = (cv::Mat_<float>(1, 4) << 0, 0.5f, 1, 1);
  cv::Mat g = (cv::Mat_<float>(1, 4) << 0, 1, 1, 0);
  // |d| = 0, .5, 0, 1 -> mean .375; d^2 = 0, .25, 0, 1 -> mean .3125
  EXPECT_NEAR(mad(a, g), 375.0, 1e-9);
  EXPECT_NEAR(mse(a, g), 312.5, 1e-9);
  cv::Mat tri = (cv::Mat_<std::uint8_t>(1, 4) << 0, 128, 128, 255);
  const MatteErrors e = matte_errors(a, g, tri);
  EXPECT_NEAR(e.sad_unknown, 0.5 / 1e3, 1e-12);
  EXPECT_NEAR(e.mse_unknown, 0.125, 1e-12);
}

TEST(MatteMetrics, DtssdByHand) {
  cv::Mat a0 = cv::Mat::zeros(2, 2, CV_32F), a1 = a0.clone(), g0 = a0.clone(), g1 = a0.clone();
  a1.at<float>(0, 0) = 0.4f;  // prediction changes by .4 at one pixel, truth is static
  EXPECT_NEAR(dtssd(a1, a0, g1, g0), std::sqrt(0.16 / 4) * 100, 1e-4);
  g1.at<float>(0, 0) = 0.4f;  // the same change in the truth: no temporal error
  EXPECT_NEAR(dtssd(a1, a0, g1, g0), 0.0, 1e-6);
}

TEST(MatteMetrics, MessddtStaticTruth) {
  // Static truth (flow 0): MESSDdt = mean |e_t - e_t-1| * 1e3.
  cv::Mat g = cv::Mat::zeros(32, 32, CV_32F);
  cv::rectangle(g, {8, 8, 16, 16}, 1.0, -1);
  cv::Mat a0 = g.clone(), a1 = g.clone();
  a1.at<float>(2, 2) = 0.5f;  // e_t = .25 there, e_t-1 = 0
  EXPECT_NEAR(messddt(a1, a0, g, g), 0.25 / 1024 * 1e3, 1e-4);
  EXPECT_NEAR(messddt(a0, a0, g, g), 0.0, 1e-9);
}

TEST(MatteMetrics, BinaryByHand) {
  cv::Mat a = (cv::Mat_<float>(1, 5) << 1, 1, 0, 0, 0.6f);
  cv::Mat g = (cv::Mat_<float>(1, 5) << 1, 0, 1, 0, 1);
  // TP 2 (x0, x4), FP 1, FN 1, TN 1
  const BinaryScores s = binary_scores(a, g);
  EXPECT_NEAR(s.recall, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.f_measure, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.pwc, 40.0, 1e-12);
}

TEST(MatteMetrics, GradientAndConnectivityZeroForPerfectMatte) {
  cv::Mat g = cv::Mat::zeros(20, 20, CV_32F);
  cv::circle(g, {10, 10}, 5, 1.0, -1);
  EXPECT_NEAR(gradient_error(g, g), 0.0, 1e-12);
  EXPECT_NEAR(connectivity_error(g, g), 0.0, 1e-12);
}

TEST(MatteMetrics, ConnectivityByHand) {
  // 1x3: g = (1, 1, 0), a = (1, 0, 1). For every t in .1..1: (a>=t)&(g>=t) = pixel 0 only,
  // so the largest component is pixel 0; pixel 1 and 2 get l = 0 at t = .1.
  // phi = 1 - d*(d >= .15), d = value - l: a: (x0: l=1 -> d=0 -> 1), (x1: d=0 -> 1), (x2: d=1 -> 0)
  // g: (x0: 1), (x1: d=1 -> 0), (x2: d=0 -> 1). sum |phi_a - phi_g| = 0 + 1 + 1 = 2 -> 2e-3.
  cv::Mat a = (cv::Mat_<float>(1, 3) << 1, 0, 1), g = (cv::Mat_<float>(1, 3) << 1, 1, 0);
  EXPECT_NEAR(connectivity_error(a, g), 2e-3, 1e-12);
}

TEST(MatteMetrics, GradientOfAStepByHand) {
  // A matte that is 0 everywhere against one with a step: the error is the sum of squared
  // gradient magnitudes of the normalised step (positive), and symmetric in its arguments.
  cv::Mat g = cv::Mat::zeros(16, 16, CV_32F);
  g(cv::Rect(8, 0, 8, 16)) = 1.0;
  cv::Mat z = cv::Mat::zeros(16, 16, CV_32F);
  const double e1 = gradient_error(z, g), e2 = gradient_error(g, z);
  EXPECT_GT(e1, 0.0);
  EXPECT_NEAR(e1, e2, 1e-12);
}

namespace {
std::string data_root() {
  const char* e = std::getenv("TELE3D_DATA");
  return e ? e : "../shared/data";
}
Image<Rgb8> to_image(const cv::Mat& bgr) {
  Image<Rgb8> img(bgr.cols, bgr.rows, Device::CPU);
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b v = bgr.at<cv::Vec3b>(y, x);
      img(x, y) = {v[2], v[1], v[0]};
    }
  return img;
}
}  // namespace

// Levin's closed-form matting against a peer method on a real still: OpenCV alphamat's
// information flow (Aksoy et al. 2017), same image and trimap. The training set has no published
// per-image figures to hold it to, so the peer is the reference. Information flow is the better
// method on hair (Aksoy et al. rank it well above closed-form on alphamatting.com), so a correct
// closed-form solve lies above it but within a small factor (measured on GT04, unknown-band MSE:
// 0.0230 against 0.0078, 2.9x), while a broken solver gives 0.1-0.25 (13x and more).
TEST(AlphamattingStills, ClosedFormOfTheOrderOfInformationFlow) {
  const std::string root = data_root() + "/matting/alphamatting_lowres";
  if (!std::filesystem::exists(root + "/input/GT01.png")) GTEST_SKIP() << "no data at " << root;
  for (const char* name : {"GT04"}) {  // one image keeps the suite fast (GT13: 0.046)
    for (const char* set : {"trimap1"}) {
      const cv::Mat bgr = cv::imread(root + "/input/" + name + ".png", cv::IMREAD_COLOR);
      const cv::Mat tri = cv::imread(root + "/" + set + "/" + name + ".png", cv::IMREAD_GRAYSCALE);
      cv::Mat gt8 = cv::imread(root + "/gt/" + name + ".png", cv::IMREAD_GRAYSCALE), gt;
      ASSERT_FALSE(bgr.empty() || tri.empty() || gt8.empty()) << name;
      gt8.convertTo(gt, CV_32F, 1 / 255.0);
      Image<std::uint8_t> t(tri.cols, tri.rows, Device::CPU);
      for (int y = 0; y < tri.rows; ++y)
        for (int x = 0; x < tri.cols; ++x) {
          const int v = tri.at<std::uint8_t>(y, x);
          t(x, y) = v < 64 ? 0 : (v > 192 ? 255 : 128);
        }
      const Image<float> a = closed_form_matte(to_image(bgr), t);
      const cv::Mat am(a.height(), a.width(), CV_32F, const_cast<float*>(a.data()));
      cv::Mat tm(tri.rows, tri.cols, CV_8U, t.data());
      const MatteErrors e = matte_errors(am, gt, tm);
      const Image<float> p = baselines::info_flow_matte(to_image(bgr), t);
      const cv::Mat pm(p.height(), p.width(), CV_32F, const_cast<float*>(p.data()));
      const MatteErrors ep = matte_errors(pm, gt, tm);
      std::printf("%s %s, unknown-band MSE: closed-form %.4f, information flow %.4f\n", name, set,
                  e.mse_unknown, ep.mse_unknown);
      EXPECT_LT(ep.mse_unknown, 0.03) << "the peer itself: " << name << " " << set;
      EXPECT_GT(e.mse_unknown, ep.mse_unknown) << name << " " << set;
      EXPECT_LT(e.mse_unknown, 5.0 * ep.mse_unknown) << name << " " << set;
    }
  }
}
