#pragma once
// Public API of the synthetic Kinect-v1 sequence generator (tele3d_datasets).
//   auto gen = t3d::synth::make_generator("actor-1", {.frames = 100, .seed = 7});
//   SynthFrame f; gen->render(i, f);   // f.frame (colour + depth), f.gt (ground truth)
// Deterministic for a given (scene, parameters, seed, size): every random value is a hash of
// (seed, frame, pixel), so threading cannot change the output.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/frame.h"
#include "core/ground_truth.h"
#include "core/sequence_info.h"
#include "sensor.h"

namespace t3d::synth {

struct ParamSpec {
  ParamSpec(std::string n, double v, double lo, double hi, std::string h, bool txt = false,
            std::string t = "")
      : name(std::move(n)), value(v), min(lo), max(hi), help(std::move(h)), is_text(txt),
        text(std::move(t)) {}
  std::string name;
  double value = 0, min = 0, max = 0;  // default and allowed range (numbers)
  std::string help;
  bool is_text = false;  // a path or name instead of a number
  std::string text;      // default of a text parameter
};

struct PresetInfo {
  std::string name, description;
  int default_frames = 30;
  std::vector<ParamSpec> params;  // including the sensor parameters common to all presets
};
// Every preset (as listed by `tele3d synth --list`).
const std::vector<PresetInfo>& presets();
const PresetInfo* find_preset(const std::string& name);

struct GenOptions {
  int frames = 0;  // 0: the preset's default
  std::uint64_t seed = 1;
  int width = 640, height = 480;
  std::map<std::string, std::string> params;  // --param k=v overrides
};

struct RenderOptions {
  bool ground_truth = true;      // fill SynthFrame::gt
  bool background_layer = false; // also fill SynthFrame::background behind covered pixels
  bool debug = false;            // fill SynthFrame::debug (noisy / quantized depth in metres)
};

struct SynthFrame {
  Frame frame;
  GroundTruthFrame gt;
  Image<Rgb8> background;  // B of I = alpha F + (1 - alpha) B (noise-free), when asked
  Image<Rgb8> clean;       // the noise-free colour I, when background_layer is asked
  SensorDebug debug;
  nlohmann::json pose;     // per-frame meta (person pose, scenario); null for static scenes
};

class SequenceGenerator {
 public:
  virtual ~SequenceGenerator() = default;
  virtual const SequenceInfo& info() const = 0;
  // Scene-level ground truth (gt/meta.json without the per-frame list).
  virtual const nlohmann::json& meta() const = 0;
  virtual void render(int index, SynthFrame& out, const RenderOptions& opt = {}) = 0;
};

// Throws UsageError for an unknown scene or parameter, a value out of range, zero frames or a
// bad size. `composite` needs make_composite (it takes images).
std::unique_ptr<SequenceGenerator> make_generator(const std::string& scene, const GenOptions& o);

// The semi-synthetic `composite` scene: a real background frame and a foreground image with
// alpha, placed as a relief at `depth` and moved along a straight path over the frames.
struct CompositeInputs {
  Frame background;          // real colour + depth (its size sets the sequence's size)
  Intrinsics intrinsics;     // of the background
  Image<Rgb8> foreground;    // foreground colour
  Image<float> alpha;        // its alpha in [0, 1], same size
};
std::unique_ptr<SequenceGenerator> make_composite(CompositeInputs in, const GenOptions& o);

// Resolves `o.params` against the preset's specs (numbers parsed, ranges checked).
struct ResolvedParams {
  std::map<std::string, double> num;
  std::map<std::string, std::string> text;
  double operator[](const std::string& k) const { return num.at(k); }
};
ResolvedParams resolve_params(const PresetInfo& p, const std::map<std::string, std::string>& kv);
SensorParams sensor_params(const ResolvedParams& r);

}  // namespace t3d::synth
