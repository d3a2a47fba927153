// Spatial order of the embedded-boundary flux against an elastic wall (physics.md 3.2, 3.3): a
// linear acoustic pulse in water meets a BegoStone bar whose face x = 0 sits inside a fluid cell at
// several sub-cell offsets. The exact answer is the incident pulse plus its reflection with the
// acoustic coefficient R = (Z2 - Z1) / (Z2 + Z1) (verification.md 3) in the water, and the
// transmitted stress sigma_xx = -T f(x c0 / C_L - c0 t), T = 2 Z2 / (Z1 + Z2), in the bar (Z2 =
// rho C_L: the 1D bar is in uniaxial strain). Unlike the rigid wall (test_embedded_wall_order.cpp)
// the wall moves under the load the fluid gives it (the star pressure at the crossing), so the
// load's accuracy enters both answers. The bar (12 mm, elements of the fluid's cell size) is long
// enough that its far end's echo comes back after the end.
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"
#include "support/wall_tube.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <optional>

namespace shockfrac::coupling {
namespace {

constexpr double rho0 = 1000.0, p0 = 1e5, gam = 6.12, p_inf = 343e6;
const double c0 = std::sqrt(gam * (p0 + p_inf) / rho0);
constexpr double a = 1e3, xc = -2e-3, w = 0.3e-3; // Pa, m: a linear Gaussian pulse
constexpr double fluid_length = 5e-3;             // m of fluid in front of the bar's face x = 0
const double t_end = 2.0 * -xc / c0;              // the reflected pulse back at xc
constexpr double bar_length = 12e-3; // m: its far end's echo (5.8 us at C_L) comes after t_end

double gauss(double x) {
  return a * std::exp(-(x - xc) * (x - xc) / (w * w));
}

struct Errors {
  double reflected = 0.0;   // L1 of p' in the water over a and the fluid length
  double transmitted = 0.0; // L1 of sigma_xx in the bar over T a and the bar's length
  // How far ahead of the exact one the transmitted pulse runs, as a lead of the load in time, in
  // units of h / c0 (the pulse's centroid in the bar, over C_L).
  double load_lead = 0.0;
};

// The errors after the reflection with `cells` fluid cells over fluid_length (elements of the same
// size in the bar), the bar's face `offset` of a cell past the last fluid face before it.
Errors elastic_wall_errors(int cells, double offset, InterfaceOrder order) {
  const double h = fluid_length / cells;
  const fluid::FluidOptions fo = test::wall_tube(fluid_length, cells, offset, fluid::Limiter::mp5);
  fluid::FluidSolver fluid(fo, std::nullopt);
  fluid.set_state([](const std::array<double, 3>& x) {
    const double dp = gauss(x[0]);
    return fluid::Primitive{rho0 + dp / (c0 * c0), dp / (rho0 * c0), 0, 0, p0 + dp};
  });
  solid::SolidOptions so;
  so.damage.model = solid::DamageModel::none;
  const int elements = int(std::lround(bar_length / h));
  solid::SolidModel bar(solid::bar_mesh(bar_length, elements), so);
  StaggeredIntegrator run(fluid, bar, {order, 0.25});
  while (run.time() < t_end * (1 - 1e-14)) run.step(std::min(run.stable_dt(), t_end - run.time()));
  const double Z1 = rho0 * c0, Z2 = bar.material().rho * bar.material().C_L();
  const double R = (Z2 - Z1) / (Z2 + Z1), T = 2 * Z2 / (Z2 + Z1);
  Errors e;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int i = b.lo[0]; i < b.hi[0]; ++i) {
    const std::size_t c = fluid.grid().index(i, 0, 0);
    const double x = fluid.grid().centre(c)[0];
    if (!fluid.active()[c]) continue;
    const double exact = gauss(x - c0 * t_end) + R * gauss(-x - c0 * t_end);
    e.reflected += std::abs(fluid.cell_state(c).p - p0 - exact) * h;
  }
  e.reflected /= a * fluid_length;
  // The transmitted pulse: the wall pressure T f(-c0 t) runs into the bar at C_L as the stress
  // sigma_xx(x, t) = -T f(x c0 / C_L - c0 t), read at the element centroids.
  const double CL = bar.material().C_L();
  double m0 = 0.0, m1 = 0.0, x0 = 0.0, x1 = 0.0; // first moments of the pulse, computed and exact
  for (std::size_t k = 0; k < bar.elements(); ++k) {
    const double x = bar.centroid(k)[0], exact = -T * gauss(x * c0 / CL - c0 * t_end);
    e.transmitted += std::abs(bar.stress(k)[0] - exact) * bar.element_volume(k);
    m0 += bar.stress(k)[0], m1 += x * bar.stress(k)[0], x0 += exact, x1 += x * exact;
  }
  e.load_lead = (m1 / m0 - x1 / x0) / CL * c0 / h;
  e.transmitted /= T * a * bar_length;
  return e;
}

std::array<double, 3> orders(const std::array<double, 4>& e) {
  return {std::log2(e[0] / e[1]), std::log2(e[1] / e[2]), std::log2(e[2] / e[3])};
}

// Offsets 0.2 and 0.8 (theta 0.7 and 0.3), h = 50, 25, 12.5, 6.25 um (6 to 48 cells per pulse
// half-width). First-order flux: both answers first order (reflected 1.01-1.28, transmitted
// 1.01-1.16), the load (W* of the cell state) running (theta - 1/2) h / c0 ahead at every
// resolution (within 0.001 of 0.2 and -0.2): the timing of a wall on the crossed face. Second-order
// flux: the flux and the load share one star state, that of the state reconstructed at the
// crossing (fluid_solid_riemann.hpp), and both answers are second order: reflected 2.25 2.06 1.90
// and 2.06 1.87 1.80, transmitted 2.18 2.02 2.02 and 2.44 2.10 1.95, the lead within 0.002 h / c0
// at every resolution. Bounds: 1.8, and 1.7 on the finest reflected pair at theta 0.3 (the rigid
// wall's floor, test_embedded_wall_order.cpp), 0.05 h / c0 on the lead. Broken on purpose: the
// face state from W_i (the former W_i + (W* - W_i) / (2 theta)) makes the reflected wave first
// order (1.32 1.04 1.00 and 1.33 1.08 1.01) and fails; the former scheme as a whole (that face
// state and the load of W* of W_i) also leads by theta - 1/2 and fails the lead.
TEST(EmbeddedElasticWall, ReflectedWaveAndTransmittedStress) {
  for (double offset : {0.2, 0.8}) {
    const double theta = offset < 0.5 ? offset + 0.5 : offset - 0.5;
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
      const bool second = order == InterfaceOrder::second;
      std::array<double, 4> r{}, t{}, lead{};
      for (int k = 0; k < 4; ++k) {
        const Errors e = elastic_wall_errors(100 << k, offset, order);
        r[k] = e.reflected, t[k] = e.transmitted, lead[k] = e.load_lead;
        if (second)
          EXPECT_NEAR(e.load_lead, 0.0, 0.05) << offset << " " << k;
        else
          EXPECT_NEAR(e.load_lead, theta - 0.5, 0.03) << offset << " " << k;
      }
      const auto o = orders(r), ot = orders(t);
      std::printf("elastic wall at offset %.1f (theta %.1f), %s-order flux: reflected L1 %.3e "
                  "%.3e %.3e %.3e, orders %.2f %.2f %.2f; transmitted L1 %.3e %.3e %.3e %.3e, "
                  "orders %.2f %.2f %.2f; load lead %.3f %.3f %.3f %.3f h/c0\n",
                  offset, theta, second ? "second" : "first", r[0], r[1], r[2], r[3], o[0], o[1],
                  o[2], t[0], t[1], t[2], t[3], ot[0], ot[1], ot[2], lead[0], lead[1], lead[2],
                  lead[3]);
      if (second) {
        for (int k = 0; k < 3; ++k) EXPECT_GE(o[k], k == 2 && theta < 0.5 ? 1.7 : 1.8) << offset;
        for (double x : ot) EXPECT_GE(x, 1.8) << offset;
      } else {
        for (double x : o) EXPECT_GT(x, 0.85) << offset;
        for (double x : o) EXPECT_LT(x, 1.5) << offset;
        EXPECT_LT(o[2], 1.15) << offset;
        for (double x : ot) EXPECT_GT(x, 0.85) << offset;
        for (double x : ot) EXPECT_LT(x, 1.25) << offset;
      }
    }
  }
}

} // namespace
} // namespace shockfrac::coupling
