// Free-stream preservation: a uniform state at rest stays uniform (relative change < 1e-12 after
// 100 steps) on stretched grids in 2D and 3D and in axisymmetric geometry.
#include "fluid_test_util.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using namespace shockfrac::fluid::testing;

namespace {

double change_after_100_steps(FluidOptions o) {
  FluidSolver s(o, std::nullopt);
  const Conserved u0 = to_conserved({1000, 0, 0, 0, 1e5}, s.eos());
  const double c0 = s.eos().sound_speed(1000, 1e5);
  for (int n = 0; n < 100; ++n) s.advance(s.stable_dt());
  const IndexBox b = s.grid().interior();
  double worst = 0;
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) {
        const Conserved u = to_conserved(s.cell_state(s.grid().index(i, j, k)), s.eos());
        worst = std::max({worst, std::abs(u.rho - u0.rho) / u0.rho, std::abs(u.E - u0.E) / u0.E,
                          std::abs(u.mx) / (u0.rho * c0), std::abs(u.my) / (u0.rho * c0),
                          std::abs(u.mz) / (u0.rho * c0)});
      }
  return worst;
}

FluidOptions stretched(Geometry g, int dims) {
  FluidOptions o =
      options(g, std::vector<double>(dims, 0.0), std::vector<double>(dims, 4e-3), 0.1e-3);
  o.grid.refine = true;
  o.grid.refine_min.assign(dims, 1e-3);
  o.grid.refine_max.assign(dims, 2e-3);
  o.grid.stretch = 1.15;
  return o;
}

} // namespace

TEST(FreeStream, StretchedPlanar2D) {
  EXPECT_LT(change_after_100_steps(stretched(Geometry::two_d, 2)), 1e-12);
}

TEST(FreeStream, StretchedAxisymmetric) {
  EXPECT_LT(change_after_100_steps(stretched(Geometry::axisymmetric, 2)), 1e-12);
  FluidOptions o = stretched(Geometry::axisymmetric, 2);
  o.scheme.integrator = Integrator::ssprk3;
  o.scheme.flux = FluxScheme::roe;
  EXPECT_LT(change_after_100_steps(o), 1e-12);
}

TEST(FreeStream, Stretched3D) {
  FluidOptions o = stretched(Geometry::three_d, 3);
  o.grid.h = 0.2e-3;
  EXPECT_LT(change_after_100_steps(o), 1e-12);
}
