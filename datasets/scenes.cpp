// The analytic scenes of the presets (world: right-handed, y up, floor y = 0, the camera looks
// along -z at yaw 0) and the generator that renders them through the sensor model.
#include <cmath>
#include <sstream>

#include "actor.h"
#include "core/errors.h"
#include "generator.h"
#include "render.h"

namespace t3d::synth {
namespace {

constexpr float kDeg = 3.14159265f / 180.f;

struct Named {
  Primitive p;
  std::string name;
};

struct SceneSpec {
  CameraPose camera;
  std::vector<Named> prims;  // world
  std::vector<Material> materials;
  Vec3f light{0.8f, 2.4f, -1.0f};
  float intensity = 0.65f, ambient = 0.4f;
  bool has_floor = false;
  bool has_actor = false;
  ActorScript script;
  ActorStyle style;
  int background_frames = 0;
  float illumination_change = 0;
};

int add_material(SceneSpec& s, Material m) {
  s.materials.push_back(m);
  return int(s.materials.size()) - 1;
}
void add(SceneSpec& s, Primitive p, int mat, const std::string& name, bool casts = true) {
  p.material = mat;
  p.id = std::uint16_t(s.prims.size() + 1);
  p.casts_shadow = casts;
  s.prims.push_back({p, name});
}

Material uniform(Vec3f c, bool no_depth = false) {
  Material m;
  m.albedo = c;
  m.no_depth = no_depth;
  return m;
}
Material noisy(Vec3f a, Vec3f b, float scale) {
  Material m;
  m.albedo = a;
  m.albedo2 = b;
  m.texture = Texture::Noise;
  m.scale = scale;
  return m;
}

void build_wall(SceneSpec& s, const ResolvedParams& r) {
  s.camera.position = {0, 0, 0};
  const float yaw = float(r["yaw"]) * kDeg, pitch = float(r["pitch"]) * kDeg;
  const Vec3f n{std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
  const float a = float(r["albedo"]);
  const int m = add_material(s, uniform({a, a, a}));
  add(s, make_rect({0, 0, -float(r["distance"])}, n, {0, 1, 0}, 40, 40), m, "wall", false);
  s.light = {0.3f, 0.5f, 0};
}

void floor_and_back_wall(SceneSpec& s, float back_z, float half_w, float wall_h) {
  const int fm = add_material(s, noisy({0.55f, 0.42f, 0.30f}, {0.42f, 0.31f, 0.21f}, 0.25f));
  const int wm = add_material(s, noisy({0.86f, 0.84f, 0.80f}, {0.80f, 0.78f, 0.74f}, 0.5f));
  add(s, make_rect({0, 0, back_z / 2}, {0, 1, 0}, {0, 0, -1}, half_w, -back_z / 2 + 0.5f), fm, "floor", false);
  add(s, make_rect({0, wall_h / 2, back_z}, {0, 0, 1}, {0, 1, 0}, half_w, wall_h / 2), wm, "back_wall", false);
  s.has_floor = true;
}

void build_cylinder(SceneSpec& s, const ResolvedParams& r) {
  s.camera.position = {0, 1.2f, 0};
  const float rad = float(r["diameter"]) / 2, dist = float(r["distance"]);
  const float axis_z = -(dist + rad);
  floor_and_back_wall(s, axis_z - float(r["wall_gap"]), 6, 3.5f);
  const int m = add_material(s, uniform({0.9f, 0.9f, 0.9f}));
  add(s, make_cylinder({0, 0, axis_z}, {0, 1, 0}, rad, float(r["height"])), m, "column");
  s.light = {0.5f, 2.6f, -0.3f};
}

void build_box(SceneSpec& s, const ResolvedParams& r) {
  s.camera.position = {0, 0, 0};
  const float h = float(r["size"]) / 2;
  const int wm = add_material(s, uniform({0.8f, 0.8f, 0.8f}));
  const int bm = add_material(s, noisy({0.7f, 0.3f, 0.2f}, {0.6f, 0.25f, 0.15f}, 0.05f));
  add(s, make_rect({0, 0, -float(r["wall_distance"])}, {0, 0, 1}, {0, 1, 0}, 40, 40), wm, "wall", false);
  add(s, make_box({0, 0, -float(r["distance"]) - h}, {h, h, h}), bm, "box");
  s.light = {0.3f, 0.5f, 0};
  if (r["wall_distance"] <= r["distance"] + 2 * h)
    throw UsageError("scene 'box': wall_distance must exceed distance + size");
}

void furniture_chair(SceneSpec& s, float x, float z, int m) {
  add(s, make_box({x, 0.45f, z}, {0.22f, 0.025f, 0.22f}), m, "chair_seat");
  add(s, make_box({x, 0.78f, z - 0.2f}, {0.22f, 0.3f, 0.02f}), m, "chair_back");
  for (int i = 0; i < 4; ++i) {
    const float dx = (i & 1) ? 0.19f : -0.19f, dz = (i & 2) ? 0.19f : -0.19f;
    add(s, make_cylinder({x + dx, 0, z + dz}, {0, 1, 0}, 0.018f, 0.43f), m, "chair_leg");
  }
}

void build_room(SceneSpec& s, const ResolvedParams& r) {
  s.camera.position = {0, float(r["camera_height"]), 0};
  s.camera.pitch = float(r["pitch"]) * kDeg;
  const float back = -4.6f, hw = 2.25f, wh = 2.6f;
  floor_and_back_wall(s, back, hw, wh);
  const int wm = add_material(s, noisy({0.78f, 0.80f, 0.83f}, {0.72f, 0.74f, 0.77f}, 0.5f));
  add(s, make_rect({-hw, wh / 2, back / 2}, {1, 0, 0}, {0, 1, 0}, -back / 2 + 0.5f, wh / 2), wm, "left_wall", false);
  add(s, make_rect({hw, wh / 2, back / 2}, {-1, 0, 0}, {0, 1, 0}, -back / 2 + 0.5f, wh / 2), wm, "right_wall", false);
  const int wood = add_material(s, noisy({0.62f, 0.45f, 0.28f}, {0.45f, 0.30f, 0.17f}, 0.08f));
  add(s, make_box({0.6f, 0.74f, -2.6f}, {0.6f, 0.02f, 0.4f}), wood, "table_top");
  for (int i = 0; i < 4; ++i) {
    const float dx = (i & 1) ? 0.55f : -0.55f, dz = (i & 2) ? 0.35f : -0.35f;
    add(s, make_cylinder({0.6f + dx, 0, -2.6f + dz}, {0, 1, 0}, 0.025f, 0.72f), wood, "table_leg");
  }
  // A glossy black monitor: specular and dark, no depth measured on it (material NMD).
  add(s, make_box({0.6f, 0.96f, -2.85f}, {0.26f, 0.18f, 0.02f}), add_material(s, uniform({0.03f, 0.03f, 0.04f}, true)), "monitor");
  const int cloth = add_material(s, noisy({0.35f, 0.45f, 0.30f}, {0.28f, 0.38f, 0.24f}, 0.03f));
  add(s, make_box({-1.2f, 0.22f, -3.8f}, {0.9f, 0.22f, 0.45f}), cloth, "sofa_seat");
  add(s, make_box({-1.2f, 0.62f, -4.2f}, {0.9f, 0.4f, 0.12f}), cloth, "sofa_back");
  add(s, make_box({-2.0f, 0.38f, -3.8f}, {0.1f, 0.2f, 0.45f}), cloth, "sofa_arm");
  add(s, make_box({-0.4f, 0.38f, -3.8f}, {0.1f, 0.2f, 0.45f}), cloth, "sofa_arm");
  furniture_chair(s, 1.6f, -3.3f, wood);
  s.light = {0.4f, 2.4f, -1.6f};
}

void build_actor_scene(SceneSpec& s, const ResolvedParams& r, const std::string& name) {
  s.camera.position = {0, 1.3f, 0};
  s.camera.pitch = -8 * kDeg;
  const float back = -3.6f, hw = 2.2f, wh = 2.6f;
  floor_and_back_wall(s, back, hw, wh);
  const int wm = add_material(s, noisy({0.80f, 0.80f, 0.82f}, {0.74f, 0.74f, 0.76f}, 0.5f));
  add(s, make_rect({-hw, wh / 2, back / 2}, {1, 0, 0}, {0, 1, 0}, -back / 2 + 0.5f, wh / 2), wm, "left_wall", false);
  add(s, make_rect({hw, wh / 2, back / 2}, {-1, 0, 0}, {0, 1, 0}, -back / 2 + 0.5f, wh / 2), wm, "right_wall", false);
  const int wood = add_material(s, noisy({0.62f, 0.45f, 0.28f}, {0.45f, 0.30f, 0.17f}, 0.08f));
  const float dist = float(r["distance"]);
  s.script.z = -dist;
  s.script.wall_z = back;
  s.script.chair_z = std::max(-dist - 0.4f, back + 0.35f);
  s.script.touch_wall = r["touch_wall"] > 0.5;
  s.script.speed = float(r["speed"]);
  furniture_chair(s, s.script.chair_x, s.script.chair_z, wood);
  add(s, make_box({-1.6f, 0.6f, back + 0.2f}, {0.4f, 0.6f, 0.2f}), wood, "shelf");
  s.has_actor = true;
  s.background_frames = int(r["background_frames"]);
  s.illumination_change = float(r["illumination_change"]);
  s.style.hair_strands = int(r["hair_strands"]);
  s.style.hair_length = float(r["hair_length"]);
  if (name == "actor-7") s.style.hair = {0.55f, 0.40f, 0.20f};
  if (r["camouflage"] > 0.5) {  // the wall's colour (as shaded) and the floor's
    s.style.shirt = {0.78f, 0.78f, 0.80f};
    s.style.trousers = {0.52f, 0.40f, 0.29f};
  }
  if (r["strong_shadows"] > 0.5) {
    s.light = {-1.4f, 1.7f, -0.9f};
    s.intensity = 1.1f;
    s.ambient = 0.12f;
  } else {
    s.light = {0.5f, 2.4f, -1.0f};
  }
}

nlohmann::json vec(const Vec3f& v) { return {v.x, v.y, v.z}; }

class SceneGenerator : public SequenceGenerator {
 public:
  SceneGenerator(SceneSpec spec, const ResolvedParams& r, const GenOptions& o, const std::string& name)
      : spec_(std::move(spec)) {
    seed_ = o.seed;
    sensor_ = sensor_params(r);
    const float f = r["focal"] > 0 ? float(r["focal"]) : 580.f * o.width / 640.f;
    info_.format = "tele3d";
    info_.width = o.width;
    info_.height = o.height;
    info_.fps = r["fps"];
    info_.depth_scale = sensor_.depth_scale;
    info_.intrinsics = {f, f, (o.width - 1) / 2.f, (o.height - 1) / 2.f};
    info_.frames = o.frames;
    info_.background_frames = spec_.has_actor ? std::min(spec_.background_frames, o.frames) : 0;
    info_.sensor = "kinect-v1-sim";
    info_.baseline_m = sensor_.baseline;
    info_.disparity_subpixel = sensor_.subpixel;
    settings_.K = info_.intrinsics;
    settings_.width = o.width;
    settings_.height = o.height;
    settings_.baseline = sensor_.baseline;
    cam_from_world_ = spec_.camera.camera_from_world();
    for (const auto& n : spec_.prims) static_.push_back(transformed(n.p, cam_from_world_));
    if (spec_.has_actor) {
      actor_mat_ = int(spec_.materials.size());
      for (const auto& m : actor_materials(spec_.style)) spec_.materials.push_back(m);
      hair_ = make_hair(spec_.style, seed_ ^ 0x4A1Bull);
    }
    build_meta(name, r);
  }

  const SequenceInfo& info() const override { return info_; }
  const nlohmann::json& meta() const override { return meta_; }

  void render(int index, SynthFrame& out, const RenderOptions& opt) override {
    if (index < 0 || index >= info_.frames)
      throw UsageError("frame " + std::to_string(index) + " is outside the sequence");
    SceneFrame& sf = frame_;
    if (sf.prims.size() < static_.size() || !sf.static_key) {
      sf.prims = static_;
      sf.materials = spec_.materials;
    }
    sf.prims.resize(static_.size());
    sf.static_count = int(static_.size());
    sf.static_key = 1;  // camera, light and static primitives never change within a sequence
    sf.light = cam_from_world_.apply(spec_.light);
    sf.light_intensity = spec_.intensity;
    sf.ambient = spec_.ambient;
    const float T = std::max(1, info_.frames - 1);
    sf.gain = 1.f - spec_.illumination_change * 0.5f * (1.f - std::cos(3.14159265f * index / T));
    out.pose = nullptr;
    if (spec_.has_actor) {
      ActorPose pose;
      if (index >= info_.background_frames)
        pose = script_pose(spec_.script, float(index - info_.background_frames) / float(info_.fps));
      world_.clear();
      build_actor(pose, spec_.style, hair_, actor_mat_, world_);
      for (const auto& p : world_) sf.prims.push_back(transformed(p, cam_from_world_));
      out.pose = pose_json(pose, index);
    }
    settings_.background_layer = opt.background_layer;
    renderer_.render(sf, settings_, layers_);
    sensor_.depth_scale = info_.depth_scale;
    sensor_model_.measure(layers_, sensor_, info_.intrinsics, seed_, index, out.frame, labels_,
                          opt.debug ? &out.debug : nullptr);
    out.frame.index = index;
    out.frame.timestamp = index / info_.fps;
    if (opt.ground_truth) fill_gt(out.gt);
    if (opt.background_layer) {
      to_rgb(layers_.background, out.background);
      to_rgb(layers_.colour, out.clean);
    }
  }

 private:
  static void to_rgb(const Image<Vec3f>& in, Image<Rgb8>& out) {
    out.resize(in.width(), in.height(), Device::CPU);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec3f c = in.data()[i];
      auto q = [](float v) { return std::uint8_t(clamp_value(std::nearbyint(v), 0.f, 255.f)); };
      out.data()[i] = {q(c.x), q(c.y), q(c.z)};
    }
  }

  void fill_gt(GroundTruthFrame& gt) {
    gt.depth.copy_from(layers_.depth);
    gt.alpha.copy_from(layers_.alpha);
    gt.object_id.copy_from(layers_.object_id);
    gt.nmd_label.copy_from(labels_);
    to_rgb(layers_.foreground, gt.foreground);
  }

  nlohmann::json pose_json(const ActorPose& pose, int index) const {
    nlohmann::json j;
    j["frame"] = index;
    j["present"] = pose.present;
    if (!pose.present) return j;
    const Joints J = actor_joints(pose);
    nlohmann::json jw, jc;
    for (int k = 0; k < kJointCount; ++k) {
      jw[joint_name(k)] = vec(J[k]);
      jc[joint_name(k)] = vec(cam_from_world_.apply(J[k]));
    }
    j["joints_world"] = jw;
    j["joints_camera"] = jc;
    j["head_top_height"] = J[kHeadTop].y;  // above the floor (y = 0)
    j["hair_top_height"] = J[kHeadTop].y + spec_.style.hair_length * 0.3f;
    j["scenario"] = pose.sit > 0.5f ? "sitting" : "standing";
    j["root"] = vec(pose.root);
    j["facing_deg"] = pose.facing / kDeg;
    return j;
  }

  void build_meta(const std::string& name, const ResolvedParams& r) {
    nlohmann::json m;
    m["scene"] = name;
    m["seed"] = seed_;
    m["coordinates"] =
        "camera: x right, y down, z forward (metres); world: right-handed, y up, floor at y = 0";
    nlohmann::json params;
    for (const auto& [k, v] : r.num) params[k] = v;
    for (const auto& [k, v] : r.text) params[k] = v;
    m["params"] = params;
    const Rigid W = spec_.camera.world_from_camera();
    m["camera_pose"] = {{"world_from_camera",
                         {{W.R[0], W.R[1], W.R[2], W.t.x}, {W.R[3], W.R[4], W.R[5], W.t.y},
                          {W.R[6], W.R[7], W.R[8], W.t.z}, {0, 0, 0, 1}}},
                        {"position", vec(spec_.camera.position)},
                        {"pitch_deg", spec_.camera.pitch / kDeg}};
    m["light"] = {{"position_world", vec(spec_.light)}, {"intensity", spec_.intensity}, {"ambient", spec_.ambient}};
    nlohmann::json planes = nlohmann::json::array(), cyl = nlohmann::json::array(),
                   boxes = nlohmann::json::array(), others = nlohmann::json::array();
    for (std::size_t i = 0; i < spec_.prims.size(); ++i) {
      const Primitive& pc = static_[i];
      const Primitive& pw = spec_.prims[i].p;
      nlohmann::json o{{"name", spec_.prims[i].name}, {"id", pc.id},
                       {"no_depth_material", spec_.materials[pc.material].no_depth}};
      if (pc.type == PrimType::Rect) {
        // n . X = offset in camera space, normal towards the camera's side.
        Vec3f n = pc.ax[2];
        if (dot(n, pc.c) > 0) n = -n;
        o["normal"] = vec(n);
        o["offset"] = dot(n, pc.c);
        o["centre"] = vec(pc.c);
        o["extent"] = {2 * pc.half.x, 2 * pc.half.y};
        o["axes"] = {vec(pc.ax[0]), vec(pc.ax[1])};
        o["normal_world"] = vec(pw.ax[2]);
        o["centre_world"] = vec(pw.c);
        planes.push_back(o);
        if (spec_.prims[i].name == "floor") m["floor"] = o;
      } else if (pc.type == PrimType::Cylinder) {
        o["base"] = vec(pc.c);
        o["axis"] = vec(pc.ax[1]);
        o["radius"] = pc.radius;
        o["height"] = pc.height;
        o["base_world"] = vec(pw.c);
        o["axis_world"] = vec(pw.ax[1]);
        cyl.push_back(o);
      } else if (pc.type == PrimType::Box) {
        o["centre"] = vec(pc.c);
        o["half_extent"] = vec(pc.half);
        o["axes"] = {vec(pc.ax[0]), vec(pc.ax[1]), vec(pc.ax[2])};
        o["centre_world"] = vec(pw.c);
        boxes.push_back(o);
      }
    }
    m["planes"] = planes;
    m["cylinders"] = cyl;
    m["boxes"] = boxes;
    if (!spec_.has_floor) m["floor"] = nullptr;
    if (spec_.has_actor) {
      m["actor"] = {{"object_ids", "100..115 body parts, 150 hair"},
                    {"hair_strands", spec_.style.hair_strands},
                    {"strand_radius", spec_.style.strand_radius},
                    {"background_frames", info_.background_frames}};
      const float hw = 2.2f;
      m["walkable_area"] = {{"x", {-hw + 0.3f, hw - 0.3f}}, {"z", {spec_.script.wall_z + 0.3f, -1.0f}},
                            {"frame", "world"}};
    }
    meta_ = m;
  }

  SceneSpec spec_;
  SequenceInfo info_;
  SensorParams sensor_;
  RenderSettings settings_;
  Rigid cam_from_world_;
  std::vector<Primitive> static_, world_;
  std::vector<Strand> hair_;
  int actor_mat_ = 0;
  std::uint64_t seed_ = 1;
  nlohmann::json meta_;
  Renderer renderer_;
  Sensor sensor_model_;
  RenderLayers layers_;
  SceneFrame frame_;
  Image<std::uint8_t> labels_;
};

}  // namespace

void check_common_options(const GenOptions& o, const PresetInfo& p, int* frames) {
  *frames = o.frames > 0 ? o.frames : p.default_frames;
  if (o.frames < 0) throw UsageError("--frames must be positive, got " + std::to_string(o.frames));
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw UsageError("image size must be between 16 and 8192 pixels, got " +
                     std::to_string(o.width) + "x" + std::to_string(o.height));
}

std::unique_ptr<SequenceGenerator> make_generator(const std::string& scene, const GenOptions& o) {
  const PresetInfo* p = find_preset(scene);
  if (!p) {
    std::string names;
    for (const auto& q : presets()) names += " " + q.name;
    throw UsageError("unknown scene '" + scene + "' (scenes:" + names + ")");
  }
  if (scene == "composite")
    throw UsageError("scene 'composite' needs images: use make_composite (tele3d synth loads them)");
  GenOptions opt = o;
  check_common_options(o, *p, &opt.frames);
  const ResolvedParams r = resolve_params(*p, o.params);
  SceneSpec s;
  if (scene == "wall" || scene.rfind("thesis-wall", 0) == 0) build_wall(s, r);
  else if (scene == "cylinder" || scene.rfind("thesis-cylinder", 0) == 0) build_cylinder(s, r);
  else if (scene == "box") build_box(s, r);
  else if (scene == "room") build_room(s, r);
  else build_actor_scene(s, r, scene);
  return std::make_unique<SceneGenerator>(std::move(s), r, opt, scene);
}

}  // namespace t3d::synth
