#include "matting/trimap_blocks_plan.h"

#include <algorithm>
#include <stdexcept>

namespace t3d {

using kernels::matting::BlockDesc;
using kernels::matting::is_unknown;
using kernels::matting::WindowDesc;

namespace {
// Whether a block's context, as it grows, holds known foreground (255) and known background (0)
// of the current frame. The contexts of one block are nested, so each growth step scans only the
// pixels new to it, and the scan stops at the pixel that completes the pair: at most one scan of
// the final context per block, a few rows for most. (154f633 used summed-area tables of the whole
// trimap instead; building them every frame cost more than the scans on the ellipse bench band:
// host plan 0.77 vs 0.31 ms on the H100 machine, results/gpu 6144a11 vs 5e7f772.)
class ContextScan {
 public:
  explicit ContextScan(ImageView<const std::uint8_t> t) : t_(t) {}
  // Adds the pixels of b's context that the previous call's did not hold; true once both labels
  // were seen.
  bool grow_to(const BlockDesc& b) {
    const int x0 = b.ex, y0 = b.ey, x1 = b.ex + b.ew, y1 = b.ey + b.eh;
    if (!started_) {
      scan(x0, y0, x1, y1);
    } else {
      scan(x0, y0, x1, py0_);  // top
      scan(x0, py1_, x1, y1);  // bottom
      scan(x0, py0_, px0_, py1_);  // left
      scan(px1_, py0_, x1, py1_);  // right
    }
    started_ = true;
    px0_ = x0, py0_ = y0, px1_ = x1, py1_ = y1;
    return fg_ && bg_;
  }

 private:
  void scan(int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1 && !(fg_ && bg_); ++y)
      for (int x = x0; x < x1; ++x) {
        fg_ |= t_(x, y) == 255;
        bg_ |= t_(x, y) == 0;
      }
  }
  ImageView<const std::uint8_t> t_;
  bool started_ = false, fg_ = false, bg_ = false;
  int px0_ = 0, py0_ = 0, px1_ = 0, py1_ = 0;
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
  for (const BlockRect& r : rects) {
    BlockDesc b{};
    b.rx = r.x, b.ry = r.y, b.rw = r.w, b.rh = r.h;
    // Grow the context until it holds known foreground and known background of the current
    // frame (else a block inside a wide band has no constraint on one side and its alpha
    // collapses to 0 or 1), up to max_margin.
    ContextScan known(trimaps[count / 2]);
    for (int m = opt.margin;; m += 2) {
      b.ex = std::max(0, r.x - m);
      b.ey = std::max(0, r.y - m);
      b.ew = std::min(W, r.x + r.w + m) - b.ex;
      b.eh = std::min(H, r.y + r.h + m) - b.ey;
      if (m >= opt.max_margin) break;
      if (known.grow_to(b)) break;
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
