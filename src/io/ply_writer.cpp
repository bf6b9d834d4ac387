#include "io/ply_writer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "io/output_dir.h"

namespace fs = std::filesystem;

namespace t3d::io {

bool valid_point(const Vec3f& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.z > 0.f;
}

namespace {

void check_inputs(const Image<Vec3f>& points, const Image<Rgb8>* colors) {
  if (points.device() != Device::CPU) throw std::invalid_argument("PLY writer: points are not on the CPU");
  if (colors && (colors->width() != points.width() || colors->height() != points.height() ||
                 colors->device() != Device::CPU))
    throw std::invalid_argument("PLY writer: colours and points differ in size or device");
}

class PlyOut {
 public:
  PlyOut(const fs::path& path, const PlyOptions& o) : file_(path, o.force), ascii_(o.ascii) {
    out_.open(file_.path(), std::ios::binary);
    if (!out_) throw std::runtime_error("cannot write " + file_.path().string());
  }
  void header(std::size_t vertices, bool color, std::size_t faces, bool with_faces) {
    out_ << "ply\nformat " << (ascii_ ? "ascii" : "binary_little_endian") << " 1.0\n"
         << "comment written by tele3d (camera space, metres, y down, z forward)\n"
         << "element vertex " << vertices << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (color) out_ << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (with_faces) out_ << "element face " << faces << "\nproperty list uchar int vertex_indices\n";
    out_ << "end_header\n";
    if (ascii_) out_.precision(9);
  }
  void vertex(const Vec3f& p, const Rgb8* c) {
    if (ascii_) {
      out_ << p.x << ' ' << p.y << ' ' << p.z;
      if (c) out_ << ' ' << int(c->r) << ' ' << int(c->g) << ' ' << int(c->b);
      out_ << '\n';
    } else {
      const float xyz[3] = {p.x, p.y, p.z};
      put(xyz, sizeof xyz);
      if (c) put(c, 3);
    }
  }
  void face(std::int32_t a, std::int32_t b, std::int32_t c) {
    if (ascii_) {
      out_ << "3 " << a << ' ' << b << ' ' << c << '\n';
    } else {
      const std::uint8_t n = 3;
      const std::int32_t v[3] = {a, b, c};
      put(&n, 1);
      put(v, sizeof v);
    }
  }
  void commit() {
    out_.close();
    if (!out_) throw std::runtime_error("cannot write " + file_.path().string());
    file_.commit();
  }

 private:
  void put(const void* p, std::size_t n) { out_.write(static_cast<const char*>(p), std::streamsize(n)); }
  // Host is little-endian (x86-64, aarch64), as binary_little_endian expects.
  OutputFile file_;
  std::ofstream out_;
  bool ascii_;
};

}  // namespace

std::size_t write_ply_points(const fs::path& path, const Image<Vec3f>& points, const Image<Rgb8>* colors,
                             const PlyOptions& options) {
  check_inputs(points, colors);
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) n += valid_point(points.data()[i]);
  PlyOut out(path, options);
  out.header(n, colors != nullptr, 0, false);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (valid_point(points.data()[i])) out.vertex(points.data()[i], colors ? &colors->data()[i] : nullptr);
  out.commit();
  return n;
}

MeshStats write_ply_mesh(const fs::path& path, const Image<Vec3f>& points, const Image<Rgb8>* colors,
                         const MeshOptions& mesh, const PlyOptions& options) {
  check_inputs(points, colors);
  const int w = points.width(), h = points.height();
  auto ok_pair = [&](const Vec3f& a, const Vec3f& b) {
    return std::fabs(a.z - b.z) <= mesh.max_jump_m + mesh.relative_jump * std::fmin(a.z, b.z);
  };
  auto ok_tri = [&](int i, int j, int k) {
    const Vec3f &a = points.data()[i], &b = points.data()[j], &c = points.data()[k];
    return valid_point(a) && valid_point(b) && valid_point(c) && ok_pair(a, b) && ok_pair(b, c) && ok_pair(a, c);
  };
  std::vector<std::int32_t> faces;
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const int a = y * w + x, b = a + 1, c = a + w, d = c + 1;
      if (ok_tri(a, c, b)) faces.insert(faces.end(), {a, c, b});
      if (ok_tri(b, c, d)) faces.insert(faces.end(), {b, c, d});
    }
  // Keep only referenced vertices, renumbered in pixel order.
  std::vector<std::int32_t> remap(points.size(), -1);
  for (std::int32_t v : faces) remap[v] = 0;
  std::int32_t next = 0;
  for (auto& r : remap)
    if (r == 0) r = next++;
  PlyOut out(path, options);
  out.header(std::size_t(next), colors != nullptr, faces.size() / 3, true);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (remap[i] >= 0) out.vertex(points.data()[i], colors ? &colors->data()[i] : nullptr);
  for (std::size_t f = 0; f < faces.size(); f += 3) out.face(remap[faces[f]], remap[faces[f + 1]], remap[faces[f + 2]]);
  out.commit();
  return {std::size_t(next), faces.size() / 3};
}

}  // namespace t3d::io
