#pragma once
// A person built from primitives (ellipsoids, capsules, spheres) with a head of sub-pixel hair
// strands, and the scripted motion of the actor-N presets: walk in, turn, wave (or touch the
// wall), turn around, walk to a chair and sit.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "primitives.h"
#include "scene.h"

namespace t3d::synth {

enum Joint : int {
  kPelvis, kChest, kNeck, kHead, kHeadTop, kShoulderL, kElbowL, kWristL, kShoulderR, kElbowR,
  kWristR, kHipL, kKneeL, kAnkleL, kToeL, kHipR, kKneeR, kAnkleR, kToeR, kJointCount
};
const char* joint_name(int j);
using Joints = std::array<Vec3f, kJointCount>;  // world coordinates, y up, floor at y = 0

struct ActorPose {
  Vec3f root{0, 0, -2.5f};  // point on the floor between the feet
  float facing = 0.f;       // yaw; 0 faces the camera (+z)
  float walk_phase = 0.f, walk = 0.f;  // gait phase (radians) and amount [0, 1]
  float wave = 0.f, wave_phase = 0.f;  // right arm raised and waving
  float reach = 0.f;                   // right hand moves to reach_target (depth camouflage)
  Vec3f reach_target{0, 0, 0};
  float sit = 0.f;                     // 0 standing ... 1 seated (seat height 0.45 m)
  float head_yaw = 0.f;
  bool present = false;
};

struct ActorStyle {
  Vec3f skin{0.80f, 0.62f, 0.52f}, shirt{0.20f, 0.35f, 0.65f}, trousers{0.18f, 0.18f, 0.22f},
      hair{0.18f, 0.12f, 0.08f}, shoes{0.08f, 0.08f, 0.08f};
  int hair_strands = 140;
  float hair_length = 0.07f;  // metres beyond the scalp
  float strand_radius = 0.0004f;
};

struct ActorScript {
  float start_x = -2.4f, x = 0.f, z = -2.5f;  // enters from the left, stands at (x, z)
  float chair_x = 0.9f, chair_z = -2.9f;      // seat centre
  bool touch_wall = false;
  float wall_z = -3.6f;
  float speed = 1.f;  // time scale (fast motion > 1); the script ping-pongs when it runs out
};

ActorPose script_pose(const ActorScript& s, float t_seconds);
Joints actor_joints(const ActorPose& pose);

// Hair strands in head-local coordinates (x right, y up, z front of the face), from the seed.
struct Strand { Vec3f p0, p1, p2; };
std::vector<Strand> make_hair(const ActorStyle& style, std::uint64_t seed);

// Appends the actor's primitives (world space) and its materials (indices from material_base).
// Object ids: 100 + body part, 150 for hair. All are foreground.
void build_actor(const ActorPose& pose, const ActorStyle& style, const std::vector<Strand>& hair,
                 int material_base, std::vector<Primitive>& prims);
std::vector<Material> actor_materials(const ActorStyle& style);

}  // namespace t3d::synth
