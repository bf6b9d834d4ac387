// The preset table (names, descriptions, parameters with defaults and ranges) and parameter
// resolution. The scenes themselves are built in scenes.cpp.
#include <cmath>
#include <sstream>

#include "core/errors.h"
#include "generator.h"

namespace t3d::synth {
namespace {

std::vector<ParamSpec> sensor_specs() {
  return {
      {"noise", 1, 0, 10, "scale of the axial and lateral noise (0 = noise-free, still quantized)"},
      {"noise_correlation", 4, 0, 8, "spatial correlation of the depth noise, Gaussian sigma in px"},
      {"colour_noise", 1.5, 0, 50, "colour sensor noise, std in 8-bit levels"},
      {"misregistration", 1, 0, 2, "colour-depth misregistration at depth edges, px"},
      {"dropout", 0.15, 0, 1, "probability of a dropout on a depth-edge pixel"},
      {"baseline", 0.075, 0.01, 0.5, "IR camera - projector baseline, metres"},
      {"focal", 0, 0, 10000, "focal length in px (0 = 580 * width / 640)"},
      {"fps", 30, 1, 240, "frame rate"},
  };
}

std::vector<ParamSpec> with_sensor(std::vector<ParamSpec> v) {
  for (auto& s : sensor_specs()) v.push_back(s);
  return v;
}

PresetInfo wall(const std::string& name, double distance, const std::string& what) {
  return {name, what, 30,
          with_sensor({{"distance", distance, 0.5, 5, "distance of the wall along the optical axis, m"},
                       {"yaw", 0, -89, 89, "rotation of the wall about the vertical axis, degrees"},
                       {"pitch", 0, -89, 89, "rotation of the wall about the horizontal axis, degrees"},
                       {"albedo", 0.8, 0, 1, "reflectance of the uniform wall"}})};
}

PresetInfo cylinder(const std::string& name, double distance, const std::string& what) {
  return {name, what, 30,
          with_sensor({{"distance", distance, 0.5, 5, "distance from the camera to the column's front surface, m"},
                       {"diameter", 0.8, 0.05, 3, "column diameter, m"},
                       {"height", 2.5, 0.1, 5, "column height, m"},
                       {"wall_gap", 1.5, 0, 5, "distance from the column's axis to the wall behind, m"}})};
}

PresetInfo actor(int k, const std::string& what, double distance, double speed, double strong,
                 double illum, double camo, double touch, double hair_len) {
  return {"actor-" + std::to_string(k), what, 500,
          with_sensor({{"background_frames", 60, 0, 100000, "leading frames without the person"},
                       {"distance", distance, 1, 3.2, "distance of the person from the camera, m"},
                       {"speed", speed, 0.1, 10, "motion speed (script time scale)"},
                       {"strong_shadows", strong, 0, 1, "1 = low side light, little ambient light"},
                       {"illumination_change", illum, 0, 0.9, "depth of a slow global dimming over the sequence"},
                       {"camouflage", camo, 0, 1, "1 = clothes coloured like the wall behind"},
                       {"touch_wall", touch, 0, 1, "1 = stand at the wall and put a hand on it"},
                       {"hair_strands", 140, 0, 2000, "number of hair strands"},
                       {"hair_length", hair_len, 0, 0.3, "hair length beyond the scalp, m"}})};
}

std::vector<PresetInfo> build() {
  std::vector<PresetInfo> v;
  v.push_back(wall("wall", 1.5, "a flat, uniformly coloured wall at `distance`, turned by `yaw`/`pitch`"));
  v.push_back(cylinder("cylinder", 1.0, "a white column (0.8 m x 2.5 m) on a floor before a wall"));
  v.push_back(wall("thesis-wall-1.0", 1.0, "thesis Sec. 3.5.1: white wall at 1.0 m"));
  v.push_back(wall("thesis-wall-1.5", 1.5, "thesis Sec. 3.5.1: white wall at 1.5 m"));
  v.push_back(cylinder("thesis-cylinder-1.0", 1.0, "thesis Sec. 3.5.1: white column at 1.0 m"));
  v.push_back(cylinder("thesis-cylinder-1.5", 1.5, "thesis Sec. 3.5.1: white column at 1.5 m"));
  v.push_back({"box", "a box at `distance` before a wall at `wall_distance` (projector shadow)", 30,
               with_sensor({{"distance", 1.0, 0.5, 5, "distance of the box's front face, m"},
                            {"wall_distance", 2.0, 0.5, 5, "distance of the wall, m"},
                            {"size", 0.3, 0.02, 2, "edge length of the box, m"}})});
  v.push_back({"room", "floor, three walls, a table with a monitor, a sofa and a chair; camera 1.2 m high", 30,
               with_sensor({{"camera_height", 1.2, 0.3, 2.5, "camera height above the floor, m"},
                            {"pitch", -10, -60, 30, "camera pitch, degrees (negative looks down)"}})});
  v.push_back(actor(1, "person walks in, waves, turns, sits (baseline)", 2.5, 1, 0, 0, 0, 0, 0.07));
  v.push_back(actor(2, "colour camouflage: clothes close to the wall's colour", 2.5, 1, 0, 0, 1, 0, 0.07));
  v.push_back(actor(3, "depth camouflage: stands at the wall and touches it with a hand", 2.5, 1, 0, 0, 0, 1, 0.07));
  v.push_back(actor(4, "strong cast shadows: low side light, little ambient", 2.5, 1, 1, 0, 0, 0, 0.07));
  v.push_back(actor(5, "slow global illumination change (dimming to 60 %)", 2.5, 1, 0, 0.4, 0, 0, 0.07));
  v.push_back(actor(6, "fast motion (three times the speed)", 2.5, 3, 0, 0, 0, 0, 0.07));
  v.push_back(actor(7, "close to the camera with long hair (wide shadows, much fractional alpha)", 1.6, 1, 0, 0, 0, 0, 0.14));
  v.push_back({"composite",
               "semi-synthetic: a real RGB-D background and a real foreground with alpha placed "
               "as a relief at `depth`, moved from (x0, y0) to (x1, y1) (fractions of the width/height)",
               60,
               with_sensor({{"background", 0, 0, 0, "background sequence (any readable format)", true,
                             "$TELE3D_DATA/real/tum_office"},
                            {"background_frame", 0, 0, 1e9, "frame of the background sequence"},
                            {"foreground", 0, 0, 0, "foreground colour image", true,
                             "$TELE3D_DATA/matting/alphamatting_lowres/input/GT01.png"},
                            {"alpha", 0, 0, 0, "foreground alpha image (8 or 16 bit)", true,
                             "$TELE3D_DATA/matting/alphamatting_lowres/gt/GT01.png"},
                            {"depth", 1.2, 0.5, 4.5, "depth of the foreground relief, m"},
                            {"relief", 0.08, 0, 0.5, "relief height (nearer by this much where alpha = 1), m"},
                            {"scale", 0.5, 0.05, 4, "foreground height as a fraction of the image height"},
                            {"x0", 0.3, -1, 2, "start centre x, fraction of the width"},
                            {"y0", 0.55, -1, 2, "start centre y, fraction of the height"},
                            {"x1", 0.7, -1, 2, "end centre x, fraction of the width"},
                            {"y1", 0.55, -1, 2, "end centre y, fraction of the height"}})});
  return v;
}

}  // namespace

const std::vector<PresetInfo>& presets() {
  static const std::vector<PresetInfo> v = build();
  return v;
}

const PresetInfo* find_preset(const std::string& name) {
  for (const auto& p : presets())
    if (p.name == name) return &p;
  return nullptr;
}

ResolvedParams resolve_params(const PresetInfo& p, const std::map<std::string, std::string>& kv) {
  ResolvedParams r;
  for (const auto& s : p.params) {
    if (s.is_text) r.text[s.name] = s.text;
    else r.num[s.name] = s.value;
  }
  for (const auto& [k, v] : kv) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : p.params)
      if (s.name == k) spec = &s;
    if (!spec) {
      std::ostringstream m;
      m << "scene '" << p.name << "' has no parameter '" << k << "' (parameters:";
      for (const auto& s : p.params) m << " " << s.name;
      m << ")";
      throw UsageError(m.str());
    }
    if (spec->is_text) {
      r.text[k] = v;
      continue;
    }
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != v.size() || !std::isfinite(x))
      throw UsageError("parameter '" + k + "' of scene '" + p.name + "' must be a number, got '" + v + "'");
    if (x < spec->min || x > spec->max) {
      std::ostringstream m;
      m << "parameter '" << k << "' of scene '" << p.name << "' must be in [" << spec->min << ", "
        << spec->max << "], got " << v;
      throw UsageError(m.str());
    }
    r.num[k] = x;
  }
  return r;
}

SensorParams sensor_params(const ResolvedParams& r) {
  SensorParams s;
  s.noise_scale = float(r["noise"]);
  s.noise_correlation = float(r["noise_correlation"]);
  s.colour_noise = float(r["colour_noise"]);
  s.misregistration = float(r["misregistration"]);
  s.dropout = float(r["dropout"]);
  s.baseline = float(r["baseline"]);
  return s;
}

}  // namespace t3d::synth
