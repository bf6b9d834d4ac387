// FreeCam-style graph-cut segmentation. The energy (our reading of Kuster et al. 2011):
//
//   E(L) = sum_p D_p(L_p) + sum_{p~q, 4-neighbours} w_pq [L_p != L_q]
//
// Data term. d_p = z_bg(p) - z(p) is how far the pixel lies in front of the background depth
// (the mean of the background frames). P_d(p) = logistic((d_p - tau) / (tau / 3)) with
// tau = max(depth_margin_m, depth_margin_steps * z_bg^2 / (f b subpixel)), so the margin grows with
// the Kinect's quantization step, clipped to [1 - depth_confidence, depth_confidence] because
// depth edges are misregistered against colour; P_d = 0.5 where either depth is missing. Colour: the background
// is a per-pixel Gaussian (mean and std of the background frames, std floored at min_color_sigma);
// the foreground is a 16^3-bin RGB histogram of the pixels that depth alone calls foreground with
// P_d > 0.9 in this frame (Laplace-smoothed). Both are densities per unit RGB volume, so
//   D_p(fg) = -log P_d - color_weight * log p(c | fg),
//   D_p(bg) = -log(1 - P_d) - color_weight * log p(c | bg), each -log clamped at 20.
// Smoothness. w_pq = smoothness * exp(-|c_p - c_q|^2 / (2 beta)) * exp(-(z_p - z_q)^2 /
// (2 depth_contrast_m^2)), beta the mean |c_p - c_q|^2 over the image (as in GrabCut): cuts are
// cheap across strong colour or depth edges.
// Only pixels within band_px of the boundary of the depth-only mask (P_d > 0.5) are graph nodes;
// the others keep the depth-only label (hard constraints), which keeps the cut fast.
// Max-flow: Boost.Graph's Boykov-Kolmogorov.
#include "baselines/matting_freecam.h"

// Boost.Graph's edge iterators trip GCC 12's -Wmaybe-uninitialized inside boost (a known false
// positive); silence it for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace t3d::baselines {

namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t,
                                                                    Traits::edge_descriptor>>>>,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

constexpr double kMaxCost = 20.0;

double clamped_nll(double p) { return std::min(kMaxCost, -std::log(std::max(p, 1e-12))); }

// Adds u->v with capacity c and v->u with capacity c_rev, linked as reverses.
void add_edge_pair(Graph& g, long u, long v, double c, double c_rev) {
  auto cap = boost::get(boost::edge_capacity, g);
  auto rev = boost::get(boost::edge_reverse, g);
  const auto e1 = boost::add_edge(u, v, g).first;
  const auto e2 = boost::add_edge(v, u, g).first;
  cap[e1] = c;
  cap[e2] = c_rev;
  rev[e1] = e2;
  rev[e2] = e1;
}

}  // namespace

void FreeCamOptions::validate() const {
  if (!(depth_confidence > 0.5f && depth_confidence < 1.f) || !(depth_margin_m > 0) || !(depth_margin_steps >= 0) || !(color_weight >= 0) ||
      !(min_color_sigma > 0) || !(smoothness >= 0) || !(depth_contrast_m > 0) || band_px < 1 ||
      !(fx > 0) || !(baseline_m > 0) || !(disparity_subpixel > 0))
    throw UsageError("freecam: options out of range (margins and sigmas must be positive)");
}

FreeCamSegmenter::FreeCamSegmenter(FreeCamOptions options) : opt_(options) { opt_.validate(); }

void FreeCamSegmenter::reset() {
  frames_ = 0;
  finalized_ = false;
  sum_c_ = {};
  sum_c2_ = {};
  depth_sum_ = {};
  depth_count_ = {};
}

void FreeCamSegmenter::learn(const Frame& bg) {
  const int w = bg.width(), h = bg.height();
  if (frames_ == 0) {
    sum_c_ = Image<float>(w * 3, h, 0.f);
    sum_c2_ = Image<float>(w * 3, h, 0.f);
    depth_sum_ = Image<float>(w, h, 0.f);
    depth_count_ = Image<std::uint16_t>(w, h, std::uint16_t(0));
    depth_scale_ = bg.depth_scale;
  } else if (w != depth_sum_.width() || h != depth_sum_.height()) {
    throw InputError("", "freecam: background frames change size");
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb8 c = bg.color(x, y);
      const float v[3] = {float(c.r), float(c.g), float(c.b)};
      for (int k = 0; k < 3; ++k) {
        sum_c_(3 * x + k, y) += v[k];
        sum_c2_(3 * x + k, y) += v[k] * v[k];
      }
      if (bg.depth(x, y)) {
        depth_sum_(x, y) += bg.depth(x, y) / bg.depth_scale;
        depth_count_(x, y) += 1;
      }
    }
  ++frames_;
  finalized_ = false;
}

void FreeCamSegmenter::finalize() const {
  if (finalized_) return;
  const int w = depth_sum_.width(), h = depth_sum_.height();
  mean_c_ = Image<float>(w * 3, h, 0.f);
  sigma_c_ = Image<float>(w * 3, h, 0.f);
  depth_bg_ = Image<float>(w, h, 0.f);
  const float n = float(frames_);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      for (int k = 0; k < 3; ++k) {
        const float m = sum_c_(3 * x + k, y) / n;
        const float var = std::max(0.f, sum_c2_(3 * x + k, y) / n - m * m);
        mean_c_(3 * x + k, y) = m;
        sigma_c_(3 * x + k, y) = std::max(opt_.min_color_sigma, std::sqrt(var));
      }
      const int cnt = depth_count_(x, y);
      depth_bg_(x, y) = cnt ? depth_sum_(x, y) / float(cnt) : 0.f;
    }
  finalized_ = true;
}

Image<std::uint8_t> FreeCamSegmenter::segment(const Image<Rgb8>& color,
                                              const Image<std::uint16_t>& depth,
                                              float depth_scale) const {
  if (frames_ == 0) throw UsageError("freecam: learn() needs background frames first");
  const int w = color.width(), h = color.height();
  if (w != depth_sum_.width() || h != depth_sum_.height() || depth.width() != w ||
      depth.height() != h)
    throw InputError("", "freecam: frame size differs from the background frames");
  finalize();
  const double step_c = double(opt_.fx) * opt_.baseline_m * opt_.disparity_subpixel;

  // Depth-only foreground probability.
  std::vector<float> pd(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float zb = depth_bg_(x, y);
      const float z = depth(x, y) / depth_scale;
      float p = 0.5f;
      if (zb > 0 && z > 0) {
        const double tau = std::max<double>(opt_.depth_margin_m,
                                            opt_.depth_margin_steps * zb * zb / step_c);
        p = float(1.0 / (1.0 + std::exp(-((zb - z) - tau) / (tau / 3.0))));
        p = std::clamp(p, 1.f - opt_.depth_confidence, opt_.depth_confidence);
      }
      pd[std::size_t(y) * w + x] = p;
    }

  // Foreground colour histogram (16 levels per bin) from confident depth foreground.
  std::vector<double> hist(4096, 1.0);  // Laplace smoothing
  double hist_n = 4096.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (pd[std::size_t(y) * w + x] >= opt_.depth_confidence) {
        const Rgb8 c = color(x, y);
        hist[(c.r >> 4) * 256 + (c.g >> 4) * 16 + (c.b >> 4)] += 1.0;
        hist_n += 1.0;
      }

  // Initial labels and the band of free pixels around their boundary.
  cv::Mat init(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) init.at<std::uint8_t>(y, x) = pd[std::size_t(y) * w + x] > 0.5f ? 255 : 0;
  cv::Mat edges, dist;
  cv::Mat eroded, dilated;
  cv::erode(init, eroded, cv::Mat());
  cv::dilate(init, dilated, cv::Mat());
  edges = (dilated != eroded);  // boundary pixels: 255
  cv::Mat not_edges = ~edges;
  cv::distanceTransform(not_edges, dist, cv::DIST_L2, 3);

  std::vector<long> node(std::size_t(w) * h, -1);
  long n_nodes = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (dist.at<float>(y, x) <= float(opt_.band_px)) node[std::size_t(y) * w + x] = n_nodes++;

  Image<std::uint8_t> mask(w, h, Device::CPU);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) mask(x, y) = init.at<std::uint8_t>(y, x);
  if (n_nodes == 0) return mask;

  // Contrast normalisation beta = mean squared colour difference of 4-neighbours.
  auto cdiff2 = [&](int x0, int y0, int x1, int y1) {
    const Rgb8 a = color(x0, y0), b = color(x1, y1);
    const double dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
    return dr * dr + dg * dg + db * db;
  };
  double beta = 0;
  long pairs = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w) beta += cdiff2(x, y, x + 1, y), ++pairs;
      if (y + 1 < h) beta += cdiff2(x, y, x, y + 1), ++pairs;
    }
  beta = std::max(1.0, beta / std::max(1L, pairs));

  Graph g(n_nodes + 2);
  const long source = n_nodes, sink = n_nodes + 1;  // source side = foreground
  const double inv_2zc2 = 1.0 / (2.0 * double(opt_.depth_contrast_m) * opt_.depth_contrast_m);
  auto weight = [&](int x0, int y0, int x1, int y1) {
    const double dz = (double(depth(x0, y0)) - double(depth(x1, y1))) / depth_scale;
    const bool both = depth(x0, y0) && depth(x1, y1);
    return opt_.smoothness * std::exp(-cdiff2(x0, y0, x1, y1) / (2.0 * beta)) *
           (both ? std::exp(-dz * dz * inv_2zc2) : 1.0);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const long v = node[std::size_t(y) * w + x];
      if (v < 0) continue;
      const float p = pd[std::size_t(y) * w + x];
      const Rgb8 c = color(x, y);
      // Colour densities per unit RGB volume.
      const double pf = hist[(c.r >> 4) * 256 + (c.g >> 4) * 16 + (c.b >> 4)] / (hist_n * 4096.0);
      double nll_bg = 0;
      const float v3[3] = {float(c.r), float(c.g), float(c.b)};
      for (int k = 0; k < 3; ++k) {
        const double s = sigma_c_(3 * x + k, y), d = (v3[k] - mean_c_(3 * x + k, y)) / s;
        nll_bg += 0.5 * d * d + std::log(s) + 0.5 * std::log(2 * M_PI);
      }
      double d_fg = clamped_nll(p) + opt_.color_weight * std::min(kMaxCost, -std::log(pf));
      double d_bg = clamped_nll(1.0 - p) + opt_.color_weight * std::min(kMaxCost, nll_bg);
      // Neighbours outside the band are fixed: their pairwise term becomes a unary one.
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
        const long u = node[std::size_t(ny[k]) * w + nx[k]];
        const double wpq = weight(x, y, nx[k], ny[k]);
        if (u < 0) {
          if (init.at<std::uint8_t>(ny[k], nx[k])) d_bg += wpq; else d_fg += wpq;
        } else if (k == 1 || k == 3) {
          add_edge_pair(g, v, u, wpq, wpq);  // each pair once
        }
      }
      // Cutting source->v labels v background (pays d_bg); v->sink labels it foreground.
      add_edge_pair(g, source, v, d_bg, 0.0);
      add_edge_pair(g, v, sink, d_fg, 0.0);
    }

  boost::boykov_kolmogorov_max_flow(g, source, sink);
  auto colour = boost::get(boost::vertex_color, g);
  const auto source_colour = boost::get(colour, source);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const long v = node[std::size_t(y) * w + x];
      if (v >= 0) mask(x, y) = boost::get(colour, v) == source_colour ? 255 : 0;
    }
  return mask;
}

}  // namespace t3d::baselines
