#pragma once
// Block-wise matting solver on either backend: every block system (L + lambda D) alpha =
// lambda beta of a frame is assembled (window Laplacians, matting_impl.h) and solved by
// Jacobi-preconditioned conjugate gradients, blocks in parallel (OpenMP threads on the CPU, one
// CUDA thread block per image block on the GPU; the whole frame in one upload + three launches,
// no per-block host round trips). Both backends run the same CG in double precision with the same
// iteration limit and tolerance, so they agree to rounding (tests: 1e-4 max abs); the CPU applies
// each window's Laplacian from its dense triangle, the GPU (by default) from its factored form,
// the same matrix to rounding (matting_impl.h says why).
#include <memory>
#include <vector>

#include "core/device.h"
#include "core/image.h"
#include "kernels/matting/matting_impl.h"

namespace t3d {

namespace cpu {
struct SolveWorkspace;  // solve_workspace_cpu.h
}

// Everything the solver needs for one frame, built on the host from the trimap partition.
struct BlockPlan {
  std::vector<kernels::matting::BlockDesc> blocks;
  std::vector<kernels::matting::WindowDesc> windows;  // grouped by block (win_offset/count)
  int num_vars = 0;
  // Which windows the blocks hold (build_block_plan's options). The CPU backend solves with
  // `windows`; the CUDA backend builds the same set on the device from these flags.
  bool spatial_windows = true;
  bool knn_windows = false;
};

// A plan of one block whose context is the whole width x height image: one system for the frame
// (the global solve, temporal:solver=global). Both backends run its CG over the variables some
// window touches only; CUDA enumerates its windows by tiles and solves it on every multiprocessor
// at once (a cooperative launch) instead of on one.
inline bool is_image_system(const BlockPlan& plan, int width, int height) {
  return plan.blocks.size() == 1 && plan.blocks[0].ex == 0 && plan.blocks[0].ey == 0 && plan.blocks[0].ew == width &&
         plan.blocks[0].eh == height;
}

// Results of the last solve (for tests and reports).
struct BlockSolveStats {
  int max_iterations = 0;     // most CG iterations used by one block
  double max_rel_residual = 0;
  // Time of the last solve's two parts, ms: building the windows (KNN search, coefficients) and
  // the CG of all blocks. CUDA: device time between events; CPU: wall clock.
  double windows_ms = 0;
  double cg_ms = 0;
  // CUDA only: the block whose CG took longest (device clock), its variables and iterations.
  double slowest_block_us = 0;
  int slowest_block_vars = 0;
  int slowest_block_iterations = 0;
};

// Launch shape of the CUDA block CG (tuning; results do not depend on it beyond summation order).
struct CudaCgLaunch {
  int threads = 512;        // threads per image block, a multiple of 32 in [32, 1024]
  // p and A p of a block live in shared memory up to this many variables (16 bytes each); larger
  // blocks use global memory. 0 (the default): every block's in global memory, and a kernel
  // compiled for that, whose window products use global loads and native double atomic adds
  // (shared-memory double atomics are compare-and-swap loops). Measured on the H100 (results/gpu,
  // 2026-12-13, eb2253e's launch sweep): actor-1 frames 9.22 ms with
  // 0 against 9.60 ms with 4608 (72 KB, best of the shared sizes since 5e7f772) and 9.68 with 7168.
  int shared_vars = 0;
  // The `big_blocks` blocks with the most windows in a launch of their own with `big_threads` threads (up to
  // 1024), concurrent with the rest (0: one launch for all).
  int big_blocks = 0;
  int big_threads = 1024;
  // > 1: each of those `big_blocks` blocks runs on a cluster of this many thread blocks, one per
  // multiprocessor (Hopper thread-block clusters, at most 8), instead of on one.
  int cluster = 0;
  // Window records in factored form (SolveParams::factored_windows): 160 instead of 360 bytes per
  // window streamed every CG iteration. false: the dense records of the CPU backend.
  bool factored_windows = true;
};

class BlockMattingSolver {
 public:
  BlockMattingSolver();
  ~BlockMattingSolver();
  BlockMattingSolver(const BlockMattingSolver&) = delete;
  BlockMattingSolver& operator=(const BlockMattingSolver&) = delete;

  // Solves every block of `plan` and writes the current frame's alpha inside each block's R into
  // `alpha` (other pixels untouched). Views live on `device`; frames.count is 1 or 3.
  void solve(const BlockPlan& plan, const kernels::matting::Frames& frames,
             const kernels::matting::SolveParams& params, ImageView<float> alpha, Device device);

  // The solution of every variable of the last solve, copied to the host (tests).
  std::vector<double> last_solution() const;
  const BlockSolveStats& stats() const { return stats_; }
  void set_cuda_launch(const CudaCgLaunch& launch);
  const CudaCgLaunch& cuda_launch() const { return launch_; }

  struct CudaWorkspace;

 private:
  std::vector<double> host_x_;
  std::unique_ptr<cpu::SolveWorkspace> cpu_;  // the CPU backend's vectors, kept between frames
  BlockSolveStats stats_;
  CudaCgLaunch launch_;
  CudaWorkspace* cuda_ = nullptr;  // device buffers, kept between frames (CUDA builds)
  Device last_device_ = Device::CPU;
};

// out = FeatureBlur(in) (matting_impl.h) on `device`; same size.
void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out, Device device);

// One frame of ColourDenoise (matting_impl.h) on `device`: reads in, updates mean (3 W x H) and
// count, writes out (all W x H but mean; std::invalid_argument otherwise).
void colour_denoise(const kernels::matting::ColourDenoise& k, Device device);

// One frame of StillAlphaMean (matting_impl.h) on `device`: updates alpha, mean and count in
// place (all W x H; std::invalid_argument otherwise).
void still_alpha_mean(const kernels::matting::StillAlphaMean& k, Device device);

// alpha = 1 where trimap is 255, else 0, on `device` (same size).
void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha, Device device);

// out = own with 128 where own is known but one of others[0..count-1] (count 0..2) is unknown:
// the union of the unknown bands, known labels kept outside it (BandUnion, matting_impl.h), on
// `device`. All the same size (std::invalid_argument otherwise).
void band_union(ImageView<const std::uint8_t> own, const ImageView<const std::uint8_t>* others, int count,
                ImageView<std::uint8_t> out, Device device);

// Fills params.mk with exp(-d2 / (2 sigma^2)) for d2 = 0..kMkTable-1.
void fill_mk_table(kernels::matting::SolveParams& params, double sigma);

namespace cpu {
void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out);
void colour_denoise(const kernels::matting::ColourDenoise& k);
void still_alpha_mean(const kernels::matting::StillAlphaMean& k);
void band_union(const kernels::matting::BandUnion& k);
void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha);
void solve_blocks(const BlockPlan& plan, const kernels::matting::Frames& frames,
                  const kernels::matting::SolveParams& params, ImageView<float> alpha,
                  std::vector<double>& x, BlockSolveStats& stats, SolveWorkspace& ws);
void solve_blocks(const BlockPlan& plan, const kernels::matting::Frames& frames,
                  const kernels::matting::SolveParams& params, ImageView<float> alpha,
                  std::vector<double>& x, BlockSolveStats& stats);  // with a fresh workspace
}
namespace cuda {
void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out);
void colour_denoise(const kernels::matting::ColourDenoise& k);
void still_alpha_mean(const kernels::matting::StillAlphaMean& k);
void band_union(const kernels::matting::BandUnion& k);
void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha);
void solve_blocks(const BlockPlan& plan, const kernels::matting::Frames& frames,
                  const kernels::matting::SolveParams& params, ImageView<float> alpha,
                  BlockMattingSolver::CudaWorkspace& ws, BlockSolveStats& stats, const CudaCgLaunch& launch);
BlockMattingSolver::CudaWorkspace* make_workspace();
void destroy_workspace(BlockMattingSolver::CudaWorkspace* ws);
std::vector<double> workspace_solution(const BlockMattingSolver::CudaWorkspace& ws);
}  // namespace cuda

}  // namespace t3d
