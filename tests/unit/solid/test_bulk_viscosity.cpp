// Optional bulk viscosity: off by default, a constant reduced stable step, a viscous pressure only
// in compression, and a compression faster than the step allows stops the run.
#include "core/error.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

SolidModel disc(const BulkViscosityOptions& bv) {
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.bulk_viscosity = bv;
  return SolidModel(axisymmetric_rectangle(1e-3, 1e-3, 10, 10), o);
}

/// Uniform axial compression (rate < 0) or extension (rate > 0): v_x = rate x, 1/s.
void set_axial_rate(SolidModel& m, double rate) {
  std::vector<double> v(2 * m.nodes(), 0.0);
  for (std::size_t i = 0; i < m.nodes(); ++i) v[2 * i] = rate * m.mesh().nodes[i][0];
  m.set_velocity(v);
}

} // namespace

TEST(BulkViscosity, OffByDefaultAndReducesTheStepByAConstantFactor) {
  EXPECT_FALSE(SolidOptions{}.bulk_viscosity.enabled());
  SolidModel plain = disc({}), viscous = disc({0.06, 1.5});
  const double ratio = viscous.stable_dt() / plain.stable_dt();
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 0.95);
  set_axial_rate(viscous, -1e4);
  const double before = viscous.stable_dt();
  viscous.step(before);
  EXPECT_DOUBLE_EQ(viscous.stable_dt(), before); // equal steps stay possible
}

TEST(BulkViscosity, ActsOnlyInCompression) {
  for (double rate : {-1e4, 1e4}) {
    SolidModel plain = disc({}), viscous = disc({0.06, 1.5});
    set_axial_rate(plain, rate);
    set_axial_rate(viscous, rate);
    plain.step(viscous.stable_dt());
    viscous.step(viscous.stable_dt());
    const auto fp = plain.internal_force(), fv = viscous.internal_force();
    double diff = 0.0, scale = 0.0;
    for (std::size_t d = 0; d < fp.size(); ++d)
      diff = std::max(diff, std::abs(fv[d] - fp[d])), scale = std::max(scale, std::abs(fp[d]));
    if (rate < 0)
      EXPECT_GT(diff, 1e-3 * scale) << "compression: the viscous pressure adds a force";
    else
      EXPECT_EQ(diff, 0.0) << "extension: no viscous force";
  }
}

TEST(BulkViscosity, CompressionFasterThanTheStepAllowsStopsTheRun) {
  SolidModel viscous = disc({0.06, 1.5});
  set_axial_rate(viscous, -0.1 * viscous.material().C_L() / 1e-4); // h |d| / C_L = 0.1
  EXPECT_THROW(viscous.step(viscous.stable_dt()), NumericalError);
}
