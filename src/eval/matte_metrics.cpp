#include "eval/matte_metrics.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace t3d::eval {

namespace {
void check(const cv::Mat& a, const cv::Mat& g, const char* what) {
  if (a.type() != CV_32F || g.type() != CV_32F || a.size() != g.size() || a.empty())
    throw std::invalid_argument(std::string(what) + ": alpha and ground truth must be CV_32F of one size");
}

// DIM's gaussgradient kernel: hx(i, j) = gauss(i) * dgauss(j), unit L2 norm.
cv::Mat dog_kernel(double sigma) {
  const double eps = 1e-2;
  const int half = int(std::ceil(sigma * std::sqrt(-2.0 * std::log(std::sqrt(2 * CV_PI) * sigma * eps))));
  const int size = 2 * half + 1;
  cv::Mat k(size, size, CV_64F);
  auto gauss = [&](double x) { return std::exp(-x * x / (2 * sigma * sigma)) / (sigma * std::sqrt(2 * CV_PI)); };
  double norm = 0;
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const double u = i - half, v = j - half;
      const double val = gauss(u) * (-v * gauss(v) / (sigma * sigma));
      k.at<double>(i, j) = val;  // row i, column j
      norm += val * val;
    }
  return k / std::sqrt(norm);
}

cv::Mat normalised(const cv::Mat& m) {
  double lo, hi;
  cv::minMaxLoc(m, &lo, &hi);
  cv::Mat out;
  if (hi > lo) m.convertTo(out, CV_64F, 1.0 / (hi - lo), -lo / (hi - lo));
  else out = cv::Mat::zeros(m.size(), CV_64F);
  return out;
}

cv::Mat gradient_magnitude(const cv::Mat& m, const cv::Mat& k) {
  cv::Mat gx, gy, mag;
  cv::filter2D(m, gx, CV_64F, k, {-1, -1}, 0, cv::BORDER_REPLICATE);
  cv::filter2D(m, gy, CV_64F, k.t(), {-1, -1}, 0, cv::BORDER_REPLICATE);
  cv::magnitude(gx, gy, mag);
  return mag;
}

cv::Mat largest_component(const cv::Mat& mask) {
  cv::Mat labels, stats, cent;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, cent, 4, CV_32S);
  int best = 0, best_area = 0;
  for (int l = 1; l < n; ++l)
    if (stats.at<int>(l, cv::CC_STAT_AREA) > best_area) {
      best_area = stats.at<int>(l, cv::CC_STAT_AREA);
      best = l;
    }
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
  if (best > 0) out = labels == best;
  return out;
}
}  // namespace

double mad(const cv::Mat& a, const cv::Mat& g) {
  check(a, g, "mad");
  return cv::norm(a, g, cv::NORM_L1) / double(a.total()) * 1e3;
}

double mse(const cv::Mat& a, const cv::Mat& g) {
  check(a, g, "mse");
  const double l2 = cv::norm(a, g, cv::NORM_L2);
  return l2 * l2 / double(a.total()) * 1e3;
}

double gradient_error(const cv::Mat& a, const cv::Mat& g, double sigma) {
  check(a, g, "gradient_error");
  const cv::Mat k = dog_kernel(sigma);
  const cv::Mat d = gradient_magnitude(normalised(a), k) - gradient_magnitude(normalised(g), k);
  return d.dot(d) / 1e3;
}

double connectivity_error(const cv::Mat& a, const cv::Mat& g, double step, double theta) {
  check(a, g, "connectivity_error");
  cv::Mat l_map(a.size(), CV_64F, cv::Scalar(-1));
  const int steps = int(std::lround(1.0 / step));
  for (int i = 1; i <= steps; ++i) {
    const double t = i * step;
    const cv::Mat both = (a >= t) & (g >= t);
    const cv::Mat omega = largest_component(both);
    const double prev = (i - 1) * step;
    for (int y = 0; y < a.rows; ++y)
      for (int x = 0; x < a.cols; ++x)
        if (l_map.at<double>(y, x) == -1 && !omega.at<std::uint8_t>(y, x)) l_map.at<double>(y, x) = prev;
  }
  double loss = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      double l = l_map.at<double>(y, x);
      if (l == -1) l = 1;
      const double pd = a.at<float>(y, x) - l, gd = g.at<float>(y, x) - l;
      const double pphi = 1 - pd * (pd >= theta), gphi = 1 - gd * (gd >= theta);
      loss += std::abs(pphi - gphi);
    }
  return loss / 1e3;
}

MatteErrors matte_errors(const cv::Mat& a, const cv::Mat& g, const cv::Mat& trimap) {
  MatteErrors e;
  e.mad = mad(a, g);
  e.mse = mse(a, g);
  e.grad = gradient_error(a, g);
  e.conn = connectivity_error(a, g);
  if (!trimap.empty()) {
    if (trimap.type() != CV_8U || trimap.size() != a.size())
      throw std::invalid_argument("matte_errors: trimap must be CV_8U of the alpha's size");
    double sad = 0, sq = 0;
    int n = 0;
    for (int y = 0; y < a.rows; ++y)
      for (int x = 0; x < a.cols; ++x)
        if (trimap.at<std::uint8_t>(y, x) == 128) {
          const double d = a.at<float>(y, x) - g.at<float>(y, x);
          sad += std::abs(d);
          sq += d * d;
          ++n;
        }
    e.sad_unknown = sad / 1e3;
    e.mse_unknown = n ? sq / n : 0;
  }
  return e;
}

double dtssd(const cv::Mat& at, const cv::Mat& ap, const cv::Mat& gt, const cv::Mat& gp) {
  check(at, gt, "dtssd");
  check(ap, gp, "dtssd");
  const cv::Mat d = (at - ap) - (gt - gp);
  return std::sqrt(d.dot(d) / double(at.total())) * 100;
}

double messddt(const cv::Mat& at, const cv::Mat& ap, const cv::Mat& gt, const cv::Mat& gp) {
  check(at, gt, "messddt");
  check(ap, gp, "messddt");
  cv::Mat g8t, g8p, flow;
  gt.convertTo(g8t, CV_8U, 255.0);
  gp.convertTo(g8p, CV_8U, 255.0);
  cv::calcOpticalFlowFarneback(g8t, g8p, flow, 0.5, 5, 10, 2, 7, 1.5, 0);
  cv::Mat et = (at - gt).mul(at - gt), ep = (ap - gp).mul(ap - gp);
  cv::Mat mapx(at.size(), CV_32F), mapy(at.size(), CV_32F);
  for (int y = 0; y < at.rows; ++y)
    for (int x = 0; x < at.cols; ++x) {
      const cv::Point2f v = flow.at<cv::Point2f>(y, x);
      mapx.at<float>(y, x) = x + v.x;
      mapy.at<float>(y, x) = y + v.y;
    }
  cv::Mat ep_w;
  cv::remap(ep, ep_w, mapx, mapy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return cv::norm(et, ep_w, cv::NORM_L1) / double(at.total()) * 1e3;
}

BinaryScores binary_scores(const cv::Mat& a, const cv::Mat& g) {
  check(a, g, "binary_scores");
  double tp = 0, fp = 0, fn = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const bool p = a.at<float>(y, x) > 0.5f, t = g.at<float>(y, x) > 0.5f;
      tp += p && t;
      fp += p && !t;
      fn += !p && t;
    }
  BinaryScores s;
  s.recall = tp + fn > 0 ? tp / (tp + fn) : 1;
  s.precision = tp + fp > 0 ? tp / (tp + fp) : 1;
  s.f_measure = s.recall + s.precision > 0 ? 2 * s.recall * s.precision / (s.recall + s.precision) : 0;
  s.pwc = 100 * (fp + fn) / double(a.total());
  return s;
}

}  // namespace t3d::eval
