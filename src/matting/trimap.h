#pragma once
// Stage 3 (thesis 4.4.2-4.4.3): fusion of the colour and depth masks (adaptive, or the
// intersection/union of the ablation in Fig. 4.9), then erosion and dilation with a 5x5 diamond
// (two iterations each) and the trimap: 255 foreground, 0 background, 128 unknown; then (ours)
// the detail band, which adds thin structures the band misses: hair-strand tips beyond it and
// background seen through gaps inside it.
#include <cstdint>
#include <string>

#include "core/image.h"
#include "kernels/foreground/foreground_types.h"

namespace t3d::matting {

Fusion fusion_from_string(const std::string& name);  // intersection | union | adaptive
std::string to_string(Fusion f);
BoundaryKernel boundary_kernel_from_string(const std::string& name);  // thin | symmetric | thesis
std::string to_string(BoundaryKernel k);

struct TrimapOptions {
  Fusion fusion = Fusion::Adaptive;  // how the colour and depth masks are combined
  // Depth-mask boundary test (mask_impl.h): Thin (ours) = [-1,-1,6,-1,-1] >= boundary_dot, i.e.
  // the Symmetric (== boundary_dot) plus runs of 1-2 px; Thesis = [1,1,6,-1,-1] in {4, 8}.
  BoundaryKernel boundary_kernel = BoundaryKernel::Thin;
  int boundary_dot = 4;              // {-4..6} Symmetric / Thin: dot([-1,-1,6,-1,-1], m5) == / >= it
  int window_radius = 3;             // [0, 8] nearest depth boundary searched in (2r+1)^2 (7x7)
  int boundary_distance = 5;         // [1, inf) colour mask when a boundary is closer than this
  int diamond_radius = 2;            // [1, 8] structuring element |dx|+|dy| <= r (5x5 diamond)
  // Ours, adaptive fusion only (mask_impl.h FuseMasks; measured in NOTES-foreground.md); 0 / false = the
  // thesis' rule. Near a depth boundary the colour mask OR the depth mask's measured-depth
  // pixels eroded this many steps of the 3x3 cross (those at least r px inside it):
  int depth_interior_radius = 1;     // [0, 8]
  // Away from it, the depth mask OR colour foreground whose depth lies in front of the
  // background's (BackgroundModel's depth-ahead mask):
  bool color_rescue = true;
  // Near it, also the depth mask where the colour is camouflaged (mask_impl.h FuseMasks): the
  // measured depth-mask pixels at least camouflage_interior px inside it (3x3-cross erosions)
  // within camouflage_radius (Chebyshev) deviate from the colour background model by less than
  // camouflage_contrast levels on average. Needs the colour deviation (TrimapEvidence); 0 = off.
  int camouflage_contrast = 45;      // [0, 255] levels
  int camouflage_radius = 7;         // [1, 16] px: 15x15
  int camouflage_interior = 4;       // [1, 16] px
  // Near it, a colour-foreground pixel whose depth stage 2 filled as noise (the rim's grazing and
  // dropout pixels) takes the depth mask, the joint-bilateral fill's colour-matched choice. The
  // rule decides the binary mask only: the trimap is built from the mask without it (those pixels
  // lie in its unknown band anyway). Needs the NMD classes (TrimapEvidence). Measured in
  // NOTES-foreground.md, "Noise depth": the masks' F +0.0012, the trimaps unchanged, so every
  // matting method's alpha too; bgsub (the binary mask as alpha) MAD 4.52 -> 4.41.
  bool noise_depth = true;
  // Ours: in the background's own depth holes (depth missing in most learning frames,
  // BackgroundModel::hole_votes), a pixel whose depth is a noise fill now takes the colour mask,
  // in the mask and the trimap (mask_impl.h FuseMasks, "hole rule"). Needs the NMD classes and
  // the hole votes (TrimapEvidence). Measured in NOTES-foreground.md, "Background holes".
  bool hole_color = true;
  // Ours, adaptive fusion only (mask_impl.h SilhouetteStep; measured in NOTES-foreground.md,
  // "Silhouette refinement"): the fused mask's edge refined by colour, after the trimap is built
  // (so the trimap, and every matte, is unchanged; the binary mask is what changes). First
  // silhouette_grow steps: a background pixel next to the mask joins it where its colour is
  // chromatic foreground, farther than silhouette_chroma levels and silhouette_chroma_relative
  // times the shaded background's length from the line through the background mean (a cast shadow
  // stays on that line); then silhouette_shrink steps: a mask pixel next to the background
  // leaves it where its colour deviation (max over channels) is below silhouette_plate levels.
  // Needs the chroma map and the colour deviation (TrimapEvidence); 0 steps = off.
  int silhouette_grow = 3;                  // [0, 8] steps
  int silhouette_shrink = 2;                // [0, 8] steps
  float silhouette_chroma = 6.f;            // [0, 255] levels
  float silhouette_chroma_relative = 0.05f; // [0, 1]
  int silhouette_plate = 5;                 // [0, 255] levels
  int erode_iterations = 2;          // [0, 16] erosions for the known foreground
  int dilate_iterations = 2;         // [0, 16] dilations for the known background
  // Ours, any fusion (mask_impl.h TrimapDetailBand; measured in NOTES-foreground.md): known-background
  // pixels on thin lines (<= 3 px) whose colour deviates from the background model by more than
  // detail_contrast levels above the pixels 2 px to either side, within detail_margin (L1) of the
  // unknown band, become unknown: hair-strand tips, which neither mask detects. Needs the colour
  // deviation (TrimapEvidence); detail_margin 0 = off, the thesis' trimap.
  int detail_margin = 6;             // [0, 16]
  int detail_contrast = 6;           // [0, 255]
  // With the detail band, gaps too (mask_impl.h TrimapGapLines): known-foreground pixels on lines
  // <= 2 gap_reach - 1 px wide whose deviation is more than gap_contrast levels below that of the
  // pixels 2..gap_reach px to either side (background seen between the limbs or legs), grown by
  // the diamond of gap_grow, become unknown. gap_contrast 0 = no gaps.
  int gap_contrast = 40;             // [0, 255]
  int gap_reach = 8;                 // [2, 16] px (at 640x480)
  int gap_grow = 2;                  // [0, 8]
  void validate() const;             // throws UsageError
};

// What the fusion's extensions and the detail band read besides the masks (same size and
// device; may be absent).
struct TrimapEvidence {
  // BackgroundModel's depth-ahead mask for the colour rescue; absent: no pixel counts as
  // ahead (the rescue adds nothing).
  const Image<std::uint8_t>* ahead = nullptr;
  // The preprocessing's NMD classes; the depth interior keeps measured pixels only. Absent:
  // every depth-mask pixel counts as measured, and noise_depth is off.
  const Image<std::uint8_t>* nmd_class = nullptr;
  // BackgroundModel's colour deviation for the detail band; absent: no detail band.
  const Image<std::uint8_t>* color_deviation = nullptr;
  // BackgroundModel::hole_votes and hole_vote_frames for the hole rule; absent (or no frames):
  // the rule is off. A pixel is a background hole when its votes exceed half the frames.
  const Image<std::uint8_t>* hole_votes = nullptr;
  int hole_vote_frames = 0;
  // BackgroundModel::chroma_foreground for the silhouette refinement's grow steps; absent: no grow.
  const Image<std::uint8_t>* chroma = nullptr;
};

class TrimapGenerator {
 public:
  explicit TrimapGenerator(TrimapOptions options = {});
  const TrimapOptions& options() const { return opt_; }
  // Masks on one device; writes the fused mask and the trimap (resized on that device).
  void process(const Image<std::uint8_t>& mask_color, const Image<std::uint8_t>& mask_depth,
               Image<std::uint8_t>& mask, Image<std::uint8_t>& trimap, TrimapEvidence evidence = {});
  // The depth-mask boundary map of the last call (adaptive fusion only).
  const Image<std::uint8_t>& boundary() const { return boundary_; }

 private:
  // in -> out by `iterations` steps of one morphology with the diamond of `radius` (ping-pong
  // through scratch_).
  void morph(const Image<std::uint8_t>& in, Image<std::uint8_t>& out, int iterations, bool dilate,
             int radius);
  // The silhouette refinement's steps on `mask` (ping-pong through refined_).
  void refine_silhouette(Image<std::uint8_t>& mask, const TrimapEvidence& evidence);
  TrimapOptions opt_;
  Image<std::uint8_t> boundary_, measured_, interior_, camo_interior_, seed_, eroded_, dilated_, scratch_,
      coarse_, gaps_, refined_;
};

}  // namespace t3d::matting
