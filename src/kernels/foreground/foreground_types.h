#pragma once
// Plain parameter and state types shared by the foreground kernels on both backends.
// Everything that needs exp() is tabulated on the host (see the *Tables structs) so the CPU and
// CUDA backends compute the same float operations in the same order.
#include <cstdint>

#include "core/hostdevice.h"

namespace t3d {

// One Gaussian of a per-pixel colour mixture (KaewTraKulPong & Bowden 2001): per-channel
// variances, ranked by sort_key = weight / sqrt(sum of variances).
struct GaussRgb {
  float sort_key, weight;
  float mean[3];
  float var[3];
};
// One Gaussian of a per-pixel 1-D (depth, in disparity units) mixture.
struct Gauss1 {
  float sort_key, weight, mean, var;
};

constexpr int kMaxMixtures = 8;

// Parameters of one mixture update; all derived on the host from the stage's options.
struct GmmParams {
  int nmixtures;           // K, 1..kMaxMixtures
  float learning_rate;     // alpha of this frame; 0 = classify only, no update
  float background_ratio;  // T: the top-ranked Gaussians whose weights sum past T are background
  float var_threshold;     // match when d^2 < var_threshold * (sum of variances) (2.5^2)
  float min_var;           // variance floor per channel (noise_sigma^2)
  float init_var;          // variance of a new Gaussian per channel ((2 init_sigma)^2)
  float init_weight;       // weight of a new Gaussian before renormalisation
  float init_sort_key;     // init_weight / sqrt(channels * init_var)
  // Ours (selective update): the learning rate where the hold mask of GmmRgbUpdate /
  // GmmDepthUpdate is nonzero (the previous frame's foreground and unknown band); 0 = classify
  // only there. Unused without a hold mask.
  float held_learning_rate;
};

// Depth -> mixture value: disparity in sub-pixel units, v = c / raw with
// c = fx * baseline * subpixel * depth_scale (raw 0 = no measurement: not modelled).
struct DepthToDisparity {
  float c;
  T3D_HD float operator()(std::uint16_t raw) const { return c / float(raw); }
};

// Cast-shadow test on the colour mask (Horprasert, Harwood, Davis 1999, as used in RGB
// background subtraction): a foreground pixel I is a shadow on the background when, against the
// mean mu of its top-ranked background Gaussian, its brightness ratio b = (I.mu)/(mu.mu) lies in
// [beta_lo, beta_hi] and its colour distortion is small: |I - b mu|^2 <= chroma^2 b^2 |mu|^2.
struct ColorShadowParams {
  int nmixtures;   // K of the colour model
  float beta_lo;   // darkest shadow accepted (0.4)
  float beta_hi;   // a shadow is darker than this (0.95)
  float chroma2;   // chroma^2: squared relative colour distortion (0.1^2)
  float min_mu2;   // |mu|^2 below this: too dark to tell, left foreground
  // Depth gate (ours): with a depth mask and NMD classes given, only pixels where the depth mask
  // says background and the depth is measured (class valid) or shadow-filled (class shadow: the
  // run takes the background's depth right of it) may become background. A cast shadow lies on
  // the wall or floor, whose depth matches the background model; dark clothing in front of the
  // wall has foreground depth and stays foreground.
  bool depth_gate;
};

// Depth "ahead" test (ours, for the adaptive fusion's colour rescue): measured depth at least
// min_steps disparity steps (1/subpixel px; Kinect: 1/8 px) in front of the mean of the depth
// mixture's top-ranked Gaussian, the background's most probable depth. A hand flat on the wall
// is 2-5 cm in front of it (2-4 steps at 2 m), inside the mixture's match band (2.5 sigma with
// the 2-step sigma floor), so the depth mask calls it background; a cast shadow on the wall is
// not in front of it at all.
struct DepthAheadParams {
  int nmixtures;    // K of the depth model
  float min_steps;  // > 0
};

// Clean-plate likeness (ours, PlateLikeness in gmm_impl.h; read by temporal matting's plate
// prior): how well a pixel's colour fits the colour model's top mean mu, lit or shadowed.
struct PlateParams {
  int nmixtures;     // K of the colour model
  float s_lo, s_hi;  // brightness ratio s = I.mu / |mu|^2 accepted (0.05, 1.05)
  float cd2_max;     // squared relative colour distortion at which the likeness reaches 0 (0.08^2)
  float min_mu2;     // |mu|^2 below this: too dark to tell, likeness 0
};

// Chromatic foreground (ours, gmm_impl.h ChromaForeground; read by the adaptive fusion's
// silhouette refinement, mask_impl.h SilhouetteStep): the colour leaves the line through the
// background's top mean by more than an absolute and a relative distance.
struct ChromaParams {
  int nmixtures;  // K of the colour model
  float min_e2;   // |I - b mu|^2 above this, levels^2 (6^2)
  float min_rel2; // and |I - b mu|^2 / (b^2 |mu|^2) above this (0.05^2)
  float min_mu2;  // |mu|^2 below this: too dark to tell, not chromatic
};

// Trimap detail band (ours, mask_impl.h TrimapDetailBand): known-background pixels on thin
// structures that deviate from the colour background model, near the unknown band, become unknown.
struct DetailBandParams {
  int contrast;  // levels: the deviation exceeds both pixels 2 px away along a line by more (6)
  int margin;    // an unknown pixel lies within this L1 distance (6)
  int gaps;      // 1: known-foreground pixels on (grown) gap lines become unknown too
};

// NMD classes written by the preprocessing kernels (nmd_class image).
enum NmdClass : std::uint8_t { kClassValid = 0, kClassShadow = 1, kClassNoise = 2 };

constexpr int kMaxFillPixels = 16;     // N of the shadow trimmed mean
constexpr int kMaxBilateralRadius = 4;  // spatial radius of the noise bilateral (9x9x3 window)
constexpr int kBilateralSide = 2 * kMaxBilateralRadius + 1;

// Shadow detection and shadow filling (thesis 4.3.1, 4.3.2 case 1).
struct ShadowParams {
  float fb_px_m;        // fx * baseline: theoretical shadow width = fb (1/z_left - 1/z_right) px
  float depth_scale;    // raw units per metre
  float threshold_px;   // |run length - theoretical width| < threshold -> shadow (7)
  float min_width_px;   // a shadow needs an occluder: theoretical width >= this
  int fill_pixels;      // N valid pixels right of the run for the trimmed mean (8)
  int edge_search_px;   // z_left / z_right: nearest / farthest valid depth this far beyond the run
  int vertical_vote;    // 1: the rows above and below vote on a run's class (nmd_impl.h), 0: off
  int split_margin_px;  // >= 0: only the rightmost round(width + margin) px are shadow; < 0: off
  float temporal_w[3];  // Gaussian weights of frames t-1, t, t+1 (host table)
  // Ours (> 0): frames t-1/t+1 enter a shadow's average only within this many disparity steps of
  // frame t's value. 0: every frame (the thesis).
  float temporal_range_steps;
  // Disparity in steps = disp_c / raw depth (DepthToDisparity's constant): the temporal range
  // test's units and those of the depth model below.
  float disp_c;
  // Background rule (ours, nmd_impl.h run_class), used where a depth model is given: runs of at
  // least bg_min_px (0: off), the model's bg_nmixtures Gaussians per pixel (top-ranked first).
  int bg_min_px;
  int bg_nmixtures;
};

// Noise filling by a spatio-temporal joint bilateral filter (thesis 4.3.2 case 2). The tables
// travel by value in the kernel's parameter block, which CUDA keeps in constant memory.
struct BilateralTables {
  int radius;                                            // <= kMaxBilateralRadius
  float space[3][kBilateralSide][kBilateralSide];        // exp(-(dx^2+dy^2+dt^2) / 2 s^2)
  float range[256];                                      // exp(-d^2 / 2 r^2) per channel
};

// Depth-mask boundary kernels of the adaptive fusion (mask_impl.h, MaskBoundary, says which is which).
enum class BoundaryKernel : int { Symmetric = 0, Thesis = 1, Thin = 2 };

// Mask fusion modes (thesis 4.4.2 and the ablation of Fig. 4.9).
enum class Fusion : int { Intersection = 0, Union = 1, Adaptive = 2 };

struct FusionParams {
  Fusion mode;
  int boundary_dot;     // depth-mask boundary where dot([-1,-1,6,-1,-1], m) == this (4; Thin: >=)
  int window_radius;    // the nearest boundary is searched in (2r+1)^2 (3 -> 7x7)
  int distance_sq;      // colour mask when (distance to the nearest boundary)^2 < this (5^2)
  // Ours (adaptive only; 0 = the thesis' rule, see mask_impl.h FuseMasks):
  int depth_interior;   // 1: near a depth boundary, colour OR the eroded depth mask
  int color_rescue;     // 1: away from it, depth OR (colour AND depth ahead of the background)
  // > 0: near a depth boundary, also the depth mask where the colour is camouflaged: the mean
  // colour deviation from the background model of the camouflage-interior pixels within
  // camo_radius (Chebyshev) is below camo_contrast levels (0 = off).
  int camo_contrast;
  int camo_radius;      // window (2r+1)^2 of the camouflage test (7 -> 15x15)
  int noise_depth;      // 1: near a depth boundary, colour pixels with noise-filled depth take depth
  // > 0: in the background's own depth holes (hole votes >= this), pixels with noise-filled depth
  // take the colour mask, in the mask and its seed (0 = off).
  int hole_min_votes;
};

}  // namespace t3d
