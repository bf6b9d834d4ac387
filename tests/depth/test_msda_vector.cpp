// The CPU launchers' 8-pixel vector paths (AVX2) against the plain per-pixel functors, which are
// what the CUDA backend runs: every map and the output must be bitwise equal. Scenes with holes,
// depth edges, image borders, widths that are not multiples of 8, and every option that changes
// the per-tap math; the vector run on 3 threads, the scalar one on 1. Where the CPU lacks AVX2 both runs would take the scalar path, so
// the test skips there.
#include <gtest/gtest.h>

#include <cstring>

#include <omp.h>

#include "depth/msda.h"
#include "kernels/depth_filter/depth_filter.h"
#include "sim.h"

using namespace t3d;
using depth::MsdaOptions;
using depth::MsdaPipeline;

namespace {
struct Maps {
  Image<std::uint16_t> out;
  Image<std::uint8_t> scale, labels;
  Image<float> center;
  Image<Vec2f> e1, grad;
};

// threads: the integral images are summed in one row block per thread, so 1 vs 3 threads also
// checks the blocks' offsets.
Maps run(const Image<std::uint16_t>& raw, const MsdaOptions& o, bool vector_paths, int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  cpu::set_vector_paths(vector_paths);
  MsdaPipeline p(o, Device::CPU);
  Maps m{Image<std::uint16_t>(raw.width(), raw.height(), Device::CPU), {}, {}, {}, {}, {}};
  p.run(raw.view(), m.out.view(), 1000.f);
  cpu::set_vector_paths(true);
  omp_set_num_threads(saved);
  m.scale = p.scale().to(Device::CPU);
  m.labels = p.labels().to(Device::CPU);
  m.center = p.center().to(Device::CPU);
  m.e1 = p.e1().to(Device::CPU);
  m.grad = p.gradient().to(Device::CPU);
  return m;
}

template <class T>
void expect_bitwise(const Image<T>& a, const Image<T>& b, const char* what, const char* variant) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      ASSERT_EQ(std::memcmp(&a(x, y), &b(x, y), sizeof(T)), 0)
          << what << " at " << x << "," << y << " (" << variant << ")";
}

Image<std::uint16_t> scene(int w, int h) {
  auto z = [](int x, int y) {
    return 1500.0 + 2.1 * x + 0.7 * y + (x > 60 && y > 20 && y < 70 ? -250.0 : 0.0) +
           ((x - 30) * (x - 30) + (y - 60) * (y - 60) < 150 ? 400.0 : 0.0);
  };
  auto raw = test::render(w, h, z, 4.0, 5);
  for (int i = 0; i < 60; ++i) raw((i * 37) % w, (i * 53) % h) = 0;  // scattered holes
  for (int y = h / 8; y < h / 8 + 6 && y < h; ++y)
    for (int x = w / 3; x < w / 3 + 7 && x < w; ++x) raw(x, y) = 0;  // a hole block
  for (int y = 0; y < h; ++y) raw(0, y) = raw(1, y) = 0;  // invalid border columns
  return raw;
}
}  // namespace

TEST(MsdaVectorPaths, EqualScalarFunctors) {
  // The launchers' condition for the vector paths (depth_filter_cpu.cpp, use_avx2).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2: no vector path to compare";
#else
  GTEST_SKIP() << "the vector paths are built for x86-64 only";
#endif
  struct V {
    const char* name;
    void (*set)(MsdaOptions&);
  };
  const V variants[] = {
      {"default", [](MsdaOptions&) {}},
      {"direction=0", [](MsdaOptions& o) { o.direction = 0; }},
      {"direction=2", [](MsdaOptions& o) { o.direction = 2; }},
      {"direction=3", [](MsdaOptions& o) { o.direction = 3; }},
      {"slope=0", [](MsdaOptions& o) { o.slope = false; }},
      {"taps=0", [](MsdaOptions& o) { o.taps = 0; }},
      {"multiscale=0", [](MsdaOptions& o) { o.multiscale = false; }},
      {"sigma_d_ref_m=0", [](MsdaOptions& o) { o.sigma_d_ref_m = 0.f; }},
      {"coherence_min=0,dog_sigma=2", [](MsdaOptions& o) { o.coherence_min = 0.f; o.dog_sigma = 2.f; }},
  };
  for (const auto& size : {std::pair<int, int>{123, 91}, {64, 40}, {13, 9}}) {
    const auto raw = scene(size.first, size.second);
    for (const V& v : variants) {
      MsdaOptions o;
      v.set(o);
      const Maps a = run(raw, o, true, 3), b = run(raw, o, false, 1);
      expect_bitwise(a.scale, b.scale, "scale", v.name);
      expect_bitwise(a.labels, b.labels, "labels", v.name);
      expect_bitwise(a.center, b.center, "center", v.name);
      expect_bitwise(a.grad, b.grad, "gradient", v.name);
      expect_bitwise(a.e1, b.e1, "e1", v.name);
      expect_bitwise(a.out, b.out, "output", v.name);
    }
  }
}
