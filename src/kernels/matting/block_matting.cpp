#include "kernels/matting/block_matting.h"

#include <cmath>
#include <stdexcept>

#include "core/dispatch.h"
#include "core/image.h"
#include "core/memory.h"
#include "kernels/matting/solve_workspace_cpu.h"

namespace t3d {

BlockMattingSolver::BlockMattingSolver() = default;
BlockMattingSolver::~BlockMattingSolver() {
#ifdef TELE3D_WITH_CUDA
  if (cuda_) cuda::destroy_workspace(cuda_);
#endif
}

void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out, Device device) {
  if (in.width != out.width || in.height != out.height)
    throw std::invalid_argument("feature_blur: input and output sizes differ");
  T3D_DISPATCH(device, feature_blur, in, out);
}

void colour_denoise(const kernels::matting::ColourDenoise& k, Device device) {
  require_same_size(k.in, k.out, "colour_denoise");
  require_same_size(k.in, k.count, "colour_denoise");
  if (k.mean.width != 3 * k.in.width || k.mean.height != k.in.height)
    throw std::invalid_argument("colour_denoise: the mean must be 3 W x H");
  T3D_DISPATCH(device, colour_denoise, k);
}

void still_alpha_mean(const kernels::matting::StillAlphaMean& k, Device device) {
  require_same_size(k.alpha, k.colour_count, "still_alpha_mean");
  require_same_size(k.alpha, k.trimap, "still_alpha_mean");
  require_same_size(k.alpha, k.mean, "still_alpha_mean");
  require_same_size(k.alpha, k.count, "still_alpha_mean");
  T3D_DISPATCH(device, still_alpha_mean, k);
}

void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha, Device device) {
  if (trimap.width != alpha.width || trimap.height != alpha.height)
    throw std::invalid_argument("trimap_alpha: trimap and alpha sizes differ");
  T3D_DISPATCH(device, trimap_alpha, trimap, alpha);
}

void band_union(ImageView<const std::uint8_t> own, const ImageView<const std::uint8_t>* others, int count,
                ImageView<std::uint8_t> out, Device device) {
  if (count < 0 || count > 2) throw std::invalid_argument("band_union: 0 to 2 other trimaps");
  kernels::matting::BandUnion k{own, {}, count, out};
  for (int i = 0; i < count; ++i) {
    if (others[i].width != own.width || others[i].height != own.height)
      throw std::invalid_argument("band_union: trimaps of different sizes");
    k.other[i] = others[i];
  }
  if (out.width != own.width || out.height != own.height)
    throw std::invalid_argument("band_union: output of a different size");
  T3D_DISPATCH(device, band_union, k);
}

void fill_mk_table(kernels::matting::SolveParams& params, double sigma) {
  if (!(sigma > 0)) throw std::invalid_argument("matting: kernel sigma must be positive");
  for (int d2 = 0; d2 < kernels::matting::kMkTable; ++d2)
    params.mk[d2] = float(std::exp(-double(d2) / (2.0 * sigma * sigma)));
}

void BlockMattingSolver::solve(const BlockPlan& plan, const kernels::matting::Frames& frames,
                               const kernels::matting::SolveParams& params,
                               ImageView<float> alpha, Device device) {
  if (frames.count < 1 || frames.count > kernels::matting::kMaxFrames || frames.current < 0 ||
      frames.current >= frames.count)
    throw std::invalid_argument("BlockMattingSolver: frames.count must be 1..3");
  for (int t = 0; t < frames.count; ++t)
    if (frames.color[t].width != alpha.width || frames.color[t].height != alpha.height ||
        frames.trimap[t].width != alpha.width || frames.trimap[t].height != alpha.height)
      throw std::invalid_argument("BlockMattingSolver: frame, trimap and alpha sizes differ");
  if (params.knn < 1 || params.knn > kernels::matting::kWin - 1)
    throw std::invalid_argument("BlockMattingSolver: knn must be 1..8");
  if (params.max_iter < 1) throw std::invalid_argument("BlockMattingSolver: max_iter must be >= 1");
  if (params.passes < 1 || params.passes > 2) throw std::invalid_argument("BlockMattingSolver: passes must be 1 or 2");
  if (params.passes == 2) {
    // Pass 1, then pass 2 with the context rings held to pass 1's alpha (a copy: pass 2 rewrites
    // `alpha` while other blocks read their rings).
    kernels::matting::SolveParams first = params;
    first.passes = 1;
    solve(plan, frames, first, alpha, device);
    const BlockSolveStats s1 = stats_;
    Image<float> held(alpha.width, alpha.height, device);
    device_memcpy_2d(held.data(), std::size_t(alpha.width) * sizeof(float), device, alpha.data,
                     std::size_t(alpha.stride) * sizeof(float), device, std::size_t(alpha.width) * sizeof(float),
                     std::size_t(alpha.height));
    kernels::matting::Frames second_frames = frames;
    second_frames.boundary = held.cview();
    solve(plan, second_frames, first, alpha, device);
    synchronize(device);
    stats_.windows_ms += s1.windows_ms;
    stats_.cg_ms += s1.cg_ms;
    return;
  }
  last_device_ = device;
  stats_ = {};
  require_device(device);
  if (device == Device::CPU) {
    if (!cpu_) cpu_ = std::make_unique<cpu::SolveWorkspace>();
    cpu::solve_blocks(plan, frames, params, alpha, host_x_, stats_, *cpu_);
    return;
  }
#ifdef TELE3D_WITH_CUDA
  if (!cuda_) cuda_ = cuda::make_workspace();
  cuda::solve_blocks(plan, frames, params, alpha, *cuda_, stats_, launch_);
#endif
}

void BlockMattingSolver::set_cuda_launch(const CudaCgLaunch& launch) {
  if (launch.threads < 32 || launch.threads > 1024 || launch.threads % 32 != 0)
    throw std::invalid_argument("BlockMattingSolver: CUDA CG threads must be a multiple of 32 in [32, 1024]");
  if (launch.shared_vars < 0 || launch.shared_vars > 7168)
    throw std::invalid_argument("BlockMattingSolver: shared_vars must be in [0, 7168]");
  if (launch.big_blocks < 0 || launch.big_threads < 32 || launch.big_threads > 1024 || launch.big_threads % 32 != 0)
    throw std::invalid_argument("BlockMattingSolver: big_blocks >= 0, big_threads a multiple of 32 in [32, 1024]");
  if (launch.cluster < 0 || launch.cluster > 8)
    throw std::invalid_argument("BlockMattingSolver: cluster must be in [0, 8] thread blocks");
  launch_ = launch;
}

std::vector<double> BlockMattingSolver::last_solution() const {
#ifdef TELE3D_WITH_CUDA
  if (last_device_ == Device::CUDA && cuda_) return cuda::workspace_solution(*cuda_);
#endif
  return host_x_;
}

}  // namespace t3d
