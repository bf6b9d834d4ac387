#pragma once
// The Kinect v1 / PrimeSense structured-light sensor model applied to rendered layers:
// projector shadows, disparity quantization to 1/8 px after spatially correlated noise
// (Nguyen, Izadi, Lovell 2012: axial and lateral), NMD by range / grazing angle / material /
// dropouts at depth edges, colour noise and colour-depth misregistration at depth edges.
#include <cstdint>
#include <vector>

#include "core/frame.h"
#include "core/intrinsics.h"
#include "render.h"

namespace t3d::synth {

struct SensorParams {
  float baseline = 0.075f;         // IR camera - projector distance, metres
  float subpixel = 8.f;            // disparity quantized to 1/subpixel px
  float noise_scale = 1.f;         // multiplies sigma_z and sigma_L (0 = noise-free)
  float noise_correlation = 4.f;    // Gaussian sigma (px) of the noise's spatial correlation
  float colour_noise = 1.5f;       // colour sensor noise, std in 8-bit levels
  float misregistration = 1.f;     // colour-depth misregistration at depth edges, px (<= 2)
  float dropout = 0.15f;           // probability of a dropout on a depth-edge pixel
  float z_min = 0.5f, z_max = 4.5f;
  float grazing_deg = 80.f;
  float depth_scale = 1000.f;      // units per metre of the uint16 depth
};

// Axial noise, metres (theta: incidence angle, radians).
float sigma_axial(float z, float theta);
// Lateral noise, pixels.
float sigma_lateral(float theta);

struct SensorDebug {
  Image<float> noisy_m;      // depth + correlated noise, before quantization (per pixel)
  Image<float> quantized_m;  // the measured depth in metres (0 = NMD), before uint16 rounding
  // The lateral jitter's law, for oracles of the labels: a pixel measures its source
  // (x + round(jitter_mean_x + jitter_sigma * g1), y + round(jitter_sigma * g2)), g1, g2
  // independent standard normals (both maps 0 outside the edge band: no jitter), and its label
  // is label_here of that source, the class the pixel itself would get without jitter.
  Image<std::uint8_t> label_here;
  Image<float> jitter_mean_x, jitter_sigma;
  // Where a dropout may be drawn: 1 on depth-edge pixels (the draw, with probability
  // dropout_probability, is made there when no other NMD cause applies), else 0. An oracle that
  // knows the scene but not the draws uses these instead of label_here's dropouts.
  Image<std::uint8_t> dropout_site;
  float dropout_probability = 0.f;
};

class Sensor {
 public:
  // Writes frame.color / frame.depth and the NMD label per pixel.
  void measure(const RenderLayers& in, const SensorParams& p, const Intrinsics& K,
               std::uint64_t seed, int frame_index, Frame& out, Image<std::uint8_t>& labels,
               SensorDebug* debug);

 private:
  std::vector<float> white_, tmp_, field_;
  std::vector<std::uint8_t> edge_, band_, band2_;
};

}  // namespace t3d::synth
