// Vibration modes with closed-form frequencies (verification.md 4): the free bar with nu = 0
// (f_n = n c_bar / 2L, exact in axisymmetry) and the radial breathing mode of a solid cylinder in
// plane strain (x J0(x) = (1-2nu)/(1-nu) J1(x), x = omega a / C_L): tests the hoop term and axis.
#include "solid/mesh_generation.hpp"
#include "solid_verification.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

/// Frequency from the mean spacing of the zero crossings of signal(model) (Hz).
double frequency(SolidModel& model, const std::function<double(const SolidModel&)>& signal,
                 double t_end) {
  const double dt = model.stable_dt();
  double prev = signal(model), t_first = -1, t_last = -1;
  int crossings = 0;
  while (model.time() < t_end) {
    model.step(dt);
    const double s = signal(model);
    if ((prev < 0) != (s < 0)) {
      const double tc = model.time() - dt * s / (s - prev);
      if (t_first < 0)
        t_first = tc;
      else
        ++crossings;
      t_last = tc;
    }
    prev = s;
  }
  return crossings > 0 ? 0.5 * crossings / (t_last - t_first) : 0.0;
}

} // namespace

TEST(SolidModes, FreeBarWithZeroPoissonRatio) {
  const double L = 10.34e-3;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.material.nu = 0.0;
  SolidModel model(axisymmetric_rectangle(L, 1e-3, 80, 4), o);
  std::vector<double> v(2 * model.nodes(), 0.0);
  for (std::size_t i = 0; i < model.nodes(); ++i)
    v[2 * i] = std::cos(std::numbers::pi * model.mesh().nodes[i][0] / L);
  model.set_velocity(v);
  const double exact = model.material().c_bar() / (2 * L);
  const double f = frequency(
      model,
      [](const SolidModel& m) {
        return m.sample("ux", {0.0, 0.5e-3, 0.0});
      },
      4.2 / exact);
  std::printf("[ solid ] free bar nu = 0: f1 = %.2f kHz (exact %.2f kHz), error %.3f %%\n",
              f * 1e-3, exact * 1e-3, 100 * (f / exact - 1));
  EXPECT_NEAR(f / exact, 1.0, 0.005);
}

TEST(SolidModes, RadialBreathingModeOfASolidCylinder) {
  const double a = 4.715e-3, h = 0.1e-3, x1 = 2.091415;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  SolidModel model(axisymmetric_rectangle(h, a, 1, static_cast<int>(a / h)), o);
  model.add_roller("proximal"); // one element thick with both ends on rollers: u_x = 0
  model.add_roller("distal");
  std::vector<double> v(2 * model.nodes(), 0.0);
  for (std::size_t i = 0; i < model.nodes(); ++i)
    v[2 * i + 1] = std::cyl_bessel_j(1.0, x1 * model.mesh().nodes[i][1] / a);
  model.set_velocity(v);
  const double exact = x1 * model.material().C_L() / (2 * std::numbers::pi * a);
  const double f = frequency(
      model,
      [a](const SolidModel& m) {
        return m.sample("uy", {0.5 * 0.1e-3, a, 0.0});
      },
      4.2 / exact);
  std::printf("[ solid ] radial breathing mode: f1 = %.2f kHz (exact %.2f kHz), error %.3f %%\n",
              f * 1e-3, exact * 1e-3, 100 * (f / exact - 1));
  EXPECT_NEAR(exact, 292.46e3, 0.05e3);
  EXPECT_NEAR(f / exact, 1.0, 0.005);
}
