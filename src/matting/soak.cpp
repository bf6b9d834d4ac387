#include "matting/soak.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace t3d {

int replay_source(int i, int n) {
  if (n < 2) throw std::invalid_argument("replay_source: the loop needs at least 2 frames");
  const int period = 2 * (n - 1), k = i % period;
  return k < n ? k : period - k;
}

double resident_mib() {
  std::ifstream f("/proc/self/statm");
  long size = 0, resident = 0;
  f >> size >> resident;
  return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

SoakRecorder::SoakRecorder(int every) : every_(every), t0_(std::chrono::steady_clock::now()) {
  if (every < 1) throw std::invalid_argument("SoakRecorder: every must be >= 1");
}

void SoakRecorder::frame_done(int i, bool last) {
  if ((i + 1) % every_ != 0 && !last) return;
  const auto t1 = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0_).count();
  windows_.push_back({i + 1, ms / double(i + 1 - window_start_), resident_mib()});
  t0_ = t1;
  window_start_ = i + 1;
}

namespace {
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double d = n * sxx - sx * sx;
  return d > 0 ? (n * sxy - sx * sy) / d : 0.0;
}
}  // namespace

SoakSummary SoakRecorder::summarize(double warmup_fraction, int min_warm_frames) const {
  return summarize_soak(windows_, warmup_fraction, min_warm_frames);
}

SoakSummary summarize_soak(const std::vector<SoakWindow>& windows_, double warmup_fraction,
                           int min_warm_frames) {
  SoakSummary s;
  if (windows_.empty()) return s;
  const int frames = windows_.back().end_frame;
  // A last window shorter than the others holds the pipeline's flush and is measured after its
  // buffers are freed: it is left out of the statistics (kept in the JSON rows).
  std::size_t n = windows_.size();
  if (n >= 3) {
    const int last_len = windows_[n - 1].end_frame - windows_[n - 2].end_frame;
    const int prev_len = windows_[n - 2].end_frame - windows_[n - 3].end_frame;
    if (last_len < prev_len) --n;
  }
  s.warmup_frames = std::max(int(warmup_fraction * frames), min_warm_frames);
  std::size_t w0 = 0;
  while (w0 + 1 < n && windows_[w0].end_frame <= s.warmup_frames) ++w0;
  std::vector<double> x, y;
  s.rss_min = 1e300;
  for (std::size_t w = w0; w < n; ++w) {
    x.push_back(windows_[w].end_frame);
    y.push_back(windows_[w].ms_per_frame);
    s.ms_per_frame_mean += windows_[w].ms_per_frame;
    s.rss_min = std::min(s.rss_min, windows_[w].rss_mib);
    s.rss_max = std::max(s.rss_max, windows_[w].rss_mib);
  }
  s.ms_per_frame_mean /= double(y.size());
  s.rss_warm = windows_[w0].rss_mib;
  s.rss_end = windows_[n - 1].rss_mib;
  s.rss_growth = (s.rss_end - s.rss_warm) / s.rss_warm;
  // Peaks of the two halves: the allocator gives memory back between frames, so single samples
  // swing with the content.
  double peak1 = 0, peak2 = 0;
  const std::size_t mid = w0 + (n - w0) / 2;
  for (std::size_t w = w0; w < n; ++w) {
    double& p = w < mid ? peak1 : peak2;
    p = std::max(p, windows_[w].rss_mib);
  }
  s.rss_peak_growth = peak1 > 0 && peak2 > 0 ? (peak2 - peak1) / peak1 : 0.0;
  s.slope_ms_per_frame = slope(x, y);
  const double span = x.size() > 1 ? x.back() - x.front() : 0.0;
  s.drift = s.ms_per_frame_mean > 0 ? s.slope_ms_per_frame * span / s.ms_per_frame_mean : 0.0;
  return s;
}

nlohmann::json soak_json(const SoakSummary& s, const std::vector<SoakWindow>& windows, int frames,
                         int processed) {
  nlohmann::json j;
  j["frames"] = frames;
  j["alphas"] = processed;
  j["warmup_frames"] = s.warmup_frames;
  j["ms_per_frame_mean"] = s.ms_per_frame_mean;
  j["fps_mean"] = s.ms_per_frame_mean > 0 ? 1000.0 / s.ms_per_frame_mean : 0.0;
  j["time_slope_ms_per_1000_frames"] = s.slope_ms_per_frame * 1000.0;
  j["time_drift_over_run"] = s.drift;
  j["rss_mib_after_warmup"] = s.rss_warm;
  j["rss_mib_end"] = s.rss_end;
  j["rss_mib_min_max_after_warmup"] = {s.rss_min, s.rss_max};
  j["rss_growth_after_warmup"] = s.rss_growth;
  j["rss_peak_growth_second_vs_first_half"] = s.rss_peak_growth;
  j["checks"] = {{"rss_growth_below_5_percent", s.rss_growth < 0.05 && s.rss_peak_growth < 0.05},
                 {"time_drift_below_5_percent", std::fabs(s.drift) < 0.05},
                 {"every_frame_matted", processed == frames}};
  nlohmann::json rows = nlohmann::json::array();
  for (const SoakWindow& w : windows) rows.push_back({w.end_frame, w.ms_per_frame, w.rss_mib});
  j["windows"] = {{"columns", {"end_frame", "ms_per_frame", "rss_mib"}}, {"rows", rows}};
  return j;
}

}  // namespace t3d
