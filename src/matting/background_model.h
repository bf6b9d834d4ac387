#pragma once
// Stage 1 (thesis 4.2.1, 4.4.1): per-pixel adaptive Gaussian mixtures of KaewTraKulPong & Bowden
// (2001), one for colour and one for depth, learned over the first frames (which show the
// background alone) and updated online afterwards; background subtraction gives the colour and
// depth masks (0/255). Rules: see kernels/foreground/gmm_impl.h.
#include <cstdint>

#include "core/image.h"
#include "kernels/foreground/foreground_types.h"
#include "matting/stage_base.h"

namespace t3d::matting {

struct GmmOptions {
  int nmixtures = 5;              // [1, 8] Gaussians per pixel (K)
  float background_ratio = 0.7f;  // (0, 1] weight share of the Gaussians taken as background (T)
  float match_sigmas = 2.5f;      // (0, 10] a value matches a Gaussian within this many std devs
  float noise_sigma = 15.f;       // > 0 floor of a Gaussian's std dev per channel
  float init_sigma = 30.f;        // > 0 std dev of a newly created Gaussian per channel
  float init_weight = 0.05f;      // (0, 1) weight of a newly created Gaussian
  void validate(const char* which) const;  // throws UsageError
};

// Optional cast-shadow test on the colour mask (not in the thesis; Horprasert et al. 1999):
// a colour-foreground pixel darker than the background mean by a ratio in [beta_lo, beta_hi]
// with nearly the same chromaticity is a shadow on the background. See NOTES-foreground.md for the
// measured effect.
struct ColorShadowOptions {
  bool enabled = true;    // ours (measured, NOTES-foreground.md); false = the thesis' colour mask
  // (0, beta_hi) darkest brightness ratio still taken as shadow. 0.4 (Horprasert-style) protects
  // dark clothing from the ungated test; with the depth gate, clothing in front of the wall is
  // excluded by its depth, and the strong cast shadows of a scene with little ambient light
  // (actor-4: ratio ~0.1) and the shadows of a dimmed scene (actor-5) are darker than 0.4, so
  // the default is 0.05 (measured, NOTES-foreground.md); the chroma test still rejects pixels too dark to
  // have a reliable chromaticity.
  float beta_lo = 0.05f;
  float beta_hi = 0.95f;  // (beta_lo, 1] a shadow is at least this much darker
  float chroma = 0.1f;    // (0, 1) max colour distortion relative to the shadowed background
  // Ours: the test applies only where the depth mask says background and the depth there is
  // measured or shadow-filled (ColorShadowParams::depth_gate); false = the ungated test.
  bool depth_gate = true;
  void validate() const;  // throws UsageError
};

struct BackgroundModelOptions {
  // Colour in 8-bit RGB levels. KB/OpenCV MOG defaults except noise_sigma (see README.md).
  GmmOptions color{5, 0.7f, 2.5f, 15.f, 30.f, 0.05f};
  // Depth in disparity units (1/subpixel px, Kinect: 1/8 px), where sensor noise is about
  // uniform over the range; see README.md for the choice.
  GmmOptions depth{5, 0.7f, 2.5f, 2.f, 8.f, 0.05f};
  int history = 300;          // [1, inf) window L: online learning rate 1/L after learn_frames
  bool update_online = true;  // false: the model is frozen after learn_frames frames
  // [0, 1] ours, selective update: after learn_frames, pixels of the hold mask (the pipeline
  // passes the previous frame's trimap: foreground and unknown band) learn at this fraction of
  // the online rate. 0: they are classified but not learned, so a person who stands still is
  // never absorbed; 1: KB's update everywhere, as OpenCV's MOG (a still person becomes
  // background after ~90 frames at history 300). Measured: src/matting/NOTES-foreground.md.
  float foreground_rate_scale = 0.f;
  ColorShadowOptions color_shadow;
  int learn_frames = 60;      // [1, inf) background-only frames, rate 1/n (usually the sequence's)
  // (0, inf) ours: the depth-ahead mask (DepthAheadParams) marks measured depth at least this
  // many disparity steps in front of the background's; used by the adaptive fusion's colour
  // rescue (TrimapOptions::color_rescue). 2 steps: the best of 1-4 on actor-1..7 (NOTES-foreground.md,
  // stage 3); 1 step lets quantization noise on the wall through.
  float depth_ahead_steps = 2.f;
  void validate() const;
};

class BackgroundModel : public FrameStage {
 public:
  explicit BackgroundModel(BackgroundModelOptions options = {});
  const BackgroundModelOptions& options() const { return opt_; }

  // One frame (colour and hole-filled depth, on `device`): updates both mixtures and writes the
  // masks (resized on `device`). to_disp converts raw depth to disparity units. nmd_class (the
  // preprocessing's classes of `depth`) is needed by the depth-gated colour shadow test and by
  // mask_ahead, which (when given) receives the depth-ahead mask (depth_ahead_steps).
  // color_deviation (when given) receives max_c |colour - top Gaussian's mean| in levels, for the
  // trimap's detail band (kernels ColorDeviation). hold (when given and not empty; frame size, on
  // the same device): nonzero pixels learn at foreground_rate_scale times the online rate.
  void process(const Image<Rgb8>& color, const Image<std::uint16_t>& depth,
               DepthToDisparity to_disp, Image<std::uint8_t>& mask_color,
               Image<std::uint8_t>& mask_depth, const Image<std::uint8_t>* nmd_class = nullptr,
               Image<std::uint8_t>* mask_ahead = nullptr,
               Image<std::uint8_t>* color_deviation = nullptr,
               const Image<std::uint8_t>* hold = nullptr);
  // Ours, for temporal matting's plate prior (TemporalMattingOptions::plate_weight): after
  // process(), likeness (resized on the colour's device) = 0-255, how well `color` fits the colour
  // model's top mean lit or in a cast shadow (kernels PlateLikeness: brightness ratio 0.05-1.05,
  // relative colour distortion under 0.08), 0 where `ahead` (the depth-ahead mask; null: no gate)
  // marks measured depth in front of the background. Chosen on actor-1, 2, 4 and composite-gt04
  // (src/matting/NOTES-matting.md, "Plate prior").
  void plate_likeness(const Image<Rgb8>& color, const Image<std::uint8_t>* ahead,
                      Image<std::uint8_t>& likeness) const;
  // Ours, for the adaptive fusion's silhouette refinement (TrimapOptions::silhouette_grow): after
  // process(), chroma (resized on the colour's device) = 255 where `color` lies farther than
  // min_levels from the line through the colour model's top mean, and farther than min_relative
  // times the shaded mean's length, else 0 (kernels ChromaForeground).
  void chroma_foreground(const Image<Rgb8>& color, float min_levels, float min_relative,
                         Image<std::uint8_t>& chroma) const;
  // The colour mixture alone (for comparisons with other MOG implementations).
  void process_color(const Image<Rgb8>& color, Image<std::uint8_t>& mask_color);

  int frames_seen() const { return frames_; }
  // Ours, for the adaptive fusion's hole rule (TrimapOptions::hole_color): per pixel, the number of
  // learning frames so far whose depth was missing (nmd_class not valid; counted when process()
  // gets nmd_class), and how many learning frames were counted (at most learn_frames: the
  // background is the background-only frames' alone). Empty before the first frame.
  const Image<std::uint8_t>& hole_votes() const { return hole_votes_; }
  int hole_vote_frames() const { return hole_vote_frames_; }
  // The depth mixture (options().depth.nmixtures Gaussians per pixel, top-ranked first, in
  // disparity units; empty before the first frame), for the preprocessing's background rule.
  const Image<Gauss1>& depth_model() const { return depth_model_; }
  // The learning rate the next frame will use.
  float next_learning_rate() const;
  // Host-side parameters of one mixture for a frame with learning rate `rate`.
  static GmmParams params(const GmmOptions& o, int channels, float rate);

 private:
  void on_reset() override;
  BackgroundModelOptions opt_;
  Image<GaussRgb> color_model_;
  Image<Gauss1> depth_model_;
  Image<std::uint8_t> hole_votes_;
  int frames_ = 0, hole_vote_frames_ = 0;
};

}  // namespace t3d::matting
