#pragma once
// Alpha-matte error measures (alpha and ground truth CV_32F in [0, 1], same size), following the
// widely used image/video matting evaluation conventions (alphamatting.com, Deep Image Matting's
// evaluation code, the video-matting benchmarks' dtSSD / MESSDdt):
//   mad  = mean |a - g| * 1e3              mse = mean (a - g)^2 * 1e3
//   grad = sum (|grad a_n| - |grad g_n|)^2 / 1e3, derivative-of-Gaussian gradients (sigma 1.4,
//          kernel half-size as in DIM's gaussgradient, replicated borders), a_n, g_n min-max
//          normalised mattes
//   conn = sum |phi(a) - phi(g)| / 1e3, thresholds 0..1 step 0.1, largest 4-connected component
//          of (a >= t) & (g >= t), theta 0.15 (DIM's compute_connectivity_error)
//   sad_unknown = sum over trimap == 128 of |a - g| / 1e3; mse_unknown = mean over it of (a-g)^2
//   dtssd   = sqrt(sum((a_t - a_t-1) - (g_t - g_t-1))^2 / N) * 100
//   messddt = sum |e_t(p) - e_t-1(p + v(p))| / N * 1e3, e = (a - g)^2, v the Farneback flow
//             (OpenCV) from g_t to g_t-1 (8-bit ground truth), e_t-1 sampled bilinearly
//   binary (alpha > 0.5 vs gt > 0.5): recall, precision, F = 2PR/(P+R), PWC = 100 (FP+FN)/N.
#include <opencv2/core.hpp>

namespace t3d::eval {

struct MatteErrors {
  double mad = 0, mse = 0, grad = 0, conn = 0;
  double sad_unknown = 0, mse_unknown = 0;  // 0 when no trimap / no unknown pixel
};

// trimap: optional CV_8U (0/128/255) for the unknown-band variants.
MatteErrors matte_errors(const cv::Mat& alpha, const cv::Mat& gt, const cv::Mat& trimap = {});

double mad(const cv::Mat& alpha, const cv::Mat& gt);
double mse(const cv::Mat& alpha, const cv::Mat& gt);
double gradient_error(const cv::Mat& alpha, const cv::Mat& gt, double sigma = 1.4);
double connectivity_error(const cv::Mat& alpha, const cv::Mat& gt, double step = 0.1,
                          double theta = 0.15);
double dtssd(const cv::Mat& a_t, const cv::Mat& a_prev, const cv::Mat& g_t, const cv::Mat& g_prev);
double messddt(const cv::Mat& a_t, const cv::Mat& a_prev, const cv::Mat& g_t, const cv::Mat& g_prev);

struct BinaryScores {
  double recall = 0, precision = 0, f_measure = 0, pwc = 0;
};
BinaryScores binary_scores(const cv::Mat& alpha, const cv::Mat& gt);

}  // namespace t3d::eval
