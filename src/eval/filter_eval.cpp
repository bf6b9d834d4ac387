#include "eval/filter_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "eval/filter_region.h"
#include "eval/shaded_mesh.h"

namespace t3d::eval {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Orthogonal deviations and local steps gathered over the frames of one method.
struct Samples {
  std::vector<double> dev, step;
};

struct MethodAcc {
  FilterMethod method;
  Samples fit, gt;
  double ms = 0;
  int frames = 0;
  long region_px = 0, region_valid = 0;
  long edge_compared = 0, edge_flying = 0, edge_band = 0;
  double edge_ss = 0;
  long common_compared = 0;
  double common_ss = 0;
  bool edge_applies = false;
  std::string error;  // an internal failure of the method (it is then skipped, and reported)
  json last_fit;
  Image<std::uint16_t> first_depth;  // the first frame's output (figures)
};

json stats_json(const Samples& s, const std::string& prefix, json& into) {
  const DeviationStats st = deviation_stats(s.dev, s.step);
  const bool ok = st.count > 0;
  into[prefix + "rmse_mm"] = ok ? json(st.rmse_mm) : json(nullptr);
  into[prefix + "mae_mm"] = ok ? json(st.mae_mm) : json(nullptr);
  into[prefix + "p95_mm"] = ok ? json(st.p95_mm) : json(nullptr);
  into[prefix + "rmse_steps"] = ok ? json(st.rmse_steps) : json(nullptr);
  into[prefix + "within_half_step"] = ok ? json(st.within_half_step) : json(nullptr);
  return into;
}

Eigen::Vector3d point_at(const Intrinsics& K, int x, int y, double z) {
  return {(x - K.cx) * z / K.fx, (y - K.cy) * z / K.fy, z};
}

// Unit normal of an organized depth map at (x, y) from central differences; zero if unavailable.
template <class DepthAt>
Eigen::Vector3d organized_normal(const Intrinsics& K, int w, int h, int x, int y, DepthAt z) {
  if (x < 1 || y < 1 || x + 1 >= w || y + 1 >= h) return Eigen::Vector3d::Zero();
  const double zl = z(x - 1, y), zr = z(x + 1, y), zu = z(x, y - 1), zd = z(x, y + 1);
  if (zl <= 0 || zr <= 0 || zu <= 0 || zd <= 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d dx = point_at(K, x + 1, y, zr) - point_at(K, x - 1, y, zl);
  const Eigen::Vector3d dy = point_at(K, x, y + 1, zd) - point_at(K, x, y - 1, zu);
  Eigen::Vector3d n = dy.cross(dx);
  if (n.norm() < 1e-15) return Eigen::Vector3d::Zero();
  n.normalize();
  return n.z() > 0 ? -n : n;
}

std::string basename_of(const std::string& path) {
  std::filesystem::path p(path);
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// Surface type and GT object. "auto": a sequence named like a cylinder capture (thesis-cylinder-*,
// cylinder) with a cylinder in gt/meta.json evaluates that cylinder; everything else evaluates a
// plane: the largest GT object that meta.json lists as a plane (walls, floor), or the most frequent
// object id when meta.json lists none. (Scenes such as room or actor-* contain small cylinders,
// table legs and limbs, which are not the surface to judge.)
std::string detect_surface(const io::SequenceReader& seq, const std::string& requested,
                           int& object_id, std::vector<int>& plane_ids) {
  object_id = 0;
  plane_ids.clear();
  const json meta = seq.meta();
  auto id_of = [](const json& o) {
    for (const char* key : {"object_id", "id"})
      if (o.contains(key) && o[key].is_number_integer()) return o[key].get<int>();
    return 0;
  };
  const bool named_cylinder = basename_of(seq.info().path).find("cylinder") != std::string::npos;
  const bool meta_cylinder = meta.is_object() && meta.contains("cylinders") &&
                             meta["cylinders"].is_array() && !meta["cylinders"].empty();
  if (meta.is_object() && meta.contains("planes") && meta["planes"].is_array())
    for (const auto& p : meta["planes"])
      if (id_of(p)) plane_ids.push_back(id_of(p));
  std::string surface = requested;
  if (surface == "auto") surface = named_cylinder ? "cylinder" : "plane";
  if (surface == "cylinder" && meta_cylinder) object_id = id_of(meta["cylinders"][0]);
  return surface;
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p);
  if (!f) throw InputError(p.string(), "cannot open for writing");
  f << text;
  if (!f) throw InputError(p.string(), "write failed");
}

std::string fmt(double v) {
  if (!std::isfinite(v)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

}  // namespace

json evaluate_filters(io::SequenceReader& seq, const MethodFactory& make,
                      const FilterEvalOptions& o, const std::filesystem::path& out_dir) {
  const SequenceInfo& info = seq.info();
  const Intrinsics K = info.intrinsics;
  if (o.methods.empty()) throw UsageError("no filter methods to evaluate");
  if (seq.size() <= 0) throw InputError(info.path, "empty sequence");
  if (o.first_frame < 0 || o.first_frame >= seq.size())
    throw UsageError("first frame " + std::to_string(o.first_frame) + " outside the sequence (" +
                     std::to_string(seq.size()) + " frames)");
  const int last = o.frames > 0 ? std::min(seq.size(), o.first_frame + o.frames) : seq.size();
  auto step_at = [&](double z) {
    return quantization_step_m(z, K.fx, info.baseline_m, info.disparity_subpixel);
  };

  std::vector<MethodAcc> acc;
  for (const auto& name : o.methods) {
    MethodAcc a;
    a.method = make(name, o.device);  // throws UsageError for unknown names
    acc.push_back(std::move(a));
  }
  int object_id = 0;
  std::vector<int> plane_ids;
  const std::string surface = detect_surface(seq, o.surface, object_id, plane_ids);
  if (surface != "plane" && surface != "cylinder")
    throw UsageError("unknown surface '" + surface + "' (auto, plane or cylinder)");

  std::string region_kind;
  long region_pixels = 0;
  int profile_row = o.profile_row;
  cv::Rect zoom;
  Image<float> first_gt_depth;
  Image<std::uint8_t> first_region;
  Image<std::uint16_t> first_raw;
  for (int fi = o.first_frame; fi < last; ++fi) {
    Frame raw = seq.read(fi);
    const auto gt = seq.ground_truth(fi);
    const int w = raw.width(), h = raw.height();
    const bool has_gt_depth = gt && !gt->depth.empty();
    // Region.
    Image<std::uint8_t> region;
    if (!o.roi.empty()) {
      region = roi_mask(o.roi, w, h);
      region_kind = "roi";
    } else if (gt && !gt->object_id.empty()) {
      // Eroded by the edge band: silhouette pixels belong to the edge metric, not the surface's.
      region = object_region(*gt, object_id, surface == "plane" ? plane_ids : std::vector<int>{},
                             o.edge.band_px + 1);
      region_kind = "gt-object";
    } else {
      region = plane_region(raw.depth, raw.depth_scale, K, o.plane_rank, o.plane_inlier_steps);
      region_kind = "plane-" + std::to_string(o.plane_rank);
    }
    long npx = 0;
    double cy = 0, cx = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (region(x, y)) {
          ++npx;
          cx += x;
          cy += y;
        }
    if (npx < 50)
      throw InputError(info.path, "frame " + std::to_string(fi) + ": evaluation region has only " +
                                      std::to_string(npx) + " pixels");
    if (fi == o.first_frame) {
      region_pixels = npx;
      if (profile_row < 0 || profile_row >= h) profile_row = int(std::lround(cy / npx));
      const int zw = std::max(16, w / 4), zh = std::max(12, h / 4);
      zoom = cv::Rect(std::clamp(int(cx / npx) - zw / 2, 0, w - zw),
                      std::clamp(int(cy / npx) - zh / 2, 0, h - zh), zw, zh);
      if (has_gt_depth) first_gt_depth = gt->depth.clone();
      first_region = region.clone();
      first_raw = raw.depth.clone();
    }
    // GT normals (for orthogonal deviations against the exact surface).
    auto gt_z = [&](int x, int y) -> double { return gt->depth(x, y); };

    for (auto& a : acc) {
      if (!a.error.empty()) continue;
      Frame out;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        a.method.process(raw, out);
      } catch (const UsageError&) {
        throw;
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& e) {
        // A broken method must not hide the others' results: record it, report it, go on.
        a.error = e.what();
        continue;
      }
      const auto t1 = std::chrono::steady_clock::now();
      a.ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
      ++a.frames;
      if (out.depth.device() != Device::CPU) out.depth = out.depth.to(Device::CPU);
      if (out.width() != w || out.height() != h)
        throw InputError(info.path, a.method.name + " returned a frame of another size");
      const float sc = out.depth_scale > 0 ? out.depth_scale : raw.depth_scale;
      auto z_of = [&](int x, int y) -> double { return out.depth(x, y) / double(sc); };

      // Region points.
      Points pts, normals;
      std::vector<double> zs;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          if (!region(x, y)) continue;
          ++a.region_px;
          if (!out.depth(x, y)) continue;
          ++a.region_valid;
          const double z = z_of(x, y);
          pts.push_back(point_at(K, x, y, z));
          zs.push_back(z);
          if (surface == "cylinder" && (x % 2 == 0) && (y % 2 == 0)) {
            const Eigen::Vector3d n = organized_normal(K, w, h, x, y, z_of);
            if (n.squaredNorm() > 0) normals.push_back(n);
          }
        }
      // Fit and deviations.
      if (pts.size() >= 50) {
        std::vector<double> zsort = zs;
        std::nth_element(zsort.begin(), zsort.begin() + zsort.size() / 2, zsort.end());
        const double zmed = zsort[zsort.size() / 2];
        if (surface == "plane") {
          PlaneFitOptions po;
          po.inlier_threshold_m = std::max(o.plane_inlier_steps * step_at(zmed), 0.004);
          const PlaneFit fit = fit_plane(pts, po);
          for (std::size_t i = 0; i < pts.size(); ++i) {
            a.fit.dev.push_back(fit.plane.signed_distance(pts[i]));
            a.fit.step.push_back(step_at(zs[i]));
          }
          a.last_fit = {{"normal", {fit.plane.n.x(), fit.plane.n.y(), fit.plane.n.z()}},
                        {"offset_m", fit.plane.d},
                        {"inlier_fraction", double(fit.inliers.size()) / pts.size()}};
        } else {
          CylinderFitOptions co;
          co.huber_m = std::max(2 * step_at(zmed), 0.003);
          const Cylinder c = fit_cylinder(pts, co, initial_cylinder(pts, normals));
          for (std::size_t i = 0; i < pts.size(); ++i) {
            a.fit.dev.push_back(c.signed_distance(pts[i]));
            a.fit.step.push_back(step_at(zs[i]));
          }
          a.last_fit = {{"axis", {c.axis.x(), c.axis.y(), c.axis.z()}},
                        {"point", {c.point.x(), c.point.y(), c.point.z()}},
                        {"radius_m", c.radius}};
        }
      }
      // Against the exact surface: (d - g) * |n_gt . (x', y', 1)| is the orthogonal distance of
      // the measured point to the GT surface's tangent plane at the pixel (exact for planes).
      if (has_gt_depth) {
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            if (!region(x, y) || !out.depth(x, y) || gt->depth(x, y) <= 0) continue;
            const Eigen::Vector3d n = organized_normal(K, w, h, x, y, gt_z);
            if (n.squaredNorm() == 0) continue;
            const Eigen::Vector3d ray((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);
            const double z = z_of(x, y);
            a.gt.dev.push_back((z - gt->depth(x, y)) * std::abs(n.dot(ray)));
            a.gt.step.push_back(step_at(z));
          }
        const EdgeStats es = edge_stats(gt->depth, out.depth, sc, K.fx, o.edge);
        if (es.band_pixels > 0) {
          a.edge_applies = true;
          a.edge_band += es.band_pixels;
          a.edge_compared += es.compared;
          a.edge_flying += es.flying;
          a.edge_ss += es.edge_rmse_mm * es.edge_rmse_mm * es.compared;
          const EdgeStats ec = edge_stats(gt->depth, out.depth, sc, K.fx, o.edge, &raw.depth);
          a.common_compared += ec.compared;
          a.common_ss += ec.edge_rmse_mm * ec.edge_rmse_mm * ec.compared;
        }
      }
      if (fi == o.first_frame) a.first_depth = out.depth.clone();
    }
  }

  // ---- results ---------------------------------------------------------------------------------
  json methods = json::object();
  for (auto& a : acc) {
    json m;
    stats_json(a.fit, "", m);
    m["valid_fraction"] = a.region_px ? json(double(a.region_valid) / a.region_px) : json(nullptr);
    m["edge_rmse_mm"] = a.edge_applies && a.edge_compared
                            ? json(std::sqrt(a.edge_ss / a.edge_compared))
                            : json(nullptr);
    m["ms_per_frame"] = a.frames ? a.ms / a.frames : 0.0;
    // Extras: against the exact ground-truth surface, flying pixels, the last frame's fit.
    if (!a.gt.dev.empty()) {
      stats_json(a.gt, "gt_", m);
    } else {
      for (const char* k : {"gt_rmse_mm", "gt_mae_mm", "gt_p95_mm", "gt_rmse_steps",
                            "gt_within_half_step"})
        m[k] = nullptr;
    }
    // Edge band on the raw input's valid pixels only (same pixels for every method), and the
    // fraction of the band each method leaves with a measurement.
    m["edge_rmse_common_mm"] = a.edge_applies && a.common_compared
                                   ? json(std::sqrt(a.common_ss / a.common_compared))
                                   : json(nullptr);
    m["edge_valid_fraction"] = a.edge_applies && a.edge_band
                                   ? json(double(a.edge_compared) / a.edge_band)
                                   : json(nullptr);
    m["flying_fraction"] = a.edge_applies && a.edge_compared
                               ? json(double(a.edge_flying) / a.edge_compared)
                               : json(nullptr);
    m["points"] = a.fit.dev.size();
    m["fit"] = a.last_fit;
    if (!a.error.empty()) m["error"] = a.error;
    methods[a.method.name] = m;
  }
  json result = {{"task", "filter"},
                 {"sequence", basename_of(info.path)},
                 {"sequence_path", info.path},
                 {"surface", surface},
                 {"frames", last - o.first_frame},
                 {"first_frame", o.first_frame},
                 {"region", {{"kind", region_kind}, {"pixels", region_pixels}}},
                 {"backend", to_string(o.device)},
                 {"width", info.width},
                 {"height", info.height},
                 {"intrinsics", {{"fx", K.fx}, {"fy", K.fy}, {"cx", K.cx}, {"cy", K.cy}}},
                 {"quantization", {{"baseline_m", info.baseline_m},
                                   {"disparity_subpixel", info.disparity_subpixel},
                                   {"step_formula", "z^2 / (subpixel * fx * baseline)"}}},
                 {"methods", methods}};
  if (out_dir.empty()) return result;

  // ---- CSV -------------------------------------------------------------------------------------
  std::vector<std::string> figures;
  // Histograms over a common symmetric range: 1.5 x the 99th percentile of |deviation| of the
  // first method (the raw input when "none" is evaluated first), at least 2 quantization steps.
  auto write_hist = [&](const std::string& file, auto samples_of) {
    const Samples& ref = samples_of(acc[0]);
    if (ref.dev.empty()) return;
    std::vector<double> ad;
    for (double v : ref.dev) ad.push_back(std::abs(v));
    std::sort(ad.begin(), ad.end());
    const double p99 = ad[std::min(ad.size() - 1, std::size_t(0.99 * ad.size()))];
    const double range_mm = std::max(1.0, std::ceil(1.5 * 1000.0 * p99));
    const int bins = 60;
    std::string csv = "bin_lo_mm,bin_hi_mm";
    std::vector<Histogram> hs;
    for (auto& a : acc) {
      csv += "," + a.method.name;
      std::vector<double> mm;
      for (double v : samples_of(a).dev) mm.push_back(1000.0 * v);
      hs.push_back(histogram(mm, -range_mm, range_mm, bins));
    }
    csv += "\n";
    for (int b = 0; b < bins; ++b) {
      const double lo = -range_mm + b * (2 * range_mm / bins);
      csv += fmt(lo) + "," + fmt(lo + 2 * range_mm / bins);
      for (const auto& hh : hs) csv += "," + std::to_string(hh.counts[b]);
      csv += "\n";
    }
    write_text(out_dir / file, csv);
    figures.push_back(file);
  };
  write_hist("hist_fit.csv", [](const MethodAcc& a) -> const Samples& { return a.fit; });
  write_hist("hist_gt.csv", [](const MethodAcc& a) -> const Samples& { return a.gt; });

  // Depth profile along the scanline (first frame), with GT where known.
  {
    std::string csv = "x";
    for (auto& a : acc) csv += "," + a.method.name + "_mm";
    if (!first_gt_depth.empty()) csv += ",gt_mm";
    csv += ",in_region\n";
    const int w = first_raw.width();
    for (int x = 0; x < w; ++x) {
      csv += std::to_string(x);
      for (auto& a : acc) {
        const auto d = a.first_depth.empty() ? 0 : a.first_depth(x, profile_row);
        csv += "," + (d ? fmt(1000.0 * d / info.depth_scale) : std::string());
      }
      if (!first_gt_depth.empty()) {
        const float g = first_gt_depth(x, profile_row);
        csv += "," + (g > 0 ? fmt(1000.0 * g) : std::string());
      }
      csv += std::string(",") + (first_region(x, profile_row) ? "1" : "0") + "\n";
    }
    write_text(out_dir / "profile.csv", csv);
    figures.push_back("profile.csv");
  }
  // Per-method summary rows.
  {
    std::string csv =
        "method,rmse_mm,mae_mm,p95_mm,rmse_steps,within_half_step,valid_fraction,edge_rmse_mm,"
        "gt_rmse_mm,flying_fraction,edge_rmse_common_mm,edge_valid_fraction,ms_per_frame\n";
    auto num = [](const json& v) { return v.is_number() ? fmt(v.get<double>()) : std::string(); };
    for (auto& [name, m] : methods.items())
      csv += name + "," + num(m["rmse_mm"]) + "," + num(m["mae_mm"]) + "," + num(m["p95_mm"]) +
             "," + num(m["rmse_steps"]) + "," + num(m["within_half_step"]) + "," +
             num(m["valid_fraction"]) + "," + num(m["edge_rmse_mm"]) + "," + num(m["gt_rmse_mm"]) +
             "," + num(m["flying_fraction"]) + "," + num(m["edge_rmse_common_mm"]) + "," +
             num(m["edge_valid_fraction"]) + "," + num(m["ms_per_frame"]) + "\n";
    write_text(out_dir / "methods.csv", csv);
    figures.push_back("methods.csv");
  }

  // The evaluated region over the first frame's raw depth (grey levels), tinted green.
  {
    const Image<std::uint16_t>& d0 = first_raw;
    cv::Mat vis(d0.height(), d0.width(), CV_8UC3);
    double zmax = 1;
    for (std::size_t i = 0; i < d0.size(); ++i) zmax = std::max(zmax, double(d0.data()[i]));
    for (int y = 0; y < d0.height(); ++y)
      for (int x = 0; x < d0.width(); ++x) {
        const int g = d0(x, y) ? int(40 + 200 * (1.0 - d0(x, y) / zmax)) : 0;
        cv::Vec3b c(g, g, g);
        if (first_region(x, y)) c = cv::Vec3b(g / 2, std::min(255, g / 2 + 120), g / 2);
        vis.at<cv::Vec3b>(y, x) = c;
      }
    cv::line(vis, {0, profile_row}, {vis.cols - 1, profile_row}, cv::Scalar(0, 0, 255), 1);
    if (!cv::imwrite((out_dir / "region.png").string(), vis))
      throw InputError((out_dir / "region.png").string(), "cannot write PNG");
    figures.push_back("region.png");
  }
  // ---- shaded meshes (Fig. 3.7): full views with the scanline and zoom box, then zoom-ins ----
  if (o.write_meshes) {
    std::vector<cv::Mat> full, zoomed;
    std::vector<std::string> captions;
    for (const auto& want : o.figure_methods)
      for (auto& a : acc) {
        if (a.method.name != want || a.first_depth.empty()) continue;
        MeshRenderOptions mo;
        cv::Mat f = render_shaded_mesh(a.first_depth, info.depth_scale, K, mo);
        cv::line(f, {0, profile_row}, {f.cols - 1, profile_row}, cv::Scalar(0, 0, 255), 1);
        cv::rectangle(f, zoom, cv::Scalar(0, 220, 255), 2);
        full.push_back(f);
        mo.zoom = zoom;
        mo.width = f.cols;
        mo.height = f.rows;
        zoomed.push_back(render_shaded_mesh(a.first_depth, info.depth_scale, K, mo));
        captions.push_back(want == "none" ? "raw" : want);
      }
    if (!full.empty()) {
      cv::Mat top = compose_row(full, captions), bottom = compose_row(zoomed, captions), both;
      cv::vconcat(top, bottom, both);
      if (both.cols > o.mesh_max_width)
        cv::resize(both, both, {}, double(o.mesh_max_width) / both.cols,
                   double(o.mesh_max_width) / both.cols, cv::INTER_AREA);
      if (!cv::imwrite((out_dir / "mesh.png").string(), both, {cv::IMWRITE_PNG_COMPRESSION, 9}))
        throw InputError((out_dir / "mesh.png").string(), "cannot write PNG");
      figures.push_back("mesh.png");
    }
  }
  const std::vector<std::string> skipped = plot_filter_figures(out_dir);
  for (const char* f : {"hist_fit.png", "hist_gt.png", "profile.png"})
    if (std::filesystem::exists(out_dir / f)) figures.push_back(f);
  result["profile_row"] = profile_row;
  result["zoom"] = {zoom.x, zoom.y, zoom.width, zoom.height};
  result["figures"] = figures;
  result["figures_skipped"] = skipped;
  return result;
}

}  // namespace t3d::eval
