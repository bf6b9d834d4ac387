// eval masks runs the listed fusion modes on one pipeline's colour and depth masks. Each mode's
// figures must not depend on its place in the list: an adaptive fusion listed after a plain one
// gets the same evidence (colour deviation, chroma, stage 1's hole votes) as the pipeline's own.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "datasets/generator.h"
#include "eval/masks_eval.h"
#include "eval/synthetic_io.h"
#include "io/sequence_reader.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

nlohmann::json masks_of(const fs::path& seq, std::vector<Fusion> fusions) {
  auto reader = io::open_sequence(seq.string());
  eval::MasksEvalOptions o;
  o.fusions = std::move(fusions);
  // Held pixels learn at the online rate, so the hold mask (the first mode's trimap) does not
  // steer stage 1 and the two runs share their colour and depth masks.
  o.foreground.background.foreground_rate_scale = 1.f;
  return eval::evaluate_masks(*reader, o);
}

}  // namespace

TEST(MasksEval, EachFusionModeScoresTheSameWhereverItIsListed) {
  const fs::path seq = fs::temp_directory_path() / ("t3d_masks_order_" + std::to_string(::getpid()));
  synth::GenOptions g;
  g.frames = 104;  // 60 learning frames, then actor-2 walking in (frames 95-103 hold the person)
  auto gen = synth::make_generator("actor-2", g);
  eval::write_synthetic_sequence(*gen, seq, true);

  const nlohmann::json alone = masks_of(seq, {Fusion::Adaptive});
  const nlohmann::json plain = masks_of(seq, {Fusion::Union});
  const nlohmann::json after = masks_of(seq, {Fusion::Union, Fusion::Adaptive});
  fs::remove_all(seq);

  const auto& a = alone.at("methods").at("adaptive");
  ASSERT_GT(a.at("recall").get<double>(), 0.5) << "the person is in view";
  EXPECT_EQ(after.at("methods").at("adaptive"), a) << after.dump(1) << "\n" << alone.dump(1);
  EXPECT_EQ(after.at("methods").at("union"), plain.at("methods").at("union"));
}
