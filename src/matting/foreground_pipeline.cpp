#include "matting/foreground_pipeline.h"

#include <chrono>

#include "core/errors.h"

namespace t3d::matting {

namespace {
Frame to_device(const Frame& f, Device d) {
  Frame out;
  out.color = f.color.to(d);
  out.depth = f.depth.to(d);
  out.depth_scale = f.depth_scale;
  out.timestamp = f.timestamp;
  out.index = f.index;
  return out;
}

BackgroundModelOptions with_learn_frames(BackgroundModelOptions o, int frames) {
  if (frames > 0) o.learn_frames = frames;
  return o;
}

int resolve_background_frames(const SequenceInfo& info, int requested) {
  const int n = requested >= 0 ? requested : info.background_frames;
  if (n < 1) throw UsageError("foreground: background_frames must be >= 1 (the sequence gives none)");
  return n;
}

class StageTimer {
 public:
  StageTimer(bool on, Device d, double& acc) : on_(on), d_(d), acc_(acc) {
    if (on_) start_ = std::chrono::steady_clock::now();
  }
  ~StageTimer() {
    if (!on_) return;
    synchronize(d_);
    acc_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool on_;
  Device d_;
  double& acc_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

ForegroundResult ForegroundResult::to(Device d) const {
  ForegroundResult r;
  r.index = index;
  r.background_frame = background_frame;
  r.mask_color = mask_color.to(d);
  r.mask_depth = mask_depth.to(d);
  r.mask_ahead = mask_ahead.to(d);
  r.color_deviation = color_deviation.to(d);
  r.mask = mask.to(d);
  r.trimap = trimap.to(d);
  r.depth_filled = depth_filled.to(d);
  r.nmd_class = nmd_class.to(d);
  r.plate_likeness = plate_likeness.to(d);
  r.chroma = chroma.to(d);
  if (!color.empty()) r.color = color.to(d);
  return r;
}

ForegroundPipeline::ForegroundPipeline(const SequenceInfo& info, ForegroundOptions options)
    : opt_(options),
      info_(info),
      background_frames_(resolve_background_frames(info, options.background_frames)),
      background_(with_learn_frames(options.background, background_frames_)),
      preprocess_(options.preprocess),
      trimap_(options.trimap) {
  require_device(opt_.device);
  geometry_.fx = info.intrinsics.fx;
  geometry_.baseline_m = info.baseline_m;
  geometry_.depth_scale = info.depth_scale;
  geometry_.disparity_subpixel = info.disparity_subpixel;
}

void ForegroundPipeline::reset() {
  prev_.reset();
  cur_.reset();
  background_.reset();
  hold_ = Image<std::uint8_t>();
  times_ = {};
}

ForegroundResult ForegroundPipeline::run(const Frame* prev, const Frame& cur, const Frame* next) {
  ForegroundResult r;
  r.index = cur.index;
  r.background_frame = cur.index < background_frames_;
  const Device d = opt_.device;
  {
    StageTimer t(opt_.time_stages, d, times_.preprocess);
    // Stage 1's depth model as it stands after frame t-1 (the background rule of the shadow test).
    const DepthBackground bg{&background_.depth_model(), background_.options().depth.nmixtures};
    preprocess_.process(prev, cur, next, geometry_, r.depth_filled, r.nmd_class, bg);
  }
  // The depth-ahead mask is needed by the colour rescue only (in any fusion mode: eval masks
  // runs the other modes on this result too).
  Image<std::uint8_t>* ahead = opt_.trimap.color_rescue ? &r.mask_ahead : nullptr;
  const bool adaptive = opt_.trimap.fusion == Fusion::Adaptive || opt_.adaptive_evidence;
  Image<std::uint8_t>* deviation =
      opt_.trimap.detail_margin > 0 || (adaptive && opt_.trimap.silhouette_shrink > 0) ? &r.color_deviation : nullptr;
  Image<std::uint8_t>* chroma = adaptive && opt_.trimap.silhouette_grow > 0 ? &r.chroma : nullptr;
  {
    StageTimer t(opt_.time_stages, d, times_.background);
    background_.process(cur.color, r.depth_filled, geometry_.disparity(), r.mask_color, r.mask_depth,
                        &r.nmd_class, ahead, deviation, &hold_);
    if (opt_.plate_likeness) background_.plate_likeness(cur.color, ahead, r.plate_likeness);
    if (chroma)
      background_.chroma_foreground(cur.color, opt_.trimap.silhouette_chroma,
                                    opt_.trimap.silhouette_chroma_relative, *chroma);
  }
  {
    StageTimer t(opt_.time_stages, d, times_.trimap);
    trimap_.process(r.mask_color, r.mask_depth, r.mask, r.trimap,
                    {ahead, &r.nmd_class, deviation, &background_.hole_votes(), background_.hole_vote_frames(),
                     chroma});
    if (!r.background_frame) {
      hold_.resize(r.trimap.width(), r.trimap.height(), d);
      hold_.copy_from(r.trimap);
    }
  }
  if (opt_.keep_color) r.color = cur.color.clone();
  ++times_.frames;
  return r;
}

std::optional<ForegroundResult> ForegroundPipeline::push(const Frame& frame) {
  if (frame.color.width() != frame.depth.width() || frame.color.height() != frame.depth.height())
    throw InputError("", "frame " + std::to_string(frame.index) + ": colour " +
                             std::to_string(frame.color.width()) + "x" +
                             std::to_string(frame.color.height()) + " and depth " +
                             std::to_string(frame.depth.width()) + "x" +
                             std::to_string(frame.depth.height()) + " differ in size");
  if (cur_ && (cur_->width() != frame.width() || cur_->height() != frame.height()))
    reset();  // a new resolution starts a new history
  Frame next;
  {
    StageTimer t(opt_.time_stages, opt_.device, times_.upload);
    next = to_device(frame, opt_.device);
  }
  std::optional<ForegroundResult> out;
  if (cur_) out = run(prev_ ? &*prev_ : nullptr, *cur_, &next);
  prev_ = std::move(cur_);
  cur_ = std::move(next);
  return out;
}

std::optional<ForegroundResult> ForegroundPipeline::flush() {
  if (!cur_) return std::nullopt;
  auto out = run(prev_ ? &*prev_ : nullptr, *cur_, nullptr);
  prev_.reset();
  cur_.reset();
  return out;
}

}  // namespace t3d::matting
