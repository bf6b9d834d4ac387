#include "matting/trimap_blocks_plan.h"

#include <algorithm>
#include <stdexcept>

namespace t3d {

using kernels::matting::BlockDesc;
using kernels::matting::is_unknown;
using kernels::matting::WindowDesc;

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
    const auto& cur = trimaps[count / 2];
    for (int m = opt.margin;; m += 2) {
      b.ex = std::max(0, r.x - m);
      b.ey = std::max(0, r.y - m);
      b.ew = std::min(W, r.x + r.w + m) - b.ex;
      b.eh = std::min(H, r.y + r.h + m) - b.ey;
      if (m >= opt.max_margin) break;
      bool fg = false, bg = false;
      for (int y = b.ey; y < b.ey + b.eh && !(fg && bg); ++y)
        for (int x = b.ex; x < b.ex + b.ew; ++x) {
          fg |= cur(x, y) == 255;
          bg |= cur(x, y) == 0;
        }
      if (fg && bg) break;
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
