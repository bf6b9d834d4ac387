// Stage 1 on colour against a peer implementation of the same paper: OpenCV bgsegm's
// BackgroundSubtractorMOG with the same parameters, on a synthetic actor sequence.
// Also the morphology against cv::erode / cv::dilate with the 5x5 diamond.
#include <gtest/gtest.h>

#include <opencv2/bgsegm.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>
#include <iostream>

#include "datasets/generator.h"
#include "kernels/foreground/foreground.h"
#include "matting/background_model.h"
#include "matting/trimap.h"

using namespace t3d;

TEST(MogAgreement, ColourMaskAgreesWithOpenCvOnAnActorSequence) {
  synth::GenOptions g;
  g.frames = 90;  // 30 background-only frames, then the actor walks in
  g.params["background_frames"] = "30";
  g.width = 320;  // half resolution keeps the test fast; the rules are per pixel
  g.height = 240;
  auto gen = synth::make_generator("actor-1", g);
  matting::BackgroundModelOptions o;
  o.learn_frames = 30;
  matting::BackgroundModel ours(o);
  auto mog = cv::bgsegm::createBackgroundSubtractorMOG(o.history, o.color.nmixtures,
                                                       o.color.background_ratio,
                                                       o.color.noise_sigma);
  double agree = 0, total = 0, fg_ours = 0, fg_cv = 0;
  Image<std::uint8_t> mask;
  for (int i = 0; i < g.frames; ++i) {
    synth::SynthFrame f;
    gen->render(i, f, {false, false, false});
    const double rate = ours.next_learning_rate();  // the same schedule for both
    ours.process_color(f.frame.color, mask);
    cv::Mat img(f.frame.color.height(), f.frame.color.width(), CV_8UC3,
                const_cast<Rgb8*>(f.frame.color.data()));
    cv::Mat ref;
    mog->apply(img, ref, rate);
    for (int y = 0; y < ref.rows; ++y)
      for (int x = 0; x < ref.cols; ++x) {
        const bool a = mask(x, y) != 0, b = ref.at<std::uint8_t>(y, x) != 0;
        agree += a == b;
        fg_ours += a;
        fg_cv += b;
        total += 1;
      }
  }
  std::cout << "agreement " << agree / total << " (ours fg " << fg_ours << ", OpenCV fg " << fg_cv
            << " of " << total << " pixels)\n";
  ASSERT_GT(fg_cv, 0.002 * total) << "the sequence must have foreground to compare";
  EXPECT_GE(agree / total, 0.99) << "ours fg " << fg_ours << ", OpenCV fg " << fg_cv;
}

TEST(MorphologyPeer, DiamondErosionAndDilationMatchOpenCv) {
  cv::Mat m(60, 80, CV_8U, cv::Scalar(0));
  cv::RNG rng(4);
  for (int i = 0; i < 25; ++i)
    cv::circle(m, {rng.uniform(10, 70), rng.uniform(10, 50)}, rng.uniform(1, 9), 255, -1);
  const cv::Mat diamond = (cv::Mat_<std::uint8_t>(5, 5) << 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 1, 1, 1,
                           1, 1, 0, 1, 1, 1, 0, 0, 0, 1, 0, 0);
  cv::Mat er, di;
  cv::erode(m, er, diamond, {-1, -1}, 2, cv::BORDER_REPLICATE);
  cv::dilate(m, di, diamond, {-1, -1}, 2, cv::BORDER_REPLICATE);
  Image<std::uint8_t> mask(80, 60, Device::CPU), fused, trimap;
  std::memcpy(mask.data(), m.data, mask.bytes());
  matting::TrimapGenerator gen;
  gen.process(mask, mask, fused, trimap);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const int e = er.at<std::uint8_t>(y, x), d = di.at<std::uint8_t>(y, x);
      const int expected = e && d ? 255 : (!e && !d ? 0 : 128);
      ASSERT_EQ(trimap(x, y), expected) << x << "," << y;
    }
}

// One diamond step of every radius the trimap uses (1: the 3x3 cross, 2: the 5x5 diamond, 3) on
// random masks of every density, so that the early exits and the border clamps are all taken.
TEST(MorphologyPeer, DiamondStepMatchesOpenCvOnRandomMasks) {
  cv::RNG rng(11);
  for (int radius = 1; radius <= 3; ++radius)
    for (double density : {0.02, 0.5, 0.98}) {
      cv::Mat m(37, 53, CV_8U);
      for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) m.at<std::uint8_t>(y, x) = rng.uniform(0.0, 1.0) < density ? 255 : 0;
      cv::Mat diamond(2 * radius + 1, 2 * radius + 1, CV_8U, cv::Scalar(0));
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
          if (std::abs(dx) + std::abs(dy) <= radius) diamond.at<std::uint8_t>(dy + radius, dx + radius) = 1;
      Image<std::uint8_t> in(m.cols, m.rows, Device::CPU), out(m.cols, m.rows, Device::CPU);
      std::memcpy(in.data(), m.data, in.bytes());
      for (bool dilate : {false, true}) {
        cv::Mat ref;
        if (dilate)
          cv::dilate(m, ref, diamond, {-1, -1}, 1, cv::BORDER_REPLICATE);
        else
          cv::erode(m, ref, diamond, {-1, -1}, 1, cv::BORDER_REPLICATE);
        morph_diamond(in.cview(), out.view(), radius, dilate, Device::CPU);
        for (int y = 0; y < m.rows; ++y)
          for (int x = 0; x < m.cols; ++x)
            ASSERT_EQ(out(x, y), ref.at<std::uint8_t>(y, x))
                << "radius " << radius << " density " << density << (dilate ? " dilation" : " erosion") << " at "
                << x << "," << y;
      }
    }
}
