// The embedded boundary's residual terms in the fused stage update (fv_operator.hpp): they change
// only their own cells, bit for bit elsewhere, and there add to the stored residual, each cell's
// in order: U0 + d (R + terms) to round-off (the kernels' floating-point contraction may differ
// by an ulp between the two sweeps; physics is unchanged).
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

Primitive varied(const std::array<double, 3>& x) {
  const double r2 = (x[0] - 0.5e-3) * (x[0] - 0.5e-3) + x[1] * x[1] + x[2] * x[2];
  const double p = 1e5 + 2e7 * std::exp(-r2 / 1e-7);
  const double rho = 1000.0 * std::pow((p + 343e6) / (1e5 + 343e6), 1 / 6.12);
  return {rho, x[0] > 0.6e-3 ? 30.0 : -30.0, x[2] > 0.4e-3 ? 3.0 : -1.0, 0.5, p};
}

} // namespace

TEST(StageTerms, TermsAddToTheirCellsResidualsOnly) {
  for (const Limiter limiter : {Limiter::van_leer, Limiter::mp5}) {
    FluidOptions o = options(Geometry::three_d, {0, 0, 0}, {1.2e-3, 1.0e-3, 0.9e-3}, 0.1e-3);
    o.scheme.limiter = limiter;
    const Grid grid(o.geometry, o.grid);
    const auto sides = resolve_sides(o.geometry, o.boundary);
    const Primitive ambient{1000, 0, 0, 0, 1e5};
    FvOperator op(grid, water, o.scheme, sides, ambient, {CavitationModel::cutoff, -27e6});
    // A block of inactive cells, and terms on the cells around it (two on some cells).
    std::vector<std::uint8_t> active(grid.storage_cells(), 1);
    std::vector<int> term_count(grid.storage_cells(), 0);
    const IndexBox b = grid.interior();
    std::vector<CellTerm> terms;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          const int di = i - b.lo[0], dj = j - b.lo[1], dk = k - b.lo[2];
          if (di >= 4 && di < 8 && dj < 4 && dk < 3) {
            active[c] = 0;
          } else if (di >= 3 && di < 9 && dj < 5 && dk < 4) {
            term_count[c] = 1 + (di + dj) % 2;
            for (int n = 0; n < term_count[c]; ++n)
              terms.push_back({c,
                               {1e3 * (n + 1), -2e8 * (di + 1), 3e8 * (dj + 1), 1e7 * (dk + 1),
                                5e10 / (n + 1)}});
          }
        }
    op.set_active(active);
    Fields u = conserved_fields(grid, water, varied);
    ASSERT_EQ(op.prepare(u), npos_cell);
    Fields r = make_fields(grid.storage_cells());
    op.residual(r);
    for (const CellTerm& t : terms) {
      r[0][t.cell] += t.dudt.rho, r[1][t.cell] += t.dudt.mx, r[2][t.cell] += t.dudt.my;
      r[3][t.cell] += t.dudt.mz, r[4][t.cell] += t.dudt.E;
    }
    const double d = 1e-8;
    auto stage_of = [&](std::span<const CellTerm> with) {
      Fields u0 = u, stage = make_fields(grid.storage_cells()), acc;
      EXPECT_EQ(op.prepare(u0), npos_cell);
      EXPECT_EQ(op.residual_and_update({StageKind::ssp_first, 0, 0, d, 0, &u0, &stage, &acc}, with),
                npos_cell);
      return stage;
    };
    const Fields plain = stage_of({}), with_terms = stage_of(terms);
    long differing = 0, off = 0;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = grid.index(i, j, k);
          for (int f = 0; f < 5; ++f) {
            if (term_count[c] == 0) {
              differing += !same_bits(with_terms[f][c], plain[f][c]);
              continue;
            }
            const double expected = u[f][c] + d * r[f][c];
            off += std::abs(with_terms[f][c] - expected) >
                   4e-16 * (std::abs(u[f][c]) + std::abs(d * r[f][c]));
            differing += same_bits(with_terms[f][c], plain[f][c]); // every term shows
          }
        }
    EXPECT_EQ(differing, 0) << int(limiter);
    EXPECT_EQ(off, 0) << int(limiter);
  }
}
