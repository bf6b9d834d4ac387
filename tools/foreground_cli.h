#pragma once
// The command-line options of foreground stages 1-3 shared by `tele3d matte` and
// `tele3d eval masks` (the variants of the thesis' rules measured in src/matting/NOTES-foreground.md),
// bound directly to the pipeline's options.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "matting/foreground_pipeline.h"

namespace t3d::tools {

// Adds --edge-search-px, --[no-]vertical-vote, --split-margin-px, --background-shadow-min-px,
// --temporal-range-steps,
// --boundary-kernel, --depth-interior-radius, --[no-]color-rescue, --[no-]noise-depth, --camouflage-contrast,
// --camouflage-radius, --camouflage-interior, --depth-ahead-steps,
// --erode-iterations, --dilate-iterations, --[no-]color-shadow, --color-shadow-beta-lo,
// --[no-]color-shadow-gate.
void add_stage_options(CLI::App& app, matting::ForegroundOptions& fo);

// Checks them (UsageError naming the option's rule).
void validate_stage_options(const matting::ForegroundOptions& fo);

// Their values, for the options record of a result file.
nlohmann::json stage_options_json(const matting::ForegroundOptions& fo);

}  // namespace t3d::tools
