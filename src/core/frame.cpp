#include "core/frame.h"

namespace t3d {

double Frame::valid_fraction() const {
  if (depth.empty()) return 0.0;
  std::size_t n = 0;
  const std::uint16_t* d = depth.data();
  for (std::size_t i = 0; i < depth.size(); ++i) n += d[i] != 0;
  return double(n) / double(depth.size());
}

Frame Frame::clone() const {
  Frame f;
  f.color = color.clone();
  f.depth = depth.clone();
  f.depth_scale = depth_scale;
  f.timestamp = timestamp;
  f.index = index;
  return f;
}

}  // namespace t3d
