// Geometry kernels at 640x480: depth -> metres -> points -> normals, device-resident data.
#include "bench_util.h"
#include "core/image.h"
#include "kernels/geometry/geometry.h"

namespace {
using namespace t3d;

void geometry_pipeline(benchmark::State& state, Device d) {
  Image<std::uint16_t> raw(640, 480, Device::CPU);
  for (std::size_t i = 0; i < raw.size(); ++i) raw.data()[i] = std::uint16_t(800 + (i * 37) % 2000);
  const Intrinsics K{580, 580, 319.5f, 239.5f};
  const auto in = raw.to(d);
  Image<float> m(640, 480, d);
  Image<Vec3f> p(640, 480, d), n(640, 480, d);
  for (auto _ : state) {
    depth_to_metres(in.view(), m.view(), 1000.f, d);
    backproject(m.view(), K, p.view(), d);
    point_normals(p.view(), n.view(), d);
    synchronize(d);
  }
}

T3D_BENCH_REGISTER(geometry)() {
  bench::register_on_devices("geometry/depth_points_normals_640x480", geometry_pipeline);
  return true;
}();
}  // namespace
