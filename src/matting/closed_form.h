#pragma once
// Closed-form matting (Levin, Lischinski & Weiss, PAMI 2008) on a trimap.
//   minimise alpha^T L alpha + lambda (alpha - beta)^T D (alpha - beta)
//   <=> (L + lambda D) alpha = lambda beta,
// L the matting Laplacian of 3x3 windows (epsilon 1e-7), D = 1 on known trimap pixels, beta = 1
// on known foreground. Trimap: 0 background, 255 foreground, any other value unknown.
//
// Three solvers:
//  * Global (CPU only; the reference): one sparse system restricted to the unknowns'
//    neighbourhood: the windows are all 3x3 windows (fully inside the image) that touch an unknown
//    pixel, the variables all pixels of those windows (unknowns and the known pixels within 2 px,
//    softly constrained by lambda); windows made of known pixels only are dropped (they only tie
//    known pixels to each other). Solved exactly by Eigen's SimplicialLDLT (sparse Cholesky, AMD
//    ordering).
//  * Blocks (CPU and CUDA): the same Laplacian per block of the thesis' trimap partition (4.5.2),
//    each block grown by a margin of context, solved by Jacobi-preconditioned CG (block_matting.h);
//    this is the per-frame GPU baseline and the temporal method without temporal neighbours.
//  * GlobalCg (CPU and CUDA): Global's system, the whole image as one block of the block solver
//    (global_partition(), the machinery of temporal:solver=global without its KNN windows), solved
//    by Jacobi-preconditioned CG from the trimap's labels (0.5 on unknowns) to tol_global; CUDA on
//    every multiprocessor at once. It equals Global's alpha up to the CG's tolerance (tested
//    against the Cholesky solve and across the two backends): Levin's exact solve on the GPU.
#include <cstdint>
#include <string>

#include "core/device.h"
#include "core/image.h"
#include "matting/trimap_blocks_plan.h"
#include "matting/trimap_blocks.h"

namespace t3d {

enum class ClosedFormSolver { Global, GlobalCg, Blocks };

struct ClosedFormOptions {
  double epsilon = 1e-7;   // colour-line regulariser of each window [0, 1]
  double lambda = 100.0;   // weight of the trimap constraints (0, 1e6]
  ClosedFormSolver solver = ClosedFormSolver::Global;
  // Blocks and GlobalCg solvers (GlobalCg uses tol_global and max_iter_global):
  PartitionOptions partition;  // thesis 4.5.2 block sizes (Blocks)
  int margin = 6;              // px of context around each block [0, 32]
  int max_margin = 16;         // grown up to this until known FG and BG are inside [margin, 64]
  int max_iter = 300;          // CG iterations per block [1, 100000]
  double tol = 1e-6;           // CG stops at |r| <= tol * max(|b|, lambda)
  // The GlobalCg solve's CG: it starts cold on one system as long as the image's whole band, and
  // with epsilon 1e-7 the system is ill-conditioned, so a residual of 1e-6 still leaves alpha
  // visibly short of the Cholesky solution (actor-1 frames 227-232: dtSSD 1.372 against 1.383,
  // MAD 1.544 against 1.542); 1e-9 reproduces all four metrics to 4 digits at 1.5x the CPU time.
  double tol_global = 1e-9;    // (0, 1)
  int max_iter_global = 30000; // [1, 100000]
  // Passes over the blocks, 1 or 2: the second holds each block's context ring to the first's
  // alpha (overlapping Schwarz; src/matting/NOTES-matting.md, "block truncation").
  int passes = 1;
};

void validate(const ClosedFormOptions& o);  // UsageError naming the option

// Options from a method spec "closed-form:key=value:..." (keys: solver=global|global-cg|blocks,
// margin, max_margin, tol, max_iter, tol_global, max_iter_global, passes) or "closed-form" alone. A spec starts
// from the block solver (the per-frame baseline of `tele3d eval matte`, which runs on both
// backends); solver=global is Levin's exact solve (CPU only), solver=global-cg the same system by
// CG on either backend. Validated; UsageError naming the spec and the bad option.
ClosedFormOptions parse_closed_form_options(const std::string& spec);

// Alpha in [0, 1] (float, on `device`); known trimap pixels get 0 or 1. img and trimap may live
// on any device (copied where needed). Throws UsageError for bad options or the Global solver on
// CUDA, std::invalid_argument for size mismatches.
Image<float> closed_form_matte(const Image<Rgb8>& img, const Image<std::uint8_t>& trimap,
                               const ClosedFormOptions& opt = {}, Device device = Device::CPU);

// Validates options (UsageError naming the option).
void validate(const ClosedFormOptions& opt);

}  // namespace t3d
