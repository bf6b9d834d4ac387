#include "primitives.h"

#include <algorithm>

namespace t3d::synth {
namespace {

// Solves a t^2 + 2 b t + c = 0; the nearest root in (tmin, tmax) or -1.
inline float nearest_root(float a, float b, float c, float tmin, float tmax) {
  const float disc = b * b - a * c;
  if (disc < 0 || a == 0) return -1.f;
  const float s = std::sqrt(disc);
  float t = (-b - s) / a;
  if (t > tmin && t < tmax) return t;
  t = (-b + s) / a;
  if (t > tmin && t < tmax) return t;
  return -1.f;
}

inline float rect_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin, float tmax) {
  const float dn = dot(d, p.ax[2]);
  if (dn == 0) return -1.f;
  const float t = dot(p.c - o, p.ax[2]) / dn;
  if (!(t > tmin && t < tmax)) return -1.f;
  const Vec3f q = o + d * t - p.c;
  if (std::fabs(dot(q, p.ax[0])) > p.half.x || std::fabs(dot(q, p.ax[1])) > p.half.y) return -1.f;
  return t;
}

inline float box_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin, float tmax) {
  const Vec3f lo = p.to_local(o), ld = p.dir_to_local(d);
  const float os[3] = {lo.x, lo.y, lo.z}, ds[3] = {ld.x, ld.y, ld.z};
  const float hs[3] = {p.half.x, p.half.y, p.half.z};
  float tnear = -1e30f, tfar = 1e30f;
  for (int i = 0; i < 3; ++i) {
    if (ds[i] == 0) {
      if (std::fabs(os[i]) > hs[i]) return -1.f;
      continue;
    }
    float a = (-hs[i] - os[i]) / ds[i], b = (hs[i] - os[i]) / ds[i];
    if (a > b) std::swap(a, b);
    tnear = std::max(tnear, a);
    tfar = std::min(tfar, b);
  }
  if (tnear > tfar) return -1.f;
  if (tnear > tmin && tnear < tmax) return tnear;
  if (tfar > tmin && tfar < tmax) return tfar;  // origin inside the box
  return -1.f;
}

inline float cylinder_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin,
                          float tmax) {
  const Vec3f lo = p.to_local(o), ld = p.dir_to_local(d);
  float best = -1.f;
  // Side: x^2 + z^2 = r^2 in the local frame, 0 <= y <= h.
  const float a = ld.x * ld.x + ld.z * ld.z;
  if (a > 0) {
    const float b = lo.x * ld.x + lo.z * ld.z;
    const float c = lo.x * lo.x + lo.z * lo.z - p.radius * p.radius;
    const float disc = b * b - a * c;
    if (disc >= 0) {
      const float s = std::sqrt(disc);
      for (float t : {(-b - s) / a, (-b + s) / a}) {
        if (t > tmin && t < tmax) {
          const float y = lo.y + ld.y * t;
          if (y >= 0 && y <= p.height) {
            best = t;
            break;
          }
        }
      }
    }
  }
  // Caps.
  if (ld.y != 0) {
    for (float yc : {0.f, p.height}) {
      const float t = (yc - lo.y) / ld.y;
      if (t > tmin && t < tmax && (best < 0 || t < best)) {
        const float x = lo.x + ld.x * t, z = lo.z + ld.z * t;
        if (x * x + z * z <= p.radius * p.radius) best = t;
      }
    }
  }
  return best;
}

inline float sphere_hit(const Vec3f& centre, float r, const Vec3f& o, const Vec3f& d, float tmin,
                        float tmax) {
  const Vec3f oc = o - centre;
  return nearest_root(dot(d, d), dot(oc, d), dot(oc, oc) - r * r, tmin, tmax);
}

// Capsule: segment a..b (b = c + ax[1] * height) swept by a sphere (after Inigo Quilez).
inline float capsule_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin,
                         float tmax) {
  const Vec3f ba = p.ax[1] * p.height, oa = o - p.c;
  const float baba = dot(ba, ba), bard = dot(ba, d), baoa = dot(ba, oa);
  const float rdoa = dot(d, oa), oaoa = dot(oa, oa), dd = dot(d, d);
  const float a = baba * dd - bard * bard;
  const float b = baba * rdoa - baoa * bard;
  const float c = baba * oaoa - baoa * baoa - p.radius * p.radius * baba;
  float best = -1.f;
  if (a > 0) {
    const float disc = b * b - a * c;
    if (disc >= 0) {
      const float s = std::sqrt(disc);
      for (float t : {(-b - s) / a, (-b + s) / a}) {
        if (t > tmin && t < tmax) {
          const float y = baoa + t * bard;
          if (y > 0 && y < baba) {
            best = t;
            break;
          }
        }
      }
    }
  }
  for (const Vec3f& e : {p.c, p.c + ba}) {
    const float t = sphere_hit(e, p.radius, o, d, tmin, tmax);
    if (t > 0 && (best < 0 || t < best)) best = t;
  }
  return best;
}

inline float ellipsoid_hit(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin,
                           float tmax) {
  Vec3f lo = p.to_local(o), ld = p.dir_to_local(d);
  lo = {lo.x / p.half.x, lo.y / p.half.y, lo.z / p.half.z};
  ld = {ld.x / p.half.x, ld.y / p.half.y, ld.z / p.half.z};
  return nearest_root(dot(ld, ld), dot(lo, ld), dot(lo, lo) - 1.f, tmin, tmax);
}

}  // namespace

float intersect(const Primitive& p, const Vec3f& o, const Vec3f& d, float tmin, float tmax) {
  switch (p.type) {
    case PrimType::Rect: return rect_hit(p, o, d, tmin, tmax);
    case PrimType::Box: return box_hit(p, o, d, tmin, tmax);
    case PrimType::Cylinder: return cylinder_hit(p, o, d, tmin, tmax);
    case PrimType::Sphere: return sphere_hit(p.c, p.radius, o, d, tmin, tmax);
    case PrimType::Capsule: return capsule_hit(p, o, d, tmin, tmax);
    case PrimType::Ellipsoid: return ellipsoid_hit(p, o, d, tmin, tmax);
  }
  return -1.f;
}

Vec3f normal_at(const Primitive& p, const Vec3f& x) {
  switch (p.type) {
    case PrimType::Rect: return p.ax[2];
    case PrimType::Box: {
      const Vec3f l = p.to_local(x);
      const float rx = std::fabs(l.x) / p.half.x, ry = std::fabs(l.y) / p.half.y,
                  rz = std::fabs(l.z) / p.half.z;
      if (rx >= ry && rx >= rz) return p.ax[0] * (l.x > 0 ? 1.f : -1.f);
      if (ry >= rz) return p.ax[1] * (l.y > 0 ? 1.f : -1.f);
      return p.ax[2] * (l.z > 0 ? 1.f : -1.f);
    }
    case PrimType::Cylinder: {
      const Vec3f l = p.to_local(x);
      if (l.y <= 1e-5f) return -p.ax[1];
      if (l.y >= p.height - 1e-5f) return p.ax[1];
      return normalized(p.ax[0] * l.x + p.ax[2] * l.z);
    }
    case PrimType::Sphere: return normalized(x - p.c);
    case PrimType::Capsule: {
      const Vec3f q = x - p.c;
      float h = dot(q, p.ax[1]);
      h = h < 0 ? 0 : (h > p.height ? p.height : h);
      return normalized(q - p.ax[1] * h);
    }
    case PrimType::Ellipsoid: {
      const Vec3f l = p.to_local(x);
      return normalized(p.from_local_dir(
          {l.x / (p.half.x * p.half.x), l.y / (p.half.y * p.half.y), l.z / (p.half.z * p.half.z)}));
    }
  }
  return {0, 0, -1};
}

void Primitive::finalize() {
  switch (type) {
    case PrimType::Rect:
      bc = c;
      br = std::sqrt(half.x * half.x + half.y * half.y);
      break;
    case PrimType::Box:
      bc = c;
      br = norm(half);
      break;
    case PrimType::Cylinder:
      bc = c + ax[1] * (0.5f * height);
      br = std::sqrt(radius * radius + 0.25f * height * height);
      break;
    case PrimType::Sphere:
      bc = c;
      br = radius;
      break;
    case PrimType::Capsule:
      bc = c + ax[1] * (0.5f * height);
      br = 0.5f * height + radius;
      break;
    case PrimType::Ellipsoid:
      bc = c;
      br = std::max(half.x, std::max(half.y, half.z));
      break;
  }
  br *= 1.0001f;
}

void frame_from_axis(const Vec3f& axis, Vec3f out[3]) {
  const Vec3f y = normalized(axis);
  const Vec3f hint = std::fabs(y.x) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 0, 1};
  const Vec3f z = normalized(cross(hint, y));
  out[0] = cross(y, z);
  out[1] = y;
  out[2] = z;
}

Primitive make_rect(Vec3f centre, Vec3f normal, Vec3f up_hint, float half_w, float half_h) {
  Primitive p;
  p.type = PrimType::Rect;
  p.c = centre;
  p.ax[2] = normalized(normal);
  p.ax[0] = normalized(cross(up_hint, p.ax[2]));
  p.ax[1] = cross(p.ax[2], p.ax[0]);
  p.half = {half_w, half_h, 0};
  p.finalize();
  return p;
}

Primitive make_box(Vec3f centre, Vec3f half, float yaw) {
  Primitive p;
  p.type = PrimType::Box;
  p.c = centre;
  const float cy = std::cos(yaw), sy = std::sin(yaw);
  p.ax[0] = {cy, 0, -sy};
  p.ax[1] = {0, 1, 0};
  p.ax[2] = {sy, 0, cy};
  p.half = half;
  p.finalize();
  return p;
}

Primitive make_cylinder(Vec3f base, Vec3f axis, float radius, float height) {
  Primitive p;
  p.type = PrimType::Cylinder;
  p.c = base;
  frame_from_axis(axis, p.ax);
  p.radius = radius;
  p.height = height;
  p.finalize();
  return p;
}

Primitive make_sphere(Vec3f centre, float radius) {
  Primitive p;
  p.type = PrimType::Sphere;
  p.c = centre;
  p.radius = radius;
  p.finalize();
  return p;
}

Primitive make_capsule(Vec3f a, Vec3f b, float radius) {
  Primitive p;
  p.type = PrimType::Capsule;
  p.c = a;
  const Vec3f ab = b - a;
  const float h = norm(ab);
  frame_from_axis(h > 0 ? ab : Vec3f{0, 1, 0}, p.ax);
  p.radius = radius;
  p.height = h;
  p.finalize();
  return p;
}

Primitive make_ellipsoid(Vec3f centre, Vec3f radii, float yaw) {
  Primitive p = make_box(centre, radii, yaw);
  p.type = PrimType::Ellipsoid;
  p.finalize();
  return p;
}

Primitive transformed(const Primitive& p, const Rigid& T) {
  Primitive q = p;
  q.c = T.apply(p.c);
  for (int i = 0; i < 3; ++i) q.ax[i] = T.rot(p.ax[i]);
  q.finalize();
  return q;
}

}  // namespace t3d::synth
