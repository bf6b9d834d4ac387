#pragma once
// Writing a synthetic sequence (datasets/) to a native folder with its ground truth and meta.
#include <filesystem>

#include "datasets/generator.h"

namespace t3d::eval {

// Renders every frame of `gen` and writes the sequence to `out` atomically (gt/ and gt/meta.json,
// with the per-frame poses, when `ground_truth`). `on_frame(i)` reports progress.
void write_synthetic_sequence(synth::SequenceGenerator& gen, const std::filesystem::path& out,
                              bool force, bool ground_truth = true,
                              const std::function<void(int)>& on_frame = {});

}  // namespace t3d::eval
