#include "baselines/matting_info_flow.h"

#include <opencv2/core.hpp>  // before alphamat.hpp, which uses its macros without including it
#include <opencv2/alphamat.hpp>
#include <algorithm>
#include <stdexcept>

namespace t3d::baselines {

Image<float> info_flow_matte(const Image<Rgb8>& color_in, const Image<std::uint8_t>& trimap_in) {
  const Image<Rgb8> color = color_in.to(Device::CPU);
  const Image<std::uint8_t> trimap = trimap_in.to(Device::CPU);
  if (color.width() != trimap.width() || color.height() != trimap.height())
    throw std::invalid_argument("info-flow: image and trimap sizes differ");
  const int W = color.width(), H = color.height();
  Image<float> alpha(W, H, Device::CPU);
  cv::Mat bgr(H, W, CV_8UC3), tri(H, W, CV_8U);
  bool unknown = false;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Rgb8 c = color(x, y);
      bgr.at<cv::Vec3b>(y, x) = {c.b, c.g, c.r};
      const std::uint8_t t = trimap(x, y);
      tri.at<std::uint8_t>(y, x) = t == 0 || t == 255 ? t : 128;
      unknown |= t != 0 && t != 255;
      alpha(x, y) = t == 255 ? 1.f : 0.f;
    }
  if (!unknown) return alpha;
  cv::Mat out;
  cv::alphamat::infoFlow(bgr, tri, out);  // CV_8U, 0..255
  cv::Mat f;
  out.convertTo(f, CV_32F, out.depth() == CV_8U ? 1.0 / 255.0 : 1.0);
  // Known trimap pixels keep their label: alphamat's solve only softly constrains them (a known
  // foreground pixel can come back as 254/255), which would count as error on the known region.
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::uint8_t t = trimap(x, y);
      if (t != 0 && t != 255) alpha(x, y) = std::min(1.f, std::max(0.f, f.at<float>(y, x)));
    }
  return alpha;
}

}  // namespace t3d::baselines
