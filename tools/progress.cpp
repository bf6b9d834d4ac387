#include "progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "command_registry.h"

namespace t3d::tools {

Progress::Progress(std::string label, int total)
    : label_(std::move(label)),
      total_(total),
      enabled_(!global_options().quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(int done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  const double fps = s > 0 ? done / s : 0.0;
  const double eta = fps > 0 ? (total_ - done) / fps : 0.0;
  std::fprintf(stderr, "\r%s: frame %d/%d, %.1f frames/s, ETA %.0f s   ", label_.c_str(), done,
               total_, fps, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && !finished_) std::fprintf(stderr, "\n");
  finished_ = true;
}

Progress::~Progress() { finish(); }

void info(const std::string& message) {
  if (!global_options().quiet) std::cerr << message << "\n";
}

}  // namespace t3d::tools
