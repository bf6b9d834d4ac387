#pragma once
// Analytic primitives and their ray intersections (camera or world space, metres).
// Every primitive carries an orthonormal frame (c, ax[0..2]) so rigid transforms are trivial and
// procedural textures use local coordinates.
#include <cmath>
#include <cstdint>

#include "core/vec.h"

namespace t3d::synth {

inline Vec3f operator-(const Vec3f& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3f operator*(float s, const Vec3f& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3f normalized(const Vec3f& a) {
  const float n = norm(a);
  return n > 0 ? a * (1.f / n) : Vec3f{0, 0, 1};
}
inline Vec3f mul(const Vec3f& a, const Vec3f& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

enum class PrimType : std::uint8_t { Rect, Box, Cylinder, Sphere, Capsule, Ellipsoid };

struct Primitive {
  PrimType type = PrimType::Sphere;
  Vec3f c{0, 0, 0};                            // centre (Rect, Box, Sphere, Ellipsoid) or base point
  Vec3f ax[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // orthonormal frame; Rect normal = ax[2],
                                               // Cylinder / Capsule axis = ax[1]
  Vec3f half{0.5f, 0.5f, 0.5f};                // Rect/Box half extents, Ellipsoid radii
  float radius = 0.5f;                         // Sphere, Cylinder, Capsule
  float height = 1.f;                          // Cylinder, Capsule: length along ax[1]
  int material = 0;
  std::uint16_t id = 0;      // object id written to the ground truth
  bool foreground = false;   // part of the actor / foreground (alpha = 1)
  bool hair = false;         // sub-pixel strand (supersampled wherever it passes)
  bool casts_shadow = true;  // blocks the light and the projector
  // Bounding sphere (filled by finalize()).
  Vec3f bc{0, 0, 0};
  float br = 0;

  Vec3f to_local(const Vec3f& p) const {
    const Vec3f q = p - c;
    return {dot(q, ax[0]), dot(q, ax[1]), dot(q, ax[2])};
  }
  Vec3f dir_to_local(const Vec3f& d) const { return {dot(d, ax[0]), dot(d, ax[1]), dot(d, ax[2])}; }
  Vec3f from_local_dir(const Vec3f& d) const { return ax[0] * d.x + ax[1] * d.y + ax[2] * d.z; }
  void finalize();
};

// Nearest intersection with t in (tmin, tmax); returns the parameter or a negative value.
float intersect(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin, float tmax);
// Outward unit normal at a surface point `x` of p.
Vec3f normal_at(const Primitive& p, const Vec3f& x);

// Conservative test: can the segment o + t d, t in [0, tmax], touch the bounding sphere?
inline bool may_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float dd, float tmax) {
  const Vec3f oc = p.bc - o;
  float t = dot(oc, d) / dd;
  t = t < 0 ? 0 : (t > tmax ? tmax : t);
  const Vec3f q = o + d * t - p.bc;
  return dot(q, q) <= p.br * p.br;
}

// Builders (world or camera space).
Primitive make_rect(Vec3f centre, Vec3f normal, Vec3f up_hint, float half_w, float half_h);
Primitive make_box(Vec3f centre, Vec3f half, float yaw = 0.f);
Primitive make_cylinder(Vec3f base, Vec3f axis, float radius, float height);
Primitive make_sphere(Vec3f centre, float radius);
Primitive make_capsule(Vec3f a, Vec3f b, float radius);
Primitive make_ellipsoid(Vec3f centre, Vec3f radii, float yaw = 0.f);
// A frame whose second axis is `axis` (for Cylinder / Capsule).
void frame_from_axis(const Vec3f& axis, Vec3f out[3]);

// Rigid transform p' = R p + t (R row-major 3x3) applied to a primitive.
struct Rigid {
  float R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3f t{0, 0, 0};
  Vec3f rot(const Vec3f& v) const {
    return {R[0] * v.x + R[1] * v.y + R[2] * v.z, R[3] * v.x + R[4] * v.y + R[5] * v.z,
            R[6] * v.x + R[7] * v.y + R[8] * v.z};
  }
  Vec3f apply(const Vec3f& v) const { return rot(v) + t; }
};
Primitive transformed(const Primitive& p, const Rigid& T);

}  // namespace t3d::synth
