#pragma once
// Trimap generation kernels (thesis 4.4.2, 4.4.3), written once for both backends; integer only,
// so the backends agree byte for byte. Included by mask_cpu.cpp and mask_cuda.cu.
// Masks are 0 (background) / 255 (foreground); any non-zero value reads as foreground.
// Border policy of the neighbourhood kernels: coordinates are clamped to the image (replicate),
// so the image border itself never creates a boundary or erodes the mask.
#include <cstdint>

#include "core/image_view.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d {
namespace kernels {

T3D_HD inline int clampi(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

T3D_HD inline int mask_at(ImageView<const std::uint8_t> m, int x, int y) {
  return m(clampi(x, 0, m.width - 1), clampi(y, 0, m.height - 1)) != 0 ? 1 : 0;
}

// Depth-mask boundary pixels: the 5x1 mask vector m centred on the pixel, along the horizontal,
// vertical and both diagonal directions, dotted with a kernel; boundary where the result marks it
// in any direction. Two kernels (BoundaryKernel):
//  - Symmetric, the reading: [-1,-1,6,-1,-1], boundary where the product equals `dot`
//    (4). With 0/1 entries it lies in -4..6; 4 = a foreground centre with exactly two
//    background pixels among the four others, any two of them (six patterns, among them
//    [B,B,F,F,F] and [F,F,F,B,B]), and the thesis' second value 8 cannot occur.
//  - Thesis: [1,1,6,-1,-1], boundary where the product is 4 or 8. The thesis (4.4.2) says that
//    4 and 8 "can only be produced by [B,B,F,F,F] and [F,F,F,B,B], respectively", which holds for
//    this kernel alone (the PDF's text lost the sign positions; two minus signs remain): 4 is the
//    first pixel of a foreground run of >= 3 after two background pixels, 8 the last one before two.
//    Isolated or two-pixel foreground runs and one-pixel gaps are no boundary.
//  - Thin (ours, the default): [-1,-1,6,-1,-1] >= `dot` (4): a foreground centre with at least two
//    background pixels among the four others, i.e. Symmetric's six patterns plus foreground runs
//    of one or two pixels along the direction. Both kernels above leave such runs out, so an
//    isolated depth-mask pixel or a 1-2 px line is never near a boundary and the fusion keeps
//    it from the depth mask. Those are the depth mask's speckle at the background's own depth
//    edges (a chair's outline flickers between the chair's and the wall's depth by the sensor's
//    lateral noise): marked as boundary they take the colour mask, which is clean there.
struct MaskBoundary {
  ImageView<const std::uint8_t> mask;
  ImageView<std::uint8_t> boundary;  // 255 boundary, 0 otherwise
  int dot;                           // Symmetric kernel's value
  BoundaryKernel kernel;

  T3D_HD void operator()(int x, int y) const {
    const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    const int c = mask_at(mask, x, y);
    bool b = false;
    for (int i = 0; i < 4 && !b; ++i) {
      const int ux = dirs[i][0], uy = dirs[i][1];
      const int before = mask_at(mask, x - 2 * ux, y - 2 * uy) + mask_at(mask, x - ux, y - uy);
      const int after = mask_at(mask, x + ux, y + uy) + mask_at(mask, x + 2 * ux, y + 2 * uy);
      if (kernel == BoundaryKernel::Thesis) {
        const int v = 6 * c + before - after;
        b = v == 4 || v == 8;
      } else if (kernel == BoundaryKernel::Thin) {
        b = 6 * c - before - after >= dot;
      } else {
        b = 6 * c - before - after == dot;
      }
    }
    boundary(x, y) = b ? 255 : 0;
  }
};

// Combined mask. Adaptive: the colour mask where a depth-boundary pixel lies within the distance
// threshold inside the (2r+1)^2 window, else the depth mask (with the thesis' 7x7 window and
// distance 5, any boundary pixel of the window qualifies: the farthest is sqrt(18) < 5 away).
// Window pixels outside the image are skipped. Extensions of the adaptive rule (ours, each a
// FusionParams flag; all off = the thesis' rule; measured in src/matting/NOTES-foreground.md):
//  - depth_interior: near a boundary, colour OR depth_interior (the depth mask's pixels with
//    measured depth, MeasuredMask, eroded by TrimapGenerator with the 3x3 cross). The depth edge
//    is unreliable by 1-2 px (lateral noise, colour/depth misregistration), and hole-filled depth
//    next to an occluder can carry its depth several px into the background, which is why the
//    thesis takes colour there; a measured pixel deeper inside the depth mask is foreground even
//    where the clothing matches the wall's colour.
//  - color_rescue: away from a boundary, depth OR (colour AND ahead), ahead = measured depth in
//    front of the background model's (DepthAheadMask): a hand on the wall, whose depth the depth
//    mask cannot separate from the wall's, is kept by its colour, while colour-only foreground
//    with the background's own depth (cast shadows, lighting) stays background.
//  - camouflage (p.camo_contrast > 0): near a boundary, also the depth mask where colour cannot
//    place the edge: the pixels of `camo_interior` (measured depth well inside the depth mask,
//    eroded by TrimapGenerator) within camo_radius differ from the background model by less than
//    camo_contrast levels on average (`deviation`, max over channels of |I - mu|). There the
//    person's colour is the wall's (actor-2's clothing), the colour mask misses the person's rim,
//    and the depth mask's edge is the better guess; where the person's colour stands out, the
//    colour mask keeps deciding (it places the edge to the pixel, the depth edge only to 1-2 px).
//    Integer sums: byte-exact on both backends.
//  - noise_depth: near a boundary, a colour-foreground pixel whose depth is a noise fill (stage 2's
//    NMD class noise: the silhouette's grazing-angle rim and dropouts) takes the depth mask, i.e.
//    the joint-bilateral fill's choice between the person's and the background's depth, which
//    weighs the valid neighbours by colour similarity. The colour mask is biased outwards there:
//    a blended rim pixel deviates from the background well below alpha 0.5. `seed` gets the mask
//    without this rule, and the trimap is built from it: the rule decides the binary mask, not
//    the trimap (the pixels it takes lie in the seed's unknown band almost always).
//  - hole rule (p.hole_min_votes > 0): a pixel whose depth was missing in at least hole_min_votes
//    learning frames (DepthHoleVotes: a hole of the background itself) and is a noise fill now
//    takes the colour mask, near a boundary or not, in the mask and the seed. The fill there is the
//    joint bilateral's extrapolation of the nearest valid depth across the hole, an occluder's as
//    soon as one stands beside it, so the depth mask would grow the occluder over the whole hole
//    (composite-gt01: a 60x67 px hole of the real background at the image border); the colour
//    mask is the only measurement there. Noise fills only: shadow fills take the background's
//    depth, and measured depth (an occluder in front of the hole) keeps the usual rule.
struct FuseMasks {
  ImageView<const std::uint8_t> color, depth, boundary;
  ImageView<const std::uint8_t> nmd_class;       // read with p.noise_depth
  ImageView<const std::uint8_t> depth_interior;  // read with p.depth_interior
  ImageView<const std::uint8_t> ahead;           // read with p.color_rescue
  ImageView<const std::uint8_t> deviation, camo_interior;  // read with p.camo_contrast > 0
  ImageView<const std::uint8_t> hole_votes;      // read with p.hole_min_votes > 0
  ImageView<std::uint8_t> out;
  ImageView<std::uint8_t> seed;                  // written with p.noise_depth
  FusionParams p;

  // Mean deviation of the camouflage-interior pixels of the window below p.camo_contrast.
  T3D_HD bool camouflaged(int x, int y) const {
    const int r = p.camo_radius;
    int count = 0, sum = 0;
    for (int yy = y - r; yy <= y + r; ++yy) {
      if (yy < 0 || yy >= camo_interior.height) continue;
      for (int xx = x - r; xx <= x + r; ++xx) {
        if (xx < 0 || xx >= camo_interior.width || camo_interior(xx, yy) == 0) continue;
        ++count;
        sum += deviation(xx, yy);
      }
    }
    return count > 0 && sum < p.camo_contrast * count;
  }

  T3D_HD void operator()(int x, int y) const {
    const bool c = color(x, y) != 0, d = depth(x, y) != 0;
    bool v;
    if (p.mode == Fusion::Intersection) {
      v = c && d;
    } else if (p.mode == Fusion::Union) {
      v = c || d;
    } else {
      bool near = false;
      const int r = p.window_radius;
      for (int dy = -r; dy <= r && !near; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= boundary.height) continue;
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= boundary.width) continue;
          if (boundary(xx, yy) != 0 && dx * dx + dy * dy < p.distance_sq) {
            near = true;
            break;
          }
        }
      }
      bool v_seed;
      if (near) {
        const bool other = (p.depth_interior && depth_interior(x, y) != 0) ||
                           (p.camo_contrast > 0 && d && camouflaged(x, y));
        v = (c && !(p.noise_depth && !d && nmd_class(x, y) == kClassNoise)) || other;
        v_seed = c || other;
      } else {
        v = v_seed = d || (p.color_rescue && c && ahead(x, y) != 0);
      }
      if (p.hole_min_votes > 0 && hole_votes(x, y) >= p.hole_min_votes && nmd_class(x, y) == kClassNoise)
        v = v_seed = c;
      if (p.noise_depth) seed(x, y) = v_seed ? 255 : 0;
    }
    out(x, y) = v ? 255 : 0;
  }
};

// The mask's pixels whose depth was measured (nmd class valid): 255, else 0.
struct MeasuredMask {
  ImageView<const std::uint8_t> mask, nmd_class;
  ImageView<std::uint8_t> out;

  T3D_HD void operator()(int x, int y) const {
    out(x, y) = mask(x, y) != 0 && nmd_class(x, y) == kClassValid ? 255 : 0;
  }
};

// One erosion (dilate = false) or dilation step with the diamond |dx| + |dy| <= radius
// (radius 2: the 5x5 diamond), clamped borders. A dilation is decided by the first foreground
// pixel of the diamond, an erosion by the first background one, so the scan stops there; pixels
// whose diamond lies inside the image skip the clamps. (The same result as testing every pixel;
// the CPU spent ~30 % of a trimap frame here before.)
struct MorphDiamond {
  ImageView<const std::uint8_t> in;
  ImageView<std::uint8_t> out;
  int radius;
  bool dilate;

  T3D_HD void operator()(int x, int y) const {
    const bool inside = x >= radius && y >= radius && x + radius < in.width && y + radius < in.height;
    bool decided = false;  // a pixel of the diamond is foreground (dilation) / background (erosion)
    for (int dy = -radius; dy <= radius && !decided; ++dy) {
      const int ady = dy < 0 ? -dy : dy;
      const std::uint8_t* row = in.row(inside ? y + dy : clampi(y + dy, 0, in.height - 1));
      for (int dx = -(radius - ady); dx <= radius - ady; ++dx) {
        const int xx = inside ? x + dx : clampi(x + dx, 0, in.width - 1);
        if ((row[xx] != 0) == dilate) {
          decided = true;
          break;
        }
      }
    }
    out(x, y) = decided == dilate ? 255 : 0;
  }
};

// Trimap from the eroded and dilated masks: 255 foreground (in both), 0 background (in neither),
// 128 unknown.
struct TrimapFromMorph {
  ImageView<const std::uint8_t> eroded, dilated;
  ImageView<std::uint8_t> trimap;

  T3D_HD void operator()(int x, int y) const {
    const bool e = eroded(x, y) != 0, d = dilated(x, y) != 0;
    trimap(x, y) = (e && d) ? 255 : (!e && !d ? 0 : 128);
  }
};

// Detail band (ours; DetailBandParams): a known-background pixel of the trimap becomes unknown
// when it lies on a thin structure that differs from the background model and is close to the
// unknown band. Thin: in one of the four directions u, its colour deviation (ColorDeviation)
// exceeds that of both pixels 2 px away, at x - 2u and x + 2u, by more than p.contrast levels,
// i.e. a line at most 3 px wide (hair strands, whose tips neither mask detects: their depth is
// the wall's and the colour shadow test takes a dark strand over a light wall for a shadow).
// Cast shadows, dimming and lighting change the deviation smoothly, so their inside never
// qualifies, and their rim is a step, not a line. Close: an unknown pixel of the input trimap lies
// within the diamond |dx| + |dy| <= p.margin. With p.gaps, a known-foreground pixel becomes
// unknown where `gaps` (TrimapGapLines, grown by TrimapGenerator) is set. Reads `in`, writes `out`
// (no chaining through new unknowns, so the result does not depend on the order of the pixels).
// Clamped borders.
struct TrimapDetailBand {
  ImageView<const std::uint8_t> in, deviation;
  ImageView<const std::uint8_t> gaps;  // read with p.gaps
  ImageView<std::uint8_t> out;
  DetailBandParams p;

  T3D_HD int dev_at(int x, int y) const {
    return deviation(clampi(x, 0, deviation.width - 1), clampi(y, 0, deviation.height - 1));
  }

  T3D_HD void operator()(int x, int y) const {
    const std::uint8_t t = in(x, y);
    out(x, y) = t;
    if (t == 255 && p.gaps && gaps(x, y) != 0) out(x, y) = 128;
    if (t != 0) return;
    const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
    const int v = dev_at(x, y);
    bool thin = false;
    for (int i = 0; i < 4 && !thin; ++i) {
      const int ux = 2 * dirs[i][0], uy = 2 * dirs[i][1];
      const int a = dev_at(x - ux, y - uy), b = dev_at(x + ux, y + uy);
      thin = v - (a > b ? a : b) > p.contrast;
    }
    if (!thin) return;
    const int r = p.margin;
    for (int dy = -r; dy <= r; ++dy) {
      const int yy = y + dy;
      if (yy < 0 || yy >= in.height) continue;
      const int ady = dy < 0 ? -dy : dy;
      for (int dx = -(r - ady); dx <= r - ady; ++dx) {
        const int xx = x + dx;
        if (xx < 0 || xx >= in.width) continue;
        if (in(xx, yy) == 128) {
          out(x, y) = 128;
          return;
        }
      }
    }
  }
};

// Gap lines (ours, for TrimapDetailBand): 255 where a known-foreground pixel of the trimap
// deviates from the colour background model by more than gap_contrast levels less than both
// pixels k px away along one of the four directions, for some k in 2..reach: a line at most
// 2 reach - 1 px wide (15 with the default reach 8)
// that looks more like the background than the person on either side, i.e. background seen
// through a gap between the limbs or the legs, which both masks fill (the depth sensor does not
// resolve it, and the fusion takes the depth mask away from a depth boundary). Else 0. Clamped
// borders.
struct TrimapGapLines {
  ImageView<const std::uint8_t> in, deviation;
  ImageView<std::uint8_t> out;
  int gap_contrast, reach;

  T3D_HD int dev_at(int x, int y) const {
    return deviation(clampi(x, 0, deviation.width - 1), clampi(y, 0, deviation.height - 1));
  }

  T3D_HD void operator()(int x, int y) const {
    bool gap = false;
    if (in(x, y) == 255) {
      const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
      const int v = dev_at(x, y);
      // min(a, b) - v > contrast, with b read only where a passes (most pixels fail on a).
      for (int k = 2; k <= reach && !gap; ++k)
        for (int i = 0; i < 4 && !gap; ++i) {
          const int ux = k * dirs[i][0], uy = k * dirs[i][1];
          gap = dev_at(x - ux, y - uy) - v > gap_contrast && dev_at(x + ux, y + uy) - v > gap_contrast;
        }
    }
    out(x, y) = gap ? 255 : 0;
  }
};

// One step of the adaptive fusion's silhouette refinement (ours; TrimapOptions::silhouette_*,
// measured in src/matting/NOTES-foreground.md, "Silhouette refinement"). The masks' errors at
// alpha 0 or 1 are few; most lie in the 1-2 px of the silhouette, where the colour mask's test
// (2.5 sigma of a Gaussian whose sigma is at least 15 levels) misses blended pixels of alpha
// 0.5-1 and keeps some that look exactly like the background. At the mask's edge a weaker test
// decides instead:
//  - grow: a background pixel with a 4-neighbour in the mask joins it where the colour is
//    chromatic foreground (`evidence` = ChromaForeground): off the line through the background's
//    mean, which a cast shadow or a lighting change does not leave;
//  - shrink (grow false): a foreground pixel with a 4-neighbour outside the mask leaves it where
//    its colour deviation (`evidence` = ColorDeviation, max over channels) is below max_deviation.
// Clamped neighbours (the image border is no edge). Integer only.
struct SilhouetteStep {
  ImageView<const std::uint8_t> in, evidence;
  ImageView<std::uint8_t> out;
  bool grow;
  int max_deviation;

  T3D_HD void operator()(int x, int y) const {
    const int c = mask_at(in, x, y);
    const int n = mask_at(in, x - 1, y) + mask_at(in, x + 1, y) + mask_at(in, x, y - 1) + mask_at(in, x, y + 1);
    int v = c;
    if (grow) {
      if (c == 0 && n > 0 && evidence(x, y) != 0) v = 1;
    } else if (c == 1 && n < 4 && evidence(x, y) < max_deviation) {
      v = 0;
    }
    out(x, y) = v ? 255 : 0;
  }
};

}  // namespace kernels
}  // namespace t3d
