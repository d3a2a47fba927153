// The fluid stage gives the same bits on any thread count (fv_operator.cpp). In 3D the sweep's
// columns, and with them the span of each face kernel call, follow the thread count; every face
// must therefore take the same arithmetic wherever a span ends (the SIMD path's reciprocal-root
// square root, not the scalar one) and wherever its neighbours in a vector stand (MP5's
// fallback next to inactive cells).
#include "fluid/boundary.hpp"
#include "fluid/cavitation.hpp"
#include "fluid/fv_operator.hpp"
#include "verification/fluid/fluid_test_util.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using shockfrac::fluid::testing::options;

namespace {

const StiffenedGas water{6.12, 343e6};

// A pressure bump, a region near p_min, a shear and a diverging flow.
Primitive varied(const std::array<double, 3>& x) {
  const double r2 = (x[0] - 0.5e-3) * (x[0] - 0.5e-3) + x[1] * x[1] + x[2] * x[2];
  const double p =
      (x[0] > 0.8e-3 ? -26e6 : 1e5) + 4e7 * std::exp(-r2 / 1e-7) + (x[1] < 0.3e-3 ? 5e6 : 0.0);
  const double rho = 1000.0 * std::pow((p + 343e6) / (1e5 + 343e6), 1 / 6.12);
  return {rho, x[0] > 0.8e-3 ? 300.0 : -300.0, x[2] > 0.4e-3 ? 3.0 : -1.0, 0.5 + 1e3 * x[1], p};
}

struct Stage {
  Fields w, acc;
};

// Two RK4 stages on `threads` threads, with a sphere of inactive cells (a body).
Stage two_stages(Limiter limiter, int threads) {
  omp_set_num_threads(threads);
  FluidOptions o = options(Geometry::three_d, {0, 0, 0}, {1.2e-3, 1.0e-3, 0.9e-3}, 0.03e-3);
  o.scheme.limiter = limiter;
  const Grid grid(o.geometry, o.grid);
  EXPECT_TRUE(grid.parallel());
  const auto sides = resolve_sides(o.geometry, o.boundary);
  const Primitive ambient{1000, 0, 0, 0, 1e5};
  const CavitationOptions cut{CavitationModel::cutoff, -27e6};
  Fields u = make_fields(grid.storage_cells());
  std::vector<std::uint8_t> active(grid.storage_cells(), 1);
  for (std::size_t c = 0; c < grid.storage_cells(); ++c) {
    const auto x = grid.centre(c);
    const Conserved q = to_conserved(varied(x), water);
    u[0][c] = q.rho, u[1][c] = q.mx, u[2][c] = q.my, u[3][c] = q.mz, u[4][c] = q.E;
    const double d2 = (x[0] - 0.7e-3) * (x[0] - 0.7e-3) + (x[1] - 0.5e-3) * (x[1] - 0.5e-3) +
                      (x[2] - 0.3e-3) * (x[2] - 0.3e-3);
    if (d2 < 0.2e-3 * 0.2e-3) active[c] = 0;
  }
  FvOperator op(grid, water, o.scheme, sides, ambient, cut);
  op.set_active(active);
  Fields u0 = u, stage;
  Stage s;
  s.acc = make_fields(grid.storage_cells());
  op.prepare(u0);
  const double dt = 2e-9;
  op.residual_and_update({StageKind::rk4_first, 0, 0, dt / 2, dt / 6, &u0, &stage, &s.acc});
  op.residual_and_update({StageKind::rk4_mid, 0, 0, dt / 2, dt / 3, &u0, &stage, &s.acc});
  s.w = op.primitive();
  return s;
}

long differing_values(const Stage& a, const Stage& b) {
  long n = 0;
  for (int f = 0; f < 5; ++f)
    for (std::size_t c = 0; c < a.w[f].size(); ++c)
      n += std::memcmp(&a.w[f][c], &b.w[f][c], sizeof(double)) != 0 ||
           std::memcmp(&a.acc[f][c], &b.acc[f][c], sizeof(double)) != 0;
  return n;
}

} // namespace

TEST(ThreadCount, ThreeDStagesGiveTheSameBitsOnOneTwoAndThreeThreads) {
  for (const Limiter limiter : {Limiter::van_leer, Limiter::mp5}) {
    const Stage one = two_stages(limiter, 1);
    for (const int threads : {2, 3})
      EXPECT_EQ(differing_values(one, two_stages(limiter, threads)), 0)
          << "limiter " << int(limiter) << ", " << threads << " threads";
  }
  omp_set_num_threads(1);
}
