#include "matting/background_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.h"
#include "kernels/foreground/foreground.h"

namespace t3d::matting {

void GmmOptions::validate(const char* which) const {
  const std::string w = std::string("background model (") + which + "): ";
  if (nmixtures < 1 || nmixtures > kMaxMixtures) throw UsageError(w + "nmixtures must be in 1..8");
  if (!(background_ratio > 0.f && background_ratio <= 1.f))
    throw UsageError(w + "background_ratio must be in (0, 1]");
  if (!(match_sigmas > 0.f && match_sigmas <= 10.f))
    throw UsageError(w + "match_sigmas must be in (0, 10]");
  if (!(noise_sigma > 0.f) || !(init_sigma > 0.f)) throw UsageError(w + "sigmas must be > 0");
  if (!(init_weight > 0.f && init_weight < 1.f)) throw UsageError(w + "init_weight must be in (0, 1)");
}

void ColorShadowOptions::validate() const {
  if (!(beta_lo > 0.f && beta_lo < beta_hi && beta_hi <= 1.f))
    throw UsageError("background model: colour shadow needs 0 < beta_lo < beta_hi <= 1");
  if (!(chroma > 0.f && chroma < 1.f))
    throw UsageError("background model: colour shadow chroma must be in (0, 1)");
}

void BackgroundModelOptions::validate() const {
  color.validate("colour");
  color_shadow.validate();
  depth.validate("depth");
  if (history < 1) throw UsageError("background model: history must be >= 1");
  if (learn_frames < 1) throw UsageError("background model: learn_frames must be >= 1");
  if (!(depth_ahead_steps > 0.f)) throw UsageError("background model: depth_ahead_steps must be > 0");
  if (!(foreground_rate_scale >= 0.f && foreground_rate_scale <= 1.f))
    throw UsageError("background model: foreground_rate_scale must be in [0, 1]");
}

BackgroundModel::BackgroundModel(BackgroundModelOptions options) : opt_(options) {
  opt_.validate();
}

void BackgroundModel::on_reset() {
  frames_ = hole_vote_frames_ = 0;
  color_model_ = Image<GaussRgb>();
  depth_model_ = Image<Gauss1>();
  hole_votes_ = Image<std::uint8_t>();
}

float BackgroundModel::next_learning_rate() const {
  // Learning (n <= learn_frames): 1/n, the running average of KB's "expected sufficient
  // statistics" window. Afterwards a constant 1/history (KB's L-recent window), or 0 when frozen.
  // (OpenCV's MOG uses 1/min(n, history) throughout; with a short learning phase that absorbs a
  // still foreground within a few frames, so online updates start at the slow rate.)
  const int n = frames_ + 1;
  if (n <= opt_.learn_frames) return float(1.0 / double(n));
  if (!opt_.update_online) return 0.f;
  return float(1.0 / double(opt_.history));
}

GmmParams BackgroundModel::params(const GmmOptions& o, int channels, float rate) {
  GmmParams p{};
  p.nmixtures = o.nmixtures;
  p.learning_rate = rate;
  p.background_ratio = o.background_ratio;
  p.var_threshold = o.match_sigmas * o.match_sigmas;
  p.min_var = o.noise_sigma * o.noise_sigma;
  p.init_var = o.init_sigma * o.init_sigma;
  p.init_weight = o.init_weight;
  p.init_sort_key = float(double(o.init_weight) / (double(o.init_sigma) * std::sqrt(double(channels))));
  p.held_learning_rate = rate;
  return p;
}

namespace {
template <class G>
void ensure_model(Image<G>& model, int w, int h, int K, Device d) {
  if (model.width() == w * K && model.height() == h && model.device() == d) return;
  model = Image<G>(w * K, h, d);
  model.set_zero();  // all weights 0: no Gaussian yet
}
}  // namespace

void BackgroundModel::process_color(const Image<Rgb8>& color, Image<std::uint8_t>& mask_color) {
  bind(color.width(), color.height(), color.device());
  const Device d = color.device();
  ensure_model(color_model_, color.width(), color.height(), opt_.color.nmixtures, d);
  mask_color.resize(color.width(), color.height(), d);
  const float rate = next_learning_rate();
  gmm_rgb_update(color.view(), color_model_.view(), mask_color.view(),
                 params(opt_.color, 3, rate), d);
  ++frames_;
}

void BackgroundModel::process(const Image<Rgb8>& color, const Image<std::uint16_t>& depth,
                              DepthToDisparity to_disp, Image<std::uint8_t>& mask_color,
                              Image<std::uint8_t>& mask_depth, const Image<std::uint8_t>* nmd_class,
                              Image<std::uint8_t>* mask_ahead,
                              Image<std::uint8_t>* color_deviation,
                              const Image<std::uint8_t>* hold) {
  if (color.width() != depth.width() || color.height() != depth.height() ||
      color.device() != depth.device())
    throw std::invalid_argument("BackgroundModel: colour and depth differ in size or device");
  const ColorShadowOptions& cs = opt_.color_shadow;
  const bool gate = cs.enabled && cs.depth_gate;
  if (gate && (!nmd_class || nmd_class->device() != color.device()))
    throw std::invalid_argument("BackgroundModel: the depth-gated colour shadow test needs nmd_class");
  if (mask_ahead && (!nmd_class || nmd_class->device() != color.device()))
    throw std::invalid_argument("BackgroundModel: the depth-ahead mask needs nmd_class");
  bind(color.width(), color.height(), color.device());
  const Device d = color.device();
  ensure_model(color_model_, color.width(), color.height(), opt_.color.nmixtures, d);
  ensure_model(depth_model_, depth.width(), depth.height(), opt_.depth.nmixtures, d);
  mask_color.resize(color.width(), color.height(), d);
  mask_depth.resize(depth.width(), depth.height(), d);
  if (hold && !hold->empty() &&
      (hold->width() != color.width() || hold->height() != color.height() || hold->device() != d))
    throw std::invalid_argument("BackgroundModel: the hold mask differs in size or device");
  const float rate = next_learning_rate();
  // The hold mask applies to online updates only: the learning frames show the background alone.
  const bool holding = hold && !hold->empty() && frames_ + 1 > opt_.learn_frames;
  const ImageView<const std::uint8_t> held = holding ? hold->cview() : ImageView<const std::uint8_t>{};
  GmmParams pc = params(opt_.color, 3, rate), pd = params(opt_.depth, 1, rate);
  pc.held_learning_rate = pd.held_learning_rate = rate * opt_.foreground_rate_scale;
  gmm_rgb_update(color.view(), color_model_.view(), mask_color.view(), pc, d, held);
  gmm_depth_update(depth.view(), depth_model_.view(), mask_depth.view(), pd, to_disp, d, held);
  if (cs.enabled) {
    const ColorShadowParams sp{opt_.color.nmixtures, cs.beta_lo, cs.beta_hi,
                               cs.chroma * cs.chroma, 16.f * 16.f * 3.f,  // |mu| < 16 levels/ch: too dark
                               gate};
    color_shadow_suppress(color.view(), color_model_.cview(), mask_color.view(),
                          gate ? mask_depth.cview() : ImageView<const std::uint8_t>{},
                          gate ? nmd_class->cview() : ImageView<const std::uint8_t>{}, sp, d);
  }
  if (mask_ahead) {
    mask_ahead->resize(depth.width(), depth.height(), d);
    depth_ahead_mask(depth.view(), depth_model_.cview(), nmd_class->cview(), mask_ahead->view(),
                     DepthAheadParams{opt_.depth.nmixtures, opt_.depth_ahead_steps}, to_disp, d);
  }
  if (nmd_class && frames_ < opt_.learn_frames) {  // learning frames: the background alone
    if (hole_votes_.width() != depth.width() || hole_votes_.height() != depth.height() ||
        hole_votes_.device() != d) {
      hole_votes_ = Image<std::uint8_t>(depth.width(), depth.height(), d);
      hole_votes_.set_zero();
      hole_vote_frames_ = 0;
    }
    depth_hole_votes(nmd_class->cview(), hole_votes_.view(), d);
    hole_vote_frames_ = std::min(hole_vote_frames_ + 1, 255);
  }
  if (color_deviation) {
    color_deviation->resize(color.width(), color.height(), d);
    t3d::color_deviation(color.view(), color_model_.cview(), color_deviation->view(),
                         opt_.color.nmixtures, d);
  }
  ++frames_;
}

void BackgroundModel::plate_likeness(const Image<Rgb8>& color, const Image<std::uint8_t>* ahead,
                                     Image<std::uint8_t>& likeness) const {
  if (color_model_.empty() || color_model_.device() != color.device() ||
      color_model_.height() != color.height())
    throw std::invalid_argument("BackgroundModel::plate_likeness: no model of this frame's size yet");
  if (ahead && ahead->device() != color.device())
    throw std::invalid_argument("BackgroundModel::plate_likeness: ahead mask on another device");
  likeness.resize(color.width(), color.height(), color.device());
  // |mu| < 16 levels per channel: too dark to tell (as the colour shadow test).
  const PlateParams p{opt_.color.nmixtures, 0.05f, 1.05f, 0.08f * 0.08f, 16.f * 16.f * 3.f};
  t3d::plate_likeness(color.view(), color_model_.cview(),
                      ahead ? ahead->cview() : ImageView<const std::uint8_t>{}, likeness.view(), p,
                      color.device());
}

void BackgroundModel::chroma_foreground(const Image<Rgb8>& color, float min_levels, float min_relative,
                                        Image<std::uint8_t>& chroma) const {
  if (color_model_.empty() || color_model_.device() != color.device() ||
      color_model_.height() != color.height())
    throw std::invalid_argument("BackgroundModel::chroma_foreground: no model of this frame's size yet");
  chroma.resize(color.width(), color.height(), color.device());
  const ChromaParams p{opt_.color.nmixtures, min_levels * min_levels, min_relative * min_relative, 1.f};
  t3d::chroma_foreground(color.view(), color_model_.cview(), chroma.view(), p, color.device());
}

}  // namespace t3d::matting
