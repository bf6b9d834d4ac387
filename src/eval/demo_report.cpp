#include "eval/demo_report.h"

#include <fstream>
#include <iomanip>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "datasets/generator.h"
#include "eval/filter_eval.h"
#include "eval/masks_eval.h"
#include "eval/report.h"
#include "eval/synthetic_io.h"
#include "io/environment.h"
#include "io/output_dir.h"
#include "io/sequence_reader.h"
#include "matting/foreground_pipeline.h"

namespace fs = std::filesystem;

namespace t3d::eval {

namespace {

cv::Mat to_mat(const Image<Rgb8>& img) {
  cv::Mat rgb(img.height(), img.width(), CV_8UC3, const_cast<Rgb8*>(img.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}
cv::Mat to_mat(const Image<std::uint8_t>& img) {
  cv::Mat g(img.height(), img.width(), CV_8U, const_cast<std::uint8_t*>(img.data())), bgr;
  cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}
// Depth as a false-colour image (0 = no measurement drawn black).
cv::Mat depth_mat(const Image<std::uint16_t>& d, float scale) {
  cv::Mat raw(d.height(), d.width(), CV_16U, const_cast<std::uint16_t*>(d.data()));
  cv::Mat m8, colour;
  raw.convertTo(m8, CV_8U, 255.0 / (5.0 * scale));  // 0..5 m
  cv::applyColorMap(m8, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), raw == 0);
  return colour;
}

cv::Mat labelled(const cv::Mat& img, const std::string& label) {
  cv::Mat small;
  cv::resize(img, small, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  cv::rectangle(small, cv::Rect(0, 0, 320, 20), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(small, label, cv::Point(4, 15), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return small;
}

std::string fmt(const nlohmann::json& v, int precision = 3) {
  if (!v.is_number()) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(precision) << v.get<double>();
  return s.str();
}

// Runs stages 1-3 over the sequence and draws colour, masks, trimap and hole-filled depth of a
// few frames after the background-learning ones.
void foreground_panels(io::SequenceReader& seq, Device device, const fs::path& png) {
  const SequenceInfo& info = seq.info();
  matting::ForegroundOptions fo;
  fo.device = device;
  matting::ForegroundPipeline pipeline(info, fo);
  const int n = info.frames, first = pipeline.background_frames();
  std::vector<int> shown;
  for (int k = 2; k >= 0; --k) shown.push_back(std::max(first, n - 1 - k * std::max(1, (n - first) / 3)));
  std::vector<cv::Mat> rows;
  auto draw = [&](const matting::ForegroundResult& r0) {
    if (std::find(shown.begin(), shown.end(), r0.index) == shown.end()) return;
    const matting::ForegroundResult r = r0.to(Device::CPU);
    const Frame f = seq.read(r.index);
    std::vector<cv::Mat> cells = {
        labelled(to_mat(f.color), "frame " + std::to_string(r.index) + ": colour"),
        labelled(depth_mat(f.depth, f.depth_scale), "raw depth"),
        labelled(depth_mat(r.depth_filled, f.depth_scale), "hole-filled depth"),
        labelled(to_mat(r.mask_color), "colour mask"),
        labelled(to_mat(r.mask_depth), "depth mask"),
        labelled(to_mat(r.trimap), "trimap (adaptive fusion)")};
    cv::Mat row;
    cv::hconcat(cells, row);
    rows.push_back(row);
  };
  for (int i = 0; i < n; ++i)
    if (auto r = pipeline.push(seq.read(i))) draw(*r);
  if (auto r = pipeline.flush()) draw(*r);
  if (rows.empty()) return;
  cv::Mat all;
  cv::vconcat(rows, all);
  cv::imwrite(png.string(), all);
}

std::string params_text(const std::map<std::string, std::string>& params) {
  std::string s;
  for (const auto& [k, v] : params) s += (s.empty() ? "" : " ") + k + "=" + v;
  return s.empty() ? "default parameters" : s;
}

}  // namespace

nlohmann::json run_demo(const DemoOptions& opt) {
  io::OutputDir out(opt.out, opt.force);
  nlohmann::json demo = {{"task", "demo"}};

  // 1. Input: the given sequence, or a short synthetic run written into the report folder.
  std::string input = opt.input;
  if (input.empty()) {
    synth::GenOptions g;
    g.frames = opt.frames;
    g.seed = opt.seed;
    g.params = opt.params;
    auto gen = synth::make_generator(opt.scene, g);
    write_synthetic_sequence(*gen, out / "input", false);
    input = (out / "input").string();
    demo["input"] = {{"scene", opt.scene}, {"frames", opt.frames}, {"seed", opt.seed},
                     {"params", opt.params}};
  } else {
    demo["input"] = {{"path", input}};
  }
  auto seq = io::open_sequence(input);
  const SequenceInfo& info = seq->info();
  demo["input"]["width"] = info.width;
  demo["input"]["height"] = info.height;
  demo["backend"] = to_string(opt.device);

  std::ostringstream md;
  md << "# tele3d demo\n\n";
  md << "Input: " << (opt.input.empty() ? "synthetic `" + opt.scene + "` (" +
                                              std::to_string(opt.frames) + " frames, seed " +
                                              std::to_string(opt.seed) + ", " + params_text(opt.params) +
                                              ", written to `input/`)"
                                        : "`" + input + "`")
     << ", " << info.width << "x" << info.height << ", backend " << to_string(opt.device)
     << ".\n\n";

  // 2. Depth filtering (thesis ch. 3) on the first frame.
  const nlohmann::json filter = filter_report(input, out / "filter", 1, opt.device, false);
  demo["filter"] = filter;
  md << "## 1. Depth filtering (thesis ch. 3)\n\nFirst frame, deviation from the fitted "
     << filter.value("surface", "surface") << " and error at ground-truth depth edges "
     << "(`filter/filter.json`, figures in `filter/`).\n\n"
     << "| method | RMSE mm | MAE mm | p95 mm | RMSE steps | within half step | valid | edge RMSE mm | ms/frame |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, m] : filter["methods"].items())
    md << "| " << name << " | " << fmt(m["rmse_mm"], 2) << " | " << fmt(m["mae_mm"], 2) << " | "
       << fmt(m["p95_mm"], 2) << " | " << fmt(m["rmse_steps"], 2) << " | "
       << fmt(m["within_half_step"]) << " | " << fmt(m["valid_fraction"]) << " | "
       << fmt(m["edge_rmse_mm"], 2) << " | " << fmt(m["ms_per_frame"], 1) << " |\n";
  md << "\n";
  std::vector<std::string> pngs;
  for (const auto& e : fs::directory_iterator(out / "filter"))
    if (e.path().extension() == ".png") pngs.push_back(e.path().filename().string());
  std::sort(pngs.begin(), pngs.end());
  for (const auto& p : pngs) md << "![" << p << "](filter/" << p << ")\n\n";

  // 3. Foreground stages 1-3 (thesis ch. 4.2-4.4).
  if (seq->ground_truth(0) && info.frames > std::max(1, info.background_frames)) {
    MasksEvalOptions mo;
    mo.foreground.device = opt.device;
    const nlohmann::json masks = summarize_masks({evaluate_masks(*seq, mo)});
    demo["masks"] = masks;
    md << "## 2. Foreground extraction, stages 1-3 (thesis ch. 4.2-4.4)\n\n"
       << "Binary masks against ground-truth alpha > 0.5 after the " << info.background_frames
       << " background-learning frames, and trimap quality.\n\n"
       << "| fusion | recall | precision | F | PWC | unknown coverage | known-fg error | known-bg error |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, m] : masks["methods"].items())
      md << "| " << name << " | " << fmt(m["recall"]) << " | " << fmt(m["precision"]) << " | "
         << fmt(m["f_measure"]) << " | " << fmt(m["pwc"]) << " | " << fmt(m["unknown_coverage"])
         << " | " << fmt(m["known_fg_error"], 4) << " | " << fmt(m["known_bg_error"], 4) << " |\n";
    md << "\nShadow detection: precision " << fmt(masks["shadow"]["precision"]) << ", recall "
       << fmt(masks["shadow"]["recall"]) << ". Hole filling: shadow MAE "
       << fmt(masks["holes"]["shadow_mae_mm"], 1) << " mm, noise MAE "
       << fmt(masks["holes"]["noise_mae_mm"], 1) << " mm.\n\n";
    foreground_panels(*seq, opt.device, out / "foreground.png");
    md << "![foreground stages](foreground.png)\n\n";
  } else {
    md << "## 2. Foreground extraction\n\nSkipped: the input has no ground truth or no frames "
          "after its background frames.\n\n";
  }

  md << "## Environment\n\n```\n" << io::environment_json().dump(2) << "\n```\n";
  std::ofstream(out / "report.md") << md.str();
  write_result_json(out / "demo.json", demo, false);
  out.commit();
  return demo;
}

}  // namespace t3d::eval
