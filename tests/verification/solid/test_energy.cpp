// Energy conservation of the undamped, unloaded central-difference scheme: total energy drifts
// < 0.5 % over 10,000 steps (axisymmetric and 3D slice), from a smooth initial velocity.
#include "solid/mesh_generation.hpp"
#include "solid_verification.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

double energy_drift(SolidModel& model, double L, int steps) {
  const int nc = model.components();
  std::vector<double> v(nc * model.nodes(), 0.0);
  for (std::size_t i = 0; i < model.nodes(); ++i) {
    const auto& x = model.mesh().nodes[i];
    v[nc * i] = 1.0 * std::cos(std::numbers::pi * x[0] / L); // m/s
    v[nc * i + 1] = 0.3 * std::sin(std::numbers::pi * x[0] / L) * x[1] / L;
  }
  model.set_velocity(v);
  const double E0 = model.kinetic_energy() + model.strain_energy();
  double drift = 0.0;
  const double dt = model.stable_dt();
  for (int n = 0; n < steps; ++n) {
    model.step(dt);
    const double E = model.kinetic_energy() + model.strain_energy();
    drift = std::max(drift, std::abs(E - E0) / E0);
  }
  EXPECT_GT(model.strain_energy(), 0.0);
  return drift;
}

} // namespace

TEST(SolidEnergy, AxisymmetricDriftBelowHalfPercent) {
  SolidOptions o;
  o.damage.model = DamageModel::none;
  const double L = 2e-3;
  SolidModel model(axisymmetric_rectangle(L, 1e-3, 20, 10), o);
  const double drift = energy_drift(model, L, 10000);
  std::printf("[ solid ] energy drift, axisymmetric, 10000 steps: %.4f %%\n", 100 * drift);
  EXPECT_LT(drift, 0.005);
}

TEST(SolidEnergy, SliceDriftBelowHalfPercent) {
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.body.length = 2e-3, o.body.diameter = 2e-3, o.h = 0.3e-3;
  SolidModel model(o, Geometry::three_d);
  const double drift = energy_drift(model, 2e-3, 10000);
  std::printf("[ solid ] energy drift, 3D slice (%zu tets), 10000 steps: %.4f %%\n",
              model.elements(), 100 * drift);
  EXPECT_LT(drift, 0.005);
}

// Bulk viscosity only dissipates: a standing wave 40 elements long loses 7.6 % in 10 us (about
// 10 periods), the price of the linear term on resolved motion. E_k + E_s read at whole steps is
// not an invariant of the central-difference scheme (E_k from the velocities estimated at t^n):
// it oscillates from step to step. That oscillation, measured on the same wave without
// viscosity, bounds any one-step growth with it.
TEST(SolidEnergy, AxisymmetricWithBulkViscosityOnlyDissipates) {
  const double L = 2e-3;
  struct Run {
    double E0 = 0, E = 0, growth = 0, t = 0;
  };
  auto run = [&](BulkViscosityOptions q) {
    SolidOptions o;
    o.damage.model = DamageModel::none;
    o.bulk_viscosity = q;
    SolidModel model(axisymmetric_rectangle(L, 1e-3, 20, 10), o);
    const int nc = model.components();
    std::vector<double> v(nc * model.nodes(), 0.0);
    for (std::size_t i = 0; i < model.nodes(); ++i)
      v[nc * i] = std::cos(std::numbers::pi * model.mesh().nodes[i][0] / L); // m/s
    model.set_velocity(v);
    Run r;
    r.E0 = r.E = model.kinetic_energy() + model.strain_energy();
    for (int n = 0; n < 1000; ++n) {
      model.step(model.stable_dt());
      const double En = model.kinetic_energy() + model.strain_energy();
      r.growth = std::max(r.growth, (En - r.E) / r.E0);
      r.E = En;
    }
    r.t = model.time();
    return r;
  };
  const Run viscous = run({0.06, 1.5}), inviscid = run({});
  std::printf("[ solid ] bulk viscosity (0.06, 1.5), axisymmetric, 1000 steps (%.1f us): energy "
              "loss %.3f %%, largest one-step growth %.2e of E0 (without viscosity %.2e)\n",
              viscous.t * 1e6, 100 * (viscous.E0 - viscous.E) / viscous.E0, viscous.growth,
              inviscid.growth);
  EXPECT_LT(viscous.E, viscous.E0);
  EXPECT_LE(viscous.growth, inviscid.growth);
  EXPECT_GT(inviscid.growth, 0.0); // the oscillation the bound stands on
  EXPECT_GT(viscous.E, 0.9 * viscous.E0);
}
