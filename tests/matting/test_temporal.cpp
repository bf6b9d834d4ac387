// Temporal matting: exact on the colour-line model for a static stack, lower dtSSD than per-frame
// closed-form under frame noise, and no seams at block borders.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "device_test.h"
#include "matting/closed_form.h"
#include "matting/temporal_matting.h"
#include "matting/trimap_blocks.h"
#include "synthetic_matte.h"

using namespace t3d;

class Temporal : public test::DeviceTest {};

TEST_P(Temporal, StaticStackOfTwoColourBlendIsExact) {
  const test::SyntheticMatte s = test::soft_disk(96, 72, 22.f, 4.f, 4.f);
  const Image<Rgb8> c = on_device(s.color);
  const Image<std::uint8_t> t = on_device(s.trimap);
  TemporalMatting tm;
  const Image<float> a = tm.process({&c, &t}, {&c, &t}, {&c, &t}, device()).to(Device::CPU);
  // 8-bit colours are off the colour line by up to half a level (closed-form's bound: 0.03).
  EXPECT_LT(test::max_abs_diff_unknown(a, s.alpha, s.trimap), 0.03f);
  // The literal Hadamard weighting (kept for the ablation) is biased on the same blend (measured
  // mean error 14x larger).
  TemporalMattingOptions h;
  h.knn_weighting = kernels::matting::kHadamardCentred;
  TemporalMatting th(h);
  const Image<float> ah = th.process({&c, &t}, {&c, &t}, {&c, &t}, device()).to(Device::CPU);
  auto mean_err = [&](const Image<float>& x) {
    double e = 0;
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (s.trimap.data()[i] == 128) e += std::abs(x.data()[i] - s.alpha.data()[i]), ++n;
    return e / n;
  };
  EXPECT_GT(mean_err(ah), 3 * mean_err(a));
  // First frame (no previous one) replicates the current frame: the same answer.
  const Image<float> a0 = tm.process({}, {&c, &t}, {&c, &t}, device()).to(Device::CPU);
  EXPECT_LT(test::max_abs_diff_unknown(a, a0, s.trimap), 1e-6f);
}

// A static scene with independent colour noise per frame: the ground truth does not change, so
// dtSSD measures the flicker each method adds. With the pull towards the previous alpha (weight 3): at most 0.7x closed-form's dtSSD
// (the target) and no higher unknown-band MAD; the thesis' method alone (no previous-alpha
// pull) at least does not flicker more than closed-form (it did 3.2x with the literal MK weighting
// on raw-noise features).
TEST_P(Temporal, LowerFlickerThanPerFrameClosedForm) {
  const int n = 6;
  std::vector<test::SyntheticMatte> f;
  for (int i = 0; i < n; ++i) f.push_back(test::soft_disk(96, 72, 22.f, 4.f, 4.f, 6.f, 100 + i));
  std::vector<Image<Rgb8>> c;
  std::vector<Image<std::uint8_t>> t;
  for (auto& s : f) {
    c.push_back(on_device(s.color));
    t.push_back(on_device(s.trimap));
  }
  TemporalMattingOptions pulled;  // the pull towards the previous alpha (off by default)
  pulled.previous_alpha_weight = 3;
  pulled.alpha_frames = 0;        // the pull measured alone (no still alpha after the solve)
  TemporalMatting tm(pulled);
  TemporalMattingOptions thesis_only;
  thesis_only.previous_alpha_weight = 0;
  thesis_only.alpha_frames = 0;
  TemporalMatting tm0(thesis_only);
  ClosedFormOptions cf;
  cf.solver = ClosedFormSolver::Blocks;
  std::vector<Image<float>> at, at0, ac;
  for (int i = 0; i < n; ++i) {
    const MatteFrame prev = i > 0 ? MatteFrame{&c[i - 1], &t[i - 1]} : MatteFrame{};
    const MatteFrame next = i + 1 < n ? MatteFrame{&c[i + 1], &t[i + 1]} : MatteFrame{};
    at.push_back(tm.process(prev, {&c[i], &t[i]}, next, device()).to(Device::CPU));
    at0.push_back(tm0.process(prev, {&c[i], &t[i]}, next, device()).to(Device::CPU));
    ac.push_back(closed_form_matte(c[i], t[i], cf, device()).to(Device::CPU));
  }
  auto mad = [&](const std::vector<Image<float>>& a) {
    double acc = 0;
    int cnt = 0;
    for (int i = 0; i < n; ++i)
      for (std::size_t k = 0; k < a[i].size(); ++k)
        if (f[i].trimap.data()[k] == 128) acc += std::abs(a[i].data()[k] - f[i].alpha.data()[k]), ++cnt;
    return acc / cnt;
  };
  auto dtssd = [&](const std::vector<Image<float>>& a) {
    double acc = 0;
    for (int i = 1; i < n; ++i) {
      double s = 0;
      for (std::size_t k = 0; k < a[i].size(); ++k) {
        const double d = a[i].data()[k] - a[i - 1].data()[k];
        s += d * d;
      }
      acc += std::sqrt(s / a[i].size()) * 100;
    }
    return acc / (n - 1);
  };
  const double dt_t = dtssd(at), dt_0 = dtssd(at0), dt_c = dtssd(ac);
  std::printf("dtSSD temporal %.4f thesis-only %.4f closed-form %.4f; MAD %.5f %.5f %.5f\n", dt_t,
              dt_0, dt_c, mad(at), mad(at0), mad(ac));
  EXPECT_LT(dt_t, 0.7 * dt_c);
  EXPECT_LE(dt_0, 1.05 * dt_c);
  EXPECT_LE(mad(at), mad(ac) * 1.05 + 1e-5);
}

// A static soft edge (6 px ramp) whose trimap band flickers between 2 and 4 px half-width from
// frame to frame, as the trimaps of stages 1-3 do: with band 2 the ramp's ends are labelled
// known (wrongly) and switch to solved alpha in the next frame, flicker every method on these
// trimaps shares. The band union (band_union 1) lets the flickering pixels be solved in every frame:
// lower full-image dtSSD than both the own-trimap variant (band_union 0) and closed-form, at no
// higher full-image MAD against the ground truth.
TEST_P(Temporal, BandUnionSmoothsTrimapFlicker) {
  const int n = 6;
  std::vector<test::SyntheticMatte> f;
  for (int i = 0; i < n; ++i) f.push_back(test::soft_disk(96, 72, 22.f, 6.f, i % 2 ? 2.f : 4.f, 2.f, 200 + i));
  std::vector<Image<Rgb8>> c;
  std::vector<Image<std::uint8_t>> t;
  for (auto& s : f) {
    c.push_back(on_device(s.color));
    t.push_back(on_device(s.trimap));
  }
  TemporalMattingOptions own, uni;
  own.band_union = kBandUnionOff;
  uni.band_union = kBandUnionCurrent;
  own.previous_alpha_weight = uni.previous_alpha_weight = 3;  // as measured with the pull
  TemporalMatting tm(uni), tm_own(own);
  ClosedFormOptions cf;
  cf.solver = ClosedFormSolver::Blocks;
  std::vector<Image<float>> au, ao, ac;
  for (int i = 0; i < n; ++i) {
    const MatteFrame prev = i > 0 ? MatteFrame{&c[i - 1], &t[i - 1]} : MatteFrame{};
    const MatteFrame next = i + 1 < n ? MatteFrame{&c[i + 1], &t[i + 1]} : MatteFrame{};
    au.push_back(tm.process(prev, {&c[i], &t[i]}, next, device()).to(Device::CPU));
    ao.push_back(tm_own.process(prev, {&c[i], &t[i]}, next, device()).to(Device::CPU));
    ac.push_back(closed_form_matte(c[i], t[i], cf, device()).to(Device::CPU));
  }
  auto mad = [&](const std::vector<Image<float>>& a) {  // full image, against the ground truth
    double acc = 0;
    for (int i = 0; i < n; ++i)
      for (std::size_t k = 0; k < a[i].size(); ++k) acc += std::abs(a[i].data()[k] - f[i].alpha.data()[k]);
    return acc / (n * a[0].size());
  };
  auto dtssd = [&](const std::vector<Image<float>>& a) {  // static ground truth: g_t - g_t-1 = 0
    double acc = 0;
    for (int i = 1; i < n; ++i) {
      double s = 0;
      for (std::size_t k = 0; k < a[i].size(); ++k) {
        const double d = a[i].data()[k] - a[i - 1].data()[k];
        s += d * d;
      }
      acc += std::sqrt(s / a[i].size()) * 100;
    }
    return acc / (n - 1);
  };
  const double dt_u = dtssd(au), dt_o = dtssd(ao), dt_c = dtssd(ac);
  std::printf("dtSSD union %.4f own trimap %.4f closed-form %.4f; MAD %.5f %.5f %.5f\n", dt_u, dt_o,
              dt_c, mad(au), mad(ao), mad(ac));
  EXPECT_LT(dt_u, 0.7 * dt_o);
  EXPECT_LT(dt_u, 0.7 * dt_c);
  EXPECT_LE(mad(au), mad(ao));
  EXPECT_LE(mad(au), mad(ac));
}

TEST_P(Temporal, NoSeamsAtBlockBorders) {
  // Error against the ground truth within 2 px of a block border is no higher than elsewhere
  // (15 % slack for sampling).
  const test::SyntheticMatte s = test::soft_disk(160, 120, 40.f, 5.f, 5.f, 3.f, 7);
  const Image<Rgb8> c = on_device(s.color);
  const Image<std::uint8_t> t = on_device(s.trimap);
  TemporalMattingOptions blocks;
  blocks.partition = PartitionOptions{};  // the thesis' blocks (the global solve has none)
  TemporalMatting tm(blocks);
  const Image<float> a = tm.process({&c, &t}, {&c, &t}, {&c, &t}, device()).to(Device::CPU);
  Image<std::uint8_t> near(160, 120, std::uint8_t(0));
  for (const auto& b : partition_trimap(s.trimap.view()))
    for (int y = b.y; y < b.y + b.h; ++y)
      for (int x = b.x; x < b.x + b.w; ++x)
        if (x - b.x < 2 || b.x + b.w - 1 - x < 2 || y - b.y < 2 || b.y + b.h - 1 - y < 2) near(x, y) = 1;
  double e_near = 0, e_far = 0;
  int n_near = 0, n_far = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (s.trimap.data()[i] != 128) continue;
    const double e = std::abs(a.data()[i] - s.alpha.data()[i]);
    (near.data()[i] ? e_near : e_far) += e;
    (near.data()[i] ? n_near : n_far)++;
  }
  ASSERT_GT(n_near, 100);
  ASSERT_GT(n_far, 100);
  std::printf("MAD near block borders %.5f elsewhere %.5f\n", e_near / n_near, e_far / n_far);
  EXPECT_LE(e_near / n_near, 1.15 * (e_far / n_far) + 1e-4);
}

T3D_INSTANTIATE_DEVICE_TEST(Temporal);
