#include "depth/depth_filter.h"

namespace t3d::depth {

void DepthFilter::reset() { on_reset(); }

void DepthFilter::process(const Frame& in, Frame& out) {
  if (in.depth.width() != width_ || in.depth.height() != height_ || in.depth_scale != scale_) {
    width_ = in.depth.width();
    height_ = in.depth.height();
    scale_ = in.depth_scale;
    reset();  // history of another resolution or depth scale is meaningless
  }
  require_device(device_);
  const Frame* src = &in;
  if (in.depth.device() != device_) {
    staged_.depth.resize(in.depth.width(), in.depth.height(), device_);
    staged_.depth.copy_from(in.depth);
    if (uses_color() && !in.color.empty()) {
      staged_.color.resize(in.color.width(), in.color.height(), device_);
      staged_.color.copy_from(in.color);
    } else {
      staged_.color = Image<Rgb8>();
    }
    staged_.depth_scale = in.depth_scale;
    staged_.timestamp = in.timestamp;
    staged_.index = in.index;
    src = &staged_;
  }
  result_.resize(in.depth.width(), in.depth.height(), device_);
  filter(*src, result_);

  out.depth.resize(in.depth.width(), in.depth.height(), in.depth.device());
  out.depth.copy_from(result_);
  if (&out != &in) {
    out.color.resize(in.color.width(), in.color.height(), in.color.device());
    if (!in.color.empty()) out.color.copy_from(in.color);
  }
  out.depth_scale = in.depth_scale;
  out.timestamp = in.timestamp;
  out.index = in.index;
}

}  // namespace t3d::depth
