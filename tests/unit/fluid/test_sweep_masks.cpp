// The sweep's fast path (fv_operator.cpp, AllActive): slabs whose stencils meet no inactive cell
// skip the active flags, and give the same bits as the masked kernels. The masked run marks
// inactive one corner ghost per z-plane, a cell no stencil reads, so that every slab takes the
// masked path with the same physics.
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

} // namespace

TEST(SweepMasks, SlabsWithoutInactiveCellsGiveTheMaskedKernelsBits) {
  for (const Limiter limiter : {Limiter::van_leer, Limiter::mp5}) {
    FluidOptions o = options(Geometry::three_d, {0, 0, 0}, {1.2e-3, 1.0e-3, 0.9e-3}, 0.1e-3);
    o.scheme.limiter = limiter;
    const Grid grid(o.geometry, o.grid);
    const auto sides = resolve_sides(o.geometry, o.boundary);
    const Primitive ambient{1000, 0, 0, 0, 1e5};
    const CavitationOptions cut{CavitationModel::cutoff, -27e6};
    Fields u = conserved_fields(grid, water, varied);
    // Two RK4 stages with the fast path (all active) and with the masked kernels everywhere.
    auto run = [&](bool masked, Fields& acc) {
      FvOperator op(grid, water, o.scheme, sides, ambient, cut);
      std::vector<std::uint8_t> active(grid.storage_cells(), 1);
      const int planes = grid.storage_extent()[2];
      if (masked)
        for (int k = 0; k < planes; ++k) active[grid.index(0, 0, k)] = 0;
      op.set_active(active);
      Fields u0 = u, stage;
      acc = make_fields(grid.storage_cells());
      EXPECT_EQ(op.prepare(u0), npos_cell);
      const double dt = 2e-8;
      EXPECT_EQ(
          op.residual_and_update({StageKind::rk4_first, 0, 0, dt / 2, dt / 6, &u0, &stage, &acc}),
          npos_cell);
      EXPECT_EQ(
          op.residual_and_update({StageKind::rk4_mid, 0, 0, dt / 2, dt / 3, &u0, &stage, &acc}),
          npos_cell);
      return op.primitive();
    };
    Fields acc_fast, acc_masked;
    const Fields fast = run(false, acc_fast), masked = run(true, acc_masked);
    const IndexBox b = grid.interior();
    long differing = 0;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          for (int f = 0; f < 5; ++f)
            differing += !same_bits(fast[f][c], masked[f][c]) ||
                         !same_bits(acc_fast[f][c], acc_masked[f][c]);
        }
    EXPECT_EQ(differing, 0) << int(limiter);
  }
}
