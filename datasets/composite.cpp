// The semi-synthetic `composite` scene: a real RGB-D background (kept as measured) and a real
// foreground with ground-truth alpha, placed as a fronto-parallel relief at `depth` (nearer by
// up to `relief` where alpha = 1) and moved along a straight path. The sensor model (noise,
// quantization, projector shadow, edge effects) is applied to the foreground only.
#include <cmath>

#include "core/errors.h"
#include "generator.h"
#include "render.h"

namespace t3d::synth {

void check_common_options(const GenOptions& o, const PresetInfo& p, int* frames);

namespace {

class CompositeGenerator : public SequenceGenerator {
 public:
  CompositeGenerator(CompositeInputs in, const ResolvedParams& r, const GenOptions& o)
      : in_(std::move(in)), r_(r), seed_(o.seed) {
    const int W = in_.background.width(), H = in_.background.height();
    sensor_ = sensor_params(r);
    info_.width = W;
    info_.height = H;
    info_.fps = r["fps"];
    info_.depth_scale = sensor_.depth_scale;
    info_.intrinsics = in_.intrinsics;
    info_.frames = o.frames;
    info_.sensor = "kinect-v1-sim (composite foreground over real background)";
    info_.baseline_m = sensor_.baseline;
    info_.disparity_subpixel = sensor_.subpixel;
    meta_ = {{"scene", "composite"},
             {"seed", seed_},
             {"relief", {{"depth", r["depth"]}, {"relief", r["relief"]}, {"scale", r["scale"]}}},
             {"planes", nlohmann::json::array()},
             {"cylinders", nlohmann::json::array()},
             {"floor", nullptr},
             {"coordinates", "camera: x right, y down, z forward (metres)"}};
    nlohmann::json params;
    for (const auto& [k, v] : r.num) params[k] = v;
    for (const auto& [k, v] : r.text) params[k] = v;
    meta_["params"] = params;
  }
  const SequenceInfo& info() const override { return info_; }
  const nlohmann::json& meta() const override { return meta_; }

  void render(int index, SynthFrame& out, const RenderOptions& opt) override {
    if (index < 0 || index >= info_.frames)
      throw UsageError("frame " + std::to_string(index) + " is outside the sequence");
    const int W = info_.width, H = info_.height;
    const Intrinsics K = info_.intrinsics;
    const Image<Rgb8>& fg = in_.foreground;
    const Image<float>& fa = in_.alpha;
    const float t = info_.frames > 1 ? float(index) / (info_.frames - 1) : 0.f;
    const float px = W * float(r_["x0"] + (r_["x1"] - r_["x0"]) * t);
    const float py = H * float(r_["y0"] + (r_["y1"] - r_["y0"]) * t);
    const float s = float(r_["scale"]) * H / fa.height();  // output px per foreground px
    const float zf = float(r_["depth"]), relief = float(r_["relief"]);
    const float ds = in_.background.depth_scale;
    for (auto* im : {&L_.depth, &L_.cos_incidence, &L_.alpha}) im->resize(W, H, Device::CPU);
    for (auto* im : {&L_.colour, &L_.foreground, &L_.background}) im->resize(W, H, Device::CPU);
    L_.object_id.resize(W, H, Device::CPU);
    L_.flags.resize(W, H, Device::CPU);
    L_.supersampled.resize(W, H, Device::CPU);
    // Bilinear alpha and premultiplied colour of the foreground at output pixel (x, y).
    auto sample = [&](float x, float y, Vec3f& F) -> float {
      const float u = (x - px) / s + fa.width() / 2.f - 0.5f, v = (y - py) / s + fa.height() / 2.f - 0.5f;
      const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
      const float au = u - u0, av = v - v0;
      float a = 0;
      Vec3f c{0, 0, 0};
      for (int j = 0; j < 4; ++j) {
        const int uu = u0 + (j & 1), vv = v0 + (j >> 1);
        if (uu < 0 || vv < 0 || uu >= fa.width() || vv >= fa.height()) continue;
        const float w = ((j & 1) ? au : 1 - au) * ((j >> 1) ? av : 1 - av);
        const float aw = w * fa(uu, vv);
        const Rgb8 q = fg(uu, vv);
        a += aw;
        c = c + Vec3f{float(q.r), float(q.g), float(q.b)} * aw;
      }
      F = a > 0 ? c * (1.f / a) : Vec3f{0, 0, 0};
      return a > 1 ? 1.f : a;
    };
#pragma omp parallel for schedule(static)
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        Vec3f F;
        float a = sample(float(x), float(y), F);
        if (a < 1.f / 1024) a = 0;
        const Rgb8 b = in_.background.color(x, y);
        const Vec3f B{float(b.r), float(b.g), float(b.b)};
        const std::uint16_t raw = in_.background.depth(x, y);
        const float zb = raw / ds;
        const bool front = a >= 0.5f;
        L_.alpha(x, y) = a;
        L_.foreground(x, y) = a > 0 ? F : Vec3f{0, 0, 0};
        L_.background(x, y) = B;
        L_.colour(x, y) = F * a + B * (1 - a);
        L_.depth(x, y) = front ? zf - relief * a : zb;
        L_.cos_incidence(x, y) = 1.f;
        L_.object_id(x, y) = front ? 100 : (raw ? 1 : 0);
        std::uint8_t fl = front ? kFlagForeground : 0;
        // Projector shadow on the background: the ray from the point towards the projector
        // crosses the relief's plane in this row at column u'.
        if (!front && raw && zb > zf) {
          const Vec3f X = K.backproject(float(x), float(y), zb);
          const float sft = (zb - zf) / zb;
          const float Xx = X.x + sft * (-sensor_.baseline - X.x);
          const float u2 = K.fx * Xx / zf + K.cx;
          Vec3f F2;
          if (sample(u2, float(y), F2) >= 0.5f) fl |= kFlagProjectorShadow;
        }
        L_.flags(x, y) = fl;
      }
    sensor_model_.measure(L_, sensor_, K, seed_, index, out.frame, labels_,
                          opt.debug ? &out.debug : nullptr);
    // The background keeps its real measurement (and colour) outside the relief's shadow.
#pragma omp parallel for schedule(static)
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (L_.flags(x, y) & (kFlagForeground | kFlagProjectorShadow)) continue;
        if (labels_(x, y) != 0 && L_.alpha(x, y) >= 0.5f) continue;
        const std::uint16_t raw = in_.background.depth(x, y);
        out.frame.depth(x, y) = raw ? std::uint16_t(std::min(65535.f, std::nearbyint(raw / ds * sensor_.depth_scale))) : 0;
        labels_(x, y) = raw ? 0 : 5;  // real holes: cause unknown, labelled dropout
        if (L_.alpha(x, y) == 0) out.frame.color(x, y) = in_.background.color(x, y);
      }
    out.frame.index = index;
    out.frame.timestamp = index / info_.fps;
    out.pose = {{"frame", index}, {"present", true}, {"centre_px", {px, py}}, {"scale", s}};
    auto to_rgb = [](const Image<Vec3f>& im, Image<Rgb8>& o) {
      o.resize(im.width(), im.height(), Device::CPU);
      for (std::size_t i = 0; i < im.size(); ++i) {
        auto q = [](float v) { return std::uint8_t(clamp_value(std::nearbyint(v), 0.f, 255.f)); };
        o.data()[i] = {q(im.data()[i].x), q(im.data()[i].y), q(im.data()[i].z)};
      }
    };
    if (opt.ground_truth) {
      out.gt.depth.copy_from(L_.depth);
      out.gt.alpha.copy_from(L_.alpha);
      out.gt.object_id.copy_from(L_.object_id);
      out.gt.nmd_label.copy_from(labels_);
      to_rgb(L_.foreground, out.gt.foreground);
    }
    if (opt.background_layer) {
      to_rgb(L_.background, out.background);
      to_rgb(L_.colour, out.clean);
    }
  }

 private:
  CompositeInputs in_;
  ResolvedParams r_;
  std::uint64_t seed_;
  SequenceInfo info_;
  SensorParams sensor_;
  nlohmann::json meta_;
  RenderLayers L_;
  Sensor sensor_model_;
  Image<std::uint8_t> labels_;
};

}  // namespace

std::unique_ptr<SequenceGenerator> make_composite(CompositeInputs in, const GenOptions& o) {
  const PresetInfo* p = find_preset("composite");
  GenOptions opt = o;
  opt.width = in.background.width();
  opt.height = in.background.height();
  check_common_options(opt, *p, &opt.frames);
  const ResolvedParams r = resolve_params(*p, o.params);
  if (in.background.color.width() != in.background.depth.width() ||
      in.background.color.height() != in.background.depth.height())
    throw InputError("composite background", "colour and depth sizes differ");
  if (in.foreground.empty() || in.foreground.width() != in.alpha.width() ||
      in.foreground.height() != in.alpha.height())
    throw InputError("composite foreground", "foreground and alpha must be non-empty and of the same size");
  in.intrinsics.validate("composite background");
  return std::make_unique<CompositeGenerator>(std::move(in), r, opt);
}

}  // namespace t3d::synth
