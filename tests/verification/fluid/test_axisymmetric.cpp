// Axisymmetric checks: the exact rigid-cylinder acoustic mode p' = A J0(k r) cos(omega t) with
// k R = 3.831706 (verification.md 6; tests the source term and the axis), and a cylindrically
// symmetric pressure bump computed axisymmetrically and on a 3D quarter domain.
#include "fluid_test_util.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::fluid;
using namespace shockfrac::fluid::testing;

namespace {
constexpr double rho0 = 1000, p0 = 1e5, gam = 6.12, pinf = 343e6;
const double c0 = std::sqrt(gam * (p0 + pinf) / rho0);
} // namespace

TEST(Axisymmetric, RigidCylinderModeFrequency) {
  const double R = 5e-3, kR = 3.831706, A = 1e4;
  const double k = kR / R, f_exact = c0 * k / (2 * std::numbers::pi);
  FluidOptions o = options(Geometry::axisymmetric, {0, 0}, {0.4e-3, R}, 0.1e-3);
  o.boundary.sides = {SideCondition::slip_wall,
                      SideCondition::slip_wall,
                      std::nullopt,
                      SideCondition::slip_wall,
                      std::nullopt,
                      std::nullopt};
  FluidSolver s(o, std::nullopt);
  s.set_state([&](const std::array<double, 3>& x) {
    const double dp = A * std::cyl_bessel_j(0.0, k * x[1]);
    return Primitive{rho0 + dp / (c0 * c0), 0, 0, 0, p0 + dp};
  });
  // Upward zero crossings of the pressure near the axis over about three periods.
  std::vector<double> crossings;
  double t_prev = 0, p_prev = A;
  const double dt = 0.5 * s.stable_dt();
  while (s.time() < 3.2 / f_exact) {
    s.advance(dt);
    const double p = s.sample({0.2e-3, 0.05e-3, 0}).p - p0;
    if (p_prev < 0 && p >= 0)
      crossings.push_back(t_prev + (s.time() - t_prev) * (-p_prev) / (p - p_prev));
    t_prev = s.time();
    p_prev = p;
  }
  ASSERT_GE(crossings.size(), 2u);
  const double period = (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  std::printf("cylinder mode: f = %.2f kHz, exact %.2f kHz (%.3f %%)\n", 1e-3 / period,
              1e-3 * f_exact, 100 * (1 / period - f_exact) / f_exact);
  EXPECT_NEAR(1 / period, f_exact, 0.01 * f_exact);
  // The source term matters: without it the mode would not be J0; its frequency bound is tight.
  EXPECT_NEAR(f_exact, 176.74e3, 0.01e3);
}

namespace {

// Pressure at a probe over time for a bump p' = A exp(-((x-x0)^2 + r^2)/w^2) at rest.
std::vector<double> bump_history(Geometry g, double h, const std::array<double, 3>& probe) {
  const double A = 1e6, x0 = 2e-3, w = 0.4e-3;
  FluidOptions o = g == Geometry::axisymmetric ? options(g, {0, 0}, {4e-3, 2e-3}, h)
                                               : options(g, {0, 0, 0}, {4e-3, 2e-3, 2e-3}, h);
  FluidSolver s(o, std::nullopt);
  s.set_state([&](const std::array<double, 3>& x) {
    const double r2 = x[1] * x[1] + x[2] * x[2];
    const double dp = A * std::exp(-((x[0] - x0) * (x[0] - x0) + r2) / (w * w));
    return Primitive{rho0 * std::pow((p0 + dp + pinf) / (p0 + pinf), 1 / gam), 0, 0, 0, p0 + dp};
  });
  std::vector<double> history;
  const double dt = 2e-9; // the same instants in both runs
  for (int n = 1; n * dt <= 0.6e-6 + 1e-15; ++n) {
    s.advance(dt);
    if (n % 10 == 0) history.push_back((s.sample(probe).p - p0) / A);
  }
  return history;
}

} // namespace

TEST(Axisymmetric, AgreesWithThreeDimensionalQuarterDomain) {
  const double r = 0.6e-3;
  const std::array<double, 3> probe_ax{2.5e-3, r, 0};
  const std::array<double, 3> probe_3d{2.5e-3, r / std::sqrt(2.0), r / std::sqrt(2.0)};
  const auto ax = bump_history(Geometry::axisymmetric, 0.1e-3, probe_ax);
  const auto ax_fine = bump_history(Geometry::axisymmetric, 0.05e-3, probe_ax);
  const auto q3 = bump_history(Geometry::three_d, 0.1e-3, probe_3d);
  double diff = 0, disc = 0, peak = 0;
  for (std::size_t n = 0; n < ax.size(); ++n) {
    diff = std::max(diff, std::abs(ax[n] - q3[n]));
    disc = std::max(disc, std::abs(ax[n] - ax_fine[n]));
    peak = std::max(peak, std::abs(ax_fine[n]));
  }
  std::printf("bump probe: peak %.3f A, |axi - 3D| %.4f A, |axi(h) - axi(h/2)| %.4f A\n", peak,
              diff, disc);
  EXPECT_GT(peak, 0.05); // the wave reaches the probe
  // Same problem, same h: the two discretisations differ by less than twice the axisymmetric
  // solution's own discretisation error (estimated from h and h/2).
  EXPECT_LT(diff, 2 * disc + 1e-3);
  EXPECT_LT(diff, 0.05 * peak + 1e-3);
}
