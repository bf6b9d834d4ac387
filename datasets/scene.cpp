#include "scene.h"

#include <cmath>

namespace t3d::synth {

Rigid CameraPose::world_from_camera() const {
  // Columns: camera x (right), y (down), z (forward) expressed in the world.
  const float cp = std::cos(pitch), sp = std::sin(pitch), cy = std::cos(yaw), sy = std::sin(yaw);
  const Vec3f fwd0{0, sp, -cp}, down0{0, -cp, -sp};
  auto yawed = [&](Vec3f v) { return Vec3f{cy * v.x + sy * v.z, v.y, -sy * v.x + cy * v.z}; };
  const Vec3f right = yawed({1, 0, 0}), down = yawed(down0), fwd = yawed(fwd0);
  Rigid T;
  const float R[9] = {right.x, down.x, fwd.x, right.y, down.y, fwd.y, right.z, down.z, fwd.z};
  for (int i = 0; i < 9; ++i) T.R[i] = R[i];
  T.t = position;
  return T;
}

Rigid CameraPose::camera_from_world() const {
  const Rigid W = world_from_camera();
  Rigid T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.R[r * 3 + c] = W.R[c * 3 + r];
  T.t = -T.rot(W.t);
  return T;
}

}  // namespace t3d::synth
