#include "foreground_cli.h"

#include <string>

namespace t3d::tools {

void add_stage_options(CLI::App& app, matting::ForegroundOptions& fo) {
  app.add_option("--edge-search-px", fo.preprocess.edge_search_px,
                 "shadow test: z_left/z_right searched this far beyond the run (0 = Yu's neighbours)");
  app.add_flag("--vertical-vote,!--no-vertical-vote", fo.preprocess.vertical_vote,
               "shadow test: the rows above and below vote on a run's class (--no-vertical-vote: Yu's)");
  app.add_option("--split-margin-px", fo.preprocess.split_margin_px,
                 "shadow runs: only the rightmost round(width + margin) px are shadow (-1: off)");
  app.add_option("--background-shadow-min-px", fo.preprocess.background_shadow_min_px,
                 "shadow test: a run this long or longer that lies within the shadow its occluder "
                 "casts on the background model's depth is a shadow on the background (0: off, Yu's)");
  app.add_option("--temporal-range-steps", fo.preprocess.temporal_range_steps,
                 "shadow fill: frames t-1/t+1 join the temporal average only within this many disparity steps "
                 "of frame t's value (0: all three frames, the thesis')");
  app.add_option_function<std::string>(
         "--boundary-kernel",
         [&fo](const std::string& v) {
           fo.trimap.boundary_kernel = matting::boundary_kernel_from_string(v);
         },
         "adaptive fusion: depth-mask boundary kernel, thin ([-1,-1,6,-1,-1] >= 4: symmetric's plus "
         "runs of 1-2 px, the default), symmetric (== 4, the issue's) or thesis ([1,1,6,-1,-1] in {4, 8})")
      ->check(CLI::IsMember({"thin", "symmetric", "thesis"}));
  app.add_option("--depth-interior-radius", fo.trimap.depth_interior_radius,
                 "adaptive fusion near a depth edge: colour OR the depth mask's measured-depth pixels eroded "
                 "this many 3x3-cross steps (0: the thesis' colour mask alone)");
  app.add_flag("--color-rescue,!--no-color-rescue", fo.trimap.color_rescue,
               "adaptive fusion away from a depth edge: depth OR colour where the depth lies in front of "
               "the background's (--no-color-rescue: the thesis' depth mask alone)");
  app.add_option("--camouflage-contrast", fo.trimap.camouflage_contrast,
                 "adaptive fusion near a depth edge: also the depth mask where the depth interior within "
                 "--camouflage-radius deviates from the colour background by less than this many levels "
                 "on average (colour camouflage; 0: off)");
  app.add_option("--camouflage-radius", fo.trimap.camouflage_radius,
                 "camouflage test: window radius, px (7: 15x15)");
  app.add_option("--camouflage-interior", fo.trimap.camouflage_interior,
                 "camouflage test: measured depth-mask pixels at least this many px inside the mask");
  app.add_flag("--noise-depth,!--no-noise-depth", fo.trimap.noise_depth,
               "adaptive fusion near a depth edge: colour-foreground pixels whose depth was filled as "
               "noise take the depth mask in the binary mask; the trimap is built without the rule "
               "(default on; --no-noise-depth: the colour mask)");
  app.add_flag("--hole-color,!--no-hole-color", fo.trimap.hole_color,
               "adaptive fusion in the background's own depth holes (depth missing in most learning "
               "frames): pixels whose depth is a noise fill take the colour mask (default on; "
               "--no-hole-color: the usual rule)");
  app.add_option("--silhouette-grow", fo.trimap.silhouette_grow,
                 "adaptive fusion, binary mask only: steps in which background pixels next to the mask "
                 "join it where their colour leaves the background's chromaticity (0: off)");
  app.add_option("--silhouette-shrink", fo.trimap.silhouette_shrink,
                 "adaptive fusion, binary mask only: then steps in which mask pixels next to the "
                 "background leave it where their colour matches the background's (0: off)");
  app.add_option("--silhouette-chroma", fo.trimap.silhouette_chroma,
                 "silhouette grow: levels off the line through the background mean");
  app.add_option("--silhouette-chroma-relative", fo.trimap.silhouette_chroma_relative,
                 "silhouette grow: and this fraction of the shaded background's length");
  app.add_option("--silhouette-plate", fo.trimap.silhouette_plate,
                 "silhouette shrink: colour deviation (max over channels) below this many levels");
  app.add_option("--depth-ahead-steps", fo.background.depth_ahead_steps,
                 "colour rescue: disparity steps in front of the background that count as ahead");
  app.add_option("--erode-iterations", fo.trimap.erode_iterations, "trimap: 5x5-diamond erosions (thesis: 2)");
  app.add_option("--dilate-iterations", fo.trimap.dilate_iterations, "trimap: 5x5-diamond dilations (thesis: 2)");
  app.add_option("--detail-margin", fo.trimap.detail_margin,
                 "trimap detail band: thin colour-deviation lines within this L1 distance of the band become unknown (0: off, the thesis' trimap)");
  app.add_option("--detail-contrast", fo.trimap.detail_contrast,
                 "trimap detail band: levels by which a line's colour deviation exceeds the pixels 2 px to either side");
  app.add_option("--gap-contrast", fo.trimap.gap_contrast,
                 "trimap detail band: levels by which a gap line's colour deviation lies below the pixels 2 to --gap-reach px to either side (0: no gaps)");
  app.add_option("--gap-reach", fo.trimap.gap_reach,
                 "trimap detail band: gap lines up to 2 * reach - 1 px wide (sides looked for 2..reach px away)");
  app.add_option("--gap-grow", fo.trimap.gap_grow, "trimap detail band: gap lines grown by the diamond of this radius");
  app.add_option("--foreground-rate-scale", fo.background.foreground_rate_scale,
                 "background model after the learning frames: learning rate where the previous frame's trimap "
                 "is foreground or unknown, as a fraction of the online rate (0: selective update, a still "
                 "person is never absorbed; 1: KB/OpenCV MOG's update everywhere)");
  auto& cs = fo.background.color_shadow;
  app.add_flag("--color-shadow,!--no-color-shadow", cs.enabled,
               "colour mask: cast-shadow test (darker than the background, same chromaticity); "
               "--no-color-shadow: the thesis' colour mask");
  app.add_option("--color-shadow-beta-lo", cs.beta_lo, "colour shadow test: darkest brightness ratio taken as shadow");
  app.add_flag("--color-shadow-gate,!--no-color-shadow-gate", cs.depth_gate,
               "colour shadow test only where the depth mask says background with measured or "
               "shadow-filled depth (--no-color-shadow-gate: everywhere)");
}

void validate_stage_options(const matting::ForegroundOptions& fo) {
  fo.background.validate();
  fo.preprocess.validate();
  fo.trimap.validate();
}

nlohmann::json stage_options_json(const matting::ForegroundOptions& fo) {
  const auto& cs = fo.background.color_shadow;
  return {{"edge_search_px", fo.preprocess.edge_search_px},
          {"vertical_vote", fo.preprocess.vertical_vote},
          {"split_margin_px", fo.preprocess.split_margin_px},
          {"background_shadow_min_px", fo.preprocess.background_shadow_min_px},
          {"temporal_range_steps", fo.preprocess.temporal_range_steps},
          {"boundary_kernel", matting::to_string(fo.trimap.boundary_kernel)},
          {"depth_interior_radius", fo.trimap.depth_interior_radius},
          {"color_rescue", fo.trimap.color_rescue},
          {"camouflage_contrast", fo.trimap.camouflage_contrast},
          {"camouflage_radius", fo.trimap.camouflage_radius},
          {"camouflage_interior", fo.trimap.camouflage_interior},
          {"noise_depth", fo.trimap.noise_depth},
          {"hole_color", fo.trimap.hole_color},
          {"silhouette_grow", fo.trimap.silhouette_grow},
          {"silhouette_shrink", fo.trimap.silhouette_shrink},
          {"silhouette_chroma", fo.trimap.silhouette_chroma},
          {"silhouette_chroma_relative", fo.trimap.silhouette_chroma_relative},
          {"silhouette_plate", fo.trimap.silhouette_plate},
          {"depth_ahead_steps", fo.background.depth_ahead_steps},
          {"erode_iterations", fo.trimap.erode_iterations},
          {"dilate_iterations", fo.trimap.dilate_iterations},
          {"detail_margin", fo.trimap.detail_margin},
          {"detail_contrast", fo.trimap.detail_contrast},
          {"gap_contrast", fo.trimap.gap_contrast},
          {"gap_reach", fo.trimap.gap_reach},
          {"gap_grow", fo.trimap.gap_grow},
          {"color_shadow", cs.enabled},
          {"color_shadow_gate", cs.depth_gate},
          {"color_shadow_beta_lo", cs.beta_lo},
          {"foreground_rate_scale", fo.background.foreground_rate_scale}};
}

}  // namespace t3d::tools
