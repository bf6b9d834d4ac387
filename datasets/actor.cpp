#include "actor.h"

#include <algorithm>
#include <cmath>

#include "rng.h"

namespace t3d::synth {
namespace {

constexpr float kPi = 3.14159265f;
inline Vec3f lerp(const Vec3f& a, const Vec3f& b, float t) { return a * (1 - t) + b * t; }
inline float clamp01(float v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }
inline float ramp(float t, float t0, float t1) { return clamp01((t - t0) / (t1 - t0)); }
inline float smoothstep(float t) { return t * t * (3 - 2 * t); }

// Two-bone IK with equal-ish bones: the elbow bends away from `pole`.
Vec3f elbow_for(const Vec3f& s, const Vec3f& target, float l1, float l2, const Vec3f& pole,
                Vec3f& hand) {
  Vec3f d = target - s;
  float len = norm(d);
  const float maxl = 0.999f * (l1 + l2);
  if (len > maxl) {
    d = d * (maxl / len);
    len = maxl;
  }
  hand = s + d;
  const float a = (l1 * l1 - l2 * l2 + len * len) / (2 * len);
  const float h = std::sqrt(std::max(0.f, l1 * l1 - a * a));
  const Vec3f u = normalized(d);
  Vec3f perp = pole - u * dot(pole, u);
  perp = normalized(perp);
  return s + u * a + perp * h;
}

}  // namespace

const char* joint_name(int j) {
  static const char* n[kJointCount] = {
      "pelvis", "chest", "neck", "head", "head_top", "shoulder_l", "elbow_l", "wrist_l",
      "shoulder_r", "elbow_r", "wrist_r", "hip_l", "knee_l", "ankle_l", "toe_l", "hip_r",
      "knee_r", "ankle_r", "toe_r"};
  return n[j];
}

ActorPose script_pose(const ActorScript& s, float t) {
  ActorPose p;
  p.present = true;
  constexpr float kEnd = 14.5f;
  float tau = t * s.speed;
  if (tau > kEnd) {  // ping-pong keeps the motion continuous
    const float m = std::fmod(tau, 2 * kEnd);
    tau = m > kEnd ? 2 * kEnd - m : m;
  }
  const float stand_z = s.touch_wall ? s.wall_z + 0.38f : s.z;
  const Vec3f stand{s.x, 0, stand_z};
  const Vec3f chair_front{s.chair_x, 0, s.chair_z + 0.25f};
  const float step = 0.7f;  // stride length per half cycle
  if (tau < 3.f) {  // walk in from the left
    const float a = tau / 3.f;
    p.root = {s.start_x + (stand.x - s.start_x) * a, 0, stand.z};
    p.facing = kPi / 2;
    p.walk = 1;
    p.walk_phase = (p.root.x - s.start_x) / step * kPi;
  } else if (tau < 3.7f) {  // turn to face the camera
    p.root = stand;
    p.facing = kPi / 2 * (1 - smoothstep(ramp(tau, 3.f, 3.7f)));
    p.walk = 1 - ramp(tau, 3.f, 3.3f);
    p.walk_phase = (stand.x - s.start_x) / step * kPi;
  } else if (tau < 7.f) {  // wave, or touch the wall behind with the right hand
    p.root = stand;
    const float a = smoothstep(ramp(tau, 3.7f, 4.1f)) * (1 - smoothstep(ramp(tau, 6.6f, 7.f)));
    if (s.touch_wall) {
      p.reach = a;
      // The right hand (image left, world -x) reaches back and sideways onto the wall.
      p.reach_target = {stand.x - 0.42f, 1.25f, s.wall_z + 0.05f};
    } else {
      p.wave = a;
      p.wave_phase = 2 * kPi * 1.5f * (tau - 3.7f);
    }
  } else if (tau < 9.5f) {  // turn around once
    p.root = stand;
    p.facing = 2 * kPi * smoothstep(ramp(tau, 7.f, 9.5f));
  } else if (tau < 11.5f) {  // walk to the chair
    const float a = ramp(tau, 9.5f, 11.5f);
    p.root = lerp(stand, chair_front, a);
    const Vec3f d = chair_front - stand;
    p.facing = std::atan2(d.x, d.z);
    p.walk = std::min(1.f, std::min(a, 1 - a) * 6.f);
    p.walk_phase = norm(d) * a / step * kPi;
  } else if (tau < 12.2f) {  // turn to face the camera
    const Vec3f d = chair_front - stand;
    p.root = chair_front;
    p.facing = std::atan2(d.x, d.z) * (1 - smoothstep(ramp(tau, 11.5f, 12.2f)));
  } else {  // sit down and stay seated, looking around
    p.root = chair_front;
    p.sit = smoothstep(ramp(tau, 12.2f, 13.2f));
    p.head_yaw = 0.35f * std::sin(1.3f * (tau - 12.2f)) * ramp(tau, 13.2f, 13.6f);
  }
  return p;
}

Joints actor_joints(const ActorPose& P) {
  const Vec3f up{0, 1, 0};
  const Vec3f f{std::sin(P.facing), 0, std::cos(P.facing)};
  const Vec3f r = cross(f, up);  // the actor's right
  const Vec3f o = P.root;
  auto at = [&](float right, float height, float fwd) { return o + r * right + up * height + f * fwd; };
  Joints J;
  // Sitting lowers the pelvis onto the seat, 0.22 m behind the feet.
  const float s = P.sit;
  const Vec3f body = f * (-0.22f * s) + up * (-0.45f * s);
  J[kPelvis] = at(0, 0.95f, 0) + body;
  J[kChest] = at(0, 1.35f, 0) + body;
  J[kNeck] = at(0, 1.50f, 0) + body;
  const Vec3f hf{std::sin(P.facing + P.head_yaw), 0, std::cos(P.facing + P.head_yaw)};
  J[kHead] = J[kNeck] + up * 0.12f + hf * 0.01f;
  J[kHeadTop] = J[kHead] + up * 0.115f;
  const float L1 = 0.28f, L2 = 0.26f, T = 0.43f, S = 0.42f;
  for (int side = 0; side < 2; ++side) {
    const float sg = side == 0 ? -1.f : 1.f;  // left = -r, right = +r
    const int sh = side == 0 ? kShoulderL : kShoulderR;
    const Vec3f shoulder = at(sg * 0.19f, 1.43f, 0) + body;
    const float swing = -0.35f * P.walk * std::sin(P.walk_phase) * sg;
    Vec3f elbow = shoulder + (up * -std::cos(swing) + f * std::sin(swing)) * L1 + r * (sg * 0.03f);
    Vec3f wrist = elbow + (up * -std::cos(swing * 1.4f) + f * std::sin(swing * 1.4f + 0.15f)) * L2;
    if (s > 0) {  // hands rest on the thighs
      const Vec3f we = shoulder + f * 0.15f + up * -0.26f + r * (sg * 0.02f);
      const Vec3f ww = we + f * 0.25f + up * -0.02f;
      elbow = lerp(elbow, we, s);
      wrist = lerp(wrist, ww, s);
    }
    if (side == 1 && P.wave > 0) {
      const Vec3f we = shoulder + normalized(r * 0.8f + up * 0.5f) * L1;
      const float w = 0.5f * std::sin(P.wave_phase);
      const Vec3f ww = we + (up * std::cos(w) + r * std::sin(w)) * L2;
      elbow = lerp(elbow, we, P.wave);
      wrist = lerp(wrist, ww, P.wave);
    }
    if (side == 1 && P.reach > 0) {
      Vec3f hand;
      const Vec3f target = P.reach_target - f * 0.0f;
      const Vec3f e = elbow_for(shoulder, target, L1, L2, up * -1.f + r * 0.5f, hand);
      elbow = lerp(elbow, e, P.reach);
      wrist = lerp(wrist, hand - normalized(hand - e) * 0.06f, P.reach);
    }
    J[sh] = shoulder;
    J[sh + 1] = elbow;
    J[sh + 2] = wrist;
    // Legs: gait swing about the hip; seated, the thighs are horizontal and the shins vertical.
    const int hp = side == 0 ? kHipL : kHipR;
    const Vec3f hip = at(sg * 0.09f, 0.92f, 0) + body;
    const float a = 0.45f * P.walk * std::sin(P.walk_phase) * sg;
    const float bend = 0.5f * P.walk * std::max(0.f, std::sin(P.walk_phase * sg + 1.2f));
    Vec3f knee = hip + (up * -std::cos(a) + f * std::sin(a)) * T;
    Vec3f ankle = knee + (up * -std::cos(a - bend) + f * std::sin(a - bend)) * S;
    if (s > 0) {
      const Vec3f ks = hip + f * T;
      const Vec3f as = at(sg * 0.1f, 0.08f, 0.2f);
      knee = lerp(knee, ks, s);
      ankle = lerp(ankle, as, s);
    }
    J[hp] = hip;
    J[hp + 1] = knee;
    J[hp + 2] = ankle;
    J[hp + 3] = ankle + f * 0.13f + up * -0.05f;
  }
  return J;
}

std::vector<Strand> make_hair(const ActorStyle& st, std::uint64_t seed) {
  std::vector<Strand> out;
  const Vec3f radii{0.085f, 0.115f, 0.1f};
  for (int i = 0, k = 0; int(out.size()) < st.hair_strands && k < 100000; ++k) {
    auto u01 = [&](int s) { return uniform01(hash_key(seed, std::uint64_t(k), std::uint64_t(s), kStreamScene)); };
    // Uniform direction on the sphere; keep the scalp (upper half, not the face).
    const float zc = 2 * u01(0) - 1, ph = 2 * kPi * u01(1), rr = std::sqrt(1 - zc * zc);
    const Vec3f u{rr * std::cos(ph), zc, rr * std::sin(ph)};  // y = zc is up
    if (u.y < -0.05f || (u.z > 0.35f && u.y < 0.55f)) continue;
    const Vec3f root{u.x * radii.x, u.y * radii.y, u.z * radii.z};
    const float len = st.hair_length * (0.6f + 0.8f * u01(2));
    const Vec3f jitter{u01(3) - 0.5f, u01(4) - 0.5f, u01(5) - 0.5f};
    const Vec3f d1 = normalized(u + Vec3f{0, -0.25f, 0} + jitter * 0.6f);
    const Vec3f p1 = root + d1 * (0.5f * len);
    const Vec3f d2 = normalized(d1 + Vec3f{0, -0.8f, 0} + jitter * 0.4f);
    out.push_back({root, p1, p1 + d2 * (0.5f * len)});
    ++i;
  }
  return out;
}

std::vector<Material> actor_materials(const ActorStyle& st) {
  std::vector<Material> m(5);
  m[0].albedo = st.skin;
  m[1].albedo = st.shirt;
  m[1].albedo2 = st.shirt * 0.85f;
  m[1].texture = Texture::Stripes;
  m[1].scale = 0.06f;
  m[2].albedo = st.trousers;
  m[3].albedo = st.hair;
  m[4].albedo = st.shoes;
  return m;
}

void build_actor(const ActorPose& P, const ActorStyle& st, const std::vector<Strand>& hair,
                 int mb, std::vector<Primitive>& prims) {
  if (!P.present) return;
  const Joints J = actor_joints(P);
  std::uint16_t part = 100;
  auto add = [&](Primitive p, int mat) {
    p.material = mb + mat;
    p.id = part++;
    p.foreground = true;
    prims.push_back(p);
  };
  const float yaw = P.facing;
  add(make_ellipsoid((J[kPelvis] + J[kChest]) * 0.5f + Vec3f{0, 0.03f, 0}, {0.17f, 0.27f, 0.11f}, yaw), 1);
  add(make_ellipsoid(J[kPelvis] + Vec3f{0, -0.02f, 0}, {0.16f, 0.11f, 0.11f}, yaw), 2);
  add(make_capsule(J[kNeck], J[kHead] + Vec3f{0, -0.06f, 0}, 0.05f), 0);
  add(make_ellipsoid(J[kHead], {0.085f, 0.115f, 0.1f}, yaw + P.head_yaw), 0);
  for (int s = 0; s < 2; ++s) {
    const int sh = s == 0 ? kShoulderL : kShoulderR, hp = s == 0 ? kHipL : kHipR;
    add(make_capsule(J[sh], J[sh + 1], 0.045f), 1);
    add(make_capsule(J[sh + 1], J[sh + 2], 0.037f), 0);
    add(make_sphere(J[sh + 2] + normalized(J[sh + 2] - J[sh + 1]) * 0.05f, 0.045f), 0);
    add(make_capsule(J[hp], J[hp + 1], 0.075f), 2);
    add(make_capsule(J[hp + 1], J[hp + 2], 0.055f), 2);
    Primitive foot = make_ellipsoid((J[hp + 2] + J[hp + 3]) * 0.5f, {0.05f, 0.045f, 0.12f}, yaw);
    add(foot, 4);
  }
  // Hair: strands in head-local coordinates, rotated with the head.
  const float hy = yaw + P.head_yaw, c = std::cos(hy), sn = std::sin(hy);
  auto to_world = [&](const Vec3f& l) {
    // Head-local x = the actor's right when facing +z is world -x; z = face direction.
    return J[kHead] + Vec3f{-l.x * c + l.z * sn, l.y, l.x * sn + l.z * c};
  };
  for (const Strand& s : hair) {
    const Vec3f a = to_world(s.p0), b = to_world(s.p1), e = to_world(s.p2);
    for (const auto& seg : {std::make_pair(a, b), std::make_pair(b, e)}) {
      Primitive p = make_capsule(seg.first, seg.second, st.strand_radius);
      p.material = mb + 3;
      p.id = 150;
      p.foreground = true;
      p.hair = true;
      p.casts_shadow = false;
      prims.push_back(p);
    }
  }
}

}  // namespace t3d::synth
