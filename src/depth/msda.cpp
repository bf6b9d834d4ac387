#include "depth/msda.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "kernels/depth_filter/depth_filter.h"

namespace t3d::depth {

std::vector<OptionSpec> MsdaOptions::specs() {
  return {
      {"t_con", 3.0, 0.1, 100,
       "conformity threshold: a pixel conforms to scale i if |D-mu_i| <= t_con*sqrt(Sigma_i+step^2/12)"},
      {"t_cov", 1.0, 0.01, 100,
       "covariance threshold in quantization steps: scale i usable if sqrt(Sigma_i) <= t_cov*step"},
      {"min_support", 0.5, 0.05, 1, "measured fraction of a window needed to use that scale"},
      {"fill_balance", 0.1, 0, 1.5,
       "holes filled only if the centroid of the window's measured pixels is within fill_balance*r of the hole (>=1.5: off)"},
      {"sigma_d", 9, 0.01, 10000, "range sigma f_d (thesis 9): mm at depth sigma_d_ref_m"},
      {"sigma_d_ref_m", 1.0, 0, 20,
       "depth (m) at which sigma_d is in mm; sigma scales with the step (z/ref)^2; 0 = fixed"},
      {"sigma_e", 30, 1, 90, "direction sigma f_e (thesis 30) in degrees of angular deviation"},
      {"direction", 1, 0, 3,
       "f_e reading: 0 off (f_e=1), 1 cross min(|v.e1|,|v.e2|), 2 gradient |v.e2| (along e1), 3 tangent |v.e1| (along e2)", true},
      {"multiscale", 1, 0, 1, "1 per-pixel optimal scale; 0 largest scale everywhere (ablation)", true},
      {"dog_sigma", 1.0, 0.5, 4, "derivative-of-Gaussian sigma (px) of the structure tensor gradients"},
      {"coherence_min", 0.3, 0, 1, "tensor coherence below which f_e = 1 (no dominant direction)"},
      {"taps", 7, 0, 51, "max samples per window axis (large windows: one jittered tap per cell); 0 = every pixel", true},
      {"min_window", 5, 1, 51, "filtering window side at least this (f_d keeps edges)", true},
      {"slope", 1, 0, 1, "1: f_d and the average on D(q) - g.(q-p), g the window's plane gradient; 0: plain D(q)", true},
      {"focal_px", 580, 100, 5000, "IR focal length (px) of the quantization step model"},
      {"baseline_m", 0.075, 0.01, 1, "stereo baseline (m) of the quantization step model"},
      {"subpixel", 8, 1, 64, "disparity subpixel steps per pixel (Kinect v1: 8)"},
  };
}

MsdaOptions MsdaOptions::from(const ParamMap& params) {
  const OptionValues v("msda", specs(), params, {"scales"});
  MsdaOptions o;
  if (auto it = params.find("scales"); it != params.end()) {
    o.scales.clear();
    std::stringstream ss(it->second);
    std::string item;
    while (std::getline(ss, item, ',')) {
      char* end = nullptr;
      const long s = std::strtol(item.c_str(), &end, 10);
      if (item.empty() || *end != '\0' || s < 3 || s > 51 || s % 2 == 0)
        throw UsageError("method msda: scales='" + it->second +
                         "': expected odd window sides in [3, 51], comma separated");
      o.scales.push_back(int(s));
    }
    if (o.scales.empty() || int(o.scales.size()) > kernels::kMaxScales)
      throw UsageError("method msda: scales: 1 to " + std::to_string(kernels::kMaxScales) +
                       " window sides");
    std::sort(o.scales.begin(), o.scales.end());
    o.scales.erase(std::unique(o.scales.begin(), o.scales.end()), o.scales.end());
  }
  o.t_con = float(v["t_con"]);
  o.t_cov = float(v["t_cov"]);
  o.min_support = float(v["min_support"]);
  o.fill_balance = float(v["fill_balance"]);
  o.sigma_d = float(v["sigma_d"]);
  o.sigma_d_ref_m = float(v["sigma_d_ref_m"]);
  o.sigma_e = float(v["sigma_e"]);
  o.direction = v.integer("direction");
  o.multiscale = v.integer("multiscale") != 0;
  o.dog_sigma = float(v["dog_sigma"]);
  o.coherence_min = float(v["coherence_min"]);
  o.taps = v.integer("taps");
  o.min_window = v.integer("min_window");
  o.slope = v.integer("slope") != 0;
  o.focal_px = float(v["focal_px"]);
  o.baseline_m = float(v["baseline_m"]);
  o.subpixel = float(v["subpixel"]);
  return o;
}

MsdaPipeline::MsdaPipeline(const MsdaOptions& options, Device device)
    : opt_(options), device_(device) {
  require_device(device);
  Image<float> gauss(kernels::kGaussSize, 1, Device::CPU);
  make_gauss_table(gauss.data());
  gauss_ = gauss.to(device);
  // Derivative-of-Gaussian taps: g normalised to sum 1, dg = -u g(u) normalised so that
  // sum_u u * dg(u) = 1 (a ramp of slope s gives exactly s).
  gr_ = std::max(1, int(std::ceil(2.0 * opt_.dog_sigma)));
  Image<float> g(2 * gr_ + 1, 1, Device::CPU), dg(2 * gr_ + 1, 1, Device::CPU);
  double gs = 0, ds = 0;
  for (int u = -gr_; u <= gr_; ++u) {
    const double w = std::exp(-0.5 * u * u / (double(opt_.dog_sigma) * opt_.dog_sigma));
    gs += w;
    ds += u * u * w;
  }
  for (int u = -gr_; u <= gr_; ++u) {
    const double w = std::exp(-0.5 * u * u / (double(opt_.dog_sigma) * opt_.dog_sigma));
    g(u + gr_, 0) = float(w / gs);
    dg(u + gr_, 0) = float(u * w / ds);
  }
  g_ = g.to(device);
  dg_ = dg.to(device);
  const auto taps = make_tap_tables(opt_.taps, fp_.tap_begin, fp_.tap_count);
  Image<kernels::Tap> t(int(taps.size()), 1, Device::CPU);
  for (std::size_t i = 0; i < taps.size(); ++i) t.data()[i] = taps[i];
  taps_ = t.to(device);
  const auto fe = make_direction_tables(taps, opt_.direction, opt_.sigma_e, fp_);
  {
    Image<float> f(int(fe.size()), 1, Device::CPU);
    std::copy(fe.begin(), fe.end(), f.data());
    fe_ = f.to(device);
  }
}

void MsdaPipeline::ensure(int w, int h) {
  moments_.resize(w + 1, h + 1, device_);
  tensor_.resize(w, h, device_);
  tensor_ii_.resize(w + 1, h + 1, device_);
  scale_.resize(w, h, device_);
  labels_.resize(w, h, device_);
  center_.resize(w, h, device_);
  grad_.resize(w, h, device_);
  e1_.resize(w, h, device_);
}

void MsdaPipeline::multiscale(ImageView<const std::uint16_t> depth, float depth_scale) {
  ensure(depth.width, depth.height);
  kernels::MsdaScaleParams p{};
  p.count = int(opt_.scales.size());
  for (int i = 0; i < p.count; ++i) p.radius[i] = opt_.scales[i] / 2;
  if (!opt_.multiscale) {  // ablation: only the largest window
    p.radius[0] = p.radius[p.count - 1];
    p.count = 1;
  }
  p.t_con = opt_.t_con;
  p.t_cov = opt_.t_cov;
  p.min_support = opt_.min_support;
  p.fill_balance = opt_.fill_balance;
  p.multiscale = opt_.multiscale;
  p.model.inv_scale_fb8 =
      float(1.0 / (double(depth_scale) * opt_.subpixel * opt_.focal_px * opt_.baseline_m));
  msda_multiscale(depth, moments_.view(), scale_.view(), labels_.view(), center_.view(),
                  grad_.view(), p, device_);
}

void MsdaPipeline::direction(ImageView<const std::uint16_t> depth) {
  msda_direction(depth, scale_.cview(), tensor_.view(), tensor_ii_.view(), e1_.view(), gr_,
                 g_.data(), dg_.data(), opt_.coherence_min, device_);
}

void MsdaPipeline::filter(ImageView<const std::uint16_t> depth, ImageView<std::uint16_t> out,
                          float depth_scale) {
  kernels::MsdaFilterParams p = fp_;
  p.taps = taps_.data();
  p.sigma_d = float(double(opt_.sigma_d) * depth_scale / 1000.0);  // mm -> depth units
  const double ref_units = double(opt_.sigma_d_ref_m) * depth_scale;
  p.inv_ref2 = ref_units > 0 ? float(1.0 / (ref_units * ref_units)) : 0.f;
  p.inv_sin_sigma_e = float(1.0 / std::sin(double(opt_.sigma_e) * M_PI / 180.0));
  p.direction = opt_.direction;
  p.min_window = opt_.min_window;
  p.slope = opt_.slope;
  p.max_side = std::max(opt_.scales.back(), opt_.min_window);
  p.gauss = gauss_.data();
  p.fe = fe_.data();
  msda_filter(depth, scale_.cview(), labels_.cview(), center_.cview(), e1_.cview(),
              grad_.cview(), out, p, device_);
}

void MsdaPipeline::run(ImageView<const std::uint16_t> depth, ImageView<std::uint16_t> out,
                       float depth_scale) {
  multiscale(depth, depth_scale);
  direction(depth);
  filter(depth, out, depth_scale);
}

MsdaFilter::MsdaFilter(const MsdaOptions& options, Device backend)
    : DepthFilter(backend), pipe_(options, backend) {}

void MsdaFilter::filter(const Frame& in, Image<std::uint16_t>& out) {
  pipe_.run(in.depth.view(), out.view(), in.depth_scale);
  if (debug()) {
    maps_.scale = pipe_.scale().to(Device::CPU);
    maps_.labels = pipe_.labels().to(Device::CPU);
    maps_.e1 = pipe_.e1().to(Device::CPU);
  }
}

}  // namespace t3d::depth
