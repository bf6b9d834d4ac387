#include "matting/temporal_matting.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "core/memory.h"
#include "matting/method_spec.h"

namespace t3d {

using namespace kernels::matting;

void validate(const TemporalMattingOptions& o) {
  if (!(o.epsilon >= 0 && o.epsilon <= 1)) throw UsageError("temporal matting: epsilon must be in [0, 1]");
  if (!(o.lambda > 0 && o.lambda <= 1e6)) throw UsageError("temporal matting: lambda must be in (0, 1e6]");
  if (!(o.sigma > 0 && o.sigma <= 100)) throw UsageError("temporal matting: sigma must be in (0, 100]");
  if (!(o.knn_epsilon >= 0 && o.knn_epsilon <= 1))
    throw UsageError("temporal matting: knn_epsilon must be in [0, 1]");
  if (!(o.knn_weight > 0 && o.knn_weight <= 100))
    throw UsageError("temporal matting: knn_weight must be in (0, 100]");
  if (!(o.previous_alpha_weight >= 0 && o.previous_alpha_weight <= 1e6))
    throw UsageError("temporal matting: previous_alpha_weight must be in [0, 1e6]");
  if (o.neighbours < 1 || o.neighbours > 8) throw UsageError("temporal matting: neighbours must be in [1, 8]");
  if (o.search_radius < 1 || o.search_radius > 16)
    throw UsageError("temporal matting: search_radius must be in [1, 16]");
  if (o.margin < 0 || o.margin > 32) throw UsageError("temporal matting: margin must be in [0, 32]");
  if (o.max_margin < o.margin || o.max_margin > 64)
    throw UsageError(std::string("temporal matting") + ": max_margin must be in [margin, 64]");
  if (o.max_iter < 1 || o.max_iter > 100000) throw UsageError("temporal matting: max_iter must be in [1, 100000]");
  if (!(o.tol > 0)) throw UsageError("temporal matting: tol must be positive");
  if (o.passes < 1 || o.passes > 2) throw UsageError("temporal matting: passes must be 1 or 2");
  if (o.band_union < kBandUnionOff || o.band_union > kBandUnionAll)
    throw UsageError("temporal matting: band_union must be 0, 1 or 2");
  if (o.denoise_frames < 0 || o.denoise_frames > 255)
    throw UsageError("temporal matting: denoise_frames must be in [0, 255]");
  if (o.denoise_levels < 1 || o.denoise_levels > 255)
    throw UsageError("temporal matting: denoise_levels must be in [1, 255]");
  if (o.alpha_frames < 0 || o.alpha_frames > 255)
    throw UsageError("temporal matting: alpha_frames must be in [0, 255]");
  if (!(o.plate_weight >= 0 && o.plate_weight <= 1))
    throw UsageError("temporal matting: plate_weight must be in [0, 1]");
  if (o.partition.base_width < 1 || o.partition.base_height < 1 || o.partition.max_unknowns < 1)
    throw UsageError("temporal matting: block sizes and max_unknowns must be positive");
}

TemporalMattingOptions parse_temporal_options(const std::string& spec) {
  TemporalMattingOptions o;
  for_each_method_option(spec, "temporal", [&](const MethodOption& m) {
    const std::string& k = m.key;
    const auto val = [&] { return m.number(); };
    if (k == "previous_alpha_weight") o.previous_alpha_weight = val();
    else if (k == "tol") o.tol = val();
    else if (k == "max_iter") o.max_iter = m.whole();
    else if (k == "margin") o.margin = m.whole();
    else if (k == "max_margin") o.max_margin = m.whole();
    else if (k == "search_radius") o.search_radius = m.whole();
    else if (k == "sigma") o.sigma = val();
    else if (k == "neighbours") o.neighbours = m.whole();
    else if (k == "knn_epsilon") o.knn_epsilon = val();
    else if (k == "knn_weight") o.knn_weight = val();
    else if (k == "warm_start") o.warm_start = val() != 0;
    else if (k == "feature_blur") o.feature_blur = val() != 0;
    else if (k == "band_union") o.band_union = m.whole();
    else if (k == "passes") o.passes = m.whole();
    else if (k == "denoise_frames") o.denoise_frames = m.whole();
    else if (k == "denoise_levels") o.denoise_levels = m.whole();
    else if (k == "alpha_frames") o.alpha_frames = m.whole();
    else if (k == "plate_weight") o.plate_weight = val();
    else if (k == "solver" && (m.text == "global" || m.text == "blocks"))
      o.partition = m.text == "global" ? global_partition() : PartitionOptions{};
    else if (k == "solver")
      throw UsageError("matting method '" + spec + "': solver must be global or blocks, got '" + m.text + "'");
    else if (k == "block_width") o.partition.base_width = m.whole();
    else if (k == "block_height") o.partition.base_height = m.whole();
    else if (k == "max_unknowns") o.partition.max_unknowns = m.whole();
    else
      throw UsageError("matting method '" + spec + "': unknown option '" + k +
                       "' (previous_alpha_weight, tol, max_iter, margin, max_margin, search_radius, sigma, "
                       "neighbours, knn_epsilon, knn_weight, warm_start, feature_blur, band_union, passes, "
                       "denoise_frames, denoise_levels, alpha_frames, plate_weight, solver, block_width, block_height, max_unknowns)");
  });
  validate(o);
  return o;
}

PlanOptions plan_options(const TemporalMattingOptions& opt, Device device) {
  PlanOptions po;
  po.margin = opt.margin;
  po.max_margin = opt.max_margin;
  po.spatial_windows = opt.spatial_windows;
  po.knn_windows = true;
  po.host_windows = device == Device::CPU;  // CUDA builds the windows on the device
  return po;
}

TemporalMatting::TemporalMatting(const TemporalMattingOptions& opt)
    : opt_(opt), solver_(std::make_unique<BlockMattingSolver>()),
      denoiser_(opt.denoise_frames, opt.denoise_levels), still_alpha_(opt.alpha_frames, opt.denoise_levels) {
  validate(opt_);
}

Image<Rgb8> TemporalMatting::input_colour(const Image<Rgb8>& color, Device device) {
  return opt_.denoise_frames > 0 ? denoiser_.apply(color, device) : color.to(device);
}

void TemporalMatting::reset() {
  const CudaCgLaunch launch = solver_->cuda_launch();
  solver_ = std::make_unique<BlockMattingSolver>();
  solver_->set_cuda_launch(launch);
  plan_ = {};
  last_alpha_ = {};
  denoiser_.reset();
  still_alpha_.reset();
}

Image<float> TemporalMatting::process(const MatteFrame& prev_in, const MatteFrame& cur,
                                      const MatteFrame& next_in, Device device) {
  if (!cur.color || !cur.trimap) throw std::invalid_argument("temporal matting: current frame missing");
  require_device(device);
  const MatteFrame prev = prev_in.color && prev_in.trimap ? prev_in : cur;
  const MatteFrame next = next_in.color && next_in.trimap ? next_in : cur;
  const MatteFrame fr[3] = {prev, cur, next};
  const int W = cur.color->width(), H = cur.color->height();
  for (const MatteFrame& f : fr)
    if (f.color->width() != W || f.color->height() != H || f.trimap->width() != W ||
        f.trimap->height() != H)
      throw std::invalid_argument("temporal matting: frames and trimaps must all be " +
                                  std::to_string(W) + "x" + std::to_string(H));
  const auto t_plan = std::chrono::steady_clock::now();
  // The trimaps on `device`, widened by band_union (the neighbours' unknowns added to the
  // current frame's, or every frame's, band) there.
  Image<std::uint8_t> tri_d[3], tri_union[3];
  ImageView<const std::uint8_t> tri[3];
  for (int t = 0; t < 3; ++t) {
    if (fr[t].trimap->device() != device) tri_d[t] = fr[t].trimap->to(device);
    tri[t] = fr[t].trimap->device() == device ? fr[t].trimap->cview() : tri_d[t].cview();
  }
  if (opt_.band_union != kBandUnionOff && (prev_in.trimap || next_in.trimap)) {
    for (int t = 0; t < 3; ++t) {
      if (t != 1 && opt_.band_union != kBandUnionAll) continue;
      ImageView<const std::uint8_t> others[2];
      int n = 0;
      for (int s = 0; s < 3; ++s)
        if (s != t) others[n++] = tri[s];
      tri_union[t] = Image<std::uint8_t>(W, H, device);
      band_union(tri[t], others, n, tri_union[t].view(), device);
    }
    for (int t = 0; t < 3; ++t)
      if (!tri_union[t].empty()) tri[t] = tri_union[t].cview();
  }
  // The partition and the blocks are made on the host. The CPU builds the windows there too,
  // from all three trimaps; CUDA builds them on the device, so the host needs only the current
  // frame's trimap (one download per frame; build_block_plan without host windows reads no other).
  ImageView<const std::uint8_t> tv[3] = {tri[0], tri[1], tri[2]};
  if (device != Device::CPU) {
    auto* host = static_cast<std::uint8_t*>(trimap_host_.reserve(std::size_t(W) * H));  // page-locked
    device_memcpy_2d(host, std::size_t(W), Device::CPU, tri[1].data, tri[1].stride, device, std::size_t(W),
                     std::size_t(H));
    tv[0] = tv[1] = tv[2] = ImageView<const std::uint8_t>{host, W, H, W};
  }
  const auto rects = partition_trimap(tv[1], opt_.partition);
  plan_ = build_block_plan(rects, tv, 3, plan_options(opt_, device));
  plan_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_plan).count();

  Image<Rgb8> col_d[3];
  Frames f{};
  f.count = 3;
  f.current = 1;
  for (int t = 0; t < 3; ++t) {
    if (fr[t].color->device() != device) col_d[t] = fr[t].color->to(device);
    f.color[t] = fr[t].color->device() == device ? fr[t].color->cview() : col_d[t].cview();
    f.trimap[t] = tri[t];
  }
  Image<Rgb8> feat[3];
  if (opt_.feature_blur)
    for (int t = 0; t < 3; ++t) {
      feat[t] = Image<Rgb8>(W, H, device);
      feature_blur(f.color[t], feat[t].view(), device);
      f.feature[t] = feat[t].cview();
    }
  // The previous call's alpha is the previous frame's when the caller passes one (sequence order).
  const bool use_prior = (opt_.previous_alpha_weight > 0 || opt_.warm_start) && prev_in.color &&
                         last_alpha_.width() == W && last_alpha_.height() == H &&
                         last_alpha_.device() == device;
  if (use_prior) f.prior = last_alpha_.cview();
  Image<std::uint8_t> plate_d;
  if (opt_.plate_weight > 0 && cur.plate && !cur.plate->empty()) {
    if (cur.plate->width() != W || cur.plate->height() != H)
      throw std::invalid_argument("temporal matting: the plate likeness must be " + std::to_string(W) + "x" +
                                  std::to_string(H));
    if (cur.plate->device() != device) plate_d = cur.plate->to(device);
    f.plate = cur.plate->device() == device ? cur.plate->cview() : plate_d.cview();
  }
  SolveParams sp;
  sp.prior_weight = opt_.previous_alpha_weight;
  sp.plate_weight = opt_.plate_weight;
  sp.eps = opt_.epsilon;
  sp.lambda = opt_.lambda;
  sp.eps_knn = opt_.knn_epsilon;
  sp.knn_weight = opt_.knn_weight;
  sp.knn_weighting = opt_.knn_weighting;
  sp.knn = opt_.neighbours;
  sp.search_radius = opt_.search_radius;
  sp.max_iter = opt_.max_iter;
  sp.tol = opt_.tol;
  sp.passes = opt_.passes;
  fill_mk_table(sp, opt_.sigma);
  // Known pixels (and pixels of no block) from the current frame's own trimap.
  Image<float> alpha(W, H, device);
  trimap_alpha(cur.trimap->device() == device ? cur.trimap->cview() : tri_d[1].cview(), alpha.view(), device);
  solver_->solve(plan_, f, sp, alpha.view(), device);
  synchronize(device);
  if (opt_.previous_alpha_weight > 0 || opt_.warm_start) last_alpha_ = alpha.clone();  // the solve's own
  if (opt_.alpha_frames > 0) {
    if (!prev_in.color) still_alpha_.reset();  // a new sequence
    const Image<Rgb8>& colour = cur.color->device() == device ? *cur.color : col_d[1];
    still_alpha_.apply(colour, cur.trimap->device() == device ? cur.trimap->cview() : tri_d[1].cview(), alpha,
                       device);
    synchronize(device);
  }
  return alpha;
}

}  // namespace t3d
