#pragma once
// Preprocessing of no-measured-depth (NMD) pixels (thesis 4.3), written once for both backends.
// Included by nmd_cpu.cpp and nmd_cuda.cu.
//
// NmdRuns runs for every pixel of the frame; it does work at valid pixels (copied through) and
// at the first pixel of each NMD run of a scanline, the "object-edge pixel" of Yu et al. (an NMD
// pixel whose left neighbour is valid) or an NMD pixel in column 0 (a run with no left edge,
// always noise). That thread walks the run to its right end, classifies it by comparing its
// length with the theoretical shadow width fb (1/z_left - 1/z_right) (run_class; ours: or with
// the shadow on the background model's depth), and fills it:
//   shadow: trimmed mean (drop min and max) of the N first valid pixels right of the run's last
//           pixel q0, in frames t-1, t and t+1, combined with Gaussian temporal weights
//           (ours: t-1 and t+1 only where they show frame t's surface, same_surface);
//           a shadow on the background: the background model's depth, pixel by pixel;
//   noise:  provisionally the same trimmed mean in frame t (or the left neighbour at the image's
//           right end); NoiseBilateral then replaces it where it has support.
// Every output pixel is written by exactly one thread (runs are disjoint).
#include <cstdint>

#include "core/image_view.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d {
namespace kernels {

// Trimmed mean of the first n valid pixels of row y strictly right of x0 (min and max dropped
// when at least 3 were found; the plain mean of 1 or 2). Returns false when none was found.
T3D_HD inline bool trimmed_mean_right(ImageView<const std::uint16_t> d, int x0, int y, int n,
                                      float& out) {
  std::uint32_t sum = 0, lo = 0xffffffffu, hi = 0;
  int count = 0;
  for (int x = x0 + 1; x < d.width && count < n; ++x) {
    const std::uint32_t v = d(x, y);
    if (v == 0) continue;
    sum += v;
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
    ++count;
  }
  if (count == 0) return false;
  if (count >= 3)
    out = float(sum - lo - hi) / float(count - 2);
  else
    out = float(sum) / float(count);
  return true;
}

T3D_HD inline std::uint16_t round_depth(float v) {
  const float r = v + 0.5f;
  return r >= 65535.f ? std::uint16_t(65535) : std::uint16_t(r);
}

// Whether a neighbouring frame's fill value zn (raw depth) shows frame t's surface (fill value
// zc; has_cur: frame t has one): within temporal_range_steps disparity steps (ours; <= 0: always,
// the thesis' average of all three frames). Where the occluder moved, the pixels right of the run
// in frame t-1 or t+1 can be the occluder itself, whose depth would pull the shadow's towards it.
T3D_HD inline bool same_surface(float zn, float zc, bool has_cur, const ShadowParams& p) {
  if (!has_cur || p.temporal_range_steps <= 0.f) return true;
  const float dd = p.disp_c / zn - p.disp_c / zc;
  return (dd < 0.f ? -dd : dd) <= p.temporal_range_steps;
}

constexpr int kRunNoise = 0, kRunShadow = 1, kRunBackgroundShadow = 2;

// The class of the NMD run [x, end) of row y (x its object-edge pixel, end the first valid
// pixel right of it or the width). Yu et al.'s test: shadow (kRunShadow) when its length is
// within threshold_px of the theoretical width fb (1/z_left - 1/z_right) >= min_width_px. A run
// touching either image border is noise. Else, with a background depth model `bg` (stage 1's
// mixture), the background rule below may give kRunBackgroundShadow.
T3D_HD inline int run_class(ImageView<const std::uint16_t> cur, ImageView<const Gauss1> bg, int x,
                            int end, int y, const ShadowParams& p, float* width_out = nullptr) {
  if (x <= 0 || end >= cur.width) return kRunNoise;
  const int len = end - x;
  // z_left is the occluder's depth, z_right the shadowed background's (Yu et al.). Yu reads
  // them at the run's two neighbours. Near depth edges a sensor's lateral noise and the
  // colour-depth misregistration move pixels by 1-2 px, so a shadow a few px wide is often
  // split by a background pixel (its second part then starts right of a background pixel:
  // z_left = z_right, width 0, "noise"), or ends at a stray occluder pixel. We therefore take
  // the nearest valid depth among the edge_search_px valid-or-not pixels left of the run and
  // the farthest among those right of it; edge_search_px = 0 is Yu's literal rule.
  std::uint16_t rl = cur(x - 1, y), rr = cur(end, y);
  for (int i = x - 2; i >= 0 && i >= x - 1 - p.edge_search_px; --i) {
    const std::uint16_t v = cur(i, y);
    if (v != 0 && v < rl) rl = v;
  }
  for (int i = end + 1; i < cur.width && i <= end + p.edge_search_px; ++i) {
    const std::uint16_t v = cur(i, y);
    if (v > rr) rr = v;
  }
  const float zl = float(rl) / p.depth_scale;
  const float zr = float(rr) / p.depth_scale;
  const float width = p.fb_px_m * (1.f / zl - 1.f / zr);
  if (width_out) *width_out = width;
  const float diff = float(len) - width;
  if (width >= p.min_width_px && (diff < 0.f ? -diff : diff) < p.threshold_px) return kRunShadow;
  // Background rule (ours, p.bg_min_px > 0): where the background seen through a gap between two
  // near surfaces lies wholly in the left one's shadow (the wall between the torso and an arm),
  // the run's right neighbour is the right surface, at about the left one's depth, and Yu's
  // width is ~0 although the shadow on the wall is several px wide. The shadowed surface is the
  // background, whose disparity the depth model knows: a run of at least bg_min_px no longer
  // than fb / z_left - d_bg + 1 px (d_bg: the farthest top-ranked background disparity over
  // the run, in px; +1 px for the edge jitter) is a shadow on the background. Measured in
  // src/matting/NOTES-foreground.md (stage 2); bg_min_px 3 keeps the 1-2 px dropouts at near depth edges.
  if (bg.empty() || p.bg_min_px <= 0 || len < p.bg_min_px) return kRunNoise;
  float d_bg = 0.f;
  bool known = false;
  for (int i = x; i < end; ++i) {
    const Gauss1& g = bg.row(y)[i * p.bg_nmixtures];
    if (g.weight > 0.f && (!known || g.mean < d_bg)) {
      d_bg = g.mean;
      known = true;
    }
  }
  if (!known) return kRunNoise;
  const float px_per_step = p.fb_px_m * p.depth_scale / p.disp_c;
  const float width_bg = p.fb_px_m / zl - d_bg * px_per_step;
  return width_bg >= p.min_width_px && float(len) <= width_bg + 1.f ? kRunBackgroundShadow
                                                                       : kRunNoise;
}

// Vertical consistency (ours, p.vertical_vote): an occlusion shadow is a band along the
// occluder's right edge, so the NMD runs of the rows above and below overlap it and are
// shadows too, while an isolated misclassified run (a 1-2 px shadow split by a stray pixel,
// a short dropout next to a depth step) disagrees with its neighbours. Vote of row yy over the
// columns [x, end): +1 when an NMD run of that row overlapping them is a shadow by run_class
// (Yu's test or the background rule), else -1 when any NMD pixel lies there, 0 when none does
// (or yy is outside the image).
T3D_HD inline int row_vote(ImageView<const std::uint16_t> cur, ImageView<const Gauss1> bg, int x,
                           int end, int yy, const ShadowParams& p) {
  if (yy < 0 || yy >= cur.height) return 0;
  int vote = 0;
  for (int i = x; i < end; ++i) {
    if (cur(i, yy) != 0) continue;
    int s = i;
    while (s > 0 && cur(s - 1, yy) == 0) --s;
    int e = i;
    while (e < cur.width && cur(e, yy) == 0) ++e;
    if (run_class(cur, bg, s, e, yy, p) != kRunNoise) return 1;
    vote = -1;
    i = e;  // the run is decided; continue right of it
  }
  return vote;
}

struct NmdRuns {
  ImageView<const std::uint16_t> prev, cur, next;  // prev/next: empty view when absent
  ImageView<const Gauss1> background;              // stage 1's depth mixture; empty: absent
  ImageView<std::uint16_t> filled;
  ImageView<std::uint8_t> cls;
  ShadowParams p;

  T3D_HD void operator()(int x, int y) const {
    const std::uint16_t d = cur(x, y);
    if (d != 0) {
      filled(x, y) = d;
      cls(x, y) = kClassValid;
      return;
    }
    if (x > 0 && cur(x - 1, y) == 0) return;  // inside a run: its first pixel's thread fills it
    int end = x;                                // first valid pixel right of the run, or width
    while (end < cur.width && cur(end, y) == 0) ++end;
    const int q0 = end - 1;

    float width = 0.f;
    const int own_class = run_class(cur, background, x, end, y, p, &width);
    bool shadow = own_class != kRunNoise;
    const bool own = own_class == kRunShadow;  // the split applies to Yu's shadows
    if (p.vertical_vote && x > 0 && end < cur.width) {
      // Own test +-1 plus the rows above and below (row_vote); a tie keeps the own test.
      const int score = (shadow ? 1 : -1) + row_vote(cur, background, x, end, y - 1, p) +
                        row_vote(cur, background, x, end, y + 1, p);
      shadow = score > 0 || (score == 0 && shadow);
    }

    float value = 0.f;
    if (shadow) {
      float z, zc = 0.f, wsum = 0.f, acc = 0.f;
      const bool has_cur = trimmed_mean_right(cur, q0, y, p.fill_pixels, zc);
      if (has_cur) {
        acc += p.temporal_w[1] * zc;
        wsum += p.temporal_w[1];
      }
      if (!prev.empty() && trimmed_mean_right(prev, q0, y, p.fill_pixels, z) && same_surface(z, zc, has_cur, p)) {
        acc += p.temporal_w[0] * z;
        wsum += p.temporal_w[0];
      }
      if (!next.empty() && trimmed_mean_right(next, q0, y, p.fill_pixels, z) && same_surface(z, zc, has_cur, p)) {
        acc += p.temporal_w[2] * z;
        wsum += p.temporal_w[2];
      }
      value = wsum > 0.f ? acc / wsum : 0.f;
    } else {
      float z;
      if (trimmed_mean_right(cur, q0, y, p.fill_pixels, z))
        value = z;
      else if (x > 0)
        value = float(cur(x - 1, y));
    }
    const std::uint16_t out = round_depth(value);
    const std::uint8_t c = shadow ? kClassShadow : kClassNoise;
    // Split (ours, p.split_margin_px >= 0): the occluder's own NMD edge pixels (grazing angle,
    // dropouts) join the shadow on its left, so of a run that passed its own test only the
    // rightmost round(width + margin) pixels are shadow; the rest are noise (provisionally the
    // occluder's depth left of the run, then the joint bilateral).
    int first_shadow = x;
    if (shadow && own && p.split_margin_px >= 0) {
      const int keep = int(width + float(p.split_margin_px) + 0.5f);
      if (end - keep > x) first_shadow = end - keep;
    }
    // A shadow on the background (own class, kept by the vote) takes the background's depth
    // pixel by pixel: the surface right of the run is not the one in shadow. Pixels the model
    // has no Gaussian for keep the trimmed mean `out`.
    const bool on_background = shadow && own_class == kRunBackgroundShadow;
    for (int i = x; i < end; ++i) {
      const bool split = i < first_shadow;
      std::uint16_t v = split ? cur(x - 1, y) : out;
      if (on_background) {
        const Gauss1& g = background.row(y)[i * p.bg_nmixtures];
        if (g.weight > 0.f && g.mean > 0.f) v = round_depth(p.disp_c / g.mean);
      }
      filled(i, y) = v;
      cls(i, y) = split ? std::uint8_t(kClassNoise) : c;
    }
  }
};

// Noise pixels: spatio-temporal joint bilateral estimate over the valid pixels of frames t-1, t,
// t+1 in a (2r+1)^2 window: spatial weight from the 3-D distance (dx, dy, dt), range weight from
// the RGB difference to the pixel's own colour (product of per-channel tables). Pixels without
// support keep NmdRuns' provisional value. Border policy: window pixels outside the image are
// skipped.
struct NoiseBilateral {
  ImageView<const std::uint16_t> depth[3];  // raw depth t-1, t, t+1 (empty view when absent)
  ImageView<const Rgb8> color[3];
  ImageView<const std::uint8_t> cls;
  ImageView<std::uint16_t> filled;
  BilateralTables t;

  T3D_HD void operator()(int x, int y) const {
    if (cls(x, y) != kClassNoise) return;
    const Rgb8 c0 = color[1](x, y);
    const int r = t.radius;
    float wsum = 0.f, acc = 0.f;
    for (int f = 0; f < 3; ++f) {
      if (depth[f].empty()) continue;
      for (int dy = -r; dy <= r; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= depth[f].height) continue;
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= depth[f].width) continue;
          const std::uint16_t z = depth[f](xx, yy);
          if (z == 0) continue;
          const Rgb8 c = color[f](xx, yy);
          const int dr = int(c.r) - int(c0.r), dg = int(c.g) - int(c0.g),
                    db = int(c.b) - int(c0.b);
          const float w = t.space[f][dy + kMaxBilateralRadius][dx + kMaxBilateralRadius] *
                          t.range[dr < 0 ? -dr : dr] * t.range[dg < 0 ? -dg : dg] *
                          t.range[db < 0 ? -db : db];
          wsum += w;
          acc += w * float(z);
        }
      }
    }
    if (wsum > 0.f) filled(x, y) = round_depth(acc / wsum);
  }
};

}  // namespace kernels
}  // namespace t3d
