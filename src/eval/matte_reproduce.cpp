#include "eval/matte_reproduce.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <utility>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/generator.h"
#include "eval/matte_eval.h"
#include "eval/gpu_results.h"
#include "eval/matte_methods.h"
#include "eval/report.h"
#include "eval/synthetic_io.h"
#include "eval/table_4_1.h"
#include "core/errors.h"
#include "io/environment.h"
#include "io/image_io.h"
#include "io/output_dir.h"
#include "io/sequence_reader.h"
#include "matting/closed_form_foreground.h"
#include "matting/foreground_pipeline.h"

namespace t3d::eval {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Protocol "entry" (sessions 1-14): actor-N with 30 background frames at twice its preset's speed,
// scored from the person's entry (frame ~44, measured on actor-1's ground-truth alpha) for
// `scored` frames: the walk-in alone, the fastest motion of the script (~7 px per frame at the
// silhouette). Protocol "windows" (default): the presets as they are (500 frames, 60 background
// frames, the preset's speed) scored in windows spread over the frames with the person in view:
// walking, waving, turning, sitting (median ~0.8 px per frame). Composites: 30 background frames.
constexpr int kBackgroundFrames = 30, kPersonEnters = 44, kCompositeEnters = 36;
// Windows protocol: frames per window (quick: 4) and the composite's motion, the composite
// preset's own (0.4 of the width in 60 frames; entry protocol: ~0.024 per frame).
constexpr int kWindowFrames = 6, kQuickWindowFrames = 4;
constexpr double kCompositeStep = 0.4 / 59;

struct SeqSpec {
  std::string name, scene;
  int frames;
  std::map<std::string, std::string> params;
  std::string background, foreground, alpha;  // composites: input paths
  int background_frame = 0;
  int background_frames = kBackgroundFrames;  // background-only leading frames
};

// An alpha image of 16 or 8 bits (first channel) in [0, 1] (as `tele3d synth` reads it).
Image<float> read_alpha(const std::string& path) {
  try {
    const auto m = io::read_u16(path);
    Image<float> a(m.width(), m.height(), Device::CPU);
    for (std::size_t i = 0; i < m.size(); ++i) a.data()[i] = m.data()[i] / 65535.f;
    return a;
  } catch (const InputError&) {
  }
  const auto c = io::read_color(path);
  Image<float> a(c.width(), c.height(), Device::CPU);
  for (std::size_t i = 0; i < c.size(); ++i) a.data()[i] = c.data()[i].r / 255.f;
  return a;
}

std::unique_ptr<synth::SequenceGenerator> generator(const SeqSpec& s) {
  synth::GenOptions g;
  g.frames = s.frames;
  g.params = s.params;
  if (s.scene != "composite") return synth::make_generator(s.scene, g);
  synth::CompositeInputs in;
  auto reader = io::open_sequence(s.background);
  in.background = reader->read(s.background_frame);
  in.intrinsics = reader->info().intrinsics;
  in.foreground = io::read_color(s.foreground);
  in.alpha = read_alpha(s.alpha);
  return synth::make_composite(std::move(in), g);
}

std::vector<SeqSpec> sequences(bool quick, bool windows, int scored, const std::string& data) {
  std::vector<SeqSpec> s;
  const int actors = quick ? 1 : 7;
  for (int i = 1; i <= actors; ++i) {
    const std::string name = "actor-" + std::to_string(i);
    const synth::PresetInfo& preset = *synth::find_preset(name);
    if (windows) {
      int bg = kBackgroundFrames;
      for (const synth::ParamSpec& p : preset.params)
        if (p.name == "background_frames") bg = int(p.value);
      s.push_back({name, name, preset.default_frames, {}, "", "", "", 0, bg});
      continue;
    }
    // Twice each preset's own speed (so actor-6, the fast-motion preset, stays 3x the others).
    double speed = 1;
    for (const synth::ParamSpec& p : preset.params)
      if (p.name == "speed") speed = p.value;
    s.push_back({name, name, kPersonEnters + scored,
                 {{"background_frames", std::to_string(kBackgroundFrames)}, {"speed", std::to_string(2 * speed)}},
                 "", "", "", 0});
  }
  // Composites (no background frames of their own): the foreground starts off-screen, is
  // outside the image for the first 30 frames (the background-learning phase, passed to the
  // pipeline) and moves in at kCompositeEnters; windows: it crosses the image (its centre from
  // -0.15 to 1.15 of the width); entry: `scored` frames with it in view follow (~0.024 width per frame).
  const std::string m = data + "/matting/alphamatting_lowres";
  const double x_enter = -0.15;
  const double step = windows ? kCompositeStep : (x_enter + 1.0) / kCompositeEnters;  // entry: from x0 = -1
  const int cf = windows ? kCompositeEnters + int(1.3 / step) : kCompositeEnters + scored;
  const std::string x0 = std::to_string(x_enter - step * kCompositeEnters),
                    x1 = std::to_string(x_enter - step * kCompositeEnters + step * (cf - 1));
  s.push_back({"composite-gt01", "composite", cf, {{"x0", x0}, {"x1", x1}},
               data + "/real/tum_office", m + "/input/GT01.png", m + "/gt/GT01.png", 0});
  if (!quick)
    s.push_back({"composite-gt04", "composite", cf,
                 {{"x0", x0}, {"x1", x1}, {"y0", "0.5"}, {"y1", "0.6"}, {"depth", "1.5"}},
                 data + "/synthetic/icl_livingroom", m + "/input/GT04.png", m + "/gt/GT04.png", 0});
  return s;
}

// `count` windows of `len` frames spread evenly over the frames after `bg` whose ground-truth
// alpha covers at least 1 % of the image (the person or foreground in view).
std::vector<std::pair<int, int>> spread_windows(io::SequenceReader& seq, int bg, int count, int len) {
  int first = -1, last = -1;
  for (int i = bg; i < seq.info().frames; ++i) {
    const auto gt = seq.ground_truth(i);
    if (!gt || gt->alpha.empty()) continue;
    double sum = 0;
    for (std::size_t k = 0; k < gt->alpha.size(); ++k) sum += gt->alpha.data()[k];
    if (sum >= 0.01 * double(gt->alpha.size())) {
      if (first < 0) first = i;
      last = i;
    }
  }
  std::vector<std::pair<int, int>> w;
  if (first < 0 || last - first + 1 < len) return w;
  // Windows start after the warm-up frames (MatteEvalOptions::warmup), all in view.
  first = std::min(first + 2, last - len + 1);
  for (int k = 0; k < count; ++k) {
    const int start = count == 1 ? first : first + int(std::lround(double(k) * (last - len + 1 - first) / (count - 1)));
    if (!w.empty() && start <= w.back().second) continue;
    w.push_back({start, start + len - 1});
  }
  return w;
}

// Levin's exact per-frame solve (one sparse Cholesky per frame, CPU), beside `closed-form`, the
// same matting Laplacian solved block by block as temporal matting solves it (both backends).
const char* const kExactClosedForm = "closed-form:solver=global";
const char* const kBlockTemporal = "temporal:solver=blocks:previous_alpha_weight=3";

const std::vector<std::string>& methods() {
  // The second is the same system solved block by block on the thesis' partition (4.5.2), the
  // default until the sixteenth session (with the pull towards the previous alpha).
  static const std::vector<std::string> m{"temporal", kBlockTemporal,
                                          "closed-form", kExactClosedForm, "bgsub", "freecam", "info-flow"};
  return m;
}

cv::Mat to_bgr(const Image<Rgb8>& img) {
  cv::Mat rgb(img.height(), img.width(), CV_8UC3, const_cast<Rgb8*>(img.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}
cv::Mat gray_bgr(const cv::Mat& g8) {
  cv::Mat bgr;
  cv::cvtColor(g8, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}
cv::Mat alpha_bgr(const Image<float>& a) {
  cv::Mat f(a.height(), a.width(), CV_32F, const_cast<float*>(a.data())), g;
  f.convertTo(g, CV_8U, 255.0);
  return gray_bgr(g);
}
cv::Mat u8_bgr(const Image<std::uint8_t>& m) {
  return gray_bgr(cv::Mat(m.height(), m.width(), CV_8U, const_cast<std::uint8_t*>(m.data())).clone());
}
cv::Mat labelled(const cv::Mat& img, const std::string& text) {
  cv::Mat out = img.clone();
  cv::rectangle(out, {0, 0}, {out.cols, 18}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(out, text, {4, 13}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return out;
}
// F * alpha + new background * (1 - alpha), F from Levin et al.'s foreground estimate.
cv::Mat composite(const Image<Rgb8>& color, const Image<float>& alpha, const cv::Mat& bg) {
  const ForegroundEstimate fb = estimate_foreground(color, alpha);
  cv::Mat out(color.height(), color.width(), CV_8UC3);
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const float a = alpha(x, y);
      const Vec3f F = fb.foreground(x, y);
      const cv::Vec3b b = bg.at<cv::Vec3b>(y, x);
      auto mix = [&](float f, int bv) { return cv::saturate_cast<uchar>(a * f * 255.f + (1 - a) * bv); };
      out.at<cv::Vec3b>(y, x) = {mix(F.z, b[0]), mix(F.y, b[1]), mix(F.x, b[2])};
    }
  return out;
}
cv::Mat grid(const std::vector<std::vector<cv::Mat>>& rows) {
  std::vector<cv::Mat> r;
  for (const auto& row : rows) {
    cv::Mat h;
    cv::hconcat(row, h);
    r.push_back(h);
  }
  cv::Mat all;
  cv::vconcat(r, all);
  return all;
}
// Square zoom-in of `img` around the centre of `box`, scaled to `size`.
cv::Mat zoom(const cv::Mat& img, const cv::Rect& box, int size) {
  cv::Mat z;
  cv::resize(img(box & cv::Rect(0, 0, img.cols, img.rows)), z, {size, size}, 0, 0, cv::INTER_NEAREST);
  return z;
}

// Background for the composites: the synthetic `room` preset's first frame.
cv::Mat new_background(int w, int h) {
  synth::GenOptions g;
  g.frames = 1;
  g.width = w;
  g.height = h;
  synth::SynthFrame room;
  synth::make_generator("room", g)->render(0, room, {false, false, false});
  return to_bgr(room.frame.color);
}

// Runs stages 1-3 (with `fusion`) and the named methods over `seq`; keeps the frames [from, to].
struct Run {
  std::map<int, Image<Rgb8>> color;
  std::map<int, Image<std::uint8_t>> trimap, mask_color, mask_depth, mask;
  std::map<std::string, std::map<int, Image<float>>> alpha;  // method -> frame -> alpha
  matting::StageTimes times;
  std::map<std::string, double> ms;  // method -> ms per matted frame
  int matted = 0;
};

Run run_methods(io::SequenceReader& seq, const std::vector<std::string>& names, int from, int to,
                Fusion fusion, bool time_stages, int background_frames) {
  Run run;
  matting::ForegroundOptions fo;
  fo.trimap.fusion = fusion;
  fo.time_stages = time_stages;
  fo.background_frames = background_frames;
  fo.plate_likeness = matte_methods_use_plate(names);
  matting::ForegroundPipeline pipeline(seq.info(), fo);
  std::vector<std::unique_ptr<MatteMethod>> ms;
  for (const auto& n : names) ms.push_back(make_matte_method(n, Device::CPU));
  std::map<int, Frame> raw;
  auto keep = [&](std::size_t m, const std::vector<MatteOutput>& outs) {
    for (const auto& o : outs)
      if (o.index >= from && o.index <= to) run.alpha[names[m]][o.index] = o.alpha.clone();
  };
  auto take = [&](const matting::ForegroundResult& r0) {
    const matting::ForegroundResult r = r0.to(Device::CPU);
    if (r.index >= from && r.index <= to) {
      run.color[r.index] = raw.at(r.index).color.clone();
      run.trimap[r.index] = r.trimap.clone();
      run.mask_color[r.index] = r.mask_color.clone();
      run.mask_depth[r.index] = r.mask_depth.clone();
      run.mask[r.index] = r.mask.clone();
    }
    // Matting on the background-learning frames (freecam learns from them; cheap for the
    // others) and from two frames before `from` (temporal needs a previous alpha) to `to`.
    if (r.background_frame || (r.index >= from - 2 && r.index <= to + 1)) {
      run.matted += !r.background_frame;
      for (std::size_t m = 0; m < ms.size(); ++m) keep(m, ms[m]->push(raw.at(r.index), r));
    }
    raw.erase(raw.begin(), raw.lower_bound(r.index - 1));
  };
  const int n = std::min(seq.info().frames, to + 2);
  for (int i = 0; i < n; ++i) {
    raw.emplace(i, seq.read(i));
    if (auto r = pipeline.push(raw.at(i))) take(*r);
  }
  if (auto r = pipeline.flush()) take(*r);
  for (std::size_t m = 0; m < ms.size(); ++m) {
    keep(m, ms[m]->flush());
    run.ms[names[m]] = ms[m]->total_ms() / std::max(1, run.matted);
  }
  run.times = pipeline.times();
  return run;
}

std::string fmt(double v, int prec = 3) { return format_significant(v, prec); }

std::string protocol_text(bool windows, int count, int len,
                          const std::map<std::string, std::vector<std::pair<int, int>>>& scored) {
  std::ostringstream t;
  if (!windows) {
    t << "Protocol `entry`: actor-N with `--param background_frames=30` and `--param speed=` twice the "
         "preset's (2; actor-6: 6), scored from the person's entry (frame ~" << kPersonEnters
      << "): the walk-in alone, the script's fastest motion; composites: 30 background frames, "
         "~0.024 of the width per frame. Every frame after the background frames is scored.";
    return t.str();
  }
  t << "Protocol `windows`: the actor presets as they are (500 frames, 60 background frames, the "
       "preset's speed); composites: 30 background frames, the composite preset's motion ("
    << fmt(kCompositeStep, 3) << " of the width per frame). Scored: " << count << " windows of " << len
    << " consecutive frames spread over the frames with the foreground in view; the methods start "
       "afresh 2 frames before each window. Windows:";
  for (const auto& [name, ws] : scored) {
    t << " " << name;
    for (const auto& w : ws) t << " " << w.first << "-" << w.second;
    t << ";";
  }
  return t.str();
}

}  // namespace

json reproduce_matte(const ReproduceMatteOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto t_start = Clock::now();
  std::string data = opt.data_dir;
  if (data.empty()) data = std::getenv("TELE3D_DATA") ? std::getenv("TELE3D_DATA") : "../shared/data";
  const bool windows = opt.protocol == "windows";
  if (!windows && opt.protocol != "entry")
    throw UsageError("reproduce matte: --protocol must be windows or entry, not '" + opt.protocol + "'");
  const int scored = opt.scored_frames > 0 ? opt.scored_frames : (opt.quick ? 8 : windows ? 24 : 12);
  const int window_len = opt.quick ? kQuickWindowFrames : kWindowFrames;
  const int window_count = (scored + window_len - 1) / window_len;
  const fs::path gpu_dir = opt.gpu_results.empty() ? opt.out.parent_path() / "gpu" : opt.gpu_results;
  io::OutputDir out(opt.out, true);
  const fs::path work = fs::temp_directory_path() / ("t3d_reproduce_matte_" + std::to_string(::getpid()));
  fs::remove_all(work);
  struct Cleanup {
    fs::path p;
    ~Cleanup() { std::error_code ec; fs::remove_all(p, ec); }
  } cleanup{work};

  // 1. Sequences and the metric table.
  const auto specs = sequences(opt.quick, windows, scored, data);
  std::map<std::string, std::vector<std::pair<int, int>>> scored_windows;  // windows protocol
  std::vector<std::string> names = opt.methods.empty() ? methods() : opt.methods;
  for (const std::string cf : {"closed-form", kExactClosedForm})  // the baselines of every ratio
    if (std::find(names.begin(), names.end(), cf) == names.end()) names.push_back(cf);
  json metrics = {{"task", "matte"}, {"sequences", json::object()}};
  std::map<std::string, std::map<std::string, double>> sum;  // method -> metric -> sum
  const std::vector<std::string> keys{"mad", "mse", "grad", "conn", "dtssd", "messddt", "f_measure", "ms_per_frame"};
  for (const SeqSpec& s : specs) {
    auto gen = generator(s);
    write_synthetic_sequence(*gen, work / s.name, true);
    auto reader = io::open_sequence((work / s.name).string());
    MatteEvalOptions eo;
    eo.methods = names;
    eo.foreground.background_frames = s.background_frames;
    if (windows) {
      eo.windows = scored_windows[s.name] = spread_windows(*reader, s.background_frames, window_count, window_len);
      if (eo.windows.empty()) throw InputError(s.name, "has no frames with the foreground in view to score");
    }
    json r = evaluate_matte(*reader, eo);
    r["generated"] = {{"scene", s.scene}, {"frames", s.frames}, {"params", s.params},
                      {"background_frames", s.background_frames}, {"windows", eo.windows}};
    for (const auto& m : names)
      for (const auto& k : keys) sum[m][k] += r["methods"][m][k].get<double>();
    metrics["sequences"][s.name] = r;
    std::fprintf(stderr, "reproduce matte: %s done (%.0f s); dtSSD / block closed-form:", s.name.c_str(),
                 std::chrono::duration<double>(Clock::now() - t_start).count());
    for (const auto& m : names)
      std::fprintf(stderr, " %s %.3f", m.c_str(),
                   r["methods"][m]["dtssd"].get<double>() / r["methods"]["closed-form"]["dtssd"].get<double>());
    std::fprintf(stderr, "\n");
  }
  json mean = json::object();
  for (const auto& m : names)
    for (const auto& k : keys) mean[m][k] = sum[m][k] / double(specs.size());
  metrics["mean"] = mean;
  write_result_json(out / "metrics.json", metrics, true);
  {
    std::ofstream csv(out / "metrics.csv"), md(out / "metrics.md");
    csv << "sequence,method";
    md << "| sequence | method | MAD | MSE | grad | conn | dtSSD | MESSDdt | F | ms/frame |\n"
          "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& k : keys) csv << ',' << k;
    csv << '\n';
    auto row = [&](const std::string& seq, const std::string& m, const json& v) {
      csv << seq << ',' << m;
      md << "| " << seq << " | " << m;
      for (const auto& k : keys) {
        csv << ',' << v[k].get<double>();
        md << " | " << fmt(v[k].get<double>(), k == "ms_per_frame" ? 4 : 3);
      }
      csv << '\n';
      md << " |\n";
    };
    for (const SeqSpec& s : specs)
      for (const auto& m : names) row(s.name, m, metrics["sequences"][s.name]["methods"][m]);
    for (const auto& m : names) row("**mean**", m, mean[m]);
  }

  if (opt.metrics_only) {
    // Variant study: each method's MAD, MSE and dtSSD against closed-form's, per video and mean.
    const double secs = std::chrono::duration<double>(Clock::now() - t_start).count();
    std::ofstream md(out / "summary.md");
    md << "# Matting variants against closed-form\n\nGenerated by `tele3d reproduce matte"
       << (opt.quick ? " --quick" : "") << " --metrics-only` in " << fmt(secs, 4)
       << " s; ratios = method / closed-form, MAD / MSE / dtSSD, against the exact solve (Levin's) and the "
       << "block solve (dtSSD target <= 0.7, MAD and MSE <= 1).\n\n"
       << protocol_text(windows, window_count, window_len, scored_windows) << "\n\n"
       << "| sequence | method | ratios to exact closed-form | ratios to block closed-form | dtSSD | trimap-oracle dtSSD |\n"
       << "|---|---|---|---|---|---|\n";
    auto ratios = [&](const json& v, const json& cf) {
      return fmt(v["mad"].get<double>() / cf["mad"].get<double>()) + " / " +
             fmt(v["mse"].get<double>() / cf["mse"].get<double>()) + " / " +
             fmt(v["dtssd"].get<double>() / cf["dtssd"].get<double>());
    };
    auto row = [&](const std::string& seq, const std::string& m, const json& ms, const std::string& oracle) {
      md << "| " << seq << " | " << m << " | " << ratios(ms[m], ms[kExactClosedForm]) << " | "
         << ratios(ms[m], ms["closed-form"]) << " | " << fmt(ms[m]["dtssd"].get<double>()) << " | " << oracle << " |\n";
    };
    for (const SeqSpec& s : specs) {
      const json& r = metrics["sequences"][s.name];
      for (const auto& m : names) row(s.name, m, r["methods"], fmt(r["trimap_oracle"]["dtssd"].get<double>()));
    }
    for (const auto& m : names) row("**mean**", m, mean, "");
    md << "\n## Metrics (metrics.md)\n\n";
    {
      std::ifstream f(out / "metrics.md");
      md << f.rdbuf();
    }
    md.close();
    json summary = {{"task", "reproduce_matte"}, {"metrics_only", true}, {"protocol", opt.protocol}, {"methods", names},
                    {"scored_frames_per_actor", scored}, {"sequences", specs.size()}, {"seconds", secs}};
    write_result_json(out / "summary.json", summary, true);
    out.commit();
    return summary;
  }

  // 2. Table 4.1 and the figures on actor-1 (or the first sequence).
  auto seq = io::open_sequence((work / specs.front().name).string());
  // Three consecutive frames last-2 .. last: the end of the first window (windows protocol) or of
  // the sequence.
  const auto& fw = scored_windows[specs.front().name];
  const int last = windows ? fw.front().second : seq->info().frames - 2;
  const int fig_bg = specs.front().background_frames;
  const Run ours = run_methods(*seq, {"temporal", "bgsub", "closed-form", "freecam"}, last - 2, last,
                               Fusion::Adaptive, true, fig_bg);
  const matting::StageTimes& st = ours.times;
  const double nf = std::max(1, st.frames);
  Table41Cpu cpu;
  cpu.sequence = specs.front().name;
  cpu.cpu = io::environment_json().value("cpu", std::string("this machine"));
  cpu.frames = st.frames;
  cpu.matted = ours.matted;
  cpu.background_ms = st.background / nf;
  cpu.preprocess_ms = (st.preprocess + st.upload) / nf;
  cpu.trimap_ms = st.trimap / nf;
  cpu.temporal_ms = ours.ms.at("temporal");
  cpu.closed_form_ms = ours.ms.at("closed-form");
  // Stages 2-4 are summed into the online totals, so their figures come from one run (card, commit).
  const Table41 t41 = make_table_4_1(cpu, gpu_cuda_entries(gpu_dir, table_4_1_summed_benches()));
  write_result_json(out / "table_4_1.json", t41.json, true);
  std::ofstream(out / "table_4_1.md") << t41.markdown;
  auto json_ms = [](const json& v) { return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN(); };
  const double gpu_online = json_ms(t41.json["online_cuda_ms"]);
  const double gpu_online_ellipse = json_ms(t41.json["online_cuda_ms_ellipse"]);

  // Fig. 4.7: input and composites over a new background (F estimate) for the last frames of
  // each evaluated sequence's first figure run (actor-1 here: three frames).
  const int W = seq->info().width, H = seq->info().height;
  const cv::Mat bg = new_background(W, H);
  {
    std::vector<cv::Mat> row{labelled(to_bgr(ours.color.at(last)), "input frame " + std::to_string(last))};
    for (int f = last - 2; f <= last; ++f)
      row.push_back(labelled(composite(ours.color.at(f), ours.alpha.at("temporal").at(f), bg),
                             "frame " + std::to_string(f) + " over a new scene"));
    cv::imwrite((out / "fig_4_7.png").string(), grid({row}));
  }
  // Fig. 4.8: per method, full frame, boundary zoom-in, three consecutive zoom-ins.
  {
    // Zoom box: around the unknown pixels' centroid of the middle frame.
    const Image<std::uint8_t>& tri = ours.trimap.at(last - 1);
    double sx = 0, sy = 0, n = 0;
    int top = H;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (tri(x, y) == 128) top = std::min(top, y);
    for (int y = top; y < std::min(H, top + 40); ++y)  // the head: the topmost unknown band
      for (int x = 0; x < W; ++x)
        if (tri(x, y) == 128) sx += x, sy += y, ++n;
    const int cx = n > 0 ? int(sx / n) : W / 2, cy = n > 0 ? int(sy / n) : H / 2;
    const cv::Rect box(std::clamp(cx - 24, 0, W - 48), std::clamp(cy - 24, 0, H - 48), 48, 48);
    std::vector<std::vector<cv::Mat>> rows;
    const std::vector<std::pair<std::string, std::string>> shown{
        {"temporal", "ours (temporal)"}, {"bgsub", "bgsub"}, {"closed-form", "closed-form"}, {"freecam", "freecam"}};
    for (const auto& [m, label] : shown) {
      std::vector<cv::Mat> row;
      cv::Mat full = alpha_bgr(ours.alpha.at(m).at(last - 1));
      cv::rectangle(full, box, cv::Scalar(0, 0, 255), 1);
      row.push_back(labelled(full, label + ", frame " + std::to_string(last - 1)));
      row.push_back(labelled(zoom(composite(ours.color.at(last - 1), ours.alpha.at(m).at(last - 1), bg), box, H / 2 * 2),
                             "composite zoom"));
      for (int f = last - 2; f <= last; ++f) {
        cv::Mat z = zoom(alpha_bgr(ours.alpha.at(m).at(f)), box, H / 2);
        cv::Mat z2;
        cv::vconcat(z, cv::Mat(H - z.rows, z.cols, CV_8UC3, cv::Scalar(0, 0, 0)), z2);
        row.push_back(labelled(z2, "alpha zoom, frame " + std::to_string(f)));
      }
      rows.push_back(row);
    }
    cv::imwrite((out / "fig_4_8.png").string(), grid(rows));
  }
  // Fig. 4.9: colour and depth masks; fused mask, trimap and final matte per fusion.
  {
    std::vector<std::vector<cv::Mat>> rows;
    const std::vector<std::pair<Fusion, std::string>> fusions{
        {Fusion::Intersection, "intersection"}, {Fusion::Union, "union"},
        {Fusion::Adaptive, "adaptive (ours)"}};
    for (const auto& [fu, label] : fusions) {
      const Run r = fu == Fusion::Adaptive
                        ? Run{}
                        : run_methods(*seq, {"temporal"}, last, last, fu, false, fig_bg);
      const Run& use = fu == Fusion::Adaptive ? ours : r;
      rows.push_back({labelled(u8_bgr(use.mask_color.at(last)), "colour mask"),
                      labelled(u8_bgr(use.mask_depth.at(last)), "depth mask"),
                      labelled(u8_bgr(use.mask.at(last)), label + ": mask"),
                      labelled(u8_bgr(use.trimap.at(last)), "trimap"),
                      labelled(alpha_bgr(use.alpha.at("temporal").at(last)), "temporal matte")});
    }
    cv::imwrite((out / "fig_4_9.png").string(), grid(rows));
  }

  // 3. Summary with the targets.
  auto mv = [&](const std::string& m, const std::string& k) { return mean[m][k].get<double>(); };
  json checks = json::array();
  auto check = [&](const std::string& what, bool pass, const std::string& value) {
    checks.push_back({{"target", what}, {"pass", pass}, {"value", value}});
  };
  // Against both closed-form baselines: the exact solve is Levin's method; the block solve
  // isolates what the temporal links add to the same block solver.
  for (const auto& [cf, label] : {std::pair<std::string, std::string>{kExactClosedForm, "exact closed-form (Levin's global solve)"},
                                  {"closed-form", "block closed-form"}}) {
    check("temporal MAD <= " + label + " MAD (mean)", mv("temporal", "mad") <= mv(cf, "mad"),
          fmt(mv("temporal", "mad")) + " vs " + fmt(mv(cf, "mad")));
    check("temporal MSE <= " + label + " MSE (mean)", mv("temporal", "mse") <= mv(cf, "mse"),
          fmt(mv("temporal", "mse")) + " vs " + fmt(mv(cf, "mse")));
    const double ratio = mv("temporal", "dtssd") / mv(cf, "dtssd");
    check("temporal dtSSD <= 0.7 x " + label + " (mean)", ratio <= 0.7, fmt(ratio) + "x");
  }
  const double ratio0 = mv(kBlockTemporal, "dtssd") / mv(kExactClosedForm, "dtssd");
  check(std::string("block solve (") + kBlockTemporal + ") dtSSD <= 0.7 x exact closed-form", ratio0 <= 0.7,
        fmt(ratio0) + "x");
  for (const std::string b : {"bgsub", "freecam"})
    check(b + " clearly worse than temporal on MAD and grad (> 1.5x)",
          mv(b, "mad") > 1.5 * mv("temporal", "mad") && mv(b, "grad") > 1.5 * mv("temporal", "grad"),
          "MAD " + fmt(mv(b, "mad")) + ", grad " + fmt(mv(b, "grad")));
  for (const auto& [what, ms] : {std::pair<std::string, double>{"actor-1 frames", gpu_online},
                                 {"stage 4 on the synthetic ellipse band", gpu_online_ellipse}})
    check("online pipeline (stages 2-4) >= 300 fps on the GPU, " + what, std::isfinite(ms) && 1000.0 / ms >= 300,
          std::isfinite(ms) ? fmt(1000.0 / ms, 4) + " fps" : "not measured on this machine");
  const double secs = std::chrono::duration<double>(Clock::now() - t_start).count();
  json summary = {{"task", "reproduce_matte"}, {"quick", opt.quick}, {"protocol", opt.protocol},
                  {"scored_frames_per_actor", scored},
                  {"sequences", specs.size()}, {"checks", checks}, {"seconds", secs}};
  write_result_json(out / "summary.json", summary, true);
  std::ofstream md(out / "summary.md");
  md << "# Thesis chapter 4 (temporal matting): reproduction\n\n"
     << "Generated by `tele3d reproduce matte" << (opt.quick ? " --quick" : "") << "` in " << fmt(secs, 4)
     << " s on the CPU. Sequences: ";
  for (const SeqSpec& s : specs) md << s.name << " (" << s.frames << " frames) ";
  md << "\n\n" << protocol_text(windows, window_count, window_len, scored_windows)
     << "\n\n## Targets\n\n| target | pass | value |\n|---|---|---|\n";
  for (const auto& c : checks)
    md << "| " << c["target"].get<std::string>() << " | " << (c["pass"].get<bool>() ? "yes" : "**no**")
       << " | " << c["value"].get<std::string>() << " |\n";
  md << "\n## Metrics (metrics.md, per video and mean)\n\n";
  {
    std::ifstream f(out / "metrics.md");
    md << f.rdbuf();
  }
  md << "\n## Table 4.1 (table_4_1.md)\n\n";
  {
    std::ifstream f(out / "table_4_1.md");
    md << f.rdbuf();
  }
  md << "\n## Figures\n\n- fig_4_7.png: input and foregrounds composited over a new scene (F estimate)\n"
     << "- fig_4_8.png: ours vs bgsub, closed-form, freecam: alpha, composite zoom-in, three "
        "consecutive alpha zoom-ins\n"
     << "- fig_4_9.png: fusion ablation: colour/depth masks, fused mask, trimap, temporal matte\n";
  md.close();
  out.commit();
  return summary;
}

}  // namespace t3d::eval
