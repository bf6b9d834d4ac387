#pragma once
// `tele3d demo`: the main job on the built-in default input. Generates (or reads) a sequence,
// runs every stage the toolkit has (depth filtering, foreground stages 1-3, matting when
// available), evaluates what can be evaluated, and writes a Markdown report with PNG figures and
// JSON figures into one folder (atomically).
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/device.h"

namespace t3d::eval {

struct DemoOptions {
  std::string input;                       // "" = synthesize the default scene
  std::string scene = "actor-1";           // default input: a short actor-1 run
  int frames = 120;                        // frames of the default input (60 background-only)
  // Scene parameters of the default input: speed 2 brings the person in and waving within the
  // 60 frames after the background ones, so the demo stays short.
  std::map<std::string, std::string> params = {{"speed", "2"}};
  std::uint64_t seed = 1;
  std::filesystem::path out = "results/demo";
  Device device = Device::CPU;
  bool force = false;
};

// Returns demo.json (also written into the report folder).
nlohmann::json run_demo(const DemoOptions& options);

}  // namespace t3d::eval
