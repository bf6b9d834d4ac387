#include "eval/masks_eval.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/errors.h"
#include "eval/masks_metrics.h"
#include "matting/trimap.h"

namespace t3d::eval {

nlohmann::json evaluate_masks(io::SequenceReader& reader, const MasksEvalOptions& options,
                              const std::function<void(int)>& progress) {
  const SequenceInfo& info = reader.info();
  int frames = info.frames;
  if (options.max_frames > 0) frames = std::min(frames, options.max_frames);
  if (options.fusions.empty()) throw UsageError("eval masks: no fusion mode given");

  matting::ForegroundOptions fo = options.foreground;
  fo.trimap.fusion = options.fusions.front();
  fo.time_stages = true;
  // The other modes are run on this pipeline's masks; an adaptive one among them needs the
  // adaptive fusion's evidence and stage 1's hole votes as the pipeline's own would get them.
  fo.adaptive_evidence = std::find(options.fusions.begin(), options.fusions.end(), Fusion::Adaptive) !=
                         options.fusions.end();
  matting::ForegroundPipeline pipeline(info, fo);
  const int bg = pipeline.background_frames();
  if (frames <= bg)
    throw InputError(info.path, "has " + std::to_string(frames) + " frames, not more than its " +
                                    std::to_string(bg) + " background frames");
  std::vector<matting::TrimapGenerator> extra;
  for (std::size_t i = 1; i < options.fusions.size(); ++i) {
    matting::TrimapOptions to = fo.trimap;
    to.fusion = options.fusions[i];
    extra.emplace_back(to);
  }

  std::map<Fusion, BinaryCounts> fused;
  std::map<Fusion, TrimapCounts> trimaps;
  BinaryCounts color, depth;
  ShadowCounts shadow;
  HoleErrors holes;
  int evaluated = 0;
  std::vector<Frame> raw_keep;  // raw depth of frames awaiting their result (latency 1)

  auto consume = [&](const matting::ForegroundResult& dev_result, const Frame& raw) {
    if (dev_result.background_frame) return;
    auto gt = reader.ground_truth(dev_result.index);
    if (!gt || gt->alpha.empty())
      throw InputError(info.path, "frame " + std::to_string(dev_result.index) + " has no ground-truth alpha");
    const matting::ForegroundResult r = dev_result.to(Device::CPU);
    color.add(r.mask_color, gt->alpha);
    depth.add(r.mask_depth, gt->alpha);
    fused[options.fusions.front()].add(r.mask, gt->alpha);
    trimaps[options.fusions.front()].add(r.trimap, gt->alpha);
    for (std::size_t i = 0; i < extra.size(); ++i) {
      Image<std::uint8_t> m, t;
      extra[i].process(dev_result.mask_color, dev_result.mask_depth, m, t,
                       {dev_result.mask_ahead.empty() ? nullptr : &dev_result.mask_ahead,
                        &dev_result.nmd_class,
                        dev_result.color_deviation.empty() ? nullptr : &dev_result.color_deviation,
                        &pipeline.background().hole_votes(), pipeline.background().hole_vote_frames(),
                        dev_result.chroma.empty() ? nullptr : &dev_result.chroma});
      fused[options.fusions[i + 1]].add(m.to(Device::CPU), gt->alpha);
      trimaps[options.fusions[i + 1]].add(t.to(Device::CPU), gt->alpha);
    }
    if (!gt->nmd_label.empty()) shadow.add(r.nmd_class, gt->nmd_label, raw.depth);
    if (!gt->depth.empty() && !gt->nmd_label.empty())
      holes.add(r.depth_filled, raw.depth, gt->depth, gt->nmd_label, info.depth_scale,
                info.intrinsics.fx, info.baseline_m, info.disparity_subpixel);
    ++evaluated;
  };

  for (int i = 0; i < frames; ++i) {
    Frame f = reader.read(i);
    f.index = i;
    auto r = pipeline.push(f);
    raw_keep.push_back(std::move(f));
    if (r) {
      consume(*r, raw_keep.front());
      raw_keep.erase(raw_keep.begin());
    }
    if (progress) progress(i + 1);
  }
  if (auto r = pipeline.flush()) consume(*r, raw_keep.front());

  nlohmann::json j;
  j["sequence"] = info.path;
  j["frames"] = frames;
  j["background_frames"] = bg;
  j["evaluated_frames"] = evaluated;
  for (Fusion f : options.fusions) {
    nlohmann::json m = fused[f].measures();
    m.update(trimaps[f].measures());
    j["methods"][matting::to_string(f)] = m;
  }
  j["color"] = color.measures();
  j["depth"] = depth.measures();
  j["shadow"] = {{"precision", shadow.precision()}, {"recall", shadow.recall()},
                 {"pixels", shadow.tp + shadow.fn}};
  if (!std::isfinite(shadow.precision())) j["shadow"]["precision"] = nullptr;
  if (!std::isfinite(shadow.recall())) j["shadow"]["recall"] = nullptr;
  j["holes"] = holes.measures();
  const auto& t = pipeline.times();
  const double n = std::max(1, t.frames);
  j["stages_ms"] = {{"device", to_string(fo.device)},
                    {"upload", t.upload / n},
                    {"preprocess", t.preprocess / n},
                    {"background", t.background / n},
                    {"trimap", t.trimap / n},
                    {"total", (t.upload + t.preprocess + t.background + t.trimap) / n}};
  return j;
}

nlohmann::json summarize_masks(const std::vector<nlohmann::json>& videos) {
  std::vector<nlohmann::json> methods, shadow, holes, stages, color, depth;
  for (const auto& v : videos) {
    methods.push_back(v["methods"]);
    shadow.push_back(v["shadow"]);
    holes.push_back(v["holes"]);
    nlohmann::json s = v["stages_ms"];
    s.erase("device");
    stages.push_back(s);
    color.push_back(v["color"]);
    depth.push_back(v["depth"]);
  }
  nlohmann::json out;
  out["task"] = "masks";
  out["methods"] = average_measures(methods);
  out["color_mask"] = average_measures(color);
  out["depth_mask"] = average_measures(depth);
  out["shadow"] = average_measures(shadow);
  out["holes"] = average_measures(holes);
  out["stages_ms"] = average_measures(stages);
  if (!videos.empty()) out["stages_ms"]["device"] = videos.front()["stages_ms"]["device"];
  out["averaged_over"] = videos.size();
  out["videos"] = videos;
  return out;
}

}  // namespace t3d::eval
