// ROI parsing, the matplotlib hand-off and the demo hook of the filter evaluation.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "eval/filter_eval.h"
#include "eval/report.h"
#include "io/output_dir.h"

#ifndef TELE3D_SOURCE_DIR
#define TELE3D_SOURCE_DIR "."
#endif

namespace t3d::eval {

Image<std::uint8_t> roi_mask(const std::string& roi, int w, int h) {
  Image<std::uint8_t> out(w, h, std::uint8_t(0));
  const bool polygon = roi.find(';') != std::string::npos ||
                       (roi.find(',') != std::string::npos && !std::filesystem::exists(roi));
  cv::Mat m;
  if (polygon) {
    std::vector<cv::Point> pts;
    std::stringstream ss(roi);
    std::string item;
    while (std::getline(ss, item, ';')) {
      if (item.empty()) continue;
      const auto comma = item.find(',');
      try {
        if (comma == std::string::npos) throw std::invalid_argument("no comma");
        std::size_t used = 0;
        const int x = std::stoi(item.substr(0, comma), &used);
        const int y = std::stoi(item.substr(comma + 1));
        pts.emplace_back(x, y);
      } catch (const std::exception&) {
        throw UsageError("--roi: malformed polygon vertex '" + item + "' (want \"x1,y1;x2,y2;...\")");
      }
    }
    if (pts.size() < 3) throw UsageError("--roi: a polygon needs at least 3 vertices");
    m = cv::Mat::zeros(h, w, CV_8U);
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(255));
  } else {
    if (!std::filesystem::exists(roi)) throw InputError(roi, "ROI mask image not found");
    m = cv::imread(roi, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw InputError(roi, "cannot read the ROI mask image");
    if (m.cols != w || m.rows != h)
      throw InputError(roi, "ROI mask is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                                ", frames are " + std::to_string(w) + "x" + std::to_string(h));
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out(x, y) = m.at<std::uint8_t>(y, x) ? 255 : 0;
  return out;
}

namespace {
bool python_has_matplotlib(const std::string& py) {
  const std::string cmd = py + " -c \"import matplotlib\" >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}
}  // namespace

std::vector<std::string> plot_filter_figures(const std::filesystem::path& dir) {
  std::vector<std::string> wanted;
  for (const char* csv : {"hist_fit", "hist_gt", "profile"})
    if (std::filesystem::exists(dir / (std::string(csv) + ".csv"))) wanted.push_back(std::string(csv) + ".png");
  if (wanted.empty()) return {};
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("TELE3D_PYTHON")) candidates.push_back(env);
  candidates.push_back("/usr/bin/python3");
  candidates.push_back("python3");
  std::filesystem::path script = std::filesystem::path(TELE3D_SOURCE_DIR) / "scripts/plot_filter.py";
  if (const char* env = std::getenv("TELE3D_SCRIPTS")) script = std::filesystem::path(env) / "plot_filter.py";
  if (!std::filesystem::exists(script)) return wanted;
  for (const auto& py : candidates) {
    if (!python_has_matplotlib(py)) continue;
    const std::string cmd = py + " \"" + script.string() + "\" \"" + dir.string() + "\" >/dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) return wanted;
    std::vector<std::string> missing;
    for (const auto& f : wanted)
      if (!std::filesystem::exists(dir / f)) missing.push_back(f);
    return missing;
  }
  return wanted;
}

nlohmann::json filter_report(const std::string& sequence, const std::filesystem::path& report_dir,
                             int frames, Device device, bool force) {
  auto seq = io::open_sequence(sequence);
  FilterEvalOptions o;
  o.frames = frames;
  o.device = device;
  for (const char* m : {"none", "bilateral-kinfu", "msda"}) {
    const auto all = available_methods();
    if (std::find(all.begin(), all.end(), m) != all.end()) o.methods.push_back(m);
  }
  io::OutputDir out(report_dir, force);
  nlohmann::json result = evaluate_filters(*seq, default_method_factory(), o, out.path());
  write_result_json(out / "filter.json", result, false);
  out.commit();
  return result;
}

}  // namespace t3d::eval
