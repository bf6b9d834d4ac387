#include "eval/masks_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/ground_truth.h"

namespace t3d::eval {

namespace {
double ratio(double a, double b) { return b > 0 ? a / b : std::numeric_limits<double>::quiet_NaN(); }

template <class A, class B>
void same_size(const A& a, const B& b, const char* what) {
  if (a.width() != b.width() || a.height() != b.height())
    throw std::invalid_argument(std::string(what) + ": image sizes differ");
}

double mean(const std::vector<float>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (float x : v) s += x;
  return s / double(v.size());
}
double median(std::vector<float> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  double hi = v[m];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + m);
  return 0.5 * (lo + hi);
}
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

void BinaryCounts::add(const Image<std::uint8_t>& mask, const Image<float>& alpha) {
  same_size(mask, alpha, "BinaryCounts");
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const bool p = mask.data()[i] != 0, t = alpha.data()[i] > 0.5f;
    tp += p && t;
    fp += p && !t;
    tn += !p && !t;
    fn += !p && t;
  }
}
BinaryCounts& BinaryCounts::operator+=(const BinaryCounts& o) {
  tp += o.tp, fp += o.fp, tn += o.tn, fn += o.fn;
  return *this;
}
nlohmann::json BinaryCounts::measures() const {
  const double recall = ratio(tp, tp + fn), precision = ratio(tp, tp + fp);
  nlohmann::json j;
  j["recall"] = num(recall);
  j["specificity"] = num(ratio(tn, tn + fp));
  j["fpr"] = num(ratio(fp, fp + tn));
  j["fnr"] = num(ratio(fn, tp + fn));
  j["pwc"] = num(100.0 * ratio(fn + fp, tp + fn + fp + tn));
  j["precision"] = num(precision);
  j["f_measure"] = num(ratio(2 * precision * recall, precision + recall));
  return j;
}

void TrimapCounts::add(const Image<std::uint8_t>& trimap, const Image<float>& alpha) {
  same_size(trimap, alpha, "TrimapCounts");
  const int w = alpha.width(), h = alpha.height();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = alpha(x, y);
      const std::uint8_t t = trimap(x, y);
      const bool frac = a > 0.f && a < 1.f;
      fractional += frac;
      fractional_unknown += frac && t == 128;
      fractional_bg += frac && t == 0;
      fractional_faint += frac && a < 0.1f;
      fractional_faint_unknown += frac && a < 0.1f && t == 128;
      known_fg += t == 255;
      known_fg_wrong += t == 255 && a < 0.5f;
      known_bg += t == 0;
      known_bg_wrong += t == 0 && a > 0.5f;
      unknown += t == 128;
      if (a > 0.5f) {
        const bool edge = (x > 0 && alpha(x - 1, y) <= 0.5f) || (x + 1 < w && alpha(x + 1, y) <= 0.5f) ||
                          (y > 0 && alpha(x, y - 1) <= 0.5f) || (y + 1 < h && alpha(x, y + 1) <= 0.5f);
        contour += edge;
      }
    }
}
TrimapCounts& TrimapCounts::operator+=(const TrimapCounts& o) {
  fractional += o.fractional, fractional_unknown += o.fractional_unknown;
  fractional_bg += o.fractional_bg, fractional_faint += o.fractional_faint;
  fractional_faint_unknown += o.fractional_faint_unknown;
  known_fg += o.known_fg, known_fg_wrong += o.known_fg_wrong;
  known_bg += o.known_bg, known_bg_wrong += o.known_bg_wrong;
  unknown += o.unknown, contour += o.contour;
  return *this;
}
nlohmann::json TrimapCounts::measures() const {
  nlohmann::json j;
  j["unknown_coverage"] = num(ratio(fractional_unknown, fractional));
  j["known_fg_error"] = num(ratio(known_fg_wrong, known_fg));
  j["known_bg_error"] = num(ratio(known_bg_wrong, known_bg));
  j["unknown_width_px"] = num(ratio(unknown, contour));
  j["fractional_in_bg"] = num(ratio(fractional_bg, fractional));
  j["fractional_in_fg"] = num(ratio(fractional - fractional_unknown - fractional_bg, fractional));
  // Coverage without the faint tail (alpha < 0.1: mostly single hair strands), whose pixels
  // are the ones a band of fixed width around the silhouette misses.
  const double strong = fractional - fractional_faint;
  const double strong_unknown = fractional_unknown - fractional_faint_unknown;
  j["unknown_coverage_alpha_ge_0.1"] = num(ratio(strong_unknown, strong));
  return j;
}

void ShadowCounts::add(const Image<std::uint8_t>& nmd_class, const Image<std::uint8_t>& gt_label,
                       const Image<std::uint16_t>& raw_depth) {
  same_size(nmd_class, gt_label, "ShadowCounts");
  same_size(nmd_class, raw_depth, "ShadowCounts");
  for (std::size_t i = 0; i < nmd_class.size(); ++i) {
    if (raw_depth.data()[i] != 0) continue;
    const bool p = nmd_class.data()[i] == 1, t = gt_label.data()[i] == kNmdShadow;
    tp += p && t;
    fp += p && !t;
    fn += !p && t;
  }
}
ShadowCounts& ShadowCounts::operator+=(const ShadowCounts& o) {
  tp += o.tp, fp += o.fp, fn += o.fn;
  return *this;
}
double ShadowCounts::precision() const { return ratio(tp, tp + fp); }
double ShadowCounts::recall() const { return ratio(tp, tp + fn); }

void HoleErrors::add(const Image<std::uint16_t>& filled, const Image<std::uint16_t>& raw_depth,
                     const Image<float>& gt_depth_m, const Image<std::uint8_t>& gt_label,
                     float depth_scale, float fx, float baseline_m, float subpixel) {
  same_size(filled, raw_depth, "HoleErrors");
  same_size(filled, gt_depth_m, "HoleErrors");
  same_size(filled, gt_label, "HoleErrors");
  const double fbs = double(fx) * baseline_m * subpixel;
  for (std::size_t i = 0; i < filled.size(); ++i) {
    if (raw_depth.data()[i] != 0) continue;
    const double z = gt_depth_m.data()[i];
    if (!(z > 0) || filled.data()[i] == 0) continue;  // no truth, or left unfilled
    const double err_mm = std::abs(double(filled.data()[i]) / depth_scale - z) * 1000.0;
    const double step_mm = z * z / fbs * 1000.0;
    const bool shadow = gt_label.data()[i] == kNmdShadow;
    (shadow ? shadow_mm : noise_mm).push_back(float(err_mm));
    (shadow ? shadow_steps : noise_steps).push_back(float(err_mm / step_mm));
  }
}
void HoleErrors::merge(const HoleErrors& o) {
  shadow_mm.insert(shadow_mm.end(), o.shadow_mm.begin(), o.shadow_mm.end());
  noise_mm.insert(noise_mm.end(), o.noise_mm.begin(), o.noise_mm.end());
  shadow_steps.insert(shadow_steps.end(), o.shadow_steps.begin(), o.shadow_steps.end());
  noise_steps.insert(noise_steps.end(), o.noise_steps.begin(), o.noise_steps.end());
}
nlohmann::json HoleErrors::measures() const {
  nlohmann::json j;
  j["shadow_mae_mm"] = num(mean(shadow_mm));
  j["shadow_median_mm"] = num(median(shadow_mm));
  j["shadow_median_steps"] = num(median(shadow_steps));
  j["noise_mae_mm"] = num(mean(noise_mm));
  j["noise_median_mm"] = num(median(noise_mm));
  j["noise_median_steps"] = num(median(noise_steps));
  j["shadow_pixels"] = shadow_mm.size();
  j["noise_pixels"] = noise_mm.size();
  return j;
}

nlohmann::json average_measures(const std::vector<nlohmann::json>& per_video) {
  nlohmann::json out = nlohmann::json::object();
  if (per_video.empty()) return out;
  for (auto it = per_video.front().begin(); it != per_video.front().end(); ++it) {
    if (it.value().is_object()) {
      std::vector<nlohmann::json> sub;
      for (const auto& v : per_video)
        if (v.contains(it.key())) sub.push_back(v[it.key()]);
      out[it.key()] = average_measures(sub);
      continue;
    }
    double s = 0;
    int n = 0;
    for (const auto& v : per_video)
      if (v.contains(it.key()) && v[it.key()].is_number()) s += v[it.key()].get<double>(), ++n;
    out[it.key()] = n ? nlohmann::json(s / n) : nlohmann::json(nullptr);
  }
  return out;
}

}  // namespace t3d::eval
