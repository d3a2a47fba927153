// The cavitation cut-off of physics.md 6.3 on the fluid side: the pointwise clip (scalar and
// SIMD), the operator's face fallback, the wall star pressure floor, the stage clip of the solver
// with its count and energy, and bit-identity with model none when nothing clips.
#include "core/error.hpp"
#include "fluid/cavitation.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/fv_operator.hpp"
#include "fluid/wall_riemann.hpp"
#include "support/same_bits.hpp"
#include "verification/fluid/fluid_test_util.hpp"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::fluid;
using shockfrac::fluid::testing::options;

using shockfrac::test::same_bits;

namespace {

const StiffenedGas water{6.12, 343e6};
constexpr double p_min = -27e6;

Conserved state(double rho, double u, double v, double p) {
  return to_conserved({rho, u, v, 0.0, p}, water);
}

} // namespace

TEST(CavitationClip, RaisesPressureKeepsDensityAndVelocityAddsExactEnergy) {
  const Conserved u = state(998.3, 12.5, -3.25, -40e6);
  const double p = to_primitive(u, water).p;
  ASSERT_LT(p, p_min);
  const Conserved c = clip_conserved(u, water, p_min);
  EXPECT_TRUE(same_bits(c.rho, u.rho));
  EXPECT_TRUE(same_bits(c.mx, u.mx));
  EXPECT_TRUE(same_bits(c.my, u.my));
  EXPECT_TRUE(same_bits(c.mz, u.mz));
  // Energy per volume added: exactly (p_min - p) / (gamma - 1).
  EXPECT_EQ(c.E, u.E + (p_min - p) / (water.gamma - 1.0));
  const Primitive q = to_primitive(c, water);
  EXPECT_NEAR(q.p, p_min, 1e-15 * water.gamma * water.p_inf * 16);
  EXPECT_TRUE(same_bits(q.u, to_primitive(u, water).u));
  EXPECT_TRUE(same_bits(q.v, to_primitive(u, water).v));
}

TEST(CavitationClip, StatesAboveTheFloorAreBitIdentical) {
  for (const double p : {-26.9e6, -11e6, 0.0, 1e5, 52e6, 1e9}) {
    const Conserved u = state(1001.7, -7.0, 2.0, p);
    const Conserved c = clip_conserved(u, water, p_min);
    EXPECT_EQ(std::memcmp(&u, &c, sizeof u), 0) << p;
  }
}

TEST(CavitationClip, VectorLanesMatchTheScalarKernelAndSkipInactiveOrNonFinite) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const double p[8] = {-40e6, -27e6, -26e6, 1e5, -300e6, -inf, nan, -30e6};
  const double active[8] = {1, 1, 1, 1, 1, 1, 1, 0};
  double clipped[8], lift[8];
  for (int k = 0; k < 8; k += simd::lanes) {
    const auto r = clip_pressure(simd::load(p + k), p_min, simd::load(active + k) > 0.0);
    simd::store(clipped + k, r.p);
    simd::store(lift + k, r.lift);
  }
  for (int k = 0; k < 8; ++k) {
    const auto s = clip_pressure(p[k], p_min, active[k] > 0.0);
    EXPECT_TRUE(same_bits(s.p, clipped[k]) || (std::isnan(s.p) && std::isnan(clipped[k]))) << k;
    EXPECT_TRUE(same_bits(s.lift, lift[k])) << k;
  }
  EXPECT_EQ(clipped[0], p_min);
  EXPECT_EQ(lift[0], p_min + 40e6);
  EXPECT_EQ(clipped[4], p_min); // below -p_inf is clipped too
  EXPECT_TRUE(same_bits(clipped[2], p[2]));
  EXPECT_EQ(lift[2], 0.0);
  EXPECT_EQ(clipped[5], -inf); // left for the admissibility check to report
  EXPECT_TRUE(std::isnan(clipped[6]));
  EXPECT_EQ(clipped[7], -30e6); // inactive cells do not change
  EXPECT_EQ(lift[7], 0.0);
}

TEST(CavitationWallRiemann, StarPressureIsHeldAtTheFloor) {
  // Receding at 600 m/s (vacuum from 566.04 m/s): none throws, the cut-off gives p_min.
  EXPECT_THROW(wall_riemann({1000, 0, 1e5}, 600.0, water), NumericalError);
  const WallStar v = wall_riemann({1000, 0, 1e5}, 600.0, water, p_min);
  EXPECT_EQ(v.p, p_min);
  EXPECT_NEAR(v.rho, 1000 * std::pow((p_min + 343e6) / (1e5 + 343e6), 1 / 6.12), 1e-9);
  EXPECT_FALSE(v.shock);
  // +100 m/s: -127.4 MPa without the floor (verification.md 1), p_min with it.
  EXPECT_NEAR(wall_riemann({1000, 0, 1e5}, 100.0, water).p, -1.27427062e8, 1e2);
  EXPECT_EQ(wall_riemann({1000, 0, 1e5}, 100.0, water, p_min).p, p_min);
  // Above the floor nothing changes, bit for bit.
  for (const double uw : {-100.0, -1.0, 0.0, 1.0, 10.0}) {
    const WallStar a = wall_riemann({1000, 0, 1e5}, uw, water);
    const WallStar b = wall_riemann({1000, 0, 1e5}, uw, water, p_min);
    EXPECT_TRUE(same_bits(a.p, b.p) && same_bits(a.rho, b.rho)) << uw;
    EXPECT_GE(b.p, p_min);
  }
}

// A pressure ramp (rho uniform, at rest) falling through p_min, before any stage: where a van
// Leer face value lies below p_min the cut-off falls back to the cell averages, i.e. the
// first-order fluxes; well above it nothing changes, bit for bit.
TEST(CavitationFaces, ReconstructionBelowTheFloorFallsBackToTheCellAverage) {
  FluidOptions o = options(Geometry::one_d, {0}, {4e-3}, 0.1e-3); // 40 cells
  const Grid grid(o.geometry, o.grid);
  const auto sides = resolve_sides(o.geometry, o.boundary);
  const Primitive ambient{1000, 0, 0, 0, 1e5};
  const int g = grid.ghosts()[0], n = grid.cells_per_axis()[0];
  // -25.7 MPa in cell 19, -28 MPa in cell 20: from cell 21 on, both faces lie below p_min.
  auto pressure = [](int i) { return 10e6 - 1.5e6 * i - 0.02e6 * i * i; };
  Fields u = make_fields(grid.storage_cells());
  for (int s = 0; s < int(grid.storage_cells()); ++s) {
    const Conserved c = to_conserved({1000, 0, 0, 0, pressure(s - g)}, water);
    u[0][s] = c.rho, u[1][s] = c.mx, u[2][s] = c.my, u[3][s] = c.mz, u[4][s] = c.E;
  }
  auto residual = [&](Limiter limiter, CavitationModel model) {
    SchemeOptions scheme;
    scheme.limiter = limiter;
    FvOperator op(grid, water, scheme, sides, ambient, {model, p_min});
    EXPECT_EQ(op.prepare(u), npos_cell);
    Fields r = make_fields(grid.storage_cells());
    op.residual(r);
    return r;
  };
  const auto cut = residual(Limiter::van_leer, CavitationModel::cutoff);
  const auto none = residual(Limiter::van_leer, CavitationModel::none);
  const auto first = residual(Limiter::none, CavitationModel::cutoff);
  // Cells well above the floor (faces >= 2 cells from the boundary and from the crossing).
  for (int f = 0; f < 5; ++f)
    for (int i = 3; i < 17; ++i) EXPECT_TRUE(same_bits(cut[f][g + i], none[f][g + i])) << i;
  // Cells whose faces are both below p_min: first order with the cut-off, MUSCL without (the
  // mass residual shows it most: first-order faces jump, MUSCL faces nearly do not).
  for (int i = 21; i < n - 3; ++i) {
    for (int f = 0; f < 5; ++f) EXPECT_EQ(cut[f][g + i], first[f][g + i]) << f << " " << i;
    EXPECT_GT(std::abs(cut[0][g + i] - none[0][g + i]), 0.1 * std::abs(cut[0][g + i])) << i;
  }
}

TEST(CavitationSolver, UniformTensionIsClippedEveryStageWithTheExactEnergy) {
  for (const Integrator integrator : {Integrator::rk4, Integrator::ssprk3}) {
    FluidOptions o = options(Geometry::axisymmetric, {0, 0}, {1.2e-3, 0.8e-3}, 0.1e-3);
    o.scheme.integrator = integrator;
    o.boundary.sides = {SideCondition::slip_wall, SideCondition::slip_wall, std::nullopt,
                        SideCondition::slip_wall};
    FluidSolver s(o, std::nullopt);
    const double p = -35e6, rho = 1000.0;
    s.set_state([&](const std::array<double, 3>&) { return Primitive{rho, 0, 0, 0, p}; });
    const double e0 = s.totals().energy, dt = 0.5 * s.stable_dt();
    s.advance(dt);
    // A uniform state at rest has no residual: every stage clips every cell.
    const auto& c = s.cavitation();
    EXPECT_EQ(c.clipped_cell_stages, std::uint64_t(s.stages_per_step()) * s.cells());
    const double volume = std::numbers::pi * 0.8e-3 * 0.8e-3 * 1.2e-3; // full body
    const double expected = volume * (p_min - p) / (6.12 - 1.0);
    EXPECT_NEAR(c.energy_added, expected, 1e-12 * expected);
    EXPECT_NEAR(s.totals().energy - e0, expected, 1e-9 * std::abs(e0));
    // The first stage's state: t + dt / 2 (RK4) or t + dt (SSP-RK3).
    EXPECT_DOUBLE_EQ(c.first_clip_time, integrator == Integrator::rk4 ? dt / 2 : dt);
    for (std::size_t k = 0; k < s.grid().storage_cells(); ++k) {
      if (!s.grid().is_interior(k)) continue;
      const Primitive q = s.cell_state(k);
      EXPECT_EQ(q.rho, rho);
      EXPECT_NEAR(q.p, p_min, 1e-6);
      EXPECT_NEAR(q.u, 0.0, 1e-9);
    }
  }
}

TEST(CavitationSolver, NothingClippedIsBitIdenticalToModelNone) {
  for (const Limiter limiter : {Limiter::van_leer, Limiter::mp5}) {
    auto run = [&](CavitationModel model) {
      FluidOptions o = options(Geometry::axisymmetric, {0, 0}, {3e-3, 1.5e-3}, 0.05e-3);
      o.scheme.limiter = limiter;
      o.cavitation.model = model;
      FluidSolver s(o, std::nullopt);
      s.set_state([](const std::array<double, 3>& x) {
        const double r2 = (x[0] - 1.5e-3) * (x[0] - 1.5e-3) + x[1] * x[1];
        return Primitive{1000, 0, 0, 0, 1e5 + 20e6 * std::exp(-r2 / 0.1e-6) - 10e6 * (x[0] > 2e-3)};
      });
      for (int k = 0; k < 5; ++k) s.advance(s.stable_dt());
      EXPECT_EQ(s.cavitation().clipped_cell_stages, 0u);
      std::vector<double> out;
      for (std::size_t k = 0; k < s.grid().storage_cells(); ++k)
        if (s.grid().is_interior(k)) {
          const Primitive q = s.cell_state(k);
          out.insert(out.end(), {q.rho, q.u, q.v, q.p});
        }
      return out;
    };
    const auto a = run(CavitationModel::cutoff), b = run(CavitationModel::none);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  }
}

TEST(CavitationSolver, InvalidFloorIsRefusedNamingTheKey) {
  FluidOptions o = options(Geometry::one_d, {0}, {1e-3}, 0.1e-3);
  for (const double bad : {-343e6, -400e6, 1e5, 1e6}) {
    o.cavitation.p_min = bad;
    try {
      FluidSolver s(o, std::nullopt);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("fluid.cavitation.p_min"), std::string::npos);
    }
  }
  o.cavitation.model = CavitationModel::none; // unused without the cut-off
  EXPECT_NO_THROW((FluidSolver{o, std::nullopt}));
}
