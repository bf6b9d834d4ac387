#pragma once
// Host tests against the synthetic ground truth: runs the default foreground pipeline over a
// preset and hands each result of frames [first, last] to `visit` with that frame's ground-truth
// alpha (the pipeline's one frame of latency handled here).
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "datasets/generator.h"
#include "matting/foreground_pipeline.h"

namespace t3d::test {

inline void for_each_result(
    const std::string& scene, int first, int last,
    const std::function<void(const matting::ForegroundResult&, const Image<float>& alpha)>& visit,
    const matting::ForegroundOptions& options = {}) {
  synth::GenOptions g;
  g.frames = last + 2;
  auto gen = synth::make_generator(scene, g);
  matting::ForegroundPipeline pipe(gen->info(), options);
  std::map<int, Image<float>> alpha;
  for (int i = 0; i <= last + 1; ++i) {
    synth::SynthFrame f;
    gen->render(i, f);
    f.frame.index = i;
    if (i >= first && i <= last) alpha[i] = std::move(f.gt.alpha);
    auto r = pipe.push(f.frame);
    if (r && r->index >= first && r->index <= last) visit(*r, alpha.at(r->index));
  }
}

}  // namespace t3d::test
