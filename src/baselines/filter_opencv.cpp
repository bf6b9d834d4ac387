#include "baselines/filter_opencv.h"

#include <opencv2/core.hpp>
#include <opencv2/rgbd.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/errors.h"

namespace t3d::baselines {

namespace {
using depth::DepthFilter;
using depth::OptionSpec;
using depth::OptionValues;
using depth::ParamMap;

cv::Mat depth_mat(const Image<std::uint16_t>& d) {
  return cv::Mat(d.height(), d.width(), CV_16UC1, const_cast<std::uint16_t*>(d.data()));
}
cv::Mat color_mat(const Image<Rgb8>& c) {
  return cv::Mat(c.height(), c.width(), CV_8UC3, const_cast<Rgb8*>(c.data()));
}
// depth_units (float) -> uint16 depth, 0 where the input was 0 or the result is not positive.
void store(const cv::Mat& f, const cv::Mat& valid, Image<std::uint16_t>& out) {
  for (int y = 0; y < f.rows; ++y)
    for (int x = 0; x < f.cols; ++x) {
      const float v = f.at<float>(y, x);
      out(x, y) = (valid.at<float>(y, x) > 0.f && v > 0.f && std::isfinite(v))
                      ? std::uint16_t(std::min(65535.f, std::nearbyint(v)))
                      : std::uint16_t(0);
    }
}

class GuidedBase : public DepthFilter {
 public:
  using DepthFilter::DepthFilter;

 protected:
  bool uses_color() const override { return true; }
  void filter(const Frame& in, Image<std::uint16_t>& out) override {
    if (in.color.empty() || in.color.width() != in.depth.width() ||
        in.color.height() != in.depth.height())
      throw InputError("", name() + ": needs a registered colour image of the depth's size");
    cv::Mat z, valid;
    depth_mat(in.depth).convertTo(z, CV_32F);
    valid = cv::Mat(z.size(), CV_32F);
    for (int y = 0; y < z.rows; ++y)
      for (int x = 0; x < z.cols; ++x) valid.at<float>(y, x) = z.at<float>(y, x) > 0.f ? 1.f : 0.f;
    cv::Mat fz, fv;
    run(color_mat(in.color), z, fz);
    run(color_mat(in.color), valid, fv);
    cv::Mat res = fz / cv::max(fv, 1e-6);
    store(res, valid, out);
  }
  virtual void run(const cv::Mat& guide, const cv::Mat& src, cv::Mat& dst) = 0;
};

class JointBilateral : public GuidedBase {
 public:
  JointBilateral(const ParamMap& p, Device) : GuidedBase(Device::CPU) {
    const OptionValues v("joint-bilateral", specs(), p);
    d_ = v.integer("d");
    sc_ = v["sigma_color"];
    ss_ = v["sigma_space"];
  }
  static std::vector<OptionSpec> specs() {
    return {{"d", 11, 3, 31, "window diameter in pixels", true},
            {"sigma_color", 20, 0.1, 255, "colour range sigma (8-bit intensity)"},
            {"sigma_space", 4.5, 0.1, 50, "spatial sigma in pixels"}};
  }
  std::string name() const override { return "joint-bilateral"; }

 protected:
  void run(const cv::Mat& guide, const cv::Mat& src, cv::Mat& dst) override {
    cv::Mat g;  // the joint image must have the source's depth (CV_32F)
    guide.convertTo(g, CV_32F);
    cv::ximgproc::jointBilateralFilter(g, src, dst, d_, sc_, ss_);
  }

 private:
  int d_;
  double sc_, ss_;
};

class Guided : public GuidedBase {
 public:
  Guided(const ParamMap& p, Device) : GuidedBase(Device::CPU) {
    const OptionValues v("guided", specs(), p);
    r_ = v.integer("radius");
    eps_ = v["eps"];
  }
  static std::vector<OptionSpec> specs() {
    return {{"radius", 8, 1, 50, "window radius in pixels", true},
            {"eps", 400, 0.01, 1e6, "regularisation (8-bit intensity squared: 400 = 20^2)"}};
  }
  std::string name() const override { return "guided"; }

 protected:
  void run(const cv::Mat& guide, const cv::Mat& src, cv::Mat& dst) override {
    cv::ximgproc::guidedFilter(guide, src, dst, r_, eps_, CV_32F);
  }

 private:
  int r_;
  double eps_;
};

class Cleaner : public DepthFilter {
 public:
  Cleaner(const ParamMap& p, Device) : DepthFilter(Device::CPU) {
    const OptionValues v("depth-cleaner", specs(), p);
    window_ = v.integer("window");
  }
  static std::vector<OptionSpec> specs() {
    return {{"window", 5, 1, 7, "window size (odd, as cv::rgbd::DepthCleaner)", true}};
  }
  std::string name() const override { return "depth-cleaner"; }

 protected:
  void filter(const Frame& in, Image<std::uint16_t>& out) override {
    if (window_ % 2 == 0) throw UsageError("method depth-cleaner: window must be odd");
    // DepthCleaner takes float metres (or 16-bit mm); metres keep any depth scale.
    cv::Mat m;
    depth_mat(in.depth).convertTo(m, CV_32F, 1.0 / in.depth_scale);
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x)
        if (m.at<float>(y, x) == 0.f) m.at<float>(y, x) = std::numeric_limits<float>::quiet_NaN();
    cv::rgbd::DepthCleaner cleaner(CV_32F, window_, cv::rgbd::DepthCleaner::DEPTH_CLEANER_NIL);
    cv::Mat res;
    cleaner(m, res);
    cv::Mat f;
    res.convertTo(f, CV_32F, in.depth_scale);
    cv::Mat valid;
    depth_mat(in.depth).convertTo(valid, CV_32F);
    store(f, valid, out);
  }

 private:
  int window_;
};
}  // namespace

std::vector<depth::FilterMethod> opencv_filter_methods() {
  return {
      {"joint-bilateral", "colour-guided joint bilateral (cv::ximgproc::jointBilateralFilter)",
       JointBilateral::specs(), false,
       [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
         return std::make_unique<JointBilateral>(p, d);
       }},
      {"guided", "colour-guided filter (cv::ximgproc::guidedFilter)", Guided::specs(), false,
       [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
         return std::make_unique<Guided>(p, d);
       }},
      {"depth-cleaner", "cv::rgbd::DepthCleaner (NIL method)", Cleaner::specs(), false,
       [](const ParamMap& p, Device d) -> std::unique_ptr<DepthFilter> {
         return std::make_unique<Cleaner>(p, d);
       }},
  };
}

}  // namespace t3d::baselines
