#include "matte_alpha.h"

#include <algorithm>
#include <cmath>

#include "io/image_io.h"
#include "io/sequence_writer.h"
#include "matting/closed_form_foreground.h"

namespace t3d::tools {

MatteAlpha::MatteAlpha(const std::string& method, Device device, const std::filesystem::path& out)
    : method_(eval::make_matte_method(method, device)), out_(out) {
  std::filesystem::create_directories(out_ / "alpha");
  std::filesystem::create_directories(out_ / "foreground");
}

void MatteAlpha::add_frame(const Frame& raw) {
  Frame f;
  f.color = raw.color.to(Device::CPU);
  f.depth = raw.depth.to(Device::CPU);
  f.depth_scale = raw.depth_scale;
  f.timestamp = raw.timestamp;
  f.index = raw.index;
  raw_.emplace(raw.index, std::move(f));
}

void MatteAlpha::push(const matting::ForegroundResult& dev) {
  const matting::ForegroundResult r = dev.to(Device::CPU);
  ++frames_;
  for (const auto& o : method_->push(raw_.at(r.index), r)) write(o);
}

void MatteAlpha::finish() {
  for (const auto& o : method_->flush()) write(o);
}

double MatteAlpha::ms_per_frame() const { return method_->total_ms() / std::max(1, frames_); }

void MatteAlpha::write(const eval::MatteOutput& o) {
  const std::string name = io::frame_name(o.index) + ".png";
  const Image<float>& a = o.alpha;
  Image<std::uint16_t> a16(a.width(), a.height(), Device::CPU);
  for (std::size_t i = 0; i < a.size(); ++i)
    a16.data()[i] = std::uint16_t(std::lround(std::clamp(a.data()[i], 0.f, 1.f) * 65535.f));
  io::write_u16(out_ / "alpha" / name, a16);
  const Frame& raw = raw_.at(o.index);
  const ForegroundEstimate fb = estimate_foreground(raw.color, a);
  Image<Rgb8> fg(a.width(), a.height(), Device::CPU);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec3f F = fb.foreground.data()[i];
    auto q = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
    fg.data()[i] = Rgb8{q(F.x), q(F.y), q(F.z)};
  }
  io::write_color(out_ / "foreground" / name, fg);
  // Frames older than this one are done (temporal matting's latency is one frame).
  raw_.erase(raw_.begin(), raw_.lower_bound(o.index));
}

}  // namespace t3d::tools
