// The block PCG solver against an exact dense solve of the same systems (Eigen LDLT), on every
// device, and CPU/CUDA parity of temporal matting.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "device_test.h"
#include "matting/temporal_matting.h"
#include "synthetic_matte.h"

using namespace t3d;
using namespace t3d::kernels::matting;

namespace {

// Dense (L + lambda D) and lambda beta of one block, assembled from the shared window math.
void dense_system(const BlockPlan& plan, int bi, const Frames& f, const SolveParams& p,
                  Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  const BlockDesc& blk = plan.blocks[bi];
  const int n = f.count * blk.ew * blk.eh;
  A = Eigen::MatrixXd::Zero(n, n);
  b = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    double d, rhs, x0;
    variable_constraint(blk, f, p, i, &d, &rhs, &x0);
    A(i, i) += d;
    b(i) = rhs;
  }
  for (int w = blk.win_offset; w < blk.win_offset + blk.win_count; ++w) {
    int idx[kWin];
    double rec[kWinCoef], coef[kWinCoef];
    build_window(plan.windows[w], blk, f, p, idx, rec);
    window_coefficients(rec, window_is_dense(plan.windows[w].kind, p), coef);
    for (int i = 0; i < kWin; ++i)
      for (int j = 0; j < kWin; ++j)
        if (idx[i] >= 0 && idx[j] >= 0)
          A(idx[i] - blk.var_offset, idx[j] - blk.var_offset) += coef[tri_index(i, j)];
  }
}

// Largest difference between x and the exact solution of every block's dense system.
double worst_against_dense_solve(const BlockPlan& plan, const Frames& f, const SolveParams& p,
                                 const std::vector<double>& x) {
  double worst = 0;
  for (std::size_t bi = 0; bi < plan.blocks.size(); ++bi) {
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
    dense_system(plan, int(bi), f, p, A, b);
    const Eigen::VectorXd ref = A.ldlt().solve(b);
    for (int i = 0; i < ref.size(); ++i)
      worst = std::max(worst, std::abs(ref[i] - x[plan.blocks[bi].var_offset + i]));
  }
  return worst;
}

struct Seq {
  test::SyntheticMatte f[3];
};

Seq noisy_sequence(int w, int h, float noise) {
  return {{test::soft_disk(w, h, h * 0.3f, 3.f, 3.f, noise, 1, -1.f),
           test::soft_disk(w, h, h * 0.3f, 3.f, 3.f, noise, 2, 0.f),
           test::soft_disk(w, h, h * 0.3f, 3.f, 3.f, noise, 3, 1.f)}};
}

// The three frames of `s` on the host, the middle one current.
Frames host_frames(const Seq& s) {
  Frames f{};
  for (int i = 0; i < 3; ++i) {
    f.color[i] = s.f[i].color.cview();
    f.trimap[i] = s.f[i].trimap.cview();
  }
  f.count = 3;
  f.current = 1;
  return f;
}

// The host plan of the 48x36 noisy sequence with ~a dozen blocks (bigger blocks at this size).
BlockPlan small_host_plan(const Seq& s, TemporalMattingOptions& o) {
  o.partition.base_width = 60;
  o.partition.base_height = 45;
  const ImageView<const std::uint8_t> tv[3] = {s.f[0].trimap.cview(), s.f[1].trimap.cview(),
                                               s.f[2].trimap.cview()};
  return build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, plan_options(o, Device::CPU));
}

}  // namespace

// Options under which the dense oracle's system is the solver's: tight CG, windows on the raw
// colours, each frame's own trimap.
static TemporalMattingOptions oracle_options() {
  TemporalMattingOptions o;
  o.max_iter = 5000;
  o.tol = 1e-13;
  o.feature_blur = false;  // the oracle builds its windows on the raw colours
  o.band_union = kBandUnionOff;  // the oracle's plan is built from each frame's own trimap
  return o;
}

class BlockSolver : public test::DeviceTest {
 protected:
  // The three frames of s on this test's device, solved by tm (the middle one current).
  void solve(const Seq& s, TemporalMatting& tm) {
    Image<Rgb8> c[3];
    Image<std::uint8_t> t[3];
    for (int i = 0; i < 3; ++i) {
      c[i] = on_device(s.f[i].color);
      t[i] = on_device(s.f[i].trimap);
    }
    tm.process({&c[0], &t[0]}, {&c[1], &t[1]}, {&c[2], &t[2]}, device());
  }
};

TEST_P(BlockSolver, MatchesDenseSolve) {
  const Seq s = noisy_sequence(48, 36, 4.f);
  TemporalMattingOptions o = oracle_options();
  o.partition.base_width = 60;  // bigger blocks at this small size: ~ a dozen blocks
  o.partition.base_height = 45;
  TemporalMatting tm(o);
  solve(s, tm);
  const std::vector<double> x = tm.last_solution();
  const BlockPlan& solved = tm.last_plan();
  ASSERT_GE(solved.blocks.size(), 4u);
  // The CUDA backend builds the windows on the device (its plan has no window list): the oracle
  // takes them from the host plan of the same blocks.
  const ImageView<const std::uint8_t> tv[3] = {s.f[0].trimap.cview(), s.f[1].trimap.cview(),
                                               s.f[2].trimap.cview()};
  const BlockPlan plan = build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, plan_options(o, Device::CPU));
  ASSERT_EQ(plan.blocks.size(), solved.blocks.size());
  for (std::size_t bi = 0; bi < plan.blocks.size(); ++bi) {
    ASSERT_EQ(plan.blocks[bi].ex, solved.blocks[bi].ex);
    ASSERT_EQ(plan.blocks[bi].ew, solved.blocks[bi].ew);
    ASSERT_EQ(plan.blocks[bi].var_offset, solved.blocks[bi].var_offset);
  }
  const Frames f = host_frames(s);
  SolveParams p;
  p.eps = o.epsilon;
  p.lambda = o.lambda;
  fill_mk_table(p, o.sigma);
  EXPECT_LT(worst_against_dense_solve(plan, f, p, x), 1e-5);
}

// The global solve (solver=global: one block, the whole image, one system per frame; on CUDA the
// tiled enumeration and the grid-wide CG) against the dense solve of that system.
TEST_P(BlockSolver, GlobalSolveMatchesDenseSolve) {
  const Seq s = noisy_sequence(32, 24, 4.f);
  TemporalMattingOptions o = oracle_options();
  o.partition = global_partition();
  TemporalMatting tm(o);
  solve(s, tm);
  ASSERT_EQ(tm.last_plan().blocks.size(), 1u);
  const BlockDesc& b = tm.last_plan().blocks[0];
  EXPECT_EQ(b.ew, 32);
  EXPECT_EQ(b.eh, 24);
  const ImageView<const std::uint8_t> tv[3] = {s.f[0].trimap.cview(), s.f[1].trimap.cview(),
                                               s.f[2].trimap.cview()};
  const BlockPlan plan = build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, plan_options(o, Device::CPU));
  const Frames f = host_frames(s);
  SolveParams p;
  p.eps = o.epsilon;
  p.lambda = o.lambda;
  fill_mk_table(p, o.sigma);
  EXPECT_LT(worst_against_dense_solve(plan, f, p, tm.last_solution()), 1e-5);
}

// The CPU's CG on factored window records (the CUDA default) solves the same systems: against the
// dense oracle built from the dense records.
TEST(BlockSolverFactored, CpuSolveWithFactoredRecordsMatchesDenseSolve) {
  const Seq s = noisy_sequence(48, 36, 4.f);
  TemporalMattingOptions o;
  const BlockPlan plan = small_host_plan(s, o);
  ASSERT_GE(plan.blocks.size(), 4u);
  const Frames f = host_frames(s);
  SolveParams p;
  fill_mk_table(p, o.sigma);
  p.max_iter = 5000;
  p.tol = 1e-13;
  SolveParams pf = p;
  pf.factored_windows = true;
  Image<float> alpha(48, 36, 0.f);
  std::vector<double> x;
  BlockSolveStats stats;
  cpu::solve_blocks(plan, f, pf, alpha.view(), x, stats);
  EXPECT_LT(worst_against_dense_solve(plan, f, p, x), 1e-5);
}

// The CPU solver keeps its vectors between frames (solve_workspace_cpu.h): a solver that has solved
// other systems before, larger and smaller, image systems and block plans, gives every system
// the alpha and solution of a fresh solver, bit for bit (a stale element read anywhere would
// show here).
TEST(BlockSolverWorkspace, ReusedWorkspaceSolvesLikeAFreshOne) {
  struct Case {
    int w, h;
    bool global;
  };
  const Case cases[] = {{64, 48, true}, {48, 36, false}, {32, 24, true}, {64, 48, false}, {48, 36, true}};
  BlockMattingSolver reused;
  for (const Case& c : cases) {
    const Seq s = noisy_sequence(c.w, c.h, 4.f);
    TemporalMattingOptions o;
    if (c.global) o.partition = global_partition();
    else {
      o.partition.base_width = c.w * 5 / 4;
      o.partition.base_height = c.h * 5 / 4;
    }
    const ImageView<const std::uint8_t> tv[3] = {s.f[0].trimap.cview(), s.f[1].trimap.cview(),
                                                 s.f[2].trimap.cview()};
    const BlockPlan plan =
        build_block_plan(partition_trimap(tv[1], o.partition), tv, 3, plan_options(o, Device::CPU));
    ASSERT_EQ(is_image_system(plan, c.w, c.h), c.global) << c.w << "x" << c.h;
    const Frames f = host_frames(s);
    SolveParams p;
    fill_mk_table(p, o.sigma);
    Image<float> a_reused(c.w, c.h, 0.f), a_fresh(c.w, c.h, 0.f);
    reused.solve(plan, f, p, a_reused.view(), Device::CPU);
    BlockMattingSolver fresh;
    fresh.solve(plan, f, p, a_fresh.view(), Device::CPU);
    const std::vector<double> x_reused = reused.last_solution(), x_fresh = fresh.last_solution();
    ASSERT_EQ(x_reused.size(), x_fresh.size());
    for (std::size_t i = 0; i < x_fresh.size(); ++i)
      ASSERT_EQ(x_reused[i], x_fresh[i]) << c.w << "x" << c.h << (c.global ? " global" : " blocks") << ", variable " << i;
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) ASSERT_EQ(a_reused(x, y), a_fresh(x, y)) << "pixel " << x << "," << y;
  }
}

// T3D_MATTING_DUMP (the offline preconditioner study's input) writes the system the CPU solved:
// the dumped matrix, right-hand side and solution equal the dense oracle's for that block.
TEST(BlockSolverDump, DumpedSystemIsTheSolvedBlocksSystem) {
  const Seq s = noisy_sequence(48, 36, 4.f);
  TemporalMattingOptions o;
  const BlockPlan plan = small_host_plan(s, o);
  const Frames f = host_frames(s);
  SolveParams p;
  fill_mk_table(p, o.sigma);
  const std::string path = ::testing::TempDir() + "t3d_block_dump.txt";
  std::remove(path.c_str());
  Image<float> alpha(48, 36, 0.f);
  std::vector<double> x;
  BlockSolveStats stats;
  setenv("T3D_MATTING_DUMP", path.c_str(), 1);
  cpu::solve_blocks(plan, f, p, alpha.view(), x, stats);
  unsetenv("T3D_MATTING_DUMP");
  std::FILE* in = std::fopen(path.c_str(), "r");
  ASSERT_NE(in, nullptr) << "no dump written to " << path;
  int n, ew, eh, frames, iters, windows, bi;
  ASSERT_EQ(std::fscanf(in, "%d %d %d %d %d %d %d", &n, &ew, &eh, &frames, &iters, &windows, &bi), 7);
  ASSERT_TRUE(bi >= 0 && bi < int(plan.blocks.size())) << bi;
  EXPECT_EQ(ew, plan.blocks[bi].ew);
  EXPECT_EQ(eh, plan.blocks[bi].eh);
  EXPECT_EQ(windows, plan.blocks[bi].win_count);
  EXPECT_EQ(n, 3 * ew * eh);
  EXPECT_EQ(frames, 3);
  EXPECT_GE(iters, 1);
  Eigen::MatrixXd A_ref, A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b_ref, b(n), sol(n), start(n);
  dense_system(plan, bi, f, p, A_ref, b_ref);
  char tag[2];
  while (std::fscanf(in, "%1s", tag) == 1) {
    if (tag[0] == 'd') {
      int i;
      double d, rhs, x0, xi;
      ASSERT_EQ(std::fscanf(in, "%d %lf %lf %lf %lf", &i, &d, &rhs, &x0, &xi), 5);
      A(i, i) += d;
      b(i) = rhs;
      sol(i) = xi;
      start(i) = x0;
    } else {
      int r, c;
      double v;
      ASSERT_EQ(std::fscanf(in, "%d %d %lf", &r, &c, &v), 3);
      A(r, c) += v;
    }
  }
  std::fclose(in);
  EXPECT_LT((A - A_ref).cwiseAbs().maxCoeff(), 1e-9 * A_ref.cwiseAbs().maxCoeff());
  EXPECT_LT((b - b_ref).cwiseAbs().maxCoeff(), 1e-12);
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(sol(i), x[plan.blocks[bi].var_offset + i]) << i;
    double d, rhs, x0;  // the warm start: the trimap's (no previous frame here)
    variable_constraint(plan.blocks[bi], f, p, i, &d, &rhs, &x0);
    ASSERT_EQ(start(i), x0) << i;
  }
}

// Launch shapes outside what the kernels support are refused up front, on any machine.
TEST(BlockSolverLaunch, RejectsShapesTheKernelsCannotRun) {
  BlockMattingSolver solver;
  const CudaCgLaunch bad[] = {{16, 4608, 0, 1024, 0},  {500, 4608, 0, 1024, 0}, {512, 8192, 0, 1024, 0},
                              {512, -1, 0, 1024, 0},   {512, 4608, -1, 1024, 0}, {512, 4608, 8, 2048, 0},
                              {512, 4608, 8, 512, 9},  {512, 4608, 8, 512, -1}};
  for (const CudaCgLaunch& l : bad)
    EXPECT_THROW(solver.set_cuda_launch(l), std::invalid_argument)
        << l.threads << " " << l.shared_vars << " " << l.big_blocks << " " << l.big_threads << " " << l.cluster;
  EXPECT_NO_THROW(solver.set_cuda_launch({512, 4608, 8, 512, 8}));
  EXPECT_NO_THROW(solver.set_cuda_launch({1024, 0, 0, 32, 0}));
}

TEST(BlockSolverParity, CpuAndCudaAgree) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  const Seq s = noisy_sequence(160, 120, 6.f);
  TemporalMattingOptions o;
  o.partition = PartitionOptions{};  // the thesis' blocks (the global solve: its own test below)
  TemporalMatting cpu_tm(o), gpu_tm(o);
  const Image<float> a_cpu = cpu_tm.process({&s.f[0].color, &s.f[0].trimap},
                                            {&s.f[1].color, &s.f[1].trimap},
                                            {&s.f[2].color, &s.f[2].trimap}, Device::CPU);
  const Image<float> a_gpu = gpu_tm.process({&s.f[0].color, &s.f[0].trimap},
                                            {&s.f[1].color, &s.f[1].trimap},
                                            {&s.f[2].color, &s.f[2].trimap}, Device::CUDA)
                                 .to(Device::CPU);
  float worst = 0;
  for (std::size_t i = 0; i < a_cpu.size(); ++i)
    worst = std::max(worst, std::abs(a_cpu.data()[i] - a_gpu.data()[i]));
  // Every variable of every block, the margins' and the neighbouring frames' included (where a
  // different KNN neighbour set would show even if the kept alpha hid it).
  const std::vector<double> x_cpu = cpu_tm.last_solution(), x_gpu = gpu_tm.last_solution();
  ASSERT_EQ(x_cpu.size(), x_gpu.size());
  double worst_x = 0;
  for (std::size_t i = 0; i < x_cpu.size(); ++i) worst_x = std::max(worst_x, std::abs(x_cpu[i] - x_gpu[i]));
  std::printf("temporal matting CPU/CUDA max |dalpha| = %.3g, max |dx| over %zu variables = %.3g "
              "(CG iterations %d / %d)\n", worst, x_cpu.size(), worst_x, cpu_tm.stats().max_iterations,
              gpu_tm.stats().max_iterations);
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_x, 1e-4);
}

// The global solve on both backends over two frames in sequence (warm start and the pull towards
// the previous alpha), at a size where the grid-wide CG runs on many thread blocks.
TEST(BlockSolverParity, GlobalSolveAgreesWithTheCpu) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  const Seq s = noisy_sequence(160, 120, 6.f);
  TemporalMattingOptions o;
  o.partition = global_partition();
  TemporalMatting cpu_tm(o), gpu_tm(o);
  auto run = [&](TemporalMatting& tm, Device d) {
    tm.process({}, {&s.f[0].color, &s.f[0].trimap}, {&s.f[1].color, &s.f[1].trimap}, d);
    return tm.process({&s.f[0].color, &s.f[0].trimap}, {&s.f[1].color, &s.f[1].trimap},
                      {&s.f[2].color, &s.f[2].trimap}, d).to(Device::CPU);
  };
  const Image<float> a_cpu = run(cpu_tm, Device::CPU), a_gpu = run(gpu_tm, Device::CUDA);
  float worst = 0;
  for (std::size_t i = 0; i < a_cpu.size(); ++i) worst = std::max(worst, std::abs(a_cpu.data()[i] - a_gpu.data()[i]));
  const std::vector<double> x_cpu = cpu_tm.last_solution(), x_gpu = gpu_tm.last_solution();
  ASSERT_EQ(x_cpu.size(), x_gpu.size());
  ASSERT_EQ(x_cpu.size(), std::size_t(3 * 160 * 120));
  double worst_x = 0;
  for (std::size_t i = 0; i < x_cpu.size(); ++i) worst_x = std::max(worst_x, std::abs(x_cpu[i] - x_gpu[i]));
  std::printf("global solve CPU/CUDA max |dalpha| = %.3g, max |dx| = %.3g (CG iterations %d / %d)\n", worst,
              worst_x, cpu_tm.stats().max_iterations, gpu_tm.stats().max_iterations);
  EXPECT_LT(worst, 1e-4);
  EXPECT_LT(worst_x, 1e-4);
}

// The overlapping Schwarz pass (passes 2: context rings held to pass 1's alpha) on both backends.
TEST(BlockSolverParity, SecondPassAgreesWithTheCpu) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  const Seq s = noisy_sequence(160, 120, 6.f);
  TemporalMattingOptions o;
  o.partition = PartitionOptions{};  // the thesis' blocks, whose context rings the pass holds
  o.passes = 2;
  o.margin = o.max_margin = 3;  // little context, so that the second pass changes alpha
  TemporalMatting cpu_tm(o), gpu_tm(o);
  auto run = [&](TemporalMatting& tm, Device d) {
    return tm.process({&s.f[0].color, &s.f[0].trimap}, {&s.f[1].color, &s.f[1].trimap},
                      {&s.f[2].color, &s.f[2].trimap}, d).to(Device::CPU);
  };
  const Image<float> a_cpu = run(cpu_tm, Device::CPU), a_gpu = run(gpu_tm, Device::CUDA);
  TemporalMattingOptions o1 = o;
  o1.passes = 1;
  TemporalMatting cpu_one(o1);
  const Image<float> a_one = run(cpu_one, Device::CPU);
  float worst = 0, changed = 0;
  for (std::size_t i = 0; i < a_cpu.size(); ++i) {
    worst = std::max(worst, std::abs(a_cpu.data()[i] - a_gpu.data()[i]));
    changed = std::max(changed, std::abs(a_cpu.data()[i] - a_one.data()[i]));
  }
  std::printf("second pass: CPU/CUDA max |dalpha| = %.3g; max change over one pass %.3g\n", worst, changed);
  EXPECT_GT(changed, 1e-3);
  EXPECT_LT(worst, 1e-4);
}

// Every CUDA CG launch shape gives the CPU's solution: p and A p in global memory
// (shared_vars 0), all in shared memory, the blocks with the most windows in a concurrent 1024-thread launch,
// and those blocks each on a cluster of 2, 4 or 8 thread blocks (64 to 1024 threads each);
// with factored window records (the default) and with dense ones.
TEST(BlockSolverParity, EveryCudaLaunchShapeAgreesWithTheCpu) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  const Seq s = noisy_sequence(160, 120, 6.f);
  auto solve = [&](Device d, const CudaCgLaunch& launch) {
    TemporalMattingOptions o;
    o.partition = PartitionOptions{};  // the block launch shapes (the image system has one)
    TemporalMatting tm(o);
    tm.set_cuda_launch(launch);
    tm.process({&s.f[0].color, &s.f[0].trimap}, {&s.f[1].color, &s.f[1].trimap},
               {&s.f[2].color, &s.f[2].trimap}, d);
    return tm.last_solution();
  };
  const std::vector<double> ref = solve(Device::CPU, {});
  const CudaCgLaunch shapes[] = {{512, 0, 0, 1024},    {256, 7168, 0, 1024},   {512, 7168, 3, 1024},
                                 {128, 0, 2, 1024},    {512, 4608, 3, 512, 8}, {256, 4608, 5, 1024, 4},
                                 {512, 4608, 1, 64, 2}, {512, 4608, 0, 1024, 0, false},
                                 {512, 0, 3, 512, 4, false}};
  for (const CudaCgLaunch& l : shapes) {
    const std::vector<double> x = solve(Device::CUDA, l);
    ASSERT_EQ(x.size(), ref.size());
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x[i] - ref[i]));
    EXPECT_LT(worst, 1e-4) << "threads " << l.threads << " shared_vars " << l.shared_vars << " big_blocks "
                           << l.big_blocks << " cluster " << l.cluster << " factored " << l.factored_windows;
  }
}

T3D_INSTANTIATE_DEVICE_TEST(BlockSolver);
