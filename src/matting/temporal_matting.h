#pragma once
// Temporal matting (thesis 4.5.2-4.5.3): closed-form matting whose windows link each unknown
// pixel to its most similar pixels in the previous, current and next frames.
//
// Per frame t: the trimap of frame t is partitioned (trimap_blocks.h); each block, grown by a
// margin, spans a sub-volume of frames t-1, t, t+1. Its variables are all pixels of that
// sub-volume (so the unknowns of the neighbouring frames are unknowns of the same system, and
// their known pixels are softly constrained by the neighbours' own trimaps). Windows:
//  * KNN windows (the thesis): for every unknown pixel of any of the 3 frames, the pixel and its
//    8 nearest pixels by the 5x5 RGB patch distance, searched in the block's sub-volume within
//    +-search_radius px and all 3 frames (the thesis: "most similar within a local spatiotemporal
//    window centred at p"; MK = exp(-d^2/4) is already below 0.1 beyond 3 px); the 9x9 affinity
//    of their mean and covariance (epsilon/9 as in the 3x3 case), weighted element-wise by
//    MK(i,j) = exp(-dist3D^2 / (2 sigma^2)), then double-centred so rows sum to zero
//    (matting_impl.h, weight_window, says why);
//  * plus (spatial_windows, default on) the 3x3 closed-form windows of every frame that touch an
//    unknown pixel. Choice: KNN windows alone can leave a cluster of unknowns with no path to a
//    known pixel (a singular system, alpha undefined); the spatial windows keep every unknown tied
//    to the trimap as in Levin et al., the KNN windows add the temporal links.
// (L3D + lambda D) alpha = lambda beta is solved per block (Jacobi-PCG, both backends), blocks
// independently and in parallel; the current frame's alpha inside the block is kept.
// First/last frame of a sequence: the missing neighbour is the current frame replicated.
#include <cstdint>
#include <memory>

#include "core/device.h"
#include "core/image.h"
#include "kernels/matting/block_matting.h"
#include "matting/trimap_blocks_plan.h"
#include "matting/trimap_blocks.h"

namespace t3d {

struct TemporalMattingOptions {
  double epsilon = 1e-7;       // colour-line regulariser of each window [0, 1]
  double lambda = 100.0;       // weight of the trimap constraints (0, 1e6]
  double sigma = 1.41421356;   // MK kernel width, sqrt(2) (thesis) (0, 100]
  int neighbours = 8;          // KNN neighbours per unknown pixel [1, 8]
  int search_radius = 3;       // KNN search window, px [1, 16]
  bool spatial_windows = true; // add the 3x3 windows (see above)
  PartitionOptions partition;  // 32x24 at 640x480, split above 100 unknowns
  int margin = 6;              // px of context around each block [0, 32]
  int max_margin = 16;         // grown up to this until known FG and BG are inside [margin, 64]
  int max_iter = 300;          // CG iterations per block [1, 100000]
  double tol = 1e-6;           // CG stops at |r| <= tol * max(|b|, lambda)
};

void validate(const TemporalMattingOptions& opt);  // UsageError naming the option

// One frame's colour and trimap (views on the device the matting runs on).
struct MatteFrame {
  const Image<Rgb8>* color = nullptr;
  const Image<std::uint8_t>* trimap = nullptr;
};

class TemporalMatting {
 public:
  explicit TemporalMatting(const TemporalMattingOptions& opt = {});
  const TemporalMattingOptions& options() const { return opt_; }

  // Alpha of `cur` (on `device`). prev/next with null pointers: replicated from cur (first/last
  // frame). Images may live on any device; they are copied to `device` where needed.
  Image<float> process(const MatteFrame& prev, const MatteFrame& cur, const MatteFrame& next,
                       Device device);

  // Forgets nothing but the solver's buffers (process() keeps no history: the caller passes the
  // three frames); present for the stage interface.
  void reset();

  const BlockSolveStats& stats() const { return solver_->stats(); }
  const BlockPlan& last_plan() const { return plan_; }
  std::vector<double> last_solution() const { return solver_->last_solution(); }

 private:
  TemporalMattingOptions opt_;
  std::unique_ptr<BlockMattingSolver> solver_;
  BlockPlan plan_;
};

}  // namespace t3d
