// The sweep's fast path (fv_operator.cpp, AllActive): blocks (3D: a column of y-rows of one
// slab) whose stencils meet no inactive cell skip the active flags, and give the same bits as the
// masked kernels everywhere (set_fast_path(false)), in a box without a body and in one with an
// inactive ball, where the blocks near the ball take the masked kernels and the others do not.
#include "fluid/boundary.hpp"
#include "fluid/cavitation.hpp"
#include "fluid/fv_operator.hpp"
#include "support/same_bits.hpp"
#include "verification/fluid/fluid_test_util.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using shockfrac::fluid::testing::conserved_fields;
using shockfrac::fluid::testing::options;

using shockfrac::test::same_bits;

namespace {

const StiffenedGas water{6.12, 343e6};

// A pressure bump, steps, a region near p_min and a diverging flow.
Primitive varied(const std::array<double, 3>& x) {
  const double r2 = (x[0] - 0.5e-3) * (x[0] - 0.5e-3) + x[1] * x[1] + x[2] * x[2];
  const double p =
      (x[0] > 0.6e-3 ? -26e6 : 1e5) + 2e7 * std::exp(-r2 / 1e-7) + (x[1] < 0.3e-3 ? 5e6 : 0.0);
  const double rho = 1000.0 * std::pow((p + 343e6) / (1e5 + 343e6), 1 / 6.12);
  return {rho, x[0] > 0.6e-3 ? 300.0 : -300.0, x[2] > 0.4e-3 ? 3.0 : -1.0, 0.5, p};
}

// Blocks of the sweep over `grid`: all of them are fast without a body.
std::size_t fast_blocks_of_empty_box(const Grid& grid, const SchemeOptions& scheme,
                                     const SideConditions& sides, const Primitive& ambient,
                                     const CavitationOptions& cut) {
  FvOperator op(grid, water, scheme, sides, ambient, cut);
  op.set_active(std::vector<std::uint8_t>(grid.storage_cells(), 1));
  return op.fast_blocks();
}

// The sweep's blocks: the fast ones, all of them, and the fast ones there would be if whole
// slabs were masked (a slab whose stencil planes, 3 either way, hold no inactive cell).
struct Blocks {
  std::size_t fast = 0, all = 0, fast_by_slab = 0, slabs = 0;
};

// Two RK4 stages of the fast path against the masked kernels everywhere, for MUSCL and MP5;
// `inactive(x)`: the cells inside a body. Returns the blocks of the MP5 sweep.
Blocks expect_fast_path_bits(bool (*inactive)(const std::array<double, 3>&)) {
  Blocks blocks;
  for (const Limiter limiter : {Limiter::van_leer, Limiter::mp5}) {
    // Rows long enough that the 3D sweep splits y into several columns (fv_operator.cpp).
    FluidOptions o = options(Geometry::three_d, {0, 0, 0}, {10e-3, 2.0e-3, 0.9e-3}, 0.05e-3);
    o.scheme.limiter = limiter;
    const Grid grid(o.geometry, o.grid);
    const auto sides = resolve_sides(o.geometry, o.boundary);
    const Primitive ambient{1000, 0, 0, 0, 1e5};
    const CavitationOptions cut{CavitationModel::cutoff, -27e6};
    Fields u = conserved_fields(grid, water, varied);
    std::vector<std::uint8_t> active(grid.storage_cells(), 1);
    const IndexBox b = grid.interior();
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i)
          if (inactive(grid.centre(grid.index(i, j, k)))) active[grid.index(i, j, k)] = 0;
    const int slabs = grid.cells_per_axis()[2];
    std::vector<bool> plane_has_inactive(std::size_t(slabs), false);
    for (int k = 0; k < slabs; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i)
          if (!active[grid.index(i, j, b.lo[2] + k)]) plane_has_inactive[std::size_t(k)] = true;
    std::size_t whole_slabs_fast = 0;
    for (int s = 0; s < slabs; ++s) {
      bool fast_slab = true;
      for (int k = std::max(0, s - 3); k <= std::min(slabs - 1, s + 3); ++k)
        fast_slab = fast_slab && !plane_has_inactive[std::size_t(k)];
      whole_slabs_fast += fast_slab;
    }
    auto run = [&](bool fast_path, Fields& acc) {
      FvOperator op(grid, water, o.scheme, sides, ambient, cut);
      op.set_fast_path(fast_path);
      op.set_active(active);
      blocks.fast = op.fast_blocks();
      Fields u0 = u, stage;
      acc = make_fields(grid.storage_cells());
      EXPECT_EQ(op.prepare(u0), npos_cell);
      const double dt = 1e-8;
      EXPECT_EQ(
          op.residual_and_update({StageKind::rk4_first, 0, 0, dt / 2, dt / 6, &u0, &stage, &acc}),
          npos_cell);
      EXPECT_EQ(
          op.residual_and_update({StageKind::rk4_mid, 0, 0, dt / 2, dt / 3, &u0, &stage, &acc}),
          npos_cell);
      return op.primitive();
    };
    Fields acc_fast, acc_masked;
    const Fields masked = run(false, acc_masked), fast_w = run(true, acc_fast);
    blocks.all = fast_blocks_of_empty_box(grid, o.scheme, sides, ambient, cut);
    blocks.slabs = std::size_t(slabs);
    blocks.fast_by_slab = whole_slabs_fast * (blocks.all / blocks.slabs);
    long differing = 0;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          for (int f = 0; f < 5; ++f)
            differing += !same_bits(fast_w[f][c], masked[f][c]) ||
                         !same_bits(acc_fast[f][c], acc_masked[f][c]);
        }
    EXPECT_EQ(differing, 0) << int(limiter);
  }
  return blocks;
}

} // namespace

TEST(SweepMasks, TheFastPathGivesTheMaskedKernelsBits) {
  const Blocks blocks = expect_fast_path_bits([](const std::array<double, 3>&) { return false; });
  EXPECT_EQ(blocks.fast, blocks.all);  // no body: every block is fast
  EXPECT_GT(blocks.all, blocks.slabs); // several columns per slab
}

TEST(SweepMasks, OnlyTheBlocksNearABodyTakeTheMaskedKernels) {
  // A ball of radius 0.2 mm (4 cells) at (0.6, 0.2, 0.2) mm: its slabs hold fast blocks too.
  const Blocks blocks = expect_fast_path_bits([](const std::array<double, 3>& x) {
    return std::hypot(x[0] - 0.6e-3, x[1] - 0.2e-3, x[2] - 0.2e-3) < 0.2e-3;
  });
  // The slabs whose stencils meet the ball hold fast blocks away from it (y > 0.55 mm): more
  // than with whole slabs masked, fewer than without the ball.
  EXPECT_GT(blocks.fast, blocks.fast_by_slab);
  EXPECT_LT(blocks.fast, blocks.all);
}
