// The CPU's assembled image system (image_cg_cpu.h): the CSR matrix against the matrix-free
// window product it replaces, the CG against Eigen's dense solve, and results that do not depend
// on the number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/matting/image_cg_cpu.h"

using namespace t3d;
using namespace t3d::kernels::matting;

namespace {

// A random system over `vars` variables: windows of up to 9 distinct variables (some slots
// empty, as in KNN windows with fewer neighbours), each record the upper triangle of M M^T (PSD,
// like a matting Laplacian), constraint weights d >= 0 with some zeros. Some variables are in no
// window (the image system's inactive ones).
struct RandomSystem {
  int vars = 0;
  std::vector<int> idx, cslot;
  std::vector<double> coef, d, b;
  std::vector<char> dense;
  std::vector<int> act;
  int windows = 0;
};

RandomSystem random_system(int vars, int windows, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomSystem s;
  s.vars = vars;
  s.windows = windows;
  // The windows touch variables 0 .. vars - 21 only: the last 20 stay inactive.
  std::uniform_int_distribution<int> pick(0, vars - 21);
  for (int w = 0; w < windows; ++w) {
    std::vector<int> ids;
    const int n = 4 + w % 6;  // 4..9 variables
    while (int(ids.size()) < n) {
      const int v = pick(rng);
      if (std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
    }
    for (int i = 0; i < kWin; ++i) s.idx.push_back(i < n ? ids[i] : -1);
    double m[kWin][kWin];
    for (auto& r : m)
      for (double& e : r) e = u(rng);
    for (int i = 0; i < kWin; ++i)
      for (int j = i; j < kWin; ++j) {
        double a = 0;
        for (int k = 0; k < kWin; ++k) a += m[i][k] * m[j][k];
        s.coef.push_back(a);
      }
    s.cslot.push_back(w);
    s.dense.push_back(1);
  }
  for (int v = 0; v < vars; ++v) {
    s.d.push_back(v % 3 == 0 ? 0.0 : 100.0 * (0.5 + 0.5 * u(rng)));
    s.b.push_back(100.0 * u(rng));
  }
  std::vector<char> on(vars, 0);
  for (int v : s.idx)
    if (v >= 0) on[v] = 1;
  for (int v = 0; v < vars; ++v)
    if (on[v]) s.act.push_back(v);
  return s;
}

cpu::WindowRecords records(const RandomSystem& s) {
  return {s.idx.data(), s.coef.data(), s.cslot.data(), std::size_t(kWinCoef), s.dense.data(), 0, s.windows};
}

// D x + sum of the windows' products, as the block CG applies them (apply_window_record).
std::vector<double> matrix_free(const RandomSystem& s, const std::vector<double>& x) {
  std::vector<double> out(s.vars);
  for (int v = 0; v < s.vars; ++v) out[v] = s.d[v] * x[v];
  for (int w = 0; w < s.windows; ++w)
    apply_window_record(&s.idx[std::size_t(w) * kWin], &s.coef[std::size_t(w) * kWinCoef], true, x.data(),
                        [&](int v, double val) { out[v] += val; });
  return out;
}

}  // namespace

TEST(ImageCg, AssembledMatrixIsTheWindowProduct) {
  const RandomSystem s = random_system(400, 300, 7);
  ASSERT_LT(s.act.size(), std::size_t(s.vars));  // some variables are inactive
  const cpu::ActiveCsr a = cpu::assemble_active_csr(records(s), s.act, s.vars, s.d.data());
  ASSERT_EQ(a.row_ptr.size(), s.act.size() + 1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(s.vars, 0.0);  // zero on the inactive variables, as the CG's vectors
  for (int v : s.act) x[v] = u(rng);
  const std::vector<double> ref = matrix_free(s, x);
  for (std::size_t k = 0; k < s.act.size(); ++k) {
    double y = 0;
    for (int e = a.row_ptr[k]; e < a.row_ptr[k + 1]; ++e) {
      if (e > a.row_ptr[k]) {
        ASSERT_LT(a.col[e - 1], a.col[e]) << "columns sorted and distinct";
      }
      y += a.val[e] * x[s.act[a.col[e]]];
    }
    EXPECT_NEAR(y, ref[s.act[k]], 1e-11 * (1 + std::abs(ref[s.act[k]]))) << "row " << k;
  }
  // The diagonal entries (the Jacobi preconditioner) include the constraint weight.
  for (std::size_t k = 0; k < s.act.size(); ++k) {
    std::vector<double> e(s.vars, 0.0);
    e[s.act[k]] = 1.0;
    EXPECT_NEAR(a.diag[k], matrix_free(s, e)[s.act[k]], 1e-12 * (1 + std::abs(a.diag[k])));
  }
}

// Solves of s with 1, 2 and 3 threads (x starts at 0.5 everywhere).
struct ThreadRuns {
  std::vector<std::vector<double>> x;
  std::vector<int> iterations;
};
ThreadRuns solve_with_threads(const RandomSystem& s, const SolveParams& p) {
  ThreadRuns r;
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const cpu::ActiveCsr a = cpu::assemble_active_csr(records(s), s.act, s.vars, s.d.data());
    std::vector<double> xi(s.vars, 0.5);
    r.iterations.push_back(cpu::solve_active_csr(a, s.act, s.b.data(), xi.data(), p).iter);
    r.x.push_back(xi);
  }
  omp_set_num_threads(saved);
  return r;
}

TEST(ImageCg, SolvesTheDenseSystem) {
  RandomSystem s = random_system(300, 200, 11);
  // Every active variable needs some constraint for a unique solution: d > 0 on all.
  for (double& v : s.d) v = v > 0 ? v : 1.0;
  const int na = int(s.act.size());
  Eigen::MatrixXd A(na, na);
  for (int j = 0; j < na; ++j) {
    std::vector<double> e(s.vars, 0.0);
    e[s.act[j]] = 1.0;
    const std::vector<double> col = matrix_free(s, e);
    for (int i = 0; i < na; ++i) A(i, j) = col[s.act[i]];
  }
  Eigen::VectorXd rhs(na);
  for (int i = 0; i < na; ++i) rhs(i) = s.b[s.act[i]];
  const Eigen::VectorXd exact = A.ldlt().solve(rhs);
  SolveParams p;
  p.tol = 1e-12;
  p.max_iter = 5000;
  const ThreadRuns r = solve_with_threads(s, p);
  double worst = 0;
  for (int i = 0; i < na; ++i) worst = std::max(worst, std::abs(r.x[0][s.act[i]] - exact(i)));
  EXPECT_LT(worst, 1e-8);
  // Inactive variables are left as they were.
  for (int v = s.vars - 20; v < s.vars; ++v) EXPECT_EQ(r.x[0][v], 0.5);
}

// Large enough that rows and dot products are split over the threads (many 1024-row chunks):
// the iterations and the solution are the same bit for bit.
TEST(ImageCg, ResultsDoNotDependOnTheThreadCount) {
  RandomSystem s = random_system(40000, 30000, 5);
  ASSERT_GT(s.act.size(), 16u * 1024u);
  SolveParams p;
  p.tol = 1e-10;
  p.max_iter = 200;
  const ThreadRuns r = solve_with_threads(s, p);
  ASSERT_GT(r.iterations[0], 5);
  for (std::size_t t = 1; t < r.x.size(); ++t) {
    EXPECT_EQ(r.iterations[t], r.iterations[0]);
    EXPECT_TRUE(r.x[t] == r.x[0]) << "run " << t << " differs from the 1-thread run";
  }
}
