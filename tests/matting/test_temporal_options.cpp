// The method spec parsers (temporal and closed-form) shared by `tele3d eval matte --methods`,
// tele3d_soak --method and the benchmarks' T3D_BENCH_TEMPORAL: keys set their fields, anything
// else is a usage error.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "eval/matte_methods.h"
#include "matting/closed_form.h"
#include "matting/temporal_matting.h"

using namespace t3d;

TEST(TemporalOptions, PlainNameGivesTheDefaults) {
  const TemporalMattingOptions d, o = parse_temporal_options("temporal");
  EXPECT_EQ(o.band_union, d.band_union);
  EXPECT_EQ(o.max_margin, d.max_margin);
  EXPECT_DOUBLE_EQ(o.previous_alpha_weight, d.previous_alpha_weight);
}

TEST(TemporalOptions, KeysSetTheirFieldsOnly) {
  const TemporalMattingOptions d;
  const TemporalMattingOptions o =
      parse_temporal_options("temporal:band_union=0:max_margin=6:tol=1e-5:previous_alpha_weight=0.5");
  EXPECT_EQ(o.band_union, 0);
  EXPECT_EQ(o.max_margin, 6);
  EXPECT_DOUBLE_EQ(o.tol, 1e-5);
  EXPECT_DOUBLE_EQ(o.previous_alpha_weight, 0.5);
  EXPECT_EQ(o.margin, d.margin);
  EXPECT_EQ(o.max_iter, d.max_iter);
  EXPECT_EQ(o.neighbours, d.neighbours);
  EXPECT_EQ(o.denoise_frames, d.denoise_frames);
  EXPECT_EQ(parse_temporal_options("temporal:denoise_frames=0").denoise_frames, 0);  // the thesis' input
  const TemporalMattingOptions dn = parse_temporal_options("temporal:denoise_frames=8:denoise_levels=9");
  EXPECT_EQ(dn.denoise_frames, 8);
  EXPECT_EQ(dn.denoise_levels, 9);
  EXPECT_EQ(dn.max_margin, d.max_margin);
  EXPECT_EQ(d.alpha_frames, 8);  // the still alpha, on by default
  EXPECT_EQ(parse_temporal_options("temporal:alpha_frames=0").alpha_frames, 0);
  EXPECT_EQ(parse_temporal_options("temporal:alpha_frames=3").denoise_frames, d.denoise_frames);
  EXPECT_NEAR(d.sigma, std::sqrt(2.0), 1e-8);  // MK's width, the thesis' sqrt(2)
  const TemporalMattingOptions mk = parse_temporal_options("temporal:sigma=3:search_radius=6");
  EXPECT_DOUBLE_EQ(mk.sigma, 3.0);
  EXPECT_EQ(mk.search_radius, 6);
  EXPECT_EQ(mk.neighbours, d.neighbours);
  EXPECT_EQ(d.plate_weight, 0.0);  // the plate prior, off by default
  EXPECT_EQ(parse_temporal_options("temporal:plate_weight=0.003").plate_weight, 0.003);
  // The partition (thesis 4.5.2) of the ablations: one block over the whole image, for example.
  const TemporalMattingOptions p =
      parse_temporal_options("temporal:block_width=640:block_height=480:max_unknowns=1000000");
  EXPECT_EQ(p.partition.base_width, 640);
  EXPECT_EQ(p.partition.base_height, 480);
  EXPECT_EQ(p.partition.max_unknowns, 1000000);
  // solver=global (the default): one block over the image at any size; solver=blocks: the
  // thesis' partition, 32x24 at 640x480, split above 100 unknowns.
  const TemporalMattingOptions bl = parse_temporal_options("temporal:solver=blocks");
  EXPECT_EQ(bl.partition.base_width, 32);
  EXPECT_EQ(bl.partition.base_height, 24);
  EXPECT_EQ(bl.partition.max_unknowns, 100);
  EXPECT_EQ(d.partition.max_unknowns, global_partition().max_unknowns);
  const TemporalMattingOptions g = parse_temporal_options("temporal:solver=global");
  int bw = 0, bh = 0;
  scaled_block_size(1280, 960, g.partition, bw, bh);
  EXPECT_EQ(bw, 1280);
  EXPECT_EQ(bh, 960);
  EXPECT_GT(g.partition.max_unknowns, 1280 * 960 * 3);
  EXPECT_EQ(parse_temporal_options("temporal:solver=global:solver=blocks").partition.max_unknowns, 100);
}

TEST(TemporalOptions, BadSpecsAreUsageErrors) {
  for (const char* spec : {"closed-form", "temporalx", "temporal:band_union", "temporal:band_union=zero",
                           "temporal:tol=1e-5x", "temporal:no_such_key=1", "temporal:neighbours=9",
                           "temporal:margin=8:max_margin=6", "temporal:max_margin=8.5", "temporal:band_union=0.5",
                           "temporal:block_width=0", "temporal:max_unknowns=-1", "temporal:solver=exact",
                           "temporal:denoise_frames=-1", "temporal:denoise_frames=256",
                           "temporal:denoise_levels=0", "temporal:denoise_frames=2.5", "temporal:alpha_frames=-1",
                           "temporal:alpha_frames=256", "temporal:plate_weight=-0.1", "temporal:plate_weight=2",
                           "temporal:sigma=0", "temporal:sigma=-1", "temporal:sigma=101"})
    EXPECT_THROW(parse_temporal_options(spec), UsageError) << spec;
}

// closed-form:key=value:... (the same spec syntax; starts from the block solver).
TEST(TemporalOptions, OnlyATemporalSpecWithAPlateWeightAsksForTheLikeness) {
  EXPECT_FALSE(eval::matte_methods_use_plate({}));
  EXPECT_FALSE(eval::matte_methods_use_plate({"bgsub", "closed-form", "temporal", "temporal:plate_weight=0"}));
  EXPECT_TRUE(eval::matte_methods_use_plate({"bgsub", "temporal:plate_weight=0.003"}));
  EXPECT_THROW(eval::matte_methods_use_plate({"temporal:plate_weight=2",
                           "temporal:sigma=0", "temporal:sigma=-1", "temporal:sigma=101"}), UsageError);
}

TEST(ClosedFormOptions, SpecStartsFromTheBlockSolverAndSetsItsKeys) {
  const ClosedFormOptions d;
  EXPECT_EQ(parse_closed_form_options("closed-form").solver, ClosedFormSolver::Blocks);
  const ClosedFormOptions o = parse_closed_form_options("closed-form:solver=global:max_margin=24:tol=1e-8");
  EXPECT_EQ(o.solver, ClosedFormSolver::Global);
  EXPECT_EQ(o.max_margin, 24);
  EXPECT_DOUBLE_EQ(o.tol, 1e-8);
  EXPECT_EQ(o.margin, d.margin);
  EXPECT_EQ(parse_closed_form_options("closed-form:solver=blocks").solver, ClosedFormSolver::Blocks);
  const ClosedFormOptions g = parse_closed_form_options("closed-form:solver=global-cg:max_iter_global=500:tol_global=1e-8");
  EXPECT_EQ(g.solver, ClosedFormSolver::GlobalCg);
  EXPECT_EQ(g.max_iter_global, 500);
  EXPECT_DOUBLE_EQ(g.tol_global, 1e-8);
  EXPECT_EQ(g.max_iter, d.max_iter);
}

TEST(ClosedFormOptions, BadSpecsAreUsageErrors) {
  for (const char* spec : {"temporal", "closed-formx", "closed-form:solver=exact", "closed-form:solver",
                           "closed-form:margin=1.5", "closed-form:no_such_key=1", "closed-form:margin=8:max_margin=6",
                           "closed-form:tol=abc", "closed-form:solver=global-cgx", "closed-form:max_iter_global=0",
                           "closed-form:max_iter_global=100001", "closed-form:tol_global=1"})
    EXPECT_THROW(parse_closed_form_options(spec), UsageError) << spec;
}

// Levin's exact solve is CPU-only: asking for it on CUDA is refused when the method is made,
// before any frame is matted (no GPU needed to check it).
TEST(ClosedFormOptions, ExactSolveOnCudaIsRefusedUpFront) {
  EXPECT_THROW(eval::make_matte_method("closed-form:solver=global", Device::CUDA), UsageError);
  EXPECT_NO_THROW(eval::make_matte_method("closed-form:solver=global", Device::CPU));
  EXPECT_NO_THROW(eval::make_matte_method("closed-form", Device::CUDA));
}
