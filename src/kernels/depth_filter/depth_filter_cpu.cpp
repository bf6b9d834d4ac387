// CPU launchers of the depth-filter kernels (math in depth_filter_impl.h).
#include "core/parallel_for_cpu.h"
#include "kernels/depth_filter/depth_filter.h"
#include "kernels/depth_filter/depth_filter_impl.h"

namespace t3d {
namespace cpu {

namespace {
// Integral image I(x+1, y+1) = sum over x' <= x, y' <= y of value(x', y'); row 0 / column 0 zero.
// Integer sums: the result does not depend on the order (same as the CUDA scan). Pass 1: row
// prefix sums, rows over threads; pass 2: column sums, strips of 64 columns over threads (one
// parallel region, each thread walks its strip down the rows).
template <class T, class F>
void integral(int w, int h, ImageView<T> I, const F& value) {
  for (int x = 0; x <= w; ++x) I(x, 0) = T{};
#pragma omp parallel for schedule(static)
  for (int y = 0; y < h; ++y) {
    T run{};
    I(0, y + 1) = T{};
    for (int x = 0; x < w; ++x) {
      run.add(value(x, y));
      I(x + 1, y + 1) = run;
    }
  }
  constexpr int kStrip = 64;
  const int strips = (w + kStrip - 1) / kStrip;
#pragma omp parallel for schedule(static)
  for (int sidx = 0; sidx < strips; ++sidx) {
    const int xa = 1 + sidx * kStrip, xb = xa + kStrip < w + 1 ? xa + kStrip : w + 1;
    for (int y = 1; y < h; ++y)
      for (int x = xa; x < xb; ++x) I(x, y + 1).add(I(x, y));
  }
}

// Rows in chunks of 8, dynamically: per-pixel cost varies a lot (window sizes, holes, early exits).
template <class F>
void for_rows_dynamic(int width, int height, const F& f) {
#pragma omp parallel for schedule(dynamic, 8)
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) f(x, y);
}
}  // namespace

void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n) {
  parallel_for_2d_cpu(dst.width, dst.height,
                      kernels::BilateralKinfu{src, dst, R, space_w, color_w, color_n});
}

void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<kernels::Moments> ii,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, ImageView<Vec2f> grad,
                     const kernels::MsdaScaleParams& params) {
  integral(depth.width, depth.height, ii,
           [&](int x, int y) { return kernels::pixel_moments(depth(x, y), x, y); });
  for_rows_dynamic(depth.width, depth.height,
                      kernels::MultiScale{depth, ii, scale, label, center, grad, params});
}

void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<kernels::Tensor3> tensor, ImageView<kernels::Tensor3> ii,
                    ImageView<Vec2f> e1, int gr, const float* g, const float* dg,
                    float coherence_min) {
  parallel_for_2d_cpu(depth.width, depth.height, kernels::DogGradient{depth, tensor, gr, g, dg});
  integral(depth.width, depth.height, ii, [&](int x, int y) { return tensor(x, y); });
  parallel_for_2d_cpu(depth.width, depth.height, kernels::Eigen2{ii, scale, e1, coherence_min});
}

void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<const Vec2f> grad,
                 ImageView<std::uint16_t> out, const kernels::MsdaFilterParams& params) {
  for_rows_dynamic(depth.width, depth.height,
                      kernels::MsdaFilter{depth, scale, label, center, e1, grad, out, params});
}

}  // namespace cpu
}  // namespace t3d
