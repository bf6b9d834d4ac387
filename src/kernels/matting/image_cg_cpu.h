#pragma once
// CPU solve of the image system (the whole-frame global solve: temporal:solver=global,
// closed-form:solver=global-cg): its matrix D + sum of window Laplacians assembled once per frame
// as CSR over the active variables, then the Jacobi-PCG of block_cg_impl.h with row-parallel
// products. Why: the image system is one block, so the block loop's matrix-free CG ran on one
// thread and applied each 9x9 window per iteration (81 multiply-adds per window, ~9 windows per
// variable), where a row of the assembled matrix holds ~25-40 entries. Results are independent of
// the thread count: each row sums in a fixed order, dot products over fixed chunks.
#include <cstddef>
#include <utility>
#include <vector>

#include "kernels/matting/block_cg_impl.h"

namespace t3d::cpu {

// The windows [w0, w1) of a system, as block_matting_cpu.cpp keeps them: window w's variables
// idx[w * kWin + i] (-1: none) and its record coef + cslot[w] * stride (dense[w]: the upper
// triangle, else a WindowFactor).
struct WindowRecords {
  const int* idx;
  const double* coef;
  const int* cslot;
  std::size_t stride;
  const char* dense;
  int w0, w1;
};

// The active system in CSR form: row k is the variable act[k]; columns are positions in act.
struct ActiveCsr {
  std::vector<int> row_ptr, col;
  std::vector<double> val, diag;  // diag: each row's diagonal entry (Jacobi)
};

// The scratch vectors of the assembly and the CG, kept between frames by the solver
// (SolveWorkspace): an actor-1 frame's system needs ~80 MB of them, and fresh allocations of that
// size are fresh pages, faulted in and zeroed every frame (measured on actor-1 frames: the
// assembly 2.1x faster with them kept; src/matting/NOTES-matting.md). Only capacity carries over; every
// buffer is rewritten before it is read.
struct ImageCgBuffers {
  std::vector<int> pos, inc_ptr, inc, fill;
  struct PerThread {
    std::vector<int> where;                     // column -> slot of the row being gathered
    std::vector<std::pair<int, double>> row, out;
  };
  std::vector<PerThread> threads;
  std::vector<double> x, b, r, z, q, ap, dinv, s0, s1, s2;
};

// act: the variables some window touches (global indices, ascending, all < num_vars); d: the
// constraint weights (incl. the prior), added to the diagonal. The result goes to `a` (its
// storage reused).
void assemble_active_csr(const WindowRecords& w, const std::vector<int>& act, int num_vars, const double* d,
                         ImageCgBuffers& buf, ActiveCsr& a);
ActiveCsr assemble_active_csr(const WindowRecords& w, const std::vector<int>& act, int num_vars,
                              const double* d);  // with fresh buffers

// Jacobi-PCG of A x = b over act (x: warm start in, solution out; global indices), with the
// stopping rule of CgState.
kernels::matting::CgState solve_active_csr(const ActiveCsr& a, const std::vector<int>& act, const double* b,
                                           double* x, const kernels::matting::SolveParams& p,
                                           ImageCgBuffers& buf);
kernels::matting::CgState solve_active_csr(const ActiveCsr& a, const std::vector<int>& act, const double* b,
                                           double* x, const kernels::matting::SolveParams& p);

}  // namespace t3d::cpu
