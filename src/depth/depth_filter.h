#pragma once
// DepthFilter: the interface of every depth-denoising method (`tele3d filter --method NAME`).
// One base class owns what all stages share: moving data to the backend and back, the output
// frame's metadata, and resetting history when the resolution or depth scale changes.
#include <cstdint>
#include <memory>
#include <string>

#include "core/device.h"
#include "core/frame.h"
#include "core/image.h"
#include "core/vec.h"

namespace t3d::depth {

// Per-pixel labels of the multi-scale analysis (msda debug map).
enum MsdaLabel : std::uint8_t {
  kLabelHole = 0,      // no measurement, not filled (no surface support around it)
  kLabelNoise = 1,     // measured but conforming to no scale: replaced by its neighbours
  kLabelBoundary = 2,  // salient, but no window keeps the covariance under t_cov
  kLabelRegion = 3,    // salient, filtered over its optimal window
  kLabelFilled = 4,    // no measurement inside a surface: filled from weighted neighbours
};

// Intermediate maps of msda (on the CPU), kept when debug output is enabled.
struct DebugMaps {
  Image<std::uint8_t> scale;   // optimal window side in pixels (0 for holes)
  Image<std::uint8_t> labels;  // MsdaLabel
  Image<Vec2f> e1;             // major eigenvector (unit) of the structure tensor; (0,0) = isotropic
};

class DepthFilter {
 public:
  explicit DepthFilter(Device backend) : device_(backend) {}
  virtual ~DepthFilter() = default;
  DepthFilter(const DepthFilter&) = delete;
  DepthFilter& operator=(const DepthFilter&) = delete;

  virtual std::string name() const = 0;
  // Where the filter runs (a CPU-only method asked for CUDA runs on the CPU and says so here).
  Device device() const { return device_; }

  // Filters in.depth into out.depth (uint16, the same depth_scale), copies colour, timestamp and
  // index. `in` may live on any device: it is moved to device() and the result back to the
  // input's device (so a CPU frame through a CUDA filter includes upload and download).
  void process(const Frame& in, Frame& out);
  // Forgets temporal history (also done automatically when the size or depth scale changes).
  void reset();

  // Keep the intermediate maps (msda only; others ignore it).
  void set_debug(bool on) { debug_ = on; }
  // The maps of the last processed frame, or nullptr (methods without them, or debug off).
  virtual const DebugMaps* debug_maps() const { return nullptr; }

 protected:
  // in.depth (and in.color when uses_color()) are on device(); out is allocated there, same size.
  virtual void filter(const Frame& in, Image<std::uint16_t>& out) = 0;
  virtual void on_reset() {}
  virtual bool uses_color() const { return false; }
  bool debug() const { return debug_; }
  void set_device(Device d) { device_ = d; }

 private:
  Device device_;
  bool debug_ = false;
  int width_ = -1, height_ = -1;
  float scale_ = 0.f;
  Frame staged_;                     // input copy on device() when the input lives elsewhere
  Image<std::uint16_t> result_;      // output on device()
};

}  // namespace t3d::depth
