#pragma once
// The CPU block solver's per-frame vectors, kept between frames by BlockMattingSolver (as the
// CUDA backend keeps its device buffers): windows, records, constraints, the block CG's vectors
// and the image system's matrix. A 640x480 actor-1 frame fills ~160 MB of them; allocated
// afresh each frame, every page of that is faulted in again (measured on actor-1 frames: ~24k
// faults per frame). Only capacity carries over: solve_blocks rewrites every element it reads.
#include <vector>

#include "kernels/matting/image_cg_cpu.h"
#include "kernels/matting/matting_impl.h"

namespace t3d::cpu {

struct SolveWorkspace {
  std::vector<int> idx, slot, knn_pixels, cslot, rep, sp_slot, kn_slot, act;
  std::vector<double> prior, coef, d, b, r, z, p, ap, dinv;
  std::vector<kernels::matting::KnnHits> hits;
  std::vector<char> dense, on;
  ImageCgBuffers image;  // the image system's assembly and CG
  ActiveCsr csr;
};

}  // namespace t3d::cpu
