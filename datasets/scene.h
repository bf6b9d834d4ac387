#pragma once
// A scene ready to render one frame: primitives in camera space (x right, y down, z forward,
// metres), materials with procedural textures, a point light that casts shadows.
#include <cstdint>
#include <vector>

#include "core/intrinsics.h"
#include "primitives.h"

namespace t3d::synth {

enum class Texture : std::uint8_t { Uniform, Checker, Noise, Stripes };

struct Material {
  Vec3f albedo{0.8f, 0.8f, 0.8f};   // linear reflectance in [0, 1]
  Vec3f albedo2{0.6f, 0.6f, 0.6f};  // second colour of the texture
  Texture texture = Texture::Uniform;
  float scale = 0.1f;        // texture period, metres
  bool no_depth = false;     // very dark or specular: the projector's pattern is lost (NMD)
};

struct SceneFrame {
  std::vector<Primitive> prims;  // camera space
  std::vector<Material> materials;
  Vec3f light{0, -2, 0};  // point light, camera space
  float light_intensity = 0.7f;
  float ambient = 0.35f;
  float gain = 1.f;  // global illumination (slow changes)
  // The first `static_count` primitives, the light and the camera do not change between frames
  // with the same non-zero `static_key`: the renderer then caches their per-pixel hits,
  // textures and shadows and only traces the others (the actor) per frame.
  int static_count = 0;
  std::uint64_t static_key = 0;
};

// Camera pose: position in the world (y up) and pitch (radians, positive looks up), yaw about y.
// The world is right-handed with y up; at yaw = 0 the camera looks along -z.
struct CameraPose {
  Vec3f position{0, 1.2f, 0};
  float pitch = 0.f, yaw = 0.f;
  Rigid world_from_camera() const;
  Rigid camera_from_world() const;
};

}  // namespace t3d::synth
