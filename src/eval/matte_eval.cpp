#include "eval/matte_eval.h"

#include <algorithm>
#include <map>
#include <memory>

#include "core/errors.h"
#include "eval/matte_methods.h"
#include "eval/matte_metrics.h"

namespace t3d::eval {

namespace {

cv::Mat as_mat(const Image<float>& a) {
  return cv::Mat(a.height(), a.width(), CV_32F, const_cast<float*>(a.data())).clone();
}
cv::Mat as_mat(const Image<std::uint8_t>& a) {
  return cv::Mat(a.height(), a.width(), CV_8U, const_cast<std::uint8_t*>(a.data())).clone();
}

struct Accum {
  double mad = 0, mse = 0, grad = 0, conn = 0, sad_u = 0, mse_u = 0, dtssd = 0, messddt = 0;
  double f = 0, recall = 0, precision = 0, pwc = 0;
  int n = 0, nt = 0;
  int last = -2;
  cv::Mat prev_a, prev_g;
};

}  // namespace

nlohmann::json evaluate_matte(io::SequenceReader& reader, const MatteEvalOptions& options,
                              const std::function<void(int)>& progress) {
  const SequenceInfo& info = reader.info();
  int frames = info.frames;
  if (options.max_frames > 0) frames = std::min(frames, options.max_frames);
  const std::vector<std::string> names =
      options.methods.empty() ? matte_method_names() : options.methods;
  std::vector<std::unique_ptr<MatteMethod>> methods;
  for (const auto& n : names) methods.push_back(make_matte_method(n, options.foreground.device));
  matting::ForegroundOptions fo = options.foreground;
  fo.plate_likeness = fo.plate_likeness || matte_methods_use_plate(names);
  matting::ForegroundPipeline pipeline(info, fo);
  const int bg = pipeline.background_frames();
  if (frames <= bg)
    throw InputError(info.path, "has " + std::to_string(frames) + " frames, not more than its " +
                                    std::to_string(bg) + " background frames");
  for (std::size_t k = 0; k < options.windows.size(); ++k) {
    const auto& w = options.windows[k];
    if (w.first < bg || w.second < w.first || w.second >= frames ||
        (k > 0 && w.first <= options.windows[k - 1].second))
      throw UsageError("eval matte: window " + std::to_string(w.first) + "-" + std::to_string(w.second) +
                       " of " + info.path + " must lie in frames " + std::to_string(bg) + "-" +
                       std::to_string(frames - 1) + " (after the background frames), after the previous window");
  }
  std::map<int, Frame> raw;                       // frames awaiting their stage 1-3 result
  std::map<int, cv::Mat> gt_alpha, trimaps;       // per index, until every method consumed it
  std::vector<Accum> acc(methods.size());
  // The trimap's own floor: ground truth inside the unknown band, the trimap's label elsewhere.
  // No matting on this trimap can do better than its MAD and (roughly) its dtSSD, which come from
  // known pixels labelled wrongly and from the band moving between frames.
  Accum oracle;
  int evaluated = 0, matted = 0;
  auto scored = [&](int i) {
    if (options.windows.empty()) return i >= bg;
    for (const auto& w : options.windows)
      if (i >= w.first && i <= w.second) return true;
    return false;
  };
  auto matted_frame = [&](int i) {
    if (options.windows.empty() || i < bg) return true;
    for (const auto& w : options.windows)
      if (i >= w.first - options.warmup && i <= w.second + 1) return true;
    return false;
  };

  auto score = [&](std::size_t m, const MatteOutput& o) {
    if (o.index < bg || !scored(o.index)) return;
    const cv::Mat a = as_mat(o.alpha), &g = gt_alpha.at(o.index), &t = trimaps.at(o.index);
    Accum& s = acc[m];
    const MatteErrors e = matte_errors(a, g, t);
    const BinaryScores b = binary_scores(a, g);
    s.mad += e.mad, s.mse += e.mse, s.grad += e.grad, s.conn += e.conn;
    s.sad_u += e.sad_unknown, s.mse_u += e.mse_unknown;
    s.f += b.f_measure, s.recall += b.recall, s.precision += b.precision, s.pwc += b.pwc;
    ++s.n;
    if (s.last == o.index - 1) {
      s.dtssd += dtssd(a, s.prev_a, g, s.prev_g);
      s.messddt += messddt(a, s.prev_a, g, s.prev_g);
      ++s.nt;
    }
    s.last = o.index;
    s.prev_a = a;
    s.prev_g = g;
  };
  auto consume = [&](const matting::ForegroundResult& dev) {
    const matting::ForegroundResult r = dev.to(Device::CPU);
    if (!matted_frame(r.index)) {
      raw.erase(r.index);
      return;
    }
    if (!r.background_frame) ++matted;
    if (!r.background_frame && scored(r.index)) {
      auto gt = reader.ground_truth(r.index);
      if (!gt || gt->alpha.empty()) throw InputError(info.path, "has no ground-truth alpha for frame " +
                                                                    std::to_string(r.index));
      gt_alpha[r.index] = as_mat(gt->alpha);
      trimaps[r.index] = as_mat(r.trimap);
      ++evaluated;
      const cv::Mat& g = gt_alpha[r.index];
      const cv::Mat& t = trimaps[r.index];
      cv::Mat oa = g.clone();
      oa.setTo(0.f, t == 0);
      oa.setTo(1.f, t == 255);
      const MatteErrors e = matte_errors(oa, g, t);
      oracle.mad += e.mad, oracle.mse += e.mse, ++oracle.n;
      if (oracle.last == r.index - 1) {
        oracle.dtssd += dtssd(oa, oracle.prev_a, g, oracle.prev_g);
        ++oracle.nt;
      }
      oracle.last = r.index;
      oracle.prev_a = oa;
      oracle.prev_g = g.clone();
    }
    const Frame& f = raw.at(r.index);
    for (std::size_t m = 0; m < methods.size(); ++m)
      for (const auto& o : methods[m]->push(f, r)) score(m, o);
    // The window ends here: the methods finish it (temporal matting solves its last frame and
    // starts afresh), while the ground truth of its frames is still kept.
    if (!r.background_frame && !options.windows.empty() && !matted_frame(r.index + 1))
      for (std::size_t m = 0; m < methods.size(); ++m)
        for (const auto& o : methods[m]->flush()) score(m, o);
    raw.erase(r.index);
    // Every method has given its alpha of frames older than this (latency <= 2 frames).
    gt_alpha.erase(gt_alpha.begin(), gt_alpha.lower_bound(r.index - 3));
    trimaps.erase(trimaps.begin(), trimaps.lower_bound(r.index - 3));
  };
  for (int i = 0; i < frames; ++i) {
    Frame f = reader.read(i);
    f.index = i;
    const Frame& kept = raw.emplace(i, std::move(f)).first->second;
    if (auto r = pipeline.push(kept)) consume(*r);
    if (progress) progress(i + 1);
  }
  if (auto r = pipeline.flush()) consume(*r);
  for (std::size_t m = 0; m < methods.size(); ++m)
    for (const auto& o : methods[m]->flush()) score(m, o);

  nlohmann::json j;
  j["task"] = "matte";
  j["sequence"] = info.path;
  j["frames"] = frames;
  j["background_frames"] = bg;
  j["evaluated_frames"] = evaluated;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Accum& s = acc[m];
    const double n = std::max(1, s.n), nt = std::max(1, s.nt);
    j["methods"][names[m]] = {{"mad", s.mad / n}, {"mse", s.mse / n}, {"grad", s.grad / n},
                              {"conn", s.conn / n}, {"dtssd", s.dtssd / nt},
                              {"messddt", s.messddt / nt}, {"sad_unknown", s.sad_u / n},
                              {"mse_unknown", s.mse_u / n}, {"f_measure", s.f / n},
                              {"recall", s.recall / n}, {"precision", s.precision / n},
                              {"pwc", s.pwc / n}, {"frames", s.n},
                              {"ms_per_frame", methods[m]->total_ms() / std::max(1, matted)}};
  }
  j["trimap_oracle"] = {{"mad", oracle.mad / std::max(1, oracle.n)},
                        {"mse", oracle.mse / std::max(1, oracle.n)},
                        {"dtssd", oracle.dtssd / std::max(1, oracle.nt)}};
  return j;
}

}  // namespace t3d::eval
