#pragma once
// Long-run measurement of the online pipeline (thesis 4.6.6 ran it for two hours): a loop video
// is replayed back and forth (0..n-1, n-2..1, 0.., so the video has no cut); every `every`
// frames the mean wall time per frame over the window and the resident set size are recorded.
// The summary gives RSS growth after warm-up and the drift of the time per frame. Used by
// `tele3d bench soak` (any method, sequences from disk) and by tele3d_soak (the dependency-light
// GPU soak of benchmarks/, sequence generated in memory).
#include <chrono>
#include <vector>

#include <nlohmann/json.hpp>

namespace t3d {

// Source frame of replay step i over a loop of n >= 2 frames (back and forth).
int replay_source(int i, int n);

// Resident set size of this process in MiB (/proc/self/statm).
double resident_mib();

struct SoakWindow {
  int end_frame;
  double ms_per_frame, rss_mib;
};

struct SoakSummary {
  int warmup_frames = 0;
  double ms_per_frame_mean = 0;
  double slope_ms_per_frame = 0;  // least-squares slope of the window times over the frames
  double drift = 0;               // slope x span / mean
  double rss_warm = 0, rss_end = 0, rss_min = 0, rss_max = 0;
  double rss_growth = 0;          // (end - after warm-up) / after warm-up
  double rss_peak_growth = 0;     // peak RSS of the second half of the run vs the first half's
};

class SoakRecorder {
 public:
  explicit SoakRecorder(int every);
  // Call after frame i (0-based) has been processed; `last`: the final frame (window closed).
  void frame_done(int i, bool last);
  int every() const { return every_; }
  const std::vector<SoakWindow>& windows() const { return windows_; }
  SoakSummary summarize(double warmup_fraction, int min_warm_frames) const;

 private:
  int every_;
  int window_start_ = 0;
  std::chrono::steady_clock::time_point t0_;
  std::vector<SoakWindow> windows_;
};

// Summary of recorded windows. Warm-up: the first max(warmup_fraction * frames, min_warm_frames)
// frames (at least one window is kept). A last window shorter than the one before (the flush)
// is not counted.
SoakSummary summarize_soak(const std::vector<SoakWindow>& windows, double warmup_fraction,
                           int min_warm_frames);

// The JSON fields shared by both soak tools: summary, checks (RSS growth < 5 %, |drift| < 5 %,
// every frame processed) and the windows.
nlohmann::json soak_json(const SoakSummary& s, const std::vector<SoakWindow>& windows, int frames,
                         int processed);

}  // namespace t3d
