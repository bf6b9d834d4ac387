#include "matting/closed_form.h"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "kernels/matting/block_matting.h"
#include "kernels/matting/matting_impl.h"
#include "matting/method_spec.h"

namespace t3d {

using namespace kernels::matting;

void validate(const ClosedFormOptions& o) {
  if (!(o.epsilon >= 0 && o.epsilon <= 1)) throw UsageError("closed-form: epsilon must be in [0, 1]");
  if (!(o.lambda > 0 && o.lambda <= 1e6)) throw UsageError("closed-form: lambda must be in (0, 1e6]");
  if (o.margin < 0 || o.margin > 32) throw UsageError("closed-form: margin must be in [0, 32]");
  if (o.max_margin < o.margin || o.max_margin > 64)
    throw UsageError(std::string("closed-form") + ": max_margin must be in [margin, 64]");
  if (o.max_iter < 1 || o.max_iter > 100000) throw UsageError("closed-form: max_iter must be in [1, 100000]");
  if (!(o.tol_global > 0 && o.tol_global < 1)) throw UsageError("closed-form: tol_global must be in (0, 1)");
  if (o.max_iter_global < 1 || o.max_iter_global > 100000)
    throw UsageError("closed-form: max_iter_global must be in [1, 100000]");
  if (!(o.tol > 0)) throw UsageError("closed-form: tol must be positive");
  if (o.passes < 1 || o.passes > 2) throw UsageError("closed-form: passes must be 1 or 2");
  if (o.partition.base_width < 1 || o.partition.base_height < 1 || o.partition.max_unknowns < 1)
    throw UsageError("closed-form: block sizes and max_unknowns must be positive");
}

ClosedFormOptions parse_closed_form_options(const std::string& spec) {
  ClosedFormOptions o;
  o.solver = ClosedFormSolver::Blocks;
  for_each_method_option(spec, "closed-form", [&](const MethodOption& m) {
    if (m.key == "solver" && m.text == "global") o.solver = ClosedFormSolver::Global;
    else if (m.key == "solver" && m.text == "global-cg") o.solver = ClosedFormSolver::GlobalCg;
    else if (m.key == "solver" && m.text == "blocks") o.solver = ClosedFormSolver::Blocks;
    else if (m.key == "solver")
      throw UsageError("matting method '" + spec + "': solver must be global, global-cg or blocks, got '" +
                       m.text + "'");
    else if (m.key == "margin") o.margin = m.whole();
    else if (m.key == "max_margin") o.max_margin = m.whole();
    else if (m.key == "tol") o.tol = m.number();
    else if (m.key == "max_iter") o.max_iter = m.whole();
    else if (m.key == "tol_global") o.tol_global = m.number();
    else if (m.key == "max_iter_global") o.max_iter_global = m.whole();
    else if (m.key == "passes") o.passes = m.whole();
    else
      throw UsageError("matting method '" + spec + "': unknown option '" + m.key +
                       "' (solver, margin, max_margin, tol, max_iter, tol_global, max_iter_global, passes)");
  });
  validate(o);
  return o;
}

namespace {

Image<float> global_solve(const Image<Rgb8>& img, const Image<std::uint8_t>& tri,
                          const ClosedFormOptions& o) {
  const int W = img.width(), H = img.height();
  const std::size_t N = img.size();
  // Windows touching an unknown; variables = their pixels.
  std::vector<int> var(N, -1);
  std::vector<int> centres;
  for (int cy = 1; cy + 1 < H; ++cy)
    for (int cx = 1; cx + 1 < W; ++cx) {
      bool touches = false;
      for (int dy = -1; dy <= 1 && !touches; ++dy)
        for (int dx = -1; dx <= 1; ++dx) touches |= is_unknown(tri(cx + dx, cy + dy));
      if (touches) centres.push_back(cy * W + cx);
    }
  int nv = 0;
  for (int c : centres)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int p = c + dy * W + dx;
        if (var[p] < 0) var[p] = nv++;
      }
  Image<float> alpha(W, H, Device::CPU);
  for (std::size_t i = 0; i < N; ++i) alpha.data()[i] = tri.data()[i] == 255 ? 1.f : 0.f;
  // Unknowns on the 1-px image border are in no full window: they take the nearest window
  // pixel's value below (rare; trimaps rarely leave the border unknown).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(centres.size() * 81 + nv);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nv);
  for (int c : centres) {
    const int cx = c % W, cy = c / W;
    float col[kWin][3];
    int id[kWin], n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx, ++n) {
        const Rgb8 px = img(cx + dx, cy + dy);
        col[n][0] = to_unit(px.r);
        col[n][1] = to_unit(px.g);
        col[n][2] = to_unit(px.b);
        id[n] = var[c + dy * W + dx];
      }
    double coef[kWinCoef];
    window_laplacian(col, kWin, o.epsilon, coef);
    for (int i = 0; i < kWin; ++i)
      for (int j = 0; j < kWin; ++j) trip.emplace_back(id[i], id[j], coef[tri_index(i, j)]);
  }
  for (std::size_t p = 0; p < N; ++p)
    if (var[p] >= 0 && !is_unknown(tri.data()[p])) {
      trip.emplace_back(var[p], var[p], o.lambda);
      b[var[p]] = tri.data()[p] == 255 ? o.lambda : 0.0;
    }
  if (nv > 0) {
    Eigen::SparseMatrix<double> A(nv, nv);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
    if (ldlt.info() != Eigen::Success)
      throw std::runtime_error("closed-form: factorisation failed (does the trimap have known pixels?)");
    const Eigen::VectorXd x = ldlt.solve(b);
    for (std::size_t p = 0; p < N; ++p)
      if (var[p] >= 0 && is_unknown(tri.data()[p]))
        alpha.data()[p] = float(std::min(1.0, std::max(0.0, x[var[p]])));
  }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (is_unknown(tri(x, y)) && var[std::size_t(y) * W + x] < 0) {
        const int nx = std::min(std::max(x, 1), W - 2), ny = std::min(std::max(y, 1), H - 2);
        alpha(x, y) = (W >= 3 && H >= 3) ? alpha(nx, ny) : 0.5f;
      }
  return alpha;
}

}  // namespace

Image<float> closed_form_matte(const Image<Rgb8>& img, const Image<std::uint8_t>& trimap,
                               const ClosedFormOptions& o, Device device) {
  validate(o);
  if (img.width() != trimap.width() || img.height() != trimap.height())
    throw std::invalid_argument("closed-form: image " + std::to_string(img.width()) + "x" +
                                std::to_string(img.height()) + " and trimap " +
                                std::to_string(trimap.width()) + "x" +
                                std::to_string(trimap.height()) + " differ in size");
  require_device(device);
  const Image<std::uint8_t> tri_host = trimap.to(Device::CPU);
  if (o.solver == ClosedFormSolver::Global) {
    if (device != Device::CPU)
      throw UsageError("closed-form: the global solver runs on the CPU only; on CUDA use solver=global-cg "
                       "(the same system by CG) or blocks");
    return global_solve(img.device() == Device::CPU ? img.clone() : img.to(Device::CPU), tri_host, o);
  }
  const bool whole = o.solver == ClosedFormSolver::GlobalCg;
  const auto rects = partition_trimap(tri_host.view(), whole ? global_partition() : o.partition);
  const ImageView<const std::uint8_t> tv = tri_host.view();
  PlanOptions po;
  po.margin = o.margin;
  po.max_margin = o.max_margin;
  po.spatial_windows = true;
  po.knn_windows = false;
  po.host_windows = device == Device::CPU;  // CUDA builds the windows on the device
  const BlockPlan plan = build_block_plan(rects, &tv, 1, po);
  const Image<Rgb8> img_d = img.device() == device ? Image<Rgb8>() : img.to(device);
  const Image<std::uint8_t> tri_d = trimap.device() == device ? Image<std::uint8_t>() : trimap.to(device);
  const Image<Rgb8>& ci = img.device() == device ? img : img_d;
  const Image<std::uint8_t>& ti = trimap.device() == device ? trimap : tri_d;
  Frames f{};
  f.color[0] = ci.view();
  f.trimap[0] = ti.view();
  f.count = 1;
  f.current = 0;
  SolveParams sp;
  sp.eps = o.epsilon;
  sp.lambda = o.lambda;
  sp.max_iter = whole ? o.max_iter_global : o.max_iter;
  sp.tol = whole ? o.tol_global : o.tol;
  sp.passes = whole ? 1 : o.passes;  // one block: no context ring for a second pass to hold
  fill_mk_table(sp, std::sqrt(2.0));
  // Known pixels (and pixels of no block) from the trimap, then every block's unknowns.
  Image<float> alpha(img.width(), img.height(), device);
  trimap_alpha(ti.cview(), alpha.view(), device);
  BlockMattingSolver solver;
  solver.solve(plan, f, sp, alpha.view(), device);
  synchronize(device);
  return alpha;
}

}  // namespace t3d
