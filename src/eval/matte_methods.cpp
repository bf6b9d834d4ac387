#include "eval/matte_methods.h"

#include <chrono>
#include <deque>
#include <stdexcept>
#include <string>

#include "baselines/matting_freecam.h"
#include "baselines/matting_info_flow.h"
#include "core/errors.h"
#include "matting/closed_form.h"
#include "matting/temporal_matting.h"

namespace t3d::eval {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::vector<MatteOutput> one(MatteOutput o) {
  std::vector<MatteOutput> v;
  v.push_back(std::move(o));
  return v;
}

Image<float> trimap_alpha(const Image<std::uint8_t>& m) {
  Image<float> a(m.width(), m.height(), Device::CPU);
  for (std::size_t i = 0; i < a.size(); ++i) a.data()[i] = m.data()[i] / 255.f;
  return a;
}

class BgSub : public MatteMethod {
 public:
  std::vector<MatteOutput> push(const Frame&, const matting::ForegroundResult& r) override {
    const auto t0 = Clock::now();
    MatteOutput o{r.index, trimap_alpha(r.mask.to(Device::CPU))};
    ms_ += ms_since(t0);
    return one(std::move(o));
  }
};

class ClosedForm : public MatteMethod {
 public:
  ClosedForm(Device d, const ClosedFormOptions& o) : device_(d), opt_(o) {
    // closed_form_matte refuses it too, but only at the first frame: refuse before any output.
    if (d != Device::CPU && o.solver == ClosedFormSolver::Global)
      throw UsageError("closed-form:solver=global runs on the CPU only (use --backend cpu, or solver=global-cg)");
  }
  std::vector<MatteOutput> push(const Frame& raw, const matting::ForegroundResult& r) override {
    const auto t0 = Clock::now();
    MatteOutput o{r.index, closed_form_matte(raw.color, r.trimap, opt_, device_).to(Device::CPU)};
    ms_ += ms_since(t0);
    return one(std::move(o));
  }

 private:
  Device device_;
  ClosedFormOptions opt_;
};

class Temporal : public MatteMethod {
 public:
  Temporal(Device d, const TemporalMattingOptions& o) : device_(d), tm_(o) {}
  std::vector<MatteOutput> push(const Frame& raw, const matting::ForegroundResult& r) override {
    const auto t0 = Clock::now();
    // Background-learning frames start a new sequence for the matting (no history across them).
    if (r.background_frame) {
      auto out = flush_inner();
      out.push_back({r.index, trimap_alpha(r.trimap.to(Device::CPU))});
      ms_ += ms_since(t0);
      return out;
    }
    buf_.push_back({tm_.input_colour(raw.color, device_), r.trimap.to(device_), r.plate_likeness.to(device_),
                    r.index});
    std::vector<MatteOutput> out;
    // Solve the middle frame once its next frame is here (the first frame: once frame 1 is).
    if (buf_.size() == 2 && !started_) out.push_back(solve(nullptr, &buf_[0], &buf_[1]));
    if (buf_.size() == 3) {
      out.push_back(solve(&buf_[0], &buf_[1], &buf_[2]));
      buf_.pop_front();
    }
    ms_ += ms_since(t0);
    return out;
  }
  std::vector<MatteOutput> flush() override {
    const auto t0 = Clock::now();
    auto out = flush_inner();
    ms_ += ms_since(t0);
    return out;
  }

 private:
  struct Item {
    Image<Rgb8> color;
    Image<std::uint8_t> trimap;
    Image<std::uint8_t> plate;  // empty without the plate prior
    int index;
  };
  MatteOutput solve(const Item* p, const Item* c, const Item* n) {
    started_ = true;
    const MatteFrame mp = p ? MatteFrame{&p->color, &p->trimap} : MatteFrame{};
    const MatteFrame mn = n ? MatteFrame{&n->color, &n->trimap} : MatteFrame{};
    return {c->index, tm_.process(mp, {&c->color, &c->trimap, &c->plate}, mn, device_).to(Device::CPU)};
  }
  std::vector<MatteOutput> flush_inner() {
    std::vector<MatteOutput> out;
    if (buf_.size() == 1 && !started_) out.push_back(solve(nullptr, &buf_[0], nullptr));
    if (buf_.size() == 2) out.push_back(solve(&buf_[0], &buf_[1], nullptr));
    buf_.clear();
    started_ = false;
    tm_.reset();
    return out;
  }
  Device device_;
  TemporalMatting tm_;
  std::deque<Item> buf_;
  bool started_ = false;
};

class FreeCam : public MatteMethod {
 public:
  std::vector<MatteOutput> push(const Frame& raw, const matting::ForegroundResult& r) override {
    const auto t0 = Clock::now();
    MatteOutput o{r.index, {}};
    if (r.background_frame) {
      seg_.learn(raw);
      o.alpha = trimap_alpha(r.trimap.to(Device::CPU));
    } else {
      if (seg_.learned_frames() == 0)
        throw InputError("freecam", "no background-learning frame before frame " + std::to_string(r.index));
      o.alpha = trimap_alpha(seg_.segment(raw.color, raw.depth, raw.depth_scale));
    }
    ms_ += ms_since(t0);
    return one(std::move(o));
  }

 private:
  baselines::FreeCamSegmenter seg_;
};

class InfoFlow : public MatteMethod {
 public:
  std::vector<MatteOutput> push(const Frame& raw, const matting::ForegroundResult& r) override {
    const auto t0 = Clock::now();
    MatteOutput o{r.index, baselines::info_flow_matte(raw.color, r.trimap.to(Device::CPU))};
    ms_ += ms_since(t0);
    return one(std::move(o));
  }
};

}  // namespace

const std::vector<std::string>& matte_method_names() {
  static const std::vector<std::string> n{"temporal", "closed-form", "bgsub", "freecam", "info-flow"};
  return n;
}

bool matte_methods_use_plate(const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if ((n == "temporal" || n.rfind("temporal:", 0) == 0) && parse_temporal_options(n).plate_weight > 0) return true;
  return false;
}

std::unique_ptr<MatteMethod> make_matte_method(const std::string& name, Device device) {
  if (name == "bgsub") return std::make_unique<BgSub>();
  if (name == "closed-form" || name.rfind("closed-form:", 0) == 0)
    return std::make_unique<ClosedForm>(device, parse_closed_form_options(name));
  if (name == "temporal" || name.rfind("temporal:", 0) == 0)
    return std::make_unique<Temporal>(device, parse_temporal_options(name));
  if (name == "freecam") return std::make_unique<FreeCam>();
  if (name == "info-flow") return std::make_unique<InfoFlow>();
  throw UsageError("unknown matting method '" + name +
                   "' (temporal, closed-form, bgsub, freecam, info-flow; temporal:key=value:... "
                   "sets temporal matting options, e.g. temporal:previous_alpha_weight=0; closed-form:solver=global "
                   "is Levin's exact per-frame solve (CPU), closed-form:solver=global-cg the same by CG (CPU, CUDA))");
}

}  // namespace t3d::eval
