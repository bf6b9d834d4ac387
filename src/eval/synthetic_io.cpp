#include "eval/synthetic_io.h"

#include "io/sequence_writer.h"

namespace t3d::eval {

void write_synthetic_sequence(synth::SequenceGenerator& gen, const std::filesystem::path& out,
                              bool force, bool ground_truth,
                              const std::function<void(int)>& on_frame) {
  const SequenceInfo& info = gen.info();
  io::SequenceWriter writer(out, info, force);
  nlohmann::json per_frame = nlohmann::json::array();
  synth::SynthFrame f;
  synth::RenderOptions ro;
  ro.ground_truth = ground_truth;
  for (int i = 0; i < info.frames; ++i) {
    gen.render(i, f, ro);
    writer.write(f.frame, ground_truth ? &f.gt : nullptr);
    if (!f.pose.is_null()) per_frame.push_back(f.pose);
    if (on_frame) on_frame(i + 1);
  }
  nlohmann::json meta = gen.meta();
  meta["frames"] = per_frame;
  if (ground_truth) writer.set_meta(meta);
  writer.commit();
}

}  // namespace t3d::eval
