#pragma once
// Builds the block systems of a frame (kernels/matting/block_matting.h) from the trimap
// partition: each block's variables are the pixels of its rectangle grown by `margin` px
// (clipped to the image; grown further, up to max_margin, until it holds known foreground and
// background of the current frame) in every frame, so that pixels near a block border see the same
// context as interior ones (no seams: the margin's alpha is solved but discarded).
// Windows: every 3x3 window inside the grown rectangle that touches an unknown pixel of its frame
// (closed-form matting restricted to the unknowns' neighbourhood), and, for temporal matting,
// one KNN window per unknown pixel of the grown rectangle in each frame.
#include <cstdint>
#include <vector>

#include "core/image_view.h"
#include "kernels/matting/block_matting.h"
#include "matting/trimap_blocks.h"

namespace t3d {

struct PlanOptions {
  int margin = 4;             // px of context around each block [0, 32]
  int max_margin = 16;        // context grown (2 px steps) up to this until the current frame's
                              // known FG and BG are both inside [margin, 64]
  bool spatial_windows = true;
  bool knn_windows = false;
  // false: blocks only (plan.windows left empty), for the CUDA backend, which builds the windows
  // on the device from the flags above.
  bool host_windows = true;
};

// trimaps[0..count-1] are host views of each frame's trimap (same size). Without host_windows
// only the current frame's (trimaps[count / 2]) is read.
BlockPlan build_block_plan(const std::vector<BlockRect>& rects,
                           const ImageView<const std::uint8_t>* trimaps, int count,
                           const PlanOptions& opt);

}  // namespace t3d
