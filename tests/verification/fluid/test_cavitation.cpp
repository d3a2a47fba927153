// The cavitation cut-off of physics.md 6.3 in whole runs: a tension film between two separating
// columns of water stops the paper's model and runs through with the cut-off (energy balance
// closed by the reported energy), and the free em-lithotripter wave (tail -11 MPa) is never
// clipped at the default p_min.
#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid_test_util.hpp"
#include "support/incident.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using shockfrac::fluid::testing::options;
using shockfrac::fluid::testing::run_to;

namespace {

// Water in a closed 1D box (slip walls at both ends) moving apart from the middle at +-u: the
// middle falls into tension; 900 m/s is well beyond the vacuum limit 2 c0 / (gamma - 1) =
// 566 m/s (at 600 m/s the HLLC scheme stays just above p = -p_inf).
FluidOptions film(CavitationModel model, Integrator integrator, double u) {
  FluidOptions o = options(Geometry::one_d, {0}, {2e-3}, 0.05e-3);
  o.boundary.sides = {SideCondition::slip_wall, SideCondition::slip_wall};
  o.initial.type = InitialType::riemann;
  o.initial.x0 = 1e-3;
  o.initial.left = {1000, -u, 1e5};
  o.initial.right = {1000, u, 1e5};
  o.cavitation.model = model;
  o.scheme.integrator = integrator;
  return o;
}

} // namespace

TEST(CavitationFilm, SeparatingWaterStopsThePapersModel) {
  FluidSolver s(film(CavitationModel::none, Integrator::rk4, 900), std::nullopt);
  EXPECT_THROW(run_to(s, 2e-6), NumericalError);
}

TEST(CavitationFilm, RunsThroughWithTheCutoffAndTheEnergyItAddsClosesTheBalance) {
  for (const Integrator integrator : {Integrator::rk4, Integrator::ssprk3}) {
    for (const double u : {900.0, 600.0, 100.0}) {
      FluidSolver s(film(CavitationModel::cutoff, integrator, u), std::nullopt);
      const Totals t0 = s.totals();
      ASSERT_NO_THROW(run_to(s, 2e-6)) << u;
      EXPECT_NEAR(s.time(), 2e-6, 1e-15);
      const CavitationTally& c = s.cavitation();
      EXPECT_GT(c.clipped_cell_stages, 0u) << u;
      EXPECT_GT(c.energy_added, 0.0) << u;
      EXPECT_NEAR(c.first_clip_position[0], 1e-3, 0.2e-3) << u; // in the middle
      EXPECT_LT(c.first_clip_time, 0.1e-6) << u;
      // Closed box: mass is conserved and the energy changes only by what the clip added.
      const Totals t1 = s.totals();
      EXPECT_NEAR(t1.mass, t0.mass, 1e-13 * t0.mass);
      EXPECT_NEAR(t1.energy - t0.energy, c.energy_added, 1e-12 * t0.energy) << u;
      EXPECT_GT(c.energy_added, 1e3 * 1e-12 * t0.energy) << u; // a check that can fail
      // Every cell stays at or above p_min.
      const auto b = s.grid().interior();
      for (int i = b.lo[0]; i < b.hi[0]; ++i)
        EXPECT_GE(s.cell_state(s.grid().index(i, 0, 0)).p, -27e6 * (1 + 1e-12));
    }
  }
}

namespace {

// The em-lithotripter wave (physics.md 2.5: 52 MPa, tail -11.09 MPa), free, coarse.
double free_wave_clips(Geometry g, double p_min) {
  FluidOptions o = g == Geometry::one_d ? options(g, {-20e-3}, {4e-3}, 0.1e-3)
                                        : options(g, {-20e-3, 0}, {4e-3, 10e-3}, 0.1e-3);
  o.initial.type = InitialType::incident_shock;
  o.cavitation.p_min = p_min;
  ShockOptions shock; // the em-lithotripter approximation by default
  shock.front = -3e-3;
  if (g != Geometry::one_d) shock.radial_profile = waveform::RadialProfile::lithotripter_focal;
  FluidSolver s(o, test::incident(o, shock));
  run_to(s, g == Geometry::one_d ? 8e-6 : 3e-6);
  return double(s.cavitation().clipped_cell_stages);
}

} // namespace

TEST(CavitationFreeWave, TheLithotripterWaveIsNotClippedAtTheDefaultFloor) {
  EXPECT_EQ(free_wave_clips(Geometry::one_d, -27e6), 0.0);
  EXPECT_EQ(free_wave_clips(Geometry::axisymmetric, -27e6), 0.0);
  // A floor above its tail clips it (the check can fail).
  EXPECT_GT(free_wave_clips(Geometry::one_d, -8e6), 0.0);
}
