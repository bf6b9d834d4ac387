#pragma once
// Alpha matting methods of `tele3d matte --method` and `tele3d eval matte`, behind one streaming
// interface: frames go in with their stage 1-3 result (ForegroundPipeline), alphas come out, in
// order, possibly later (temporal matting needs the next frame: one more frame of latency).
//   bgsub       the fused RGB-D background-subtraction mask as alpha (the thesis' [30])
//   closed-form Levin et al. per frame on the trimap (block solver of the thesis' partition)
//   temporal    the thesis' temporal matting (matting/temporal_matting.h)
//   freecam     FreeCam-style graph cut (baselines/matting_freecam.h), learnt on the
//               background-learning frames
//   info-flow   OpenCV alphamat information-flow matting per frame on the trimap
#include <memory>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/image.h"
#include "matting/foreground_pipeline.h"

namespace t3d::eval {

const std::vector<std::string>& matte_method_names();

struct MatteOutput {
  int index = 0;
  Image<float> alpha;  // CPU, [0, 1]
};

class MatteMethod {
 public:
  virtual ~MatteMethod() = default;
  // `raw` is the input frame of `r` (same index), both on the CPU.
  virtual std::vector<MatteOutput> push(const Frame& raw, const matting::ForegroundResult& r) = 0;
  virtual std::vector<MatteOutput> flush() { return {}; }
  // Milliseconds spent in push/flush (the method's own work, not stages 1-3).
  double total_ms() const { return ms_; }

 protected:
  double ms_ = 0;
};

// Whether any of the named methods reads stage 1's clean-plate likeness (temporal with
// plate_weight > 0): the caller then sets ForegroundOptions::plate_likeness. Throws UsageError for
// a bad spec.
bool matte_methods_use_plate(const std::vector<std::string>& names);

// Throws UsageError for an unknown name. `device`: where closed-form / temporal run.
std::unique_ptr<MatteMethod> make_matte_method(const std::string& name, Device device);

}  // namespace t3d::eval
