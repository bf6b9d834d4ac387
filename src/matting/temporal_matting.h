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
//    window centred at p"; MK = exp(-d^2/4) is already below 0.1 beyond 3 px). Choices where the
//    thesis is ambiguous (src/matting/NOTES-matting.md has the measurements):
//     - features: the patches are taken from a 3x3 binomial-smoothed copy of the volume
//       (feature_blur), so the neighbour sets follow the image structure, not each frame's noise;
//     - MK: the literal Hadamard product MK o L breaks the colour-line null space (alpha affine in
//       colour is no longer free), which biases every KNN window (a noise-free two-colour blend:
//       MAD 14x that of closed-form) and flickers with the neighbour sets. Default
//       (kColourLineWeights): MK's row of the window's own pixel weights a weighted colour-line
//       fit (affinity (w w^T) o A, PSD, exact on blends); kHadamardCentred keeps the literal
//       product, double-centred, for the ablation;
//     - epsilon of the 9-pixel affinity: knn_epsilon = 1e-7 as in the 3x3 windows (larger values
//       smooth along the neighbour chains and bias curved edges: measured worse MAD and dtSSD);
//  * plus (spatial_windows, default on) the 3x3 closed-form windows of every frame that touch an
//    unknown pixel. Choice: KNN windows alone can leave a cluster of unknowns with no path to a
//    known pixel (a singular system, alpha undefined); the spatial windows keep every unknown tied
//    to the trimap as in Levin et al., the KNN windows add the temporal links.
// (L3D + lambda D) alpha = lambda beta is solved per block (Jacobi-PCG, both backends; by default
// one block, the whole frame: solver=global below), blocks
// independently and in parallel; the current frame's alpha inside the block is kept.
// First/last frame of a sequence: the missing neighbour is the current frame replicated.
// How the unknowns of the neighbouring frames enter the current frame (band_union; the thesis
// leaves it open). The trimaps of stages 1-3 flicker: pixels at the band's edges switch between
// known and unknown from frame to frame, and a known label is a hard (lambda) constraint, so on
// its own trimap every method switches such a pixel between the label and a solved alpha (the
// trimap oracle's dtSSD, a floor for any method on those trimaps, is 0.71x closed-form's on
// composite-gt01). Default (kBandUnionOff, the literal reading): each frame keeps its own trimap.
// kBandUnionCurrent makes a pixel of the current frame unknown when it is unknown in the previous
// or next frame too (partition, windows and constraints use this union; it is solved wherever
// the band passes near it); kBandUnionAll widens the neighbours' bands the same way. Measured
// over actor-1..7 and the composites (src/matting/NOTES-matting.md): the union lowers dtSSD only from
// 0.898x to 0.870x closed-form's (neither reaches 0.7x) at 2-3x the work per frame, which keeps
// actor-1 frames far from 300 frames/s on the GPU, so the default is the literal reading.
// Beyond the thesis (previous_alpha_weight, 0 = the thesis' method and the default; was 3 with the block solve): the colour-line
// windows explain colour noise as alpha change in every frame (noise along F - B is a valid
// blend), so the KNN links alone do not average the noise over time (measured: dtSSD equal to
// per-frame closed-form on a static noisy scene). Each unknown of the current frame is therefore
// also pulled, with weight previous_alpha_weight * MK, towards the alpha already solved for its
// nearest KNN neighbour in the previous frame (motion-compensated by the patch match; no pull when
// no neighbour lies in the previous frame). This halves dtSSD on the static scene at equal MAD.
// The CG of the current frame starts from the previous alpha (warm_start).
#include <cstdint>
#include <memory>
#include <string>

#include "core/device.h"
#include "core/image.h"
#include "core/memory.h"
#include "kernels/matting/block_matting.h"
#include "matting/colour_denoiser.h"
#include "matting/still_alpha.h"
#include "matting/trimap_blocks_plan.h"
#include "matting/trimap_blocks.h"

namespace t3d {

// How the unknowns of the neighbouring frames enter the current frame's trimap (band_union).
enum BandUnion : int {
  kBandUnionOff = 0,      // each frame of the sub-volume keeps its own trimap (thesis-literal, default)
  kBandUnionCurrent = 1,  // current frame: unknown where any of the 3 frames is unknown
  kBandUnionAll = 2,      // all 3 frames: unknown where any of the 3 frames is unknown
};

// The partition of the global solve ("temporal:solver=global", the default since the sixteenth
// session) is global_partition() (trimap_blocks.h): one block, the whole image, so one system per
// frame (L3D over all unknowns of the three frames) instead of the thesis' blocks (solver=blocks:
// PartitionOptions{}, 32x24 split above 100 unknowns). The CPU solves it like any block; CUDA on
// every multiprocessor at once (block_matting_cuda.cu). Why the default: the blocks truncate the
// system (the hair's alpha depends on known pixels beyond any block's context), and the
// whole-frame solve is both closer to ground truth and faster on the GPU (one cooperative CG
// instead of a slowest block); measured in src/matting/NOTES-matting.md ("Global solve").

struct TemporalMattingOptions {
  double epsilon = 1e-7;       // colour-line regulariser of each window [0, 1]
  double lambda = 100.0;       // weight of the trimap constraints (0, 1e6]
  double sigma = 1.41421356;   // MK kernel width, sqrt(2) (thesis) (0, 100]
  int neighbours = 8;          // KNN neighbours per unknown pixel [1, 8]
  int search_radius = 3;       // KNN search window, px [1, 16]
  bool spatial_windows = true; // add the 3x3 windows (see above)
  double knn_epsilon = 1e-7;   // epsilon of the KNN windows' affinity [0, 1]
  double knn_weight = 1.0;     // scale of the KNN windows against the 3x3 windows (0, 100]
  bool feature_blur = true;    // KNN features from a 3x3 binomial-smoothed volume
  int knn_weighting = kernels::matting::kColourLineWeights;  // see above
  // Pull of each unknown towards the previous frame's solved alpha along its KNN links (beyond
  // the thesis) [0, 1e6]. 0 since the sixteenth session (was 3 with the block solve, where it
  // pinned the truncated blocks): with the global solve it raises MAD and MSE (actor-1 windows
  // 1.23 / 0.36 against 1.03 / 0.24) for a dtSSD within 2 % on the mean.
  double previous_alpha_weight = 0.0;
  bool warm_start = true;      // CG starts from the previous frame's alpha
  int band_union = kBandUnionOff;  // unknown band of the frames in the system (see above)
  PartitionOptions partition = global_partition();  // solver=blocks: 32x24 at 640x480, split above 100 unknowns
  int margin = 6;              // px of context around each block [0, 32]
  // Grown up to this until known FG and BG are inside [margin, 64]. 8 (was 16 until session 9):
  // over actor-1..7 and the composites MAD / MSE / dtSSD ratios to closed-form 0.971 / 0.951 /
  // 0.898 against 0.959 / 0.934 / 0.884 with 16, at 0.67x the GPU time per actor-1 frame
  // (H200: 3.01 against 4.48 ms; src/matting/NOTES-matting.md).
  int max_margin = 8;
  int max_iter = 300;          // CG iterations per block [1, 100000]
  double tol = 1e-6;           // CG stops at |r| <= tol * max(|b|, lambda)
  // Passes over the blocks, 1 or 2: the second holds each block's context ring to the first's
  // alpha (overlapping Schwarz; src/matting/NOTES-matting.md, "block truncation").
  int passes = 1;
  // Temporal colour denoising of the input (ours, beyond the thesis; colour_denoiser.h): a still
  // pixel's colour is its mean over up to denoise_frames frames [0, 255], 0 = off (the thesis'
  // input); a pixel is still while every channel stays within denoise_levels [1, 255] of it
  // (6: 4 sigma of the synthetic sensor's colour noise, 1.5 levels). Default 8 since the
  // twenty-third session: over actor-1..7 and the composites MAD / MSE / dtSSD ratios to the
  // exact closed-form 0.947 / 0.929 / 0.799 against 0.983 / 0.948 / 0.856 without
  // (src/matting/NOTES-matting.md, "Temporal colour denoising").
  int denoise_frames = 8;
  int denoise_levels = 6;
  // The mean of a still pixel's solved alpha over up to alpha_frames frames [0, 255], 0 = off
  // (ours, beyond the thesis; still_alpha.h): an unknown pixel none of whose 3x3 window's colour
  // moved (by denoise_levels, the test above) keeps the running mean of its alpha; one that is
  // known, enters the band or sees its window move restarts. Measured in
  // src/matting/NOTES-matting.md ("Still alpha").
  int alpha_frames = 8;
  // Plate prior (ours, beyond the thesis): each unknown pixel of the current frame is pulled
  // towards alpha 0 with weight plate_weight * likeness / 255 [0, 1], likeness being stage 1's
  // clean-plate likeness (MatteFrame::plate: the colour is the background as learnt or in a cast
  // shadow, and no measured depth stands in front of it). The weight is far below lambda, so it
  // decides only where the matting Laplacian leaves alpha free: background seen through a narrow
  // gap that the unknown band covers whole (between the legs, arm and torso), which the colour
  // lines leave at the neighbours' alpha. 0 = off. Measured in src/matting/NOTES-matting.md
  // ("Plate prior").
  double plate_weight = 0.0;
};

void validate(const TemporalMattingOptions& opt);  // UsageError naming the option



// Options from a method spec "temporal:key=value:key=value" (the keys are the fields above, e.g.
// "temporal:band_union=0:max_margin=6"; ':' separates them since ',' separates --methods), or
// "temporal" alone (the defaults). Validated; UsageError naming the spec and the bad option.
TemporalMattingOptions parse_temporal_options(const std::string& spec);

// The block plan's options of a temporal matting frame on `device` (the CPU builds the windows
// on the host, CUDA on the device).
PlanOptions plan_options(const TemporalMattingOptions& opt, Device device);

// One frame's colour and trimap (views on the device the matting runs on).
struct MatteFrame {
  const Image<Rgb8>* color = nullptr;
  const Image<std::uint8_t>* trimap = nullptr;
  // Stage 1's clean-plate likeness (ForegroundResult::plate_likeness), read for the current frame
  // with plate_weight > 0; null or empty: no plate prior.
  const Image<std::uint8_t>* plate = nullptr;
};

class TemporalMatting {
 public:
  explicit TemporalMatting(const TemporalMattingOptions& opt = {});
  const TemporalMattingOptions& options() const { return opt_; }

  // Alpha of `cur` (on `device`). prev/next with null pointers: replicated from cur (first/last
  // frame). Images may live on any device; they are copied to `device` where needed.
  Image<float> process(const MatteFrame& prev, const MatteFrame& cur, const MatteFrame& next,
                       Device device);

  // The colour of the next frame that enters the matting, as process() must receive it: with
  // denoise_frames > 0 the denoised colour (ColourDenoiser: call once per frame, in sequence
  // order), else a copy; on `device`.
  Image<Rgb8> input_colour(const Image<Rgb8>& color, Device device);

  // Forgets the previous frame's alpha (used by previous_alpha_weight and warm_start: process()
  // must then be called in sequence order; a call without `prev` starts a new sequence), the
  // denoiser's means and the still alpha's runs.
  void reset();

  const BlockSolveStats& stats() const { return solver_->stats(); }
  void set_cuda_launch(const CudaCgLaunch& launch) { solver_->set_cuda_launch(launch); }
  const BlockPlan& last_plan() const { return plan_; }
  // Wall-clock ms of the last call's host part: trimap download, band union, partition and plan.
  double last_plan_ms() const { return plan_ms_; }
  std::vector<double> last_solution() const { return solver_->last_solution(); }

 private:
  TemporalMattingOptions opt_;
  std::unique_ptr<BlockMattingSolver> solver_;
  BlockPlan plan_;
  PinnedHostBuffer trimap_host_;  // CUDA: the current frame's trimap, downloaded for the host plan
  Image<float> last_alpha_;  // the previous call's result (on its device)
  ColourDenoiser denoiser_;
  StillAlpha still_alpha_;
  double plan_ms_ = 0;
};

}  // namespace t3d
