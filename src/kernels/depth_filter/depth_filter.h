#pragma once
// Depth-filter kernels (msda's three stages, the KinectFusion bilateral) on either backend; the
// device is where all views' memory lives (tables included). Per-pixel math: depth_filter_impl.h.
#include <cstdint>
#include <vector>

#include "core/device.h"
#include "core/image.h"
#include "core/vec.h"
#include "kernels/depth_filter/depth_filter_impl.h"

namespace t3d {

// PCL KinectFusion bilateral: tables as described in BilateralKinfu.
void bilateral_kinfu(ImageView<const std::uint16_t> src, ImageView<std::uint16_t> dst, int R,
                     const float* space_w, const float* color_w, int color_n, Device device);

// msda stage 1: integral image of the moments ((w+1) x (h+1), filled here), then the scale map,
// labels and range centres.
void msda_multiscale(ImageView<const std::uint16_t> depth, ImageView<kernels::Moments> integral,
                     ImageView<std::uint8_t> scale, ImageView<std::uint8_t> label,
                     ImageView<float> center, ImageView<Vec2f> grad,
                     const kernels::MsdaScaleParams& params, Device device);
// msda stage 2: DoG gradients -> per-pixel tensor (`tensor`, w x h) -> integral ((w+1) x (h+1))
// -> eigenvector map over each pixel's optimal window.
void msda_direction(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                    ImageView<kernels::Tensor3> tensor, ImageView<kernels::Tensor3> integral,
                    ImageView<Vec2f> e1, int gr, const float* g, const float* dg,
                    float coherence_min, Device device);
// msda stage 3: filtering and hole filling.
void msda_filter(ImageView<const std::uint16_t> depth, ImageView<const std::uint8_t> scale,
                 ImageView<const std::uint8_t> label, ImageView<const float> center,
                 ImageView<const Vec2f> e1, ImageView<const Vec2f> grad,
                 ImageView<std::uint16_t> out, const kernels::MsdaFilterParams& params,
                 Device device);

// Host-side tables shared by both backends.
void make_gauss_table(float* table);  // kernels::kGaussSize entries of exp(-t^2/2)
// Tap tables for every odd window side 1..kMaxSide: dense up to `taps_per_axis` samples per axis
// (0 = always dense), else one tap per k x k cell (k = ceil(side / taps_per_axis)) at a fixed
// pseudo-random, point-symmetric position inside the cell. Fills begin/count (indexed by side).
std::vector<kernels::Tap> make_tap_tables(int taps_per_axis, int* begin, int* count);
// f_e of every tap for each of kernels::kDirBins e1 bins (bin centre angle (b + 1/2) pi / bins),
// laid out as MsdaFilterParams::fe says; exact exp in double; 1 at the centre tap. Also fills the
// bin boundaries p.bin_cos / p.bin_sin, p.tap_centre and p.fe_ones (a row of ones at the end;
// only that row for direction == kDirOff).
std::vector<float> make_direction_tables(const std::vector<kernels::Tap>& taps, int direction,
                                         double sigma_e_deg, kernels::MsdaFilterParams& p);

namespace cpu {
// The CPU launchers run some stages on 8 pixels at once (AVX2, where the CPU has it) with the
// per-pixel functors' exact operations; false forces the plain per-pixel functors (tests compare).
void set_vector_paths(bool on);
void bilateral_kinfu(ImageView<const std::uint16_t>, ImageView<std::uint16_t>, int, const float*,
                     const float*, int);
void msda_multiscale(ImageView<const std::uint16_t>, ImageView<kernels::Moments>,
                     ImageView<std::uint8_t>, ImageView<std::uint8_t>, ImageView<float>,
                     ImageView<Vec2f>, const kernels::MsdaScaleParams&);
void msda_direction(ImageView<const std::uint16_t>, ImageView<const std::uint8_t>,
                    ImageView<kernels::Tensor3>, ImageView<kernels::Tensor3>, ImageView<Vec2f>, int,
                    const float*, const float*, float);
void msda_filter(ImageView<const std::uint16_t>, ImageView<const std::uint8_t>,
                 ImageView<const std::uint8_t>, ImageView<const float>, ImageView<const Vec2f>,
                 ImageView<const Vec2f>, ImageView<std::uint16_t>, const kernels::MsdaFilterParams&);
}  // namespace cpu
namespace cuda {
void bilateral_kinfu(ImageView<const std::uint16_t>, ImageView<std::uint16_t>, int, const float*,
                     const float*, int);
void msda_multiscale(ImageView<const std::uint16_t>, ImageView<kernels::Moments>,
                     ImageView<std::uint8_t>, ImageView<std::uint8_t>, ImageView<float>,
                     ImageView<Vec2f>, const kernels::MsdaScaleParams&);
void msda_direction(ImageView<const std::uint16_t>, ImageView<const std::uint8_t>,
                    ImageView<kernels::Tensor3>, ImageView<kernels::Tensor3>, ImageView<Vec2f>, int,
                    const float*, const float*, float);
void msda_filter(ImageView<const std::uint16_t>, ImageView<const std::uint8_t>,
                 ImageView<const std::uint8_t>, ImageView<const float>, ImageView<const Vec2f>,
                 ImageView<const Vec2f>, ImageView<std::uint16_t>, const kernels::MsdaFilterParams&);
}  // namespace cuda

}  // namespace t3d
