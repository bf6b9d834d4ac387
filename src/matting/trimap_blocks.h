#pragma once
// Trimap partitioning (thesis 4.5.2): fixed blocks (32x24 at 640x480, scaled with the
// resolution), each subdivided into four while it holds more than `max_unknowns` unknown pixels;
// blocks without unknowns are dropped. Block systems get a margin of context (see block_plan.h).
#include <cstdint>
#include <vector>

#include "core/image_view.h"

namespace t3d {

struct BlockRect {
  int x, y, w, h;
};

struct PartitionOptions {
  int base_width = 32;     // block width at 640 px image width [4, 640]
  int base_height = 24;    // block height at 480 px image height [3, 480]
  int max_unknowns = 100;  // subdivide while a block holds more unknowns than this [1, ...]
};

// One block over the whole image at any size (never split): the whole-image system of the global
// solves (temporal:solver=global, closed-form:solver=global-cg).
PartitionOptions global_partition();

// The top-level block size for an image of width x height: the base size scaled by
// width/640 and height/480 (rounded, at least 2 px).
void scaled_block_size(int width, int height, const PartitionOptions& opt, int& bw, int& bh);

// Unknown = trimap value other than 0 and 255. Blocks are listed in raster order of the top-level
// grid, children in the order top-left, top-right, bottom-left, bottom-right. A block of 1 px in
// a dimension is split only in the other; a 1x1 block is never split.
std::vector<BlockRect> partition_trimap(ImageView<const std::uint8_t> trimap,
                                        const PartitionOptions& opt = {});

}  // namespace t3d
