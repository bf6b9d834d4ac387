#pragma once
// Temporal matting of a static soft disk whose foreground and background carry a fixed texture
// (+-24 levels per channel, so the colour lines of the 3x3 windows do not hold and colour noise
// shows up in alpha) with independent per-channel noise in every frame; measured over frames
// 4..n-1 (the temporal means then hold 4 or more frames): dtSSD against the static ground truth
// and the unknown band's MAD. Shared by the colour-denoising and still-alpha tests.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "matting/temporal_matting.h"
#include "synthetic_matte.h"

namespace t3d::test {

struct FlickerMeasures {
  double dtssd = 0, band_mad = 0;
};

inline FlickerMeasures static_disk_flicker(const TemporalMattingOptions& opt, double noise_sigma, Device device,
                                           int n = 8) {
  const int w = 96, h = 72;
  const SyntheticMatte s = soft_disk(w, h, 22.f, 4.f, 4.f);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> texture(-24, 24);
  std::normal_distribution<double> noise(0, noise_sigma);
  std::vector<int> tex(s.color.size() * 3);
  for (int& v : tex) v = texture(rng);
  TemporalMatting tm(opt);
  std::vector<Image<Rgb8>> c;
  std::vector<Image<std::uint8_t>> t;
  for (int f = 0; f < n; ++f) {
    Image<Rgb8> im(w, h);
    for (std::size_t k = 0; k < im.size(); ++k) {
      const Rgb8 b = s.color.data()[k];
      const int base[3] = {b.r, b.g, b.b};
      std::uint8_t o[3];
      for (int ch = 0; ch < 3; ++ch)
        o[ch] = std::uint8_t(std::lround(std::fmin(255, std::fmax(0, base[ch] + tex[k * 3 + ch] + noise(rng)))));
      im.data()[k] = {o[0], o[1], o[2]};
    }
    c.push_back(tm.input_colour(im, device));  // the denoised colour, or a copy when denoising is off
    t.push_back(s.trimap.to(device));
  }
  std::vector<Image<float>> a;
  for (int i = 0; i < n; ++i) {
    const MatteFrame prev = i > 0 ? MatteFrame{&c[i - 1], &t[i - 1]} : MatteFrame{};
    const MatteFrame next = i + 1 < n ? MatteFrame{&c[i + 1], &t[i + 1]} : MatteFrame{};
    a.push_back(tm.process(prev, {&c[i], &t[i]}, next, device).to(Device::CPU));
  }
  FlickerMeasures m;
  int cnt = 0;
  for (int i = 4; i < n; ++i) {
    double sq = 0;
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      const double d = a[i].data()[k] - a[i - 1].data()[k];
      sq += d * d;
      if (s.trimap.data()[k] == 128) m.band_mad += std::abs(a[i].data()[k] - s.alpha.data()[k]), ++cnt;
    }
    m.dtssd += std::sqrt(sq / a[i].size()) * 100 / (n - 4);
  }
  m.band_mad /= cnt;
  return m;
}

}  // namespace t3d::test
