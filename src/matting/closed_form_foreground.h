#pragma once
// Foreground and background colours given alpha (Levin, Lischinski & Weiss 2008, sec. 7):
//   min sum_i |alpha_i F_i + (1 - alpha_i) B_i - I_i|^2
//       + sum_{i~j} w_ij (|F_i - F_j|^2 + |B_i - B_j|^2),   w_ij = |alpha_i - alpha_j| + s0
// over 4-neighbour pairs, per colour channel; composites then use F (not the observed colour).
// Solved (CPU, Eigen SimplicialLDLT, one factorisation for the three channels) on the pixels
// within `band` px of a mixed pixel (alpha_low < alpha < alpha_high); elsewhere F = B = I.
// s0 (a small constant smoothness) extends F and B smoothly where alpha gives them no data
// (F where alpha = 0), and a 1e-6 pull towards I keeps the system definite.
#include "core/image.h"
#include "core/vec.h"

namespace t3d {

struct ForegroundOptions {
  double smooth_floor = 0.01;  // s0 above [0, 1]
  int band = 3;                // px around mixed pixels solved for [1, 64]
  float alpha_low = 1.0f / 255.0f, alpha_high = 254.0f / 255.0f;
};

struct ForegroundEstimate {
  Image<Vec3f> foreground;  // F in [0, 1]
  Image<Vec3f> background;  // B in [0, 1]
};

// img and alpha on the CPU, same size (std::invalid_argument otherwise).
ForegroundEstimate estimate_foreground(const Image<Rgb8>& img, const Image<float>& alpha,
                                       const ForegroundOptions& opt = {});

}  // namespace t3d
