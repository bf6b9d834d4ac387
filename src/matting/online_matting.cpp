#include "matting/online_matting.h"

#include <chrono>

namespace t3d::matting {

namespace {
ForegroundOptions for_matting(ForegroundOptions o, const TemporalMattingOptions& matting) {
  o.keep_color = true;  // matting reads the colour of three frames; a device copy, no upload
  o.plate_likeness = matting.plate_weight > 0;
  return o;
}
}  // namespace

OnlineMatting::OnlineMatting(const SequenceInfo& info, ForegroundOptions foreground,
                             const TemporalMattingOptions& matting)
    : device_(foreground.device), pipeline_(info, for_matting(foreground, matting)), matting_(matting) {}

OnlineAlpha OnlineMatting::matte(const ForegroundResult* prev, const ForegroundResult& cur,
                                 const ForegroundResult* next) {
  const auto t0 = std::chrono::steady_clock::now();
  const MatteFrame p = prev ? MatteFrame{&prev->color, &prev->trimap} : MatteFrame{};
  const MatteFrame n = next ? MatteFrame{&next->color, &next->trimap} : MatteFrame{};
  OnlineAlpha a;
  a.index = cur.index;
  a.background_frame = cur.background_frame;
  a.alpha = matting_.process(p, {&cur.color, &cur.trimap, &cur.plate_likeness}, n, device_).to(Device::CPU);
  a.matting_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  a.plan_ms = matting_.last_plan_ms();
  a.solve = matting_.stats();
  a.blocks = int(matting_.last_plan().blocks.size());
  a.vars = matting_.last_plan().num_vars;
  return a;
}

void OnlineMatting::add(ForegroundResult&& r, std::vector<OnlineAlpha>& out) {
  if (matting_.options().denoise_frames > 0) r.color = matting_.input_colour(r.color, device_);
  pending_.push_back(std::move(r));
  if (pending_.size() == 2 && !started_) {  // the first frame: no previous one
    out.push_back(matte(nullptr, pending_[0], &pending_[1]));
    started_ = true;
  }
  if (pending_.size() == 3) {
    out.push_back(matte(&pending_[0], pending_[1], &pending_[2]));
    pending_.pop_front();
  }
}

std::vector<OnlineAlpha> OnlineMatting::push(const Frame& frame) {
  std::vector<OnlineAlpha> out;
  if (auto r = pipeline_.push(frame)) add(std::move(*r), out);
  return out;
}

std::vector<OnlineAlpha> OnlineMatting::flush() {
  std::vector<OnlineAlpha> out;
  if (auto r = pipeline_.flush()) add(std::move(*r), out);
  if (pending_.size() == 2) out.push_back(matte(&pending_[0], pending_[1], nullptr));
  else if (pending_.size() == 1) out.push_back(matte(nullptr, pending_[0], nullptr));
  pending_.clear();
  started_ = false;
  matting_.reset();
  return out;
}

}  // namespace t3d::matting
