#pragma once
// Stage 4 of `tele3d matte --stages all --method NAME`: alpha matting of each frame with one of
// the methods of eval/matte_methods.h on the trimaps of stages 1-3, writing
//   OUT/alpha/NNNNNN.png       16-bit alpha (0..65535)
//   OUT/foreground/NNNNNN.png  8-bit RGB foreground colour F (Levin et al. sec. 7) for composites.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "core/frame.h"
#include "eval/matte_methods.h"
#include "matting/foreground_pipeline.h"

namespace t3d::tools {

class MatteAlpha {
 public:
  // Throws UsageError for an unknown method; creates OUT/alpha and OUT/foreground.
  MatteAlpha(const std::string& method, Device device, const std::filesystem::path& out);
  void add_frame(const Frame& raw);                  // before pipeline.push(raw)
  void push(const matting::ForegroundResult& r);     // each stage 1-3 result, in order
  void finish();                                     // after the last result
  double ms_per_frame() const;

 private:
  void write(const eval::MatteOutput& o);
  std::unique_ptr<eval::MatteMethod> method_;
  std::filesystem::path out_;
  std::map<int, Frame> raw_;
  int frames_ = 0;
};

}  // namespace t3d::tools
