// Smooth acoustic pulse in 1D: second-order convergence of the L1 error against the linear
// exact solution (MUSCL), fourth order and more (MP5 with RK4); far-field reflection of a normal
// pulse leaving the domain.
#include "fluid_test_util.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;
using namespace shockfrac::fluid::testing;

namespace {

constexpr double L = 10e-3, rho0 = 1000, p0 = 1e5, gam = 6.12, pinf = 343e6;
const double c0 = std::sqrt(gam * (p0 + pinf) / rho0);

// A right-running linear pulse p' = a exp(-((x - xc)/w)^2), u' = p'/(rho0 c0), rho' = p'/c0^2.
Primitive pulse(double x, double a, double xc, double w) {
  const double dp = a * std::exp(-(x - xc) * (x - xc) / (w * w));
  return {rho0 + dp / (c0 * c0), dp / (rho0 * c0), 0, 0, p0 + dp};
}

double pulse_l1(int cells, Limiter limiter) {
  FluidOptions o = options(Geometry::one_d, {0}, {L}, L / cells);
  o.scheme.limiter = limiter;
  o.boundary.far_field = FarField::outflow;
  FluidSolver s(o, std::nullopt);
  const double a = 1e3, xc = 4e-3, w = 0.5e-3, t = 2e-6;
  s.set_state([&](const std::array<double, 3>& x) { return pulse(x[0], a, xc, w); });
  run_to(s, t);
  double err = 0;
  const IndexBox b = s.grid().interior();
  for (int i = b.lo[0]; i < b.hi[0]; ++i) {
    const std::size_t c = s.grid().index(i, 0, 0);
    err += std::abs(s.cell_state(c).p - pulse(s.grid().centre(c)[0] - c0 * t, a, xc, w).p);
  }
  return err / cells / a;
}

// The same pulse as an exact simple wave: isentropic density, u = 2 (c - c0) / (gamma - 1).
Primitive simple_pulse(double x, double a, double xc, double w) {
  const double p = p0 + a * std::exp(-(x - xc) * (x - xc) / (w * w));
  const double rho = rho0 * std::pow((p + pinf) / (p0 + pinf), 1 / gam);
  const double c = std::sqrt(gam * (p + pinf) / rho);
  return {rho, 2 * (c - c0) / (gam - 1), 0, 0, p};
}

} // namespace

TEST(AcousticPulse, SecondOrderConvergence) {
  // Both pairs of 400, 800 and 1600 cells (the pulse's half-width w is 20 to 80 cells). At 200
  // cells (10 per w) the limiter still clips the peak over a sizeable share of the pulse: the
  // pair 200/400 reads 1.76 (van Leer) and 1.75 (MC), reported only.
  for (Limiter l : {Limiter::van_leer, Limiter::mc}) {
    const double e0 = pulse_l1(200, l), e1 = pulse_l1(400, l), e2 = pulse_l1(800, l),
                 e3 = pulse_l1(1600, l);
    std::printf("acoustic pulse L1 (limiter %d): %.3e %.3e %.3e %.3e, orders %.2f %.2f %.2f\n",
                int(l), e0, e1, e2, e3, order(e0, e1), order(e1, e2), order(e2, e3));
    EXPECT_GE(order(e1, e2), 1.8);
    EXPECT_GE(order(e2, e3), 1.8);
  }
  // First order without a limiter (none): the order test must be able to tell.
  const double f2 = pulse_l1(400, Limiter::none), f3 = pulse_l1(800, Limiter::none);
  EXPECT_LT(order(f2, f3), 1.3);
}

TEST(AcousticPulse, Mp5ConvergesAtFourthOrderOrMore) {
  const double e1 = pulse_l1(100, Limiter::mp5), e2 = pulse_l1(200, Limiter::mp5),
               e3 = pulse_l1(400, Limiter::mp5);
  std::printf("acoustic pulse L1 (MP5): %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3,
              order(e1, e2), order(e2, e3));
  EXPECT_GE(order(e1, e2), 3.8);
  EXPECT_GE(order(e2, e3), 3.8);
  // At 200 cells (10 cells per pulse width) MP5 is more accurate than van Leer at 800.
  EXPECT_LT(e2, pulse_l1(800, Limiter::van_leer));
}

TEST(FarField, NormalPulseLeavesWithoutReflection) {
  auto residual_after_exit = [](SideCondition right) {
    FluidOptions o = options(Geometry::one_d, {0}, {L}, L / 400);
    o.boundary.sides[1] = right;
    o.boundary.sides[0] = SideCondition::non_reflecting;
    FluidSolver s(o, std::nullopt);
    const double a = 1e6; // 1 MPa
    s.set_state(
        [&](const std::array<double, 3>& x) { return simple_pulse(x[0], a, 7e-3, 0.3e-3); });
    run_to(s, 5e-3 / c0); // the pulse centre is now 2 mm past the boundary
    return s.totals().max_overpressure / a;
  };
  const double nr = residual_after_exit(SideCondition::non_reflecting);
  const double out = residual_after_exit(SideCondition::outflow);
  const double wall = residual_after_exit(SideCondition::slip_wall);
  std::printf("far-field reflection of a 1 MPa normal pulse: non-reflecting %.2e, outflow %.2e, "
              "wall %.2f\n",
              nr, out, wall);
  EXPECT_LT(nr, 1e-4);
  EXPECT_LT(out, 5e-4);
  EXPECT_GT(wall, 0.9); // the measure sees a reflection when there is one
}
