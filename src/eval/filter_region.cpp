#include "eval/filter_region.h"

#include <algorithm>
#include <map>

#include <opencv2/imgproc.hpp>

#include "eval/filter_metrics.h"
#include "eval/surface_fit.h"

namespace t3d::eval {
namespace {

Image<std::uint8_t> from_mat(const cv::Mat& m) {
  Image<std::uint8_t> out(m.cols, m.rows, std::uint8_t(0));
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) out(x, y) = m.at<std::uint8_t>(y, x) ? 255 : 0;
  return out;
}

// Largest 8-connected component of `mask` (CV_8U), holes closed with a 7x7 closing.
cv::Mat largest_component(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) {
      best_area = stats.at<int>(i, cv::CC_STAT_AREA);
      best = i;
    }
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
  if (best) out = labels == best;
  cv::morphologyEx(out, out, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(7, 7)));
  return out;
}

}  // namespace

Image<std::uint8_t> object_region(const GroundTruthFrame& gt, int id,
                                  const std::vector<int>& candidates, int erode_px) {
  const auto& ids = gt.object_id;
  if (id == 0) {
    std::map<int, long> count;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const int v = ids.data()[i];
      if (v && (candidates.empty() ||
                std::find(candidates.begin(), candidates.end(), v) != candidates.end()))
        ++count[v];
    }
    long best = 0;
    for (const auto& [k, c] : count)
      if (c > best) {
        best = c;
        id = k;
      }
  }
  cv::Mat m(ids.height(), ids.width(), CV_8U);
  for (int y = 0; y < ids.height(); ++y)
    for (int x = 0; x < ids.width(); ++x) m.at<std::uint8_t>(y, x) = (id && ids(x, y) == id) ? 255 : 0;
  if (erode_px > 0)
    cv::erode(m, m, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * erode_px + 1, 2 * erode_px + 1)),
              cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  return from_mat(m);
}

Image<std::uint8_t> plane_region(const Image<std::uint16_t>& depth, float scale,
                                 const Intrinsics& K, int rank, double steps) {
  const int w = depth.width(), h = depth.height();
  cv::Mat taken = cv::Mat::zeros(h, w, CV_8U);
  cv::Mat result = cv::Mat::zeros(h, w, CV_8U);
  auto band = [&](double z) { return std::max(steps * quantization_step_m(z, K.fx), 0.004); };
  for (int r = 0; r <= rank; ++r) {
    Points pts;
    std::vector<double> zs;
    const int sub = 2;  // every 2nd pixel in x and y is plenty for RANSAC
    for (int y = 0; y < h; y += sub)
      for (int x = 0; x < w; x += sub)
        if (depth(x, y) && !taken.at<std::uint8_t>(y, x)) {
          const Vec3f p = K.backproject(float(x), float(y), depth(x, y) / scale);
          pts.emplace_back(p.x, p.y, p.z);
          zs.push_back(p.z);
        }
    if (pts.size() < 100) return from_mat(cv::Mat::zeros(h, w, CV_8U));
    std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
    PlaneFitOptions po;
    po.inlier_threshold_m = band(zs[zs.size() / 2]);
    po.iterations = 400;
    po.seed = 11 + r;
    const PlaneFit fit = fit_plane(pts, po);
    cv::Mat in = cv::Mat::zeros(h, w, CV_8U);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!depth(x, y) || taken.at<std::uint8_t>(y, x)) continue;
        const Vec3f p = K.backproject(float(x), float(y), depth(x, y) / scale);
        if (std::abs(fit.plane.signed_distance({p.x, p.y, p.z})) <= band(p.z))
          in.at<std::uint8_t>(y, x) = 255;
      }
    cv::Mat comp = largest_component(in);
    if (r == rank) {
      result = comp;
      break;
    }
    // Remove this plane (its inliers, slightly dilated) before looking for the next one.
    cv::Mat grown;
    cv::dilate(in | comp, grown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
    taken |= grown;
  }
  return from_mat(result);
}

}  // namespace t3d::eval
