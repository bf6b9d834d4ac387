#include "kernels/depth_filter/depth_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/dispatch.h"

namespace t3d {

namespace {
template <class A, class B>
void same_size(const A& a, const B& b, const char* what) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(what) + ": image sizes differ");
}
template <class A, class B>
void integral_size(const A& a, const B& ii, const char* what) {
  if (ii.width != a.width + 1 || ii.height != a.height + 1)
    throw std::invalid_argument(std::string(what) + ": integral image must be (w+1) x (h+1)");
}
}  // namespace

void make_gauss_table(float* table) {
  for (int k = 0; k < kernels::kGaussSize; ++k) {
    const double t = double(k) / kernels::kGaussPerUnit;
    table[k] = float(std::exp(-0.5 * t * t));
  }
}

void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n, Device device) {
  same_size(src, dst, "bilateral_kinfu");
  if (R < 0) throw std::invalid_argument("bilateral_kinfu: negative radius");
  T3D_DISPATCH(device, bilateral_kinfu, src, dst, R, space_w, color_w, color_n);
}

void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<kernels::Moments> integral,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, const kernels::MsdaScaleParams& params,
                     Device device) {
  same_size(depth, scale, "msda_multiscale");
  same_size(depth, label, "msda_multiscale");
  same_size(depth, center, "msda_multiscale");
  integral_size(depth, integral, "msda_multiscale");
  if (params.count < 1 || params.count > kernels::kMaxScales)
    throw std::invalid_argument("msda_multiscale: bad number of scales");
  T3D_DISPATCH(device, msda_multiscale, depth, integral, scale, label, center, params);
}

void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<kernels::Tensor3> tensor, ImageView<kernels::Tensor3> integral,
                    ImageView<Vec2f> e1, int gr, const float* g, const float* dg,
                    float coherence_min, Device device) {
  same_size(depth, scale, "msda_direction");
  same_size(depth, tensor, "msda_direction");
  same_size(depth, e1, "msda_direction");
  integral_size(depth, integral, "msda_direction");
  T3D_DISPATCH(device, msda_direction, depth, scale, tensor, integral, e1, gr, g, dg,
               coherence_min);
}

void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<std::uint16_t> out,
                 const kernels::MsdaFilterParams& params, Device device) {
  same_size(depth, scale, "msda_filter");
  same_size(depth, label, "msda_filter");
  same_size(depth, center, "msda_filter");
  same_size(depth, e1, "msda_filter");
  same_size(depth, out, "msda_filter");
  T3D_DISPATCH(device, msda_filter, depth, scale, label, center, e1, out, params);
}

}  // namespace t3d
