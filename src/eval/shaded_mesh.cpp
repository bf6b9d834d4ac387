#include "eval/shaded_mesh.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "eval/filter_metrics.h"

namespace t3d::eval {
namespace {

struct Vertex {
  Eigen::Vector3d p, n;
  bool valid = false;
};

}  // namespace

cv::Mat render_shaded_mesh(const Image<std::uint16_t>& depth, float scale, const Intrinsics& K,
                           const MeshRenderOptions& o) {
  const int w = depth.width(), h = depth.height();
  const int ow = o.width > 0 ? o.width : w, oh = o.height > 0 ? o.height : h;
  cv::Mat img(oh, ow, CV_8UC3, cv::Scalar(o.background[0], o.background[1], o.background[2]));
  if (w < 2 || h < 2) return img;

  std::vector<Vertex> v(std::size_t(w) * h);
  auto at = [&](int x, int y) -> Vertex& { return v[std::size_t(y) * w + x]; };
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t nvalid = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!depth(x, y)) continue;
      const Vec3f p = K.backproject(float(x), float(y), depth(x, y) / scale);
      at(x, y).p = {p.x, p.y, p.z};
      at(x, y).valid = true;
      centroid += at(x, y).p;
      ++nvalid;
    }
  if (!nvalid) return img;
  centroid /= double(nvalid);

  auto connected = [&](const Vertex& a, const Vertex& b) {
    if (!a.valid || !b.valid) return false;
    const double zn = std::min(a.p.z(), b.p.z());
    return std::abs(a.p.z() - b.p.z()) <=
           std::max(o.jump_steps * quantization_step_m(zn, K.fx), o.jump_min_m);
  };
  // Vertex normals from central differences (one-sided where a neighbour is cut off).
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      Vertex& c = at(x, y);
      if (!c.valid) continue;
      auto diff = [&](int dx, int dy) -> Eigen::Vector3d {
        const bool fwd = x + dx < w && y + dy < h && connected(c, at(x + dx, y + dy));
        const bool bwd = x - dx >= 0 && y - dy >= 0 && connected(c, at(x - dx, y - dy));
        if (fwd && bwd) return at(x + dx, y + dy).p - at(x - dx, y - dy).p;
        if (fwd) return at(x + dx, y + dy).p - c.p;
        if (bwd) return c.p - at(x - dx, y - dy).p;
        return Eigen::Vector3d::Zero();
      };
      Eigen::Vector3d n = diff(0, 1).cross(diff(1, 0));
      if (n.norm() < 1e-15) n = -c.p;  // isolated point: face the camera
      n.normalize();
      if (n.dot(c.p) > 0) n = -n;
      c.n = n;
    }

  // View transform: rotate about the centroid; camera stays at the origin.
  const double d2r = M_PI / 180.0;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(o.pitch_deg * d2r, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(o.yaw_deg * d2r, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  // Intrinsics of the output: the zoom rectangle (in source pixels) fills the image.
  const cv::Rect zr = o.zoom.area() > 0 ? o.zoom : cv::Rect(0, 0, w, h);
  const double sx = double(ow) / zr.width, sy = double(oh) / zr.height;
  const double fx = K.fx * sx, fy = K.fy * sy, cx = (K.cx - zr.x) * sx, cy = (K.cy - zr.y) * sy;

  struct Screen {
    double u, v, z;
    Eigen::Vector3d p, n;
  };
  std::vector<Screen> s(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].valid) continue;
    const Eigen::Vector3d p = R * (v[i].p - centroid) + centroid;
    s[i] = {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy, p.z(), p, R * v[i].n};
  }
  Eigen::Vector3d L(o.light[0], o.light[1], o.light[2]);
  L.normalize();
  std::vector<double> zbuf(std::size_t(ow) * oh, 1e30);

  auto shade = [&](const Eigen::Vector3d& p, Eigen::Vector3d n) {
    n.normalize();
    const Eigen::Vector3d V = (-p).normalized();
    if (n.dot(V) < 0) n = -n;
    const double diff = std::max(0.0, n.dot(L));
    const Eigen::Vector3d Rl = 2 * n.dot(L) * n - L;
    const double spec = diff > 0 ? std::pow(std::max(0.0, Rl.dot(V)), o.shininess) : 0;
    return std::min(1.0, o.ambient + o.diffuse * diff + o.specular * spec);
  };
  auto raster = [&](const Screen& a, const Screen& b, const Screen& c) {
    const double area = (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
    if (std::abs(area) < 1e-12) return;
    const int x0 = std::max(0, int(std::floor(std::min({a.u, b.u, c.u}))));
    const int x1 = std::min(ow - 1, int(std::ceil(std::max({a.u, b.u, c.u}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.v, b.v, c.v}))));
    const int y1 = std::min(oh - 1, int(std::ceil(std::max({a.v, b.v, c.v}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;  // pixel centre
        const double w0 = ((b.u - px) * (c.v - py) - (b.v - py) * (c.u - px)) / area;
        const double w1 = ((c.u - px) * (a.v - py) - (c.v - py) * (a.u - px)) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * a.z + w1 * b.z + w2 * c.z;
        double& zb = zbuf[std::size_t(y) * ow + x];
        if (z >= zb) continue;
        zb = z;
        const double I = shade(w0 * a.p + w1 * b.p + w2 * c.p, w0 * a.n + w1 * b.n + w2 * c.n);
        const auto g = cv::saturate_cast<std::uint8_t>(255.0 * I);
        // A slightly warm grey material.
        img.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(0.92 * g), g,
                                            cv::saturate_cast<std::uint8_t>(1.0 * g));
      }
  };
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::size_t i00 = std::size_t(y) * w + x, i10 = i00 + 1, i01 = i00 + w, i11 = i01 + 1;
      if (connected(v[i00], v[i10]) && connected(v[i00], v[i01]) && connected(v[i10], v[i01]))
        raster(s[i00], s[i10], s[i01]);
      if (connected(v[i10], v[i11]) && connected(v[i01], v[i11]) && connected(v[i10], v[i01]))
        raster(s[i10], s[i11], s[i01]);
    }
  return img;
}

cv::Mat compose_row(const std::vector<cv::Mat>& panels, const std::vector<std::string>& captions) {
  if (panels.empty()) return {};
  const int ph = panels[0].rows, bar = 28;
  std::vector<cv::Mat> cols;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    cv::Mat p;
    const double k = double(ph) / panels[i].rows;
    cv::resize(panels[i], p, cv::Size(int(std::lround(panels[i].cols * k)), ph), 0, 0,
               cv::INTER_AREA);
    cv::Mat col(ph + bar, p.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    p.copyTo(col(cv::Rect(0, bar, p.cols, ph)));
    if (i < captions.size())
      cv::putText(col, captions[i], cv::Point(6, bar - 8), cv::FONT_HERSHEY_SIMPLEX, 0.6,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    if (i + 1 < panels.size())
      cv::copyMakeBorder(col, col, 0, 0, 0, 4, cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
    cols.push_back(col);
  }
  cv::Mat out;
  cv::hconcat(cols, out);
  return out;
}

}  // namespace t3d::eval
