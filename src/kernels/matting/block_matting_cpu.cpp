// CPU backend of the block solver: windows assembled in parallel, then one Jacobi-PCG per block
// (blocks spread over OpenMP threads), the same algorithm, order of window application and
// stopping rule as block_matting_cuda.cu; the image system (one block) is assembled and solved
// row-parallel instead (image_cg_cpu.h).
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/parallel_for_cpu.h"
#include "kernels/matting/block_matting.h"
#include "kernels/matting/block_cg_impl.h"
#include "kernels/matting/image_cg_cpu.h"
#include "kernels/matting/solve_workspace_cpu.h"

namespace t3d::cpu {

using namespace kernels::matting;

void feature_blur(ImageView<const Rgb8> in, ImageView<Rgb8> out) {
  parallel_for_2d_cpu(out.width, out.height, FeatureBlur{in, out});
}

void band_union(const BandUnion& k) { parallel_for_2d_cpu(k.out.width, k.out.height, k); }

void colour_denoise(const ColourDenoise& k) { parallel_for_2d_cpu(k.out.width, k.out.height, k); }

void still_alpha_mean(const StillAlphaMean& k) { parallel_for_2d_cpu(k.alpha.width, k.alpha.height, k); }

void trimap_alpha(ImageView<const std::uint8_t> trimap, ImageView<float> alpha) {
  parallel_for_2d_cpu(alpha.width, alpha.height, TrimapAlpha{trimap, alpha});
}

namespace {

// T3D_MATTING_DUMP=FILE (diagnostic): the system of the costliest block solved so far in this
// process (windows x CG iterations) is written to FILE, so that preconditioners can be studied
// offline (scripts/cg_study.py reads it). Text: a header "n ew eh frames iterations
// windows block", one line "d i D_ii b_i x0_i x_i" per variable (constraint weight incl. the prior,
// right-hand side, warm start, solution), and one line "a row col value" per nonzero of each
// window's matrix (duplicates add). Variables are block-local: frame-major, then rows of ew.
struct BlockDump {
  const BlockDesc& blk;
  int block;
  int n, frames, iterations;
  const double *d, *b, *x0, *x;  // block-local
  const int* idx;                // the block's first window's indices
  const double* coef;
  const int* cslot;              // from the block's first window on
  std::size_t stride;
  const char* dense;             // from the block's first window on
};

void dump_block_system(const char* path, const BlockDump& s, int num_vars) {
  std::FILE* fo = std::fopen(path, "w");
  if (!fo) {
    std::fprintf(stderr, "T3D_MATTING_DUMP: cannot write %s\n", path);
    return;
  }
  std::fprintf(fo, "%d %d %d %d %d %d %d\n", s.n, s.blk.ew, s.blk.eh, s.frames, s.iterations, s.blk.win_count,
               s.block);
  for (int i = 0; i < s.n; ++i)
    std::fprintf(fo, "d %d %.17g %.17g %.17g %.17g\n", i, s.d[i], s.b[i], s.x0[i], s.x[i]);
  std::vector<double> e(num_vars, 0.0);  // unit vector, by global variable index
  const int o = s.blk.var_offset;
  for (int w = 0; w < s.blk.win_count; ++w) {
    const int* id = s.idx + std::size_t(w) * kWin;
    for (int j = 0; j < kWin; ++j) {
      if (id[j] < 0) continue;
      e[id[j]] = 1.0;
      apply_window_record(id, s.coef + s.cslot[w] * s.stride, s.dense[w], e.data(), [&](int v, double val) {
        if (val != 0) std::fprintf(fo, "a %d %d %.17g\n", v - o, id[j] - o, val);
      });
      e[id[j]] = 0.0;
    }
  }
  std::fclose(fo);
}

// Jacobi-PCG of one block (variables o .. o + n), matrix-free: each iteration applies the
// block's windows in order (the order of block_matting_cuda.cu's cg_block).
CgState block_cg(const BlockDesc& blk, int n, int o, const std::vector<int>& idx, const std::vector<double>& coef,
                 const std::vector<int>& cslot, std::size_t stride, const std::vector<char>& dense,
                 const std::vector<double>& d, const std::vector<double>& b, std::vector<double>& x,
                 std::vector<double>& r, std::vector<double>& z, std::vector<double>& p, std::vector<double>& ap,
                 std::vector<double>& dinv, const SolveParams& params) {
  const int w0 = blk.win_offset, w1 = blk.win_offset + blk.win_count;
  // Jacobi preconditioner: D + diag(L).
  for (int i = o; i < o + n; ++i) dinv[i] = d[i];
  for (int w = w0; w < w1; ++w)
    for (int i = 0; i < kWin; ++i) {
      const int v = idx[std::size_t(w) * kWin + i];
      if (v >= 0) dinv[v] += window_diagonal(&coef[cslot[w] * stride], dense[w], i);
    }
  for (int i = o; i < o + n; ++i) dinv[i] = dinv[i] > 0 ? 1.0 / dinv[i] : 0.0;
  auto matvec = [&](const double* in, double* out) {
    for (int i = o; i < o + n; ++i) out[i] = d[i] * in[i];
    for (int w = w0; w < w1; ++w)
      apply_window_record(&idx[std::size_t(w) * kWin], &coef[cslot[w] * stride], dense[w], in,
                          [&](int v, double val) { out[v] += val; });
  };
  auto dot = [&](const double* a, const double* c) {
    double s = 0;
    for (int i = o; i < o + n; ++i) s += a[i] * c[i];
    return s;
  };
  CgState st;
  matvec(x.data(), ap.data());
  for (int i = o; i < o + n; ++i) {
    r[i] = b[i] - ap[i];
    z[i] = dinv[i] * r[i];
    p[i] = z[i];
  }
  st.init(dot(b.data(), b.data()), dot(r.data(), z.data()), dot(r.data(), r.data()), params);
  while (st.running(params)) {
    matvec(p.data(), ap.data());
    const double a = st.step_length(dot(p.data(), ap.data()));
    if (a == 0) break;
    for (int i = o; i < o + n; ++i) {
      x[i] += a * p[i];
      r[i] -= a * ap[i];
      z[i] = dinv[i] * r[i];
    }
    const double beta = st.next(dot(r.data(), z.data()), dot(r.data(), r.data()));
    for (int i = o; i < o + n; ++i) p[i] = z[i] + beta * p[i];
  }
  return st;
}

}  // namespace

void solve_blocks(const BlockPlan& plan, const Frames& frames, const SolveParams& params,
                  ImageView<float> alpha, std::vector<double>& x, BlockSolveStats& stats) {
  SolveWorkspace ws;
  solve_blocks(plan, frames, params, alpha, x, stats, ws);
}

void solve_blocks(const BlockPlan& plan, const Frames& frames, const SolveParams& params,
                  ImageView<float> alpha, std::vector<double>& x, BlockSolveStats& stats, SolveWorkspace& ws) {
  const auto t_start = std::chrono::steady_clock::now();
  const int nw = int(plan.windows.size());
  // (Every element is written below before it is read; resize only keeps the capacity.)
  std::vector<int>& idx = ws.idx;
  idx.resize(std::size_t(nw) * kWin);
  std::vector<double>& prior = ws.prior;
  prior.resize(std::size_t(nw) * 2);
  // KNN neighbours once per (frame, pixel), searched over the image: the blocks' extended
  // rectangles overlap (every pixel lies in ~3 of them), and build_window falls back to the
  // in-block search wherever a block's rectangle cuts the search window and the neighbours, so the windows are
  // exactly those of the per-block search (and of the CUDA backend, which searches per window).
  const int W = alpha.width, H = alpha.height;
  const std::size_t plane = std::size_t(W) * H;
  std::vector<int>& slot = ws.slot;
  slot.assign(plane * frames.count, -1);
  std::vector<int>& knn_pixels = ws.knn_pixels;  // t * plane + y * W + x
  knn_pixels.clear();
  for (const WindowDesc& wd : plan.windows)
    if (wd.kind == kKnn) {
      int& s = slot[wd.t * plane + std::size_t(wd.y) * W + wd.x];
      if (s < 0) {
        s = int(knn_pixels.size());
        knn_pixels.push_back(int(wd.t * plane + std::size_t(wd.y) * W + wd.x));
      }
    }
  std::vector<KnnHits>& hits = ws.hits;
  hits.resize(knn_pixels.size());
  const int nk = int(knn_pixels.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (int i = 0; i < nk; ++i) {
    const int t = int(knn_pixels[i] / plane);
    const int r = int(knn_pixels[i] % plane), y = r / W, x = r % W;
    int x0, x1, y0, y1;
    knn_rect(params, nullptr, W, H, x, y, x0, x1, y0, y1);
    knn_search(frames, params, t, x, y, x0, x1, y0, y1, hits[i]);
  }
  // Coefficients once per distinct window: a 3x3 window of frame t at (x, y), or a KNN window
  // with the image-wide neighbours, is the same in every block whose rectangle holds it; only
  // its variable indices differ. (A KNN window whose block cuts its search and its neighbours
  // keeps its own coefficients.)
  std::vector<int>& cslot = ws.cslot;
  std::vector<int>& rep = ws.rep;
  cslot.resize(nw);
  rep.clear();
  {
    std::vector<int>& sp_slot = ws.sp_slot;
    std::vector<int>& kn_slot = ws.kn_slot;
    sp_slot.assign(plane * frames.count, -1);
    kn_slot.assign(plane * frames.count, -1);
    for (int w = 0; w < nw; ++w) {
      const WindowDesc& wd = plan.windows[w];
      const std::size_t key = wd.t * plane + std::size_t(wd.y) * W + wd.x;
      int* s = nullptr;
      if (wd.kind == kSpatial) {
        s = &sp_slot[key];
      } else {
        int x0, x1, y0, y1;
        knn_rect(params, &plan.blocks[wd.block], W, H, wd.x, wd.y, x0, x1, y0, y1);
        if (knn_cache_valid(hits[slot[key]], x0, x1, y0, y1)) s = &kn_slot[key];
      }
      if (s && *s >= 0) {
        cslot[w] = *s;
        continue;
      }
      cslot[w] = int(rep.size());
      if (s) *s = cslot[w];
      rep.push_back(w);
    }
  }
  const std::size_t stride = std::size_t(window_record_size(params));
  std::vector<double>& coef = ws.coef;
  coef.resize(rep.size() * stride);
  auto cached_of = [&](const WindowDesc& wd) -> const KnnHits* {
    return wd.kind == kKnn ? &hits[slot[wd.t * plane + std::size_t(wd.y) * W + wd.x]] : nullptr;
  };
  const int ns = int(rep.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (int s = 0; s < ns; ++s) {
    const int w = rep[s];
    const WindowDesc& wd = plan.windows[w];
    build_window(wd, plan.blocks[wd.block], frames, params, &idx[std::size_t(w) * kWin],
                 &coef[std::size_t(s) * stride], &prior[std::size_t(w) * 2], cached_of(wd));
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (int w = 0; w < nw; ++w) {
    if (rep[cslot[w]] == w) continue;
    const WindowDesc& wd = plan.windows[w];
    build_window(wd, plan.blocks[wd.block], frames, params, &idx[std::size_t(w) * kWin], nullptr,
                 &prior[std::size_t(w) * 2], cached_of(wd));
  }
  std::vector<char>& dense = ws.dense;
  dense.resize(nw);
  for (int w = 0; w < nw; ++w) dense[w] = window_is_dense(plan.windows[w].kind, params);
  const auto t_windows = std::chrono::steady_clock::now();
  // The image system (the global solve) is one block: its CG runs row-parallel on the assembled
  // matrix (image_cg_cpu.h), with its own vectors; any other plan spreads its blocks over the
  // threads, one matrix-free CG each (cache-resident blocks).
  const bool image = is_image_system(plan, W, H);
  x.assign(plan.num_vars, 0.0);
  const std::size_t cg_vars = image ? 0 : std::size_t(plan.num_vars);
  // d, b: written for every variable of a block by variable_constraint; r .. dinv by block_cg.
  for (std::vector<double>* v : {&ws.d, &ws.b}) v->resize(plan.num_vars);
  for (std::vector<double>* v : {&ws.r, &ws.z, &ws.p, &ws.ap, &ws.dinv}) v->resize(cg_vars);
  std::vector<double>&d = ws.d, &b = ws.b, &r = ws.r, &z = ws.z, &p = ws.p, &ap = ws.ap, &dinv = ws.dinv;
  const int nb = int(plan.blocks.size());
  int max_it = 0;
  double max_res = 0;
  // T3D_MATTING_PROFILE=1: phase times and system sizes per frame on stderr; 2: also each block's
  // windows and CG iterations (its cost; src/matting/NOTES-matting.md, "where the work is").
  const char* profile_env = std::getenv("T3D_MATTING_PROFILE");
  const int profile = profile_env ? std::atoi(profile_env) : 0;
  std::vector<int> block_iter(profile >= 2 ? nb : 0);
  const char* dump_path = std::getenv("T3D_MATTING_DUMP");
  static double dumped_cost = 0;  // (the process's costliest block so far)
#pragma omp parallel for schedule(dynamic, 1) reduction(max : max_it, max_res) if (!image)
  for (int bi = 0; bi < nb; ++bi) {
    const BlockDesc& blk = plan.blocks[bi];
    const int n = frames.count * blk.ew * blk.eh;
    const int o = blk.var_offset;
    // The image system: the CG runs over the variables some window touches (ascending), every
    // other one is its trimap constraint alone, d x = b, solved here; as the CUDA backend does
    // (block_matting_cuda.cu, cg_block's kActive).
    // (The image system is the only block: its lists live in the workspace.)
    std::vector<int> act_local;
    std::vector<char> on_local;
    std::vector<int>& act = image ? ws.act : act_local;
    std::vector<char>& on = image ? ws.on : on_local;  // is_active of the CUDA backend
    act.clear();
    on.assign(image ? n : 0, 0);
    if (image) {
      for (int w = blk.win_offset; w < blk.win_offset + blk.win_count; ++w)
        for (int i = 0; i < kWin; ++i)
          if (idx[std::size_t(w) * kWin + i] >= 0) on[idx[std::size_t(w) * kWin + i] - o] = 1;
      for (int i = 0; i < n; ++i)
        if (on[i]) act.push_back(o + i);
    }
    // (Within the image system's single block these loops run over the threads; inside the
    // block loop's threads they run serially.)
#pragma omp parallel for schedule(static) if (image)
    for (int i = 0; i < n; ++i) {
      variable_constraint(blk, frames, params, i, &d[o + i], &b[o + i], &x[o + i]);
      if (image && !on[i] && d[o + i] > 0) x[o + i] = b[o + i] / d[o + i];
    }
    for (int w = blk.win_offset; w < blk.win_offset + blk.win_count; ++w) {
      const double pw = prior[std::size_t(w) * 2];
      if (pw == 0) continue;
      const int v = idx[std::size_t(w) * kWin];
      d[v] += pw;
      b[v] += prior[std::size_t(w) * 2 + 1];
    }
    std::vector<double> x_start;  // the warm start (T3D_MATTING_DUMP)
    if (dump_path) x_start.assign(x.begin() + o, x.begin() + o + n);
    CgState st;
    if (image) {
      const WindowRecords rw{idx.data(), coef.data(), cslot.data(), stride, dense.data(), blk.win_offset,
                             blk.win_offset + blk.win_count};
      const auto t0 = std::chrono::steady_clock::now();
      ActiveCsr& a = ws.csr;
      assemble_active_csr(rw, act, plan.num_vars, d.data(), ws.image, a);
      const auto t1 = std::chrono::steady_clock::now();
      st = solve_active_csr(a, act, b.data(), x.data(), params, ws.image);
      using ms = std::chrono::duration<double, std::milli>;
      if (profile >= 1)
        std::fprintf(stderr,
                     "matting profile: image system set-up %.3f ms, %zu active variables, %zu nonzeros, "
                     "assembly %.3f ms, CG %.3f ms\n",
                     ms(t0 - t_windows).count(), act.size(), a.col.size(), ms(t1 - t0).count(),
                     ms(std::chrono::steady_clock::now() - t1).count());
    } else {
      st = block_cg(blk, n, o, idx, coef, cslot, stride, dense, d, b, x, r, z, p, ap, dinv, params);
    }
    max_it = std::max(max_it, st.iter);
    if (profile >= 2) block_iter[bi] = st.iter;
    if (dump_path) {
      const double cost = double(blk.win_count) * st.iter;
      const std::size_t w0 = std::size_t(blk.win_offset);
#pragma omp critical(t3d_matting_dump)
      if (cost > dumped_cost) {
        dumped_cost = cost;
        dump_block_system(dump_path,
                          {blk, bi, n, frames.count, st.iter, &d[o], &b[o], x_start.data(), &x[o], &idx[w0 * kWin],
                           coef.data(), &cslot[w0], stride, &dense[w0]},
                          plan.num_vars);
      }
    }
    max_res = std::max(max_res, st.relative_residual());
#pragma omp parallel for schedule(static) if (image)
    for (int k = 0; k < blk.rw * blk.rh; ++k) write_block_pixel(blk, frames, x.data(), alpha, k);
  }
  const auto t_end = std::chrono::steady_clock::now();
  stats.windows_ms = std::chrono::duration<double, std::milli>(t_windows - t_start).count();
  stats.cg_ms = std::chrono::duration<double, std::milli>(t_end - t_windows).count();
  stats.max_iterations = max_it;
  stats.max_rel_residual = max_res;
  if (profile >= 1)
    std::fprintf(stderr, "matting profile: windows %.3f ms, cg %.3f ms, blocks %d, vars %d, windows %d, max iterations %d\n",
                 stats.windows_ms, stats.cg_ms, nb, plan.num_vars, nw, max_it);
  for (int bi = 0; bi < int(block_iter.size()); ++bi) {
    const BlockDesc& b = plan.blocks[bi];
    int unknown = 0;  // of the current frame's context (its share drives the iterations)
    for (int py = b.ey; py < b.ey + b.eh; ++py)
      for (int px = b.ex; px < b.ex + b.ew; ++px) unknown += is_unknown(frames.trimap[frames.current](px, py));
    // Active variables: those some window touches (the others keep x0 = beta with a zero residual).
    std::vector<char> touched(std::size_t(frames.count) * b.ew * b.eh, 0);
    for (int w = b.win_offset; w < b.win_offset + b.win_count; ++w)
      for (int i = 0; i < kWin; ++i)
        if (idx[std::size_t(w) * kWin + i] >= 0) touched[idx[std::size_t(w) * kWin + i] - b.var_offset] = 1;
    const long active = std::count(touched.begin(), touched.end(), char(1));
    std::fprintf(stderr,
                 "matting block %d: rect %dx%d, context %dx%d, windows %d, iterations %d, unknown %.3f, active %.3f\n", bi,
                 b.rw, b.rh, b.ew, b.eh, b.win_count, block_iter[bi], unknown / double(b.ew * b.eh),
                 active / double(touched.size()));
  }
}

}  // namespace t3d::cpu
