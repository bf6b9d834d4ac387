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
#include "eval/matte_methods.h"
#include "eval/matte_metrics.h"
#include "eval/report.h"
#include "eval/synthetic_io.h"
#include "io/environment.h"
#include "io/output_dir.h"
#include "io/sequence_reader.h"
#include "matting/closed_form_foreground.h"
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

// A float alpha in [0, 1] drawn as grey.
cv::Mat alpha_mat(const Image<float>& a) {
  cv::Mat f(a.height(), a.width(), CV_32F, const_cast<float*>(a.data())), g, bgr;
  f.convertTo(g, CV_8U, 255.0);
  cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// I' = alpha F + (1 - alpha) B' with F the closed-form foreground estimate (not the observed
// colour, which carries the old background at fractional pixels).
cv::Mat composite(const Image<Rgb8>& color, const Image<float>& alpha, const cv::Mat& background) {
  const Image<Vec3f> fg = estimate_foreground(color, alpha).foreground;  // RGB in [0, 1]
  cv::Mat bg, out(color.height(), color.width(), CV_8UC3);
  cv::resize(background, bg, out.size());
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const float a = alpha(x, y);
      const Vec3f F = fg(x, y);
      const float rgb[3] = {F.x, F.y, F.z};
      const auto B = bg.at<cv::Vec3b>(y, x);  // BGR
      for (int k = 0; k < 3; ++k)
        out.at<cv::Vec3b>(y, x)[k] = cv::saturate_cast<uchar>(a * 255.f * rgb[2 - k] + (1 - a) * B[k]);
    }
  return out;
}

struct ForegroundFigures {
  nlohmann::json matte;  // per shown frame: alpha errors against ground truth
};

// Runs stages 1-3 over the sequence and temporal matting (stage 4) over its last frames, and
// draws, for three consecutive frames: colour, raw and hole-filled depth, colour and depth masks,
// trimap, alpha and the person composited over a new background.
ForegroundFigures foreground_panels(io::SequenceReader& seq, Device device, const fs::path& png) {
  const SequenceInfo& info = seq.info();
  matting::ForegroundOptions fo;
  fo.device = device;
  matting::ForegroundPipeline pipeline(info, fo);
  const int n = info.frames;
  // Temporal matting costs seconds per frame on the CPU: only the last frames are matted (the
  // first of them without a previous alpha), which is enough for three consecutive panels.
  const int matte_from = std::max(pipeline.background_frames(), n - 6);
  const int shown_from = n - 3;
  auto method = make_matte_method("temporal", device);

  // The new background: the synthetic `room` preset's first frame.
  synth::GenOptions g;
  g.frames = 1;
  g.width = info.width;
  g.height = info.height;
  synth::SynthFrame room;
  synth::make_generator("room", g)->render(0, room, {false, false, false});
  const cv::Mat new_background = to_mat(room.frame.color);

  std::map<int, matting::ForegroundResult> results;
  std::vector<cv::Mat> rows;
  ForegroundFigures figs;
  figs.matte = nlohmann::json::array();
  auto draw = [&](const MatteOutput& m) {
    if (m.index < shown_from) return;
    const matting::ForegroundResult& r = results.at(m.index);
    const Frame f = seq.read(m.index);
    std::vector<cv::Mat> cells = {
        labelled(to_mat(f.color), "frame " + std::to_string(m.index) + ": colour"),
        labelled(depth_mat(f.depth, f.depth_scale), "raw depth"),
        labelled(depth_mat(r.depth_filled, f.depth_scale), "hole-filled depth"),
        labelled(to_mat(r.mask_color), "colour mask"),
        labelled(to_mat(r.mask_depth), "depth mask"),
        labelled(to_mat(r.trimap), "trimap (adaptive fusion)"),
        labelled(alpha_mat(m.alpha), "alpha (temporal matting)"),
        labelled(composite(f.color, m.alpha, new_background), "composite over a new scene")};
    cv::Mat row;
    cv::hconcat(cells, row);
    rows.push_back(row);
    if (auto gt = seq.ground_truth(m.index); gt && !gt->alpha.empty()) {
      const cv::Mat a(m.alpha.height(), m.alpha.width(), CV_32F, const_cast<float*>(m.alpha.data()));
      const cv::Mat ga(gt->alpha.height(), gt->alpha.width(), CV_32F, gt->alpha.data());
      const MatteErrors e = matte_errors(a, ga);
      figs.matte.push_back({{"frame", m.index}, {"mad", e.mad}, {"mse", e.mse}, {"grad", e.grad},
                            {"conn", e.conn}});
    }
  };
  auto take = [&](const matting::ForegroundResult& r0) {
    if (r0.index < matte_from) return;
    matting::ForegroundResult r = r0.to(Device::CPU);
    const Frame raw = seq.read(r.index);
    const int index = r.index;
    results.emplace(index, std::move(r));
    for (const auto& m : method->push(raw, results.at(index))) draw(m);
  };
  for (int i = 0; i < n; ++i)
    if (auto r = pipeline.push(seq.read(i))) take(*r);
  if (auto r = pipeline.flush()) take(*r);
  for (const auto& m : method->flush()) draw(m);
  if (!rows.empty()) {
    cv::Mat all;
    cv::vconcat(rows, all);
    cv::imwrite(png.string(), all);
  }
  return figs;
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
       << fmt(masks["shadow"]["recall"]) << ". Hole filling against ground-truth depth: shadow pixels median "
       << fmt(masks["holes"]["shadow_median_steps"], 2) << " quantization steps ("
       << fmt(masks["holes"]["shadow_median_mm"], 1) << " mm; mean " << fmt(masks["holes"]["shadow_mae_mm"], 1)
       << " mm: a tail of large errors carries the mean), noise pixels median "
       << fmt(masks["holes"]["noise_median_steps"], 2) << " steps (mean " << fmt(masks["holes"]["noise_mae_mm"], 1)
       << " mm).\n\n";
    const ForegroundFigures figs = foreground_panels(*seq, opt.device, out / "foreground.png");
    demo["matte"] = figs.matte;
    md << "## 3. Temporal matting and composite (thesis ch. 4.5)\n\n"
       << "Three consecutive frames: stages 1-3, the temporal matte and the person composited "
          "over a new scene with the closed-form foreground estimate F. Alpha errors against "
          "ground truth (x1e3, as in the video-matting benchmarks):\n\n"
       << "| frame | MAD | MSE | gradient | connectivity |\n|---|---|---|---|---|\n";
    for (const auto& m : figs.matte)
      md << "| " << m["frame"].get<int>() << " | " << fmt(m["mad"], 2) << " | " << fmt(m["mse"], 2)
         << " | " << fmt(m["grad"], 2) << " | " << fmt(m["conn"], 2) << " |\n";
    md << "\n![foreground stages, matte and composite](foreground.png)\n\n";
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
