#pragma once
// Counter-based random numbers: every value is a pure function of (seed, frame, pixel, stream),
// so results do not depend on the order in which OpenMP threads visit pixels.
#include <cstdint>

namespace t3d::synth {

// splitmix64's finaliser: a bijective 64-bit mixer with good avalanche.
inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Named streams keep independent uses of the same (frame, pixel) uncorrelated.
enum Stream : std::uint32_t {
  kStreamDepthNoise = 1,
  kStreamLateral = 2,
  kStreamDropout = 3,
  kStreamColour = 4,
  kStreamScene = 5,
  kStreamMisregistration = 6,
  kStreamTexture = 7,
};

inline std::uint64_t hash_key(std::uint64_t seed, std::uint64_t frame, std::uint64_t index,
                              std::uint32_t stream) {
  return mix64(mix64(mix64(seed ^ (std::uint64_t(stream) << 56)) ^ frame) ^ index);
}

// Uniform in [0, 1) from 24 bits of h.
inline float uniform01(std::uint64_t h) { return float(h >> 40) * (1.0f / 16777216.0f); }

// Approximately standard normal from one hash: the sum of four 16-bit uniforms (Irwin-Hall,
// exact mean 0 and variance 1, tails cut at +-3.46). Cheap enough for every pixel and frame.
inline float gaussian(std::uint64_t h) {
  const float s = float(h & 0xFFFF) + float((h >> 16) & 0xFFFF) + float((h >> 32) & 0xFFFF) +
                  float(h >> 48);
  // Each term is uniform on {0..65535}: mean 32767.5, variance (65536^2 - 1) / 12.
  constexpr float kMean = 4.f * 32767.5f;
  constexpr float kInvStd = 1.7320508f / 65536.f;  // 1 / sqrt(4 * 65536^2 / 12)
  return (s - kMean) * kInvStd;
}

}  // namespace t3d::synth
