#pragma once
// The scalar part of the block CG shared by both backends (stopping rule, step lengths), and the
// write-back of a block's alpha, so the CPU loop and the CUDA thread block take the same decisions.
#include "core/hostdevice.h"
#include "core/vec.h"
#include "kernels/matting/matting_impl.h"

namespace t3d::kernels::matting {

struct CgState {
  double rz = 0, rr = 0, limit2 = 0, scale2 = 1;
  int iter = 0;
  T3D_HD void init(double bb, double rz0, double rr0, const SolveParams& p) {
    const double s2 = bb > p.lambda * p.lambda ? bb : p.lambda * p.lambda;
    scale2 = s2;
    limit2 = p.tol * p.tol * s2;
    rz = rz0;
    rr = rr0;
    iter = 0;
  }
  T3D_HD bool running(const SolveParams& p) const { return iter < p.max_iter && rr > limit2; }
  // alpha = rz / p.Ap (0 when the direction has no curvature: stop).
  T3D_HD double step_length(double pap) const { return pap > 0 ? rz / pap : 0.0; }
  // Records the new residual; returns beta.
  T3D_HD double next(double rz_new, double rr_new) {
    const double beta = rz > 0 ? rz_new / rz : 0.0;
    rz = rz_new;
    rr = rr_new;
    ++iter;
    return beta;
  }
  T3D_HD double relative_residual() const { return sqrt_d(rr / scale2); }
  T3D_HD static double sqrt_d(double v) {
#if defined(__CUDA_ARCH__)
    return ::sqrt(v);
#else
    return std::sqrt(v);
#endif
  }
};

// Writes the current frame's alpha (clamped to [0,1]) of the unknown pixels of R; known pixels
// of R get their trimap value.
T3D_HD inline void write_block_pixel(const BlockDesc& b, const Frames& f, const double* x,
                                     ImageView<float> alpha, int k) {
  const int xx = b.rx + k % b.rw, yy = b.ry + k / b.rw;
  const std::uint8_t tri = f.trimap[f.current](xx, yy);
  float a;
  if (is_unknown(tri)) {
    const double v = x[var_index(b, f.current, xx, yy)];
    a = float(v < 0 ? 0.0 : (v > 1 ? 1.0 : v));
  } else {
    a = tri == 255 ? 1.0f : 0.0f;
  }
  alpha(xx, yy) = a;
}

// Alpha of the known pixels from the trimap (255 -> 1, else 0): the start image the solver writes
// the blocks into (pixels of no block keep it).
struct TrimapAlpha {
  ImageView<const std::uint8_t> trimap;
  ImageView<float> alpha;
  T3D_HD void operator()(int x, int y) const { alpha(x, y) = trimap(x, y) == 255 ? 1.0f : 0.0f; }
};

inline void write_block_alpha(const BlockDesc& b, const Frames& f, const double* x,
                              ImageView<float> alpha) {
  for (int k = 0; k < b.rw * b.rh; ++k) write_block_pixel(b, f, x, alpha, k);
}

}  // namespace t3d::kernels::matting
