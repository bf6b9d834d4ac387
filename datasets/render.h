#pragma once
// Ray casting of a SceneFrame: noise-free depth, normals, object ids, colour, and exact alpha
// by 4x4 supersampling where coverage can be fractional (foreground silhouettes and hair).
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/intrinsics.h"
#include "scene.h"

namespace t3d::synth {

struct RenderLayers {
  Image<float> depth;          // z of the centre ray's hit, metres; 0 = nothing
  Image<float> cos_incidence;  // cos of the angle between the normal and the viewing ray
  Image<std::uint16_t> object_id;
  Image<std::uint8_t> flags;   // bit 0 foreground, 1 material without depth, 2 hidden from projector
  Image<std::uint8_t> supersampled;
  Image<float> alpha;          // foreground coverage
  Image<Vec3f> colour;         // noise-free image I, 0..255
  Image<Vec3f> foreground;     // F (0 where alpha = 0)
  Image<Vec3f> background;     // B (where alpha < 1; with background_layer, everywhere)
};
enum : std::uint8_t { kFlagForeground = 1, kFlagNoDepth = 2, kFlagProjectorShadow = 4 };

struct RenderSettings {
  Intrinsics K;
  int width = 640, height = 480;
  float baseline = 0.075f;        // projector at (-baseline, 0, 0) in camera space
  bool background_layer = false;  // also render B behind fully covered pixels
};

class Renderer {
 public:
  void render(const SceneFrame& scene, const RenderSettings& s, RenderLayers& out);

 private:
  void build_tiles(const SceneFrame& scene, const RenderSettings& s);
  std::vector<std::vector<std::uint16_t>> tiles_;  // primitives per 16x16 tile
  std::vector<std::vector<std::uint16_t>> rows_;   // non-hair casters per tile row (projector)
  std::vector<std::uint16_t> casters_;             // light casters
  struct Hair2D { float ax, ay, bx, by, w; };
  std::vector<Hair2D> hair2d_;                     // per primitive (hair only)
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<std::int16_t> hit_;  // per-frame workspaces, reused
  std::vector<std::uint8_t> near_hair_, fg_;
  // Dynamic-only lists (primitives from static_count on).
  std::vector<std::vector<std::uint16_t>> dtiles_, drows_;
  std::vector<std::uint16_t> dcasters_;
  Primitive dyn_bound_;  // bounding sphere of all dynamic casters (br < 0: none)
  // Light-space grid of the dynamic casters: directions from the light in tangent-plane
  // coordinates (a, b) = (D.u, D.v) / D.w, cells listing the casters whose bounds cover them.
  struct LightGrid {
    bool on = false;
    Vec3f u, v, w;
    float half = 0;  // grid covers [-half, half]^2
    static constexpr int kCells = 32;
    std::vector<std::vector<std::uint16_t>> cells;
  } lgrid_;
  void build_light_grid(const std::vector<Primitive>& prims, const Vec3f& light);
  // Static cache: per pixel hit, depth, incidence, albedo, diffuse term (static shadows
  // included) and projector occlusion by static primitives.
  struct StaticPixel {
    float t, cos_inc, diffuse;
    Vec3f albedo;
    std::int16_t prim;
    std::uint8_t projector_blocked;
  };
  std::vector<StaticPixel> cache_;
  std::uint64_t cache_key_ = 0;
  int cache_w_ = 0, cache_h_ = 0;
  void build_cache(const SceneFrame& scene, const RenderSettings& s);
};

constexpr int kTile = 16;
constexpr int kSuper = 4;  // 4x4 samples per supersampled pixel

}  // namespace t3d::synth
