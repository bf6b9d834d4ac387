#pragma once
// A progress line on stderr for long runs (frame, frames/s, ETA), shown only when stderr is a
// terminal and --quiet is not given.
#include <chrono>
#include <string>

namespace t3d::tools {

class Progress {
 public:
  Progress(std::string label, int total);
  void update(int done);  // frames done so far
  void finish();
  ~Progress();

 private:
  std::string label_;
  int total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// Informational message on stderr unless --quiet.
void info(const std::string& message);

}  // namespace t3d::tools
