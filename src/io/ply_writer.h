#pragma once
// PLY output of organized point maps: point clouds (valid points only) and meshes (organized
// triangulation of the pixel grid, cut where the depth jumps). Binary little-endian by default.
#include <filesystem>

#include "core/image.h"
#include "core/vec.h"

namespace t3d::io {

struct PlyOptions {
  bool ascii = false;  // ASCII instead of binary_little_endian (larger, for inspection and tests)
  bool force = false;  // replace an existing file
};

// A point is valid when z > 0 and all coordinates are finite.
bool valid_point(const Vec3f& p);

// Writes the valid points of `points` (camera space, metres), with the colours of `colors` when
// given (same size). Returns the number of points written. Atomic (OutputFile).
std::size_t write_ply_points(const std::filesystem::path& path, const Image<Vec3f>& points,
                             const Image<Rgb8>* colors = nullptr, const PlyOptions& options = {});

// Edge cutting of the organized mesh: a triangle is kept when its three points are valid and
// every pair differs in z by at most max_jump_m + relative_jump * (smaller z). The caller picks
// the threshold (e.g. a few Kinect quantization steps, about z^2/348 m each).
struct MeshOptions {
  float max_jump_m = 0.05f;
  float relative_jump = 0.f;
};

struct MeshStats {
  std::size_t vertices = 0, triangles = 0;
};

// Two triangles per 2x2 pixel cell, (x,y),(x,y+1),(x+1,y) and (x+1,y),(x,y+1),(x+1,y+1), wound so
// that their normals face the camera (-z). Only vertices used by a triangle are written.
MeshStats write_ply_mesh(const std::filesystem::path& path, const Image<Vec3f>& points,
                         const Image<Rgb8>* colors, const MeshOptions& mesh, const PlyOptions& options = {});

}  // namespace t3d::io
