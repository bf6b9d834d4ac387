#include "matting/trimap_blocks_plan.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace t3d {

using kernels::matting::BlockDesc;
using kernels::matting::is_unknown;
using kernels::matting::WindowDesc;

namespace {
// Summed-area tables of the known foreground (255) and known background (0) pixels of a trimap,
// so that the context growth below tests each candidate rectangle in O(1) (3x faster host plan
// on actor-1 than scanning each rectangle; this layer has no OpenCV, so no cv::integral).
class KnownCounts {
 public:
  explicit KnownCounts(ImageView<const std::uint8_t> t)
      : w_(t.width + 1), sum_(2 * std::size_t(w_) * (t.height + 1), 0) {
    for (int y = 0; y < t.height; ++y) {
      int row_fg = 0, row_bg = 0;
      for (int x = 0; x < t.width; ++x) {
        row_fg += t(x, y) == 255;
        row_bg += t(x, y) == 0;
        at(0, x + 1, y + 1) = at(0, x + 1, y) + row_fg;
        at(1, x + 1, y + 1) = at(1, x + 1, y) + row_bg;
      }
    }
  }
  // Pixels of `kind` (0 foreground, 1 background) in the block's context rectangle.
  int count(int kind, const BlockDesc& b) const {
    return at(kind, b.ex + b.ew, b.ey + b.eh) - at(kind, b.ex, b.ey + b.eh) - at(kind, b.ex + b.ew, b.ey) +
           at(kind, b.ex, b.ey);
  }

 private:
  int& at(int kind, int x, int y) { return sum_[2 * (std::size_t(y) * w_ + x) + kind]; }
  int at(int kind, int x, int y) const { return sum_[2 * (std::size_t(y) * w_ + x) + kind]; }
  int w_;
  std::vector<int> sum_;
};
}  // namespace

BlockPlan build_block_plan(const std::vector<BlockRect>& rects,
                           const ImageView<const std::uint8_t>* trimaps, int count,
                           const PlanOptions& opt) {
  if (opt.margin < 0 || opt.max_margin < opt.margin)
    throw std::invalid_argument("matting: block margin must be >= 0 and <= max_margin");
  BlockPlan plan;
  plan.spatial_windows = opt.spatial_windows;
  plan.knn_windows = opt.knn_windows;
  if (count < 1) return plan;
  const int W = trimaps[0].width, H = trimaps[0].height;
  const KnownCounts known(trimaps[count / 2]);
  for (const BlockRect& r : rects) {
    BlockDesc b{};
    b.rx = r.x, b.ry = r.y, b.rw = r.w, b.rh = r.h;
    // Grow the context until it holds known foreground and known background of the current
    // frame (else a block inside a wide band has no constraint on one side and its alpha
    // collapses to 0 or 1), up to max_margin.
    // Whether a rectangle holds known FG and BG: O(1) from the summed-area tables.
    for (int m = opt.margin;; m += 2) {
      b.ex = std::max(0, r.x - m);
      b.ey = std::max(0, r.y - m);
      b.ew = std::min(W, r.x + r.w + m) - b.ex;
      b.eh = std::min(H, r.y + r.h + m) - b.ey;
      if (m >= opt.max_margin) break;
      if (known.count(0, b) > 0 && known.count(1, b) > 0) break;
    }
    b.var_offset = plan.num_vars;
    b.win_offset = int(plan.windows.size());
    const int bi = int(plan.blocks.size());
    for (int t = 0; t < count && opt.host_windows; ++t) {
      const auto& tri = trimaps[t];
      if (opt.spatial_windows)
        for (int y = b.ey + 1; y < b.ey + b.eh - 1; ++y)
          for (int x = b.ex + 1; x < b.ex + b.ew - 1; ++x) {
            bool touches = false;
            for (int dy = -1; dy <= 1 && !touches; ++dy)
              for (int dx = -1; dx <= 1; ++dx)
                if (is_unknown(tri(x + dx, y + dy))) {
                  touches = true;
                  break;
                }
            if (touches) plan.windows.push_back(WindowDesc{bi, t, x, y, kernels::matting::kSpatial});
          }
      if (opt.knn_windows)
        for (int y = b.ey; y < b.ey + b.eh; ++y)
          for (int x = b.ex; x < b.ex + b.ew; ++x)
            if (is_unknown(tri(x, y))) plan.windows.push_back(WindowDesc{bi, t, x, y, kernels::matting::kKnn});
    }
    b.win_count = int(plan.windows.size()) - b.win_offset;
    plan.num_vars += count * b.ew * b.eh;
    plan.blocks.push_back(b);
  }
  return plan;
}

}  // namespace t3d
