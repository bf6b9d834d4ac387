#pragma once
// `tele3d eval filter`: runs depth filters on a sequence and measures each against a fitted
// surface (plane or cylinder; thesis sec. 3.5.1), the exact ground-truth surface (synthetic data),
// and ground-truth depth edges; writes the figures of Fig. 3.5-3.7 as CSV and PNG.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/device.h"
#include "core/frame.h"
#include "eval/filter_metrics.h"
#include "eval/surface_fit.h"
#include "io/sequence_reader.h"

namespace t3d::eval {

// A filtering method under evaluation (an adapter over depth::DepthFilter or anything else).
struct FilterMethod {
  std::string name;
  std::function<void(const Frame&, Frame&)> process;
  std::function<void()> reset;
};
// Builds the method `name` on `device`; throws UsageError for an unknown name.
using MethodFactory = std::function<FilterMethod(const std::string& name, Device device)>;

struct FilterEvalOptions {
  std::vector<std::string> methods;  // evaluated in this order
  std::string surface = "auto";      // auto | plane | cylinder
  // Region: "" = automatic (ground-truth object on synthetic data, else the plane_rank-th largest
  // plane of the raw frame found by RANSAC); a polygon "x1,y1;x2,y2;..." in pixels; or a mask image
  // path (non-zero = region).
  std::string roi;
  int plane_rank = 0;       // automatic planes: 0 = largest, 1 = second largest, ...
  int first_frame = 0;
  int frames = 0;           // 0 = all from first_frame
  int profile_row = -1;     // depth-profile scanline; -1 = through the region's centroid
  Device device = Device::CPU;
  // Methods shown side by side in the figures (those evaluated, in this order).
  std::vector<std::string> figure_methods = {"none", "bilateral-kinfu", "msda"};
  bool write_meshes = true;  // shaded-mesh panels (the slowest figure)
  int mesh_max_width = 1280; // the mesh figure is scaled down to at most this width
  double plane_inlier_steps = 4;   // RANSAC band: max(k * step(z), 4 mm) at the median depth
  EdgeOptions edge;
};

// Result JSON as documented for `tele3d eval filter` (without "env"; see write_result_json).
// When `out_dir` is non-empty (an existing folder), per-frame rows, histograms, the profile and
// the figures go there; plots needing matplotlib are listed in "figures_skipped" when absent.
nlohmann::json evaluate_filters(io::SequenceReader& seq, const MethodFactory& make,
                                const FilterEvalOptions& options,
                                const std::filesystem::path& out_dir = {});

// Demo hook: msda vs bilateral-kinfu (and the raw input) on `sequence`, first `frames` frames,
// figures and filter.json written into `report_dir` (created, must not exist unless force).
nlohmann::json filter_report(const std::string& sequence, const std::filesystem::path& report_dir,
                             int frames = 1, Device device = Device::CPU, bool force = false);

// The factory over the project's filter registry (baselines/filter_methods.h) plus "none".
MethodFactory default_method_factory();
// Every method name the default factory knows, in registry order.
std::vector<std::string> available_methods();

// Region mask from a ROI string (see FilterEvalOptions::roi) for a w x h frame. Throws UsageError
// for a malformed polygon, InputError for an unreadable or wrongly sized mask image.
Image<std::uint8_t> roi_mask(const std::string& roi, int w, int h);

// Runs scripts/plot_filter.py on `dir` (histograms, profiles). Returns the figures it could not
// make (all of them when no Python with matplotlib is found: /usr/bin/python3, then python3, or
// $TELE3D_PYTHON).
std::vector<std::string> plot_filter_figures(const std::filesystem::path& dir);

}  // namespace t3d::eval
