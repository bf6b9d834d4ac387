// CSR assembly and row-parallel Jacobi-PCG of the image system (image_cg_cpu.h).
#include "kernels/matting/image_cg_cpu.h"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace t3d::cpu {

using namespace kernels::matting;

namespace {

double record_entry(const double* rec, bool dense, int i, int j) {
  return dense ? rec[tri_index(i, j)] : factor_entry(as_factor(rec), i, j);
}

// Row k's entries: the windows in which row k's variable is the i-th (inc[inc_ptr[k] ..): w * kWin
// + i, ascending w), each adding its row i. Duplicates of a column are summed in window order
// (where: per-thread column -> slot map, all -1 between rows), then the columns are sorted.
void gather_row(const WindowRecords& w, const std::vector<int>& pos, const std::vector<int>& inc_ptr,
                const std::vector<int>& inc, int k, std::vector<int>& where,
                std::vector<std::pair<int, double>>& row) {
  row.clear();
  for (int e = inc_ptr[k]; e < inc_ptr[k + 1]; ++e) {
    const int win = inc[e] / kWin, i = inc[e] % kWin;
    const int* id = w.idx + std::size_t(win) * kWin;
    const double* rec = w.coef + std::size_t(w.cslot[win]) * w.stride;
    const bool dense = w.dense[win] != 0;
    for (int j = 0; j < kWin; ++j) {
      if (id[j] < 0) continue;
      const int c = pos[id[j]];
      const double v = record_entry(rec, dense, i, j);
      if (where[c] < 0) {
        where[c] = int(row.size());
        row.emplace_back(c, v);
      } else {
        row[where[c]].second += v;
      }
    }
  }
  for (const auto& e : row) where[e.first] = -1;
  // Insertion sort: rows hold a few dozen columns.
  for (std::size_t e = 1; e < row.size(); ++e)
    for (std::size_t f = e; f > 0 && row[f - 1].first > row[f].first; --f) std::swap(row[f - 1], row[f]);
}

}  // namespace

void assemble_active_csr(const WindowRecords& w, const std::vector<int>& act, int num_vars, const double* d,
                         ImageCgBuffers& buf, ActiveCsr& a) {
  const int na = int(act.size());
  std::vector<int>& pos = buf.pos;
  pos.assign(std::size_t(num_vars), -1);
  for (int k = 0; k < na; ++k) pos[act[k]] = k;
  // Incidence of rows and windows, in window order.
  std::vector<int>& inc_ptr = buf.inc_ptr;
  inc_ptr.assign(std::size_t(na) + 1, 0);
  for (int win = w.w0; win < w.w1; ++win)
    for (int i = 0; i < kWin; ++i) {
      const int v = w.idx[std::size_t(win) * kWin + i];
      if (v >= 0) ++inc_ptr[pos[v] + 1];
    }
  for (int k = 0; k < na; ++k) inc_ptr[k + 1] += inc_ptr[k];
  std::vector<int>& inc = buf.inc;
  inc.resize(static_cast<std::size_t>(inc_ptr[na]));
  buf.fill.assign(inc_ptr.begin(), inc_ptr.end() - 1);
  for (int win = w.w0; win < w.w1; ++win)
    for (int i = 0; i < kWin; ++i) {
      const int v = w.idx[std::size_t(win) * kWin + i];
      if (v >= 0) inc[buf.fill[pos[v]]++] = win * kWin + i;
    }
  // One pass: each thread gathers a contiguous range of rows into its own buffer; the buffers
  // are then laid out in row order.
  a.row_ptr.assign(std::size_t(na) + 1, 0);
  a.diag.assign(std::size_t(na), 0.0);
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    if (buf.threads.size() < std::size_t(nt)) buf.threads.resize(std::size_t(nt));
    const int k0 = int(std::int64_t(na) * t / nt), k1 = int(std::int64_t(na) * (t + 1) / nt);
    ImageCgBuffers::PerThread& own = buf.threads[t];
    std::vector<int>& where = own.where;
    where.assign(std::size_t(na), -1);
    std::vector<std::pair<int, double>>& row = own.row;
    auto& out = own.out;
    out.clear();
    for (int k = k0; k < k1; ++k) {
      gather_row(w, pos, inc_ptr, inc, k, where, row);
      for (auto& e : row) {
        if (e.first == k) {
          e.second += d[act[k]];
          a.diag[k] = e.second;
        }
        out.push_back(e);
      }
      a.row_ptr[k + 1] = int(row.size());
    }
#pragma omp barrier
#pragma omp single
    {
      for (int k = 0; k < na; ++k) a.row_ptr[k + 1] += a.row_ptr[k];
      a.col.resize(std::size_t(a.row_ptr[na]));
      a.val.resize(a.col.size());
    }
    // (implicit barrier)
    std::size_t e = std::size_t(a.row_ptr[k0]);
    for (const auto& [c, v] : out) {
      a.col[e] = c;
      a.val[e] = v;
      ++e;
    }
  }
}

ActiveCsr assemble_active_csr(const WindowRecords& w, const std::vector<int>& act, int num_vars,
                              const double* d) {
  ImageCgBuffers buf;
  ActiveCsr a;
  assemble_active_csr(w, act, num_vars, d, buf, a);
  return a;
}

// Dot products are summed over fixed chunks of rows, the partial sums added in chunk order: the
// same value for any number of threads.
constexpr int kChunk = 1024;

CgState solve_active_csr(const ActiveCsr& a, const std::vector<int>& act, const double* b_global,
                         double* x_global, const SolveParams& p, ImageCgBuffers& buf) {
  const int na = int(act.size());
  const int nc = (na + kChunk - 1) / kChunk;
  // (Each is written before it is read: x, b, dinv in the first loop, r, z, q in the second,
  // ap and the chunk sums in the iteration that reads them.)
  for (std::vector<double>* v : {&buf.x, &buf.b, &buf.r, &buf.z, &buf.q, &buf.ap, &buf.dinv}) v->resize(na);
  std::vector<double>&x = buf.x, &b = buf.b, &r = buf.r, &z = buf.z, &q = buf.q, &ap = buf.ap, &dinv = buf.dinv;
  // Per-chunk partial sums of the dot products, added in chunk order by one thread.
  for (std::vector<double>* v : {&buf.s0, &buf.s1, &buf.s2}) v->resize(nc);
  std::vector<double>&s0 = buf.s0, &s1 = buf.s1, &s2 = buf.s2;
  auto total = [](const std::vector<double>& s) {
    double t = 0;
    for (double v : s) t += v;
    return t;
  };
  auto row_times = [&](const std::vector<double>& in, int k) {
    double s = 0;
    for (int e = a.row_ptr[k]; e < a.row_ptr[k + 1]; ++e) s += a.val[e] * in[a.col[e]];
    return s;
  };
  CgState st;
  double alpha = 0, beta = 0;
  // One parallel region for the whole solve (a fork per vector operation cost more than the
  // operation at these sizes); every thread takes the same branch, as CgState is only changed
  // inside `single` (whose barrier publishes it).
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (int k = 0; k < na; ++k) {
      x[k] = x_global[act[k]];
      b[k] = b_global[act[k]];
      dinv[k] = a.diag[k] > 0 ? 1.0 / a.diag[k] : 0.0;
    }
    // (implicit barrier: x is complete before A x)
#pragma omp for schedule(static)
    for (int c = 0; c < nc; ++c) {
      double bb = 0, rz = 0, rr = 0;
      for (int k = c * kChunk; k < std::min(na, (c + 1) * kChunk); ++k) {
        r[k] = b[k] - row_times(x, k);
        z[k] = dinv[k] * r[k];
        q[k] = z[k];
        bb += b[k] * b[k];
        rz += r[k] * z[k];
        rr += r[k] * r[k];
      }
      s0[c] = bb;
      s1[c] = rz;
      s2[c] = rr;
    }
#pragma omp single
    st.init(total(s0), total(s1), total(s2), p);
    while (st.running(p)) {
#pragma omp for schedule(static)
      for (int c = 0; c < nc; ++c) {
        double qap = 0;
        for (int k = c * kChunk; k < std::min(na, (c + 1) * kChunk); ++k) {
          ap[k] = row_times(q, k);
          qap += q[k] * ap[k];
        }
        s0[c] = qap;
      }
#pragma omp single
      alpha = st.step_length(total(s0));
      if (alpha == 0) break;
#pragma omp for schedule(static)
      for (int c = 0; c < nc; ++c) {
        double rz = 0, rr = 0;
        for (int k = c * kChunk; k < std::min(na, (c + 1) * kChunk); ++k) {
          x[k] += alpha * q[k];
          r[k] -= alpha * ap[k];
          z[k] = dinv[k] * r[k];
          rz += r[k] * z[k];
          rr += r[k] * r[k];
        }
        s1[c] = rz;
        s2[c] = rr;
      }
#pragma omp single
      beta = st.next(total(s1), total(s2));
#pragma omp for schedule(static)
      for (int k = 0; k < na; ++k) q[k] = z[k] + beta * q[k];
    }
#pragma omp for schedule(static)
    for (int k = 0; k < na; ++k) x_global[act[k]] = x[k];
  }
  return st;
}

CgState solve_active_csr(const ActiveCsr& a, const std::vector<int>& act, const double* b, double* x,
                         const SolveParams& p) {
  ImageCgBuffers buf;
  return solve_active_csr(a, act, b, x, p, buf);
}

}  // namespace t3d::cpu
