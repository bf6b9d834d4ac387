#include "matting/trimap_blocks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kernels/matting/matting_impl.h"

namespace t3d {

void scaled_block_size(int width, int height, const PartitionOptions& opt, int& bw, int& bh) {
  if (opt.base_width < 1 || opt.base_height < 1 || opt.max_unknowns < 1)
    throw std::invalid_argument("partition_trimap: block sizes and max_unknowns must be positive");
  bw = std::max(2, int(std::lround(opt.base_width * double(width) / 640.0)));
  bh = std::max(2, int(std::lround(opt.base_height * double(height) / 480.0)));
}

PartitionOptions global_partition() {
  PartitionOptions p;
  p.base_width = 640;  // scaled with the image: the whole image at any size
  p.base_height = 480;
  p.max_unknowns = std::numeric_limits<int>::max();
  return p;
}

namespace {
int count_unknowns(ImageView<const std::uint8_t> t, const BlockRect& b) {
  int n = 0;
  for (int y = b.y; y < b.y + b.h; ++y)
    for (int x = b.x; x < b.x + b.w; ++x) n += kernels::matting::is_unknown(t(x, y));
  return n;
}

void split(ImageView<const std::uint8_t> t, const BlockRect& b, int max_unknowns,
           std::vector<BlockRect>& out) {
  const int n = count_unknowns(t, b);
  if (n == 0) return;
  if (n <= max_unknowns || (b.w == 1 && b.h == 1)) {
    out.push_back(b);
    return;
  }
  const int w0 = b.w > 1 ? b.w / 2 : b.w, h0 = b.h > 1 ? b.h / 2 : b.h;
  const BlockRect kids[4] = {{b.x, b.y, w0, h0},
                             {b.x + w0, b.y, b.w - w0, h0},
                             {b.x, b.y + h0, w0, b.h - h0},
                             {b.x + w0, b.y + h0, b.w - w0, b.h - h0}};
  for (const BlockRect& k : kids)
    if (k.w > 0 && k.h > 0) split(t, k, max_unknowns, out);
}
}  // namespace

std::vector<BlockRect> partition_trimap(ImageView<const std::uint8_t> trimap,
                                        const PartitionOptions& opt) {
  int bw, bh;
  scaled_block_size(trimap.width, trimap.height, opt, bw, bh);
  std::vector<BlockRect> out;
  for (int y = 0; y < trimap.height; y += bh)
    for (int x = 0; x < trimap.width; x += bw)
      split(trimap, {x, y, std::min(bw, trimap.width - x), std::min(bh, trimap.height - y)},
            opt.max_unknowns, out);
  return out;
}

}  // namespace t3d
