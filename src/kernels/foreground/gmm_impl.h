#pragma once
// Per-pixel adaptive Gaussian mixture background model (KaewTraKulPong & Bowden 2001, thesis
// 4.2.1 and 4.4.1), written once for both backends. Included by gmm_cpu.cpp and gmm_cuda.cu.
//
// Update rules (those of OpenCV bgsegm's BackgroundSubtractorMOG, an implementation of the same
// paper, so the two agree on colour with equal parameters):
//  - Gaussians are kept sorted by sort_key = w / sqrt(sum var); the first one that matches
//    (|x - mu|^2 < var_threshold * sum var) is updated with the frame's learning rate a:
//    w += a (1 - w), mu += a (x - mu), var_c = max(var_c + a ((x_c - mu_c)^2 - var_c), min_var),
//    and bubbled up to keep the order; the other weights change only by renormalisation.
//  - No match: the last (weakest) Gaussian, or the first unused slot, is replaced by one at x
//    with init_weight and init_var.
//  - Weights are renormalised to sum 1; the Gaussians before the one whose cumulative weight
//    first exceeds background_ratio are "background"; a pixel is foreground when the Gaussian
//    it fell into is not among them.
//  - learning_rate 0: classify only (unmatched -> foreground), the model is left unchanged.
//  - Ours, selective update (not in KB's paper nor in OpenCV's MOG): where the optional hold mask
//    is nonzero, the frame's rate is held_learning_rate instead (0 by default: classify only).
//    Without it a person who stands still for ~90 frames (1/300 rate, T = 0.7) becomes
//    background; see src/matting/NOTES-foreground.md, "Selective update".
// Loop range: every pixel of the frame; no neighbours, so no border policy.
#include <cstdint>

#include "core/image_view.h"
#include "core/vec.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d {
namespace kernels {

template <class G>
T3D_HD inline void swap_gauss(G& a, G& b) {
  G t = a;
  a = b;
  b = t;
}

// Renormalises the weights (and sort keys) of K Gaussians summing to wsum and returns the
// number of background Gaussians (index of the first foreground one).
template <class G>
T3D_HD inline int renormalise(G* g, int K, float wsum, float T) {
  const float scale = 1.f / wsum;
  float cum = 0.f;
  int n_bg = -1;
  for (int k = 0; k < K; ++k) {
    g[k].weight *= scale;
    g[k].sort_key *= scale;
    cum += g[k].weight;
    if (cum > T && n_bg < 0) n_bg = k + 1;
  }
  return n_bg;
}

// Channel access of the two Gaussian types, so that one update serves both mixtures.
T3D_HD inline float* means(GaussRgb& g) { return g.mean; }
T3D_HD inline float* vars(GaussRgb& g) { return g.var; }
T3D_HD inline float* means(Gauss1& g) { return &g.mean; }
T3D_HD inline float* vars(Gauss1& g) { return &g.var; }

constexpr float kGmmWeightEps = 1.1920929e-07f;  // FLT_EPSILON: weights below it are unused slots

// Squared distance of x to Gaussian g and whether it matches (d2 < var_threshold * sum var);
// diff receives x - mean per channel.
template <int C, class G>
T3D_HD inline bool gauss_match(G& g, const float* x, float var_threshold, float* diff) {
  float d2 = 0.f, vsum = 0.f;
  for (int ch = 0; ch < C; ++ch) {
    diff[ch] = x[ch] - means(g)[ch];
    d2 += diff[ch] * diff[ch];
    vsum += vars(g)[ch];
  }
  return d2 < var_threshold * vsum;
}

// One pixel's mixture of K Gaussians of C channels (the rules at the top of this file): updates
// the model with x (or only classifies when learning_rate is 0) and returns the mask value,
// 255 foreground, 0 background.
template <int C, class G>
T3D_HD inline std::uint8_t gmm_pixel(G* g, const float* x, const GmmParams& p) {
  const int K = p.nmixtures;
  const float a = p.learning_rate;
  float diff[C];
  if (!(a > 0.f)) {  // classification only: unmatched -> foreground
    int hit = -1;
    for (int k = 0; k < K && g[k].weight >= kGmmWeightEps; ++k)
      if (gauss_match<C>(g[k], x, p.var_threshold, diff)) {
        hit = k;
        break;
      }
    int n_bg = -1;
    float cum = 0.f;
    for (int k = 0; k < K && hit >= 0; ++k) {
      cum += g[k].weight;
      if (cum > p.background_ratio) {
        n_bg = k + 1;
        break;
      }
    }
    return (hit < 0 || hit >= n_bg) ? 255 : 0;
  }
  float wsum = 0.f;
  int hit = -1, k = 0;
  for (; k < K; ++k) {
    const float w = g[k].weight;
    wsum += w;
    if (w < kGmmWeightEps) break;  // unused slots follow
    if (gauss_match<C>(g[k], x, p.var_threshold, diff)) {
      wsum -= w;
      g[k].weight = w + a * (1.f - w);
      wsum += g[k].weight;  // positions after k are untouched by the bubbling below
      float nv = 0.f;
      for (int ch = 0; ch < C; ++ch) {
        means(g[k])[ch] = means(g[k])[ch] + a * diff[ch];
        float v = vars(g[k])[ch] + a * (diff[ch] * diff[ch] - vars(g[k])[ch]);
        v = v > p.min_var ? v : p.min_var;
        vars(g[k])[ch] = v;
        nv += v;
      }
      g[k].sort_key = w / sqrt_f(nv);  // the key uses the weight before the update (as MOG)
      int j = k;
      while (j > 0 && g[j - 1].sort_key < g[j].sort_key) {
        swap_gauss(g[j - 1], g[j]);
        --j;
      }
      hit = j;
      break;
    }
  }
  if (hit < 0) {  // replace the weakest Gaussian (or the first unused slot) by one at x
    k = k < K - 1 ? k : K - 1;
    hit = k;
    wsum += p.init_weight - g[k].weight;
    g[k].weight = p.init_weight;
    for (int ch = 0; ch < C; ++ch) {
      means(g[k])[ch] = x[ch];
      vars(g[k])[ch] = p.init_var;
    }
    g[k].sort_key = p.init_sort_key;
  } else {
    for (++k; k < K; ++k) wsum += g[k].weight;
  }
  const int n_bg = renormalise(g, K, wsum, p.background_ratio);
  return hit >= n_bg ? 255 : 0;
}

// The parameters of pixel (x, y): p, or p at its held rate where hold (if given) is nonzero.
T3D_HD inline GmmParams params_at(const GmmParams& p, ImageView<const std::uint8_t> hold, int x, int y) {
  GmmParams q = p;
  if (!hold.empty() && hold(x, y) != 0) q.learning_rate = p.held_learning_rate;
  return q;
}

// Colour mixture: model holds K Gaussians per pixel at (x*K .. x*K+K-1, y).
struct GmmRgbUpdate {
  ImageView<const Rgb8> color;
  ImageView<GaussRgb> model;
  ImageView<std::uint8_t> mask;  // 255 foreground, 0 background
  GmmParams p;
  ImageView<const std::uint8_t> hold;  // optional (empty: every pixel at p.learning_rate)

  T3D_HD void operator()(int x, int y) const {
    const Rgb8 c = color(x, y);
    const float px[3] = {float(c.r), float(c.g), float(c.b)};
    mask(x, y) = gmm_pixel<3>(model.row(y) + x * p.nmixtures, px, params_at(p, hold, x, y));
  }
};

// Depth mixture on disparity (sub-pixel units), whose noise is roughly uniform over the range.
// Pixels without depth (raw 0) are background in the mask and leave the model unchanged.
struct GmmDepthUpdate {
  ImageView<const std::uint16_t> depth;
  ImageView<Gauss1> model;
  ImageView<std::uint8_t> mask;
  GmmParams p;
  DepthToDisparity to_disp;
  ImageView<const std::uint8_t> hold;  // optional, as in GmmRgbUpdate

  T3D_HD void operator()(int x, int y) const {
    const std::uint16_t raw = depth(x, y);
    if (raw == 0) {
      mask(x, y) = 0;
      return;
    }
    const float v[1] = {to_disp(raw)};
    mask(x, y) = gmm_pixel<1>(model.row(y) + x * p.nmixtures, v, params_at(p, hold, x, y));
  }
};

// Horprasert et al.'s (1999) decomposition of a colour I against a background mean mu: the
// brightness ratio b = I.mu / |mu|^2 and e2 = |I - b mu|^2, the squared distance from the line
// through mu (unnormalised; e2 / (b^2 |mu|^2) is the squared relative colour distortion). Callers
// check mu2 before they use b. Shared by the colour shadow test and the clean-plate likeness.
struct Shading {
  float mu2, b, e2;
};
T3D_HD inline Shading shading(const Rgb8& c, const float mu[3]) {
  const float I[3] = {float(c.r), float(c.g), float(c.b)};
  Shading s{0.f, 0.f, 0.f};
  float im = 0.f;
  for (int ch = 0; ch < 3; ++ch) {
    im += I[ch] * mu[ch];
    s.mu2 += mu[ch] * mu[ch];
  }
  if (!(s.mu2 > 0.f)) return s;
  s.b = im / s.mu2;
  for (int ch = 0; ch < 3; ++ch) {
    const float d = I[ch] - s.b * mu[ch];
    s.e2 += d * d;
  }
  return s;
}

// Colour mask pixels that are cast shadows on the background (see ColorShadowParams) become
// background. Runs after GmmRgbUpdate on the updated model; Gaussian 0, the top-ranked one, is
// the background's most probable mode (it is always among the background Gaussians). Only +, -,
// * and one division per pixel: exact CPU/CUDA parity. Loop range: every pixel; no neighbours.
struct ColorShadowSuppress {
  ImageView<const Rgb8> color;
  ImageView<const GaussRgb> model;
  ImageView<std::uint8_t> mask;
  ImageView<const std::uint8_t> depth_mask;  // used when p.depth_gate (0 = background)
  ImageView<const std::uint8_t> nmd_class;   // used when p.depth_gate (NmdClass)
  ColorShadowParams p;

  T3D_HD void operator()(int x, int y) const {
    if (mask(x, y) == 0) return;
    if (p.depth_gate) {
      if (depth_mask(x, y) != 0) return;
      const std::uint8_t c = nmd_class(x, y);
      if (c != kClassValid && c != kClassShadow) return;
    }
    const GaussRgb& g = model.row(y)[x * p.nmixtures];
    if (!(g.weight > 0.f)) return;
    const Shading sh = shading(color(x, y), g.mean);
    if (!(sh.mu2 >= p.min_mu2)) return;
    if (!(sh.b >= p.beta_lo && sh.b <= p.beta_hi)) return;
    if (sh.e2 <= p.chroma2 * (sh.b * sh.b) * sh.mu2) mask(x, y) = 0;
  }
};

// Colour deviation from the background (ours, for the trimap's detail band, DetailBandParams):
// the largest per-channel |I - mu| in 8-bit levels (truncated, at most 255) against the mean mu of
// the top-ranked Gaussian, after GmmRgbUpdate; 0 where that Gaussian has no weight yet. Only
// -, a sign flip and a conversion: exact CPU/CUDA parity. Loop range: every pixel; no neighbours.
struct ColorDeviation {
  ImageView<const Rgb8> color;
  ImageView<const GaussRgb> model;
  ImageView<std::uint8_t> deviation;
  int nmixtures;

  T3D_HD void operator()(int x, int y) const {
    const GaussRgb& g = model.row(y)[x * nmixtures];
    float m = 0.f;
    if (g.weight > 0.f) {
      const Rgb8 c = color(x, y);
      const float I[3] = {float(c.r), float(c.g), float(c.b)};
      for (int ch = 0; ch < 3; ++ch) {
        const float d = I[ch] - g.mean[ch];
        const float ad = d < 0.f ? -d : d;
        m = ad > m ? ad : m;
      }
    }
    deviation(x, y) = std::uint8_t(m >= 255.f ? 255 : int(m));
  }
};

// Depth ahead of the background (DepthAheadParams): 255 where the pixel's depth is measured
// (nmd class valid) and its disparity exceeds the top-ranked Gaussian's mean by min_steps, else
// 0. Runs after GmmDepthUpdate on the updated model. One division and one subtraction, as in
// GmmDepthUpdate: exact CPU/CUDA parity. Loop range: every pixel; no neighbours.
struct DepthAheadMask {
  ImageView<const std::uint16_t> depth;
  ImageView<const Gauss1> model;
  ImageView<const std::uint8_t> nmd_class;
  ImageView<std::uint8_t> ahead;
  DepthAheadParams p;
  DepthToDisparity to_disp;

  T3D_HD void operator()(int x, int y) const {
    const std::uint16_t raw = depth(x, y);
    const Gauss1& g = model.row(y)[x * p.nmixtures];
    bool a = false;
    if (raw != 0 && nmd_class(x, y) == kClassValid && g.weight > 0.f)
      a = to_disp(raw) - g.mean >= p.min_steps;
    ahead(x, y) = a ? 255 : 0;
  }
};

// Clean-plate likeness (ours; PlateParams): 255 (1 - cd^2 / cd2_max), truncated, where the
// colour I is the top Gaussian's mean mu scaled by a brightness ratio s = I.mu / |mu|^2 in
// [s_lo, s_hi] (the background as learnt, or in a cast shadow) with squared relative colour
// distortion cd^2 = |I - s mu|^2 / (s^2 |mu|^2) < cd2_max, else 0; also 0 where `ahead` (the
// depth-ahead mask, optional) says measured depth is in front of the background. An
// Epanechnikov weight rather than a Gaussian: only +, -, *, / (exact CPU/CUDA parity). Loop
// range: every pixel; no neighbours.
struct PlateLikeness {
  ImageView<const Rgb8> color;
  ImageView<const GaussRgb> model;
  ImageView<const std::uint8_t> ahead;  // null data: no gate
  ImageView<std::uint8_t> likeness;
  PlateParams p;

  T3D_HD void operator()(int x, int y) const {
    const GaussRgb& g = model.row(y)[x * p.nmixtures];
    int v = 0;
    if (g.weight > 0.f && (ahead.data == nullptr || ahead(x, y) == 0)) {
      const Shading sh = shading(color(x, y), g.mean);
      if (sh.mu2 >= p.min_mu2 && sh.b >= p.s_lo && sh.b <= p.s_hi) {
        const float cd2 = sh.e2 / (sh.b * sh.b * sh.mu2);
        if (cd2 < p.cd2_max) v = int(255.f * (1.f - cd2 / p.cd2_max));
      }
    }
    likeness(x, y) = std::uint8_t(v);
  }
};

// Chromatic foreground (ours; ChromaParams): 255 where the colour I lies farther from the line
// through the top Gaussian's mean mu than p.min_e2 (levels^2) and, relative to the shaded
// background b mu, than p.min_rel2, else 0 (also where that Gaussian has no weight or mu is too
// dark). A cast shadow or a lighting change scales the background along that line, so it stays
// 0; a blend with a foreground of another chromaticity leaves the line. Read by the adaptive
// fusion's silhouette refinement (mask_impl.h SilhouetteStep). Only +, -, * (exact CPU/CUDA
// parity). Loop range: every pixel; no neighbours.
struct ChromaForeground {
  ImageView<const Rgb8> color;
  ImageView<const GaussRgb> model;
  ImageView<std::uint8_t> chroma;
  ChromaParams p;

  T3D_HD void operator()(int x, int y) const {
    const GaussRgb& g = model.row(y)[x * p.nmixtures];
    bool c = false;
    if (g.weight > 0.f) {
      const Shading sh = shading(color(x, y), g.mean);
      if (sh.mu2 >= p.min_mu2) c = sh.e2 > p.min_e2 && sh.e2 > p.min_rel2 * (sh.b * sh.b) * sh.mu2;
    }
    chroma(x, y) = c ? 255 : 0;
  }
};

// Background depth holes (ours, for the adaptive fusion's hole rule, FuseMasks): one vote per
// learning frame in which the pixel's depth was missing (nmd class not valid), saturating at
// 255. A pixel missing in most learning frames is a hole of the background itself (a window, a
// black or specular surface, the image border's dropouts). Loop range: every pixel; no neighbours.
struct DepthHoleVotes {
  ImageView<const std::uint8_t> nmd_class;
  ImageView<std::uint8_t> votes;

  T3D_HD void operator()(int x, int y) const {
    if (nmd_class(x, y) != kClassValid && votes(x, y) < 255) votes(x, y) = std::uint8_t(votes(x, y) + 1);
  }
};

}  // namespace kernels
}  // namespace t3d
