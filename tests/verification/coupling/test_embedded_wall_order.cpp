// Spatial order of the embedded-boundary flux (physics.md 3.2): a linear acoustic pulse reflects
// from a rigid wall that sits inside a cell, at several sub-cell offsets. The exact answer is the
// incident pulse plus its mirror image about the wall; the first-order flux (W* on the crossed
// face) puts the wall on the face, (theta - 1/2) h from where it is, the second-order flux (W* of
// the state reconstructed at the crossing, interpolated to the face from the cell behind,
// fluid_solid_riemann.hpp) puts it where it is at every theta.
// Also in axisymmetry: the radial mode of a rigid tube whose bore sits inside a cell.
// The fluid interior runs MP5 (fifth order on this pulse), so the wall's error dominates the L1
// error from 100 cells up (with van Leer the interior's own second-order error blurs the first
// pair: second-order orders 1.77-1.98, first-order 1.08-1.91 measured).
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"
#include "support/wall_tube.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

namespace shockfrac::coupling {
namespace {

constexpr double rho0 = 1000.0, p0 = 1e5, gam = 6.12, p_inf = 343e6;
const double c0 = std::sqrt(gam * (p0 + p_inf) / rho0);
constexpr double a = 1e3, xc = -2e-3, w = 0.3e-3; // Pa, m: a linear Gaussian pulse
constexpr double fluid_length = 5e-3;             // m of fluid in front of the wall at x = 0
const double t_end = 2.0 * -xc / c0;              // the reflected pulse back at xc

double gauss(double x) {
  return a * std::exp(-(x - xc) * (x - xc) / (w * w));
}

// L1 error of p (over the pulse's amplitude and the fluid length) after the reflection; the wall
// at x = 0 sits `offset` of a cell past the last face before it.
double reflection_error(int cells, double offset, InterfaceOrder order, fluid::Limiter limiter) {
  const double h = fluid_length / cells;
  const fluid::FluidOptions fo = test::wall_tube(fluid_length, cells, offset, limiter);
  fluid::FluidSolver fluid(fo, std::nullopt);
  fluid.set_state([](const std::array<double, 3>& x) {
    const double dp = gauss(x[0]);
    return fluid::Primitive{rho0 + dp / (c0 * c0), dp / (rho0 * c0), 0, 0, p0 + dp};
  });
  // A bar so heavy (rho 1e12 kg/m3) that the pulse cannot move it: a rigid wall.
  solid::SolidOptions so;
  so.damage.model = solid::DamageModel::none;
  so.material.rho = 1e12;
  solid::SolidModel wall(solid::bar_mesh(1e-3, 10), so);
  StaggeredIntegrator run(fluid, wall, {order, 0.25});
  while (run.time() < t_end * (1 - 1e-14)) run.step(std::min(run.stable_dt(), t_end - run.time()));
  double err = 0.0;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int i = b.lo[0]; i < b.hi[0]; ++i) {
    const std::size_t c = fluid.grid().index(i, 0, 0);
    const double x = fluid.grid().centre(c)[0];
    if (!fluid.active()[c]) continue;
    const double exact = gauss(x - c0 * t_end) + gauss(-x - c0 * t_end);
    err += std::abs(fluid.cell_state(c).p - p0 - exact) * h;
  }
  return err / (a * fluid_length);
}

// The three orders of four resolutions (h = 50, 25, 12.5, 6.25 um; the pulse half-width is 6 to
// 48 cells) at a sub-cell offset of the wall.
std::array<double, 3> orders(double offset, InterfaceOrder order) {
  std::array<double, 4> e{};
  for (int k = 0; k < 4; ++k) e[k] = reflection_error(100 << k, offset, order, fluid::Limiter::mp5);
  const std::array<double, 3> o{std::log2(e[0] / e[1]), std::log2(e[1] / e[2]),
                                std::log2(e[2] / e[3])};
  const double theta = offset < 0.5 ? offset + 0.5 : offset - 0.5;
  std::printf("wall at offset %.1f (theta %.1f), %s-order flux: L1 %.3e %.3e %.3e %.3e, orders "
              "%.2f %.2f %.2f\n",
              offset, theta, order == InterfaceOrder::first ? "first" : "second", e[0], e[1], e[2],
              e[3], o[0], o[1], o[2]);
  return o;
}

// Offsets 0.2, 0.4, 0.8: theta 0.7, 0.9, 0.3 (an active cell centre on either side of the wall
// cell's centre). Measured: second order 2.12 2.13 2.00, 2.13 2.15 1.88, 2.08 1.93 1.77; first
// order 1.00-1.28 (the coarse pair reads above 1 where the interior's error still counts). The
// finest pair at theta 0.3 (and 0.1, below) drops as the error nears about 6e-5 at 800 cells,
// which is not the time step's (CFL 0.2 reads the same to three digits): 1.7 there, 1.8 on the
// rest. Broken on purpose: the face state from W_i instead of the cell behind (the former
// W_i + (W* - W_i) / (2 max(theta, 0.25)) form) reads 1.31 1.06 1.03, 1.00 0.99 1.01 and
// 1.29 1.10 1.03, and fails. (The star of W_i instead of the crossing state passes here: in 1D
// the face state alone decides, test_embedded_wall_angle.cpp shows where the star matters.)
TEST(EmbeddedWallOrder, SecondOrderFluxIsSecondOrderFirstOrderFluxFirstOrder) {
  for (double offset : {0.2, 0.4, 0.8}) {
    const auto second = orders(offset, InterfaceOrder::second);
    for (int k = 0; k < 3; ++k) EXPECT_GE(second[k], k == 2 && offset > 0.5 ? 1.7 : 1.8) << offset;
    const auto first = orders(offset, InterfaceOrder::first);
    for (double o : first) EXPECT_GT(o, 0.85) << offset;
    for (double o : first) EXPECT_LT(o, 1.5) << offset;
    EXPECT_LT(first[2], 1.15) << offset;
  }
}

// A wall 0.1 of a cell past the fluid cell's centre (theta 0.1): the face state comes from the
// cell behind and W* (a factor 1.5 / 1.1 of extrapolation), so no small theta divides anything.
// Measured 2.00 1.73 1.44 (the former W_i + (W* - W_i) / (2 max(theta, 0.25)) read 1.07 1.02
// 1.01: the wall (0.25 - theta) h from where it is). The finest pair meets the floor of the test
// above; bounds 1.8, 1.6, 1.3 sit above every first-order reading. Broken on purpose: the former
// face state reads 1.17 1.02 1.00 and fails all three.
TEST(EmbeddedWallOrder, SecondOrderFluxAtSmallTheta) {
  const auto o = orders(0.6, InterfaceOrder::second);
  EXPECT_GE(o[0], 1.8);
  EXPECT_GE(o[1], 1.6);
  EXPECT_GE(o[2], 1.3);
}

// The first radial mode of water in a rigid tube (verification.md 6): p' = a J0(k r) cos(w t),
// k R = 3.831706, w = c0 k; the wall r = R sits `offset` of a cell past a radial face. A heavy
// tube (rho 1e12 kg/m3) from x = 0 to 3 mm holds the mode, open at both ends; the error is read
// over 1.2 < x < 1.8 mm after half a period (0.57 us), before the ends' disturbance (0.82 mm
// at c0) arrives. Returns the r-weighted L1 error of p over a and the cell size.
std::pair<double, double> tube_mode_error(int cells, double offset, InterfaceOrder order) {
  const double R = 1e-3, kR = 3.831706, k = kR / R, omega = c0 * k, L = 3e-3;
  const double h = R / (cells + offset), t = std::numbers::pi / omega;
  fluid::FluidOptions fo;
  fo.geometry = Geometry::axisymmetric;
  fo.grid.h = h;
  const int nx = int(std::ceil(3.8e-3 / h));
  fo.grid.min = {-0.4e-3, 0.0};
  fo.grid.max = {-0.4e-3 + nx * h, (cells + 5) * h};
  fo.initial.type = fluid::InitialType::ambient;
  fo.scheme.limiter = fluid::Limiter::mp5;
  fo.boundary.sides[3] = fluid::SideCondition::slip_wall;
  fluid::FluidSolver fluid(fo, std::nullopt);
  fluid.set_state([&](const std::array<double, 3>& x) {
    const double dp = x[0] > 0 && x[0] < L && x[1] < R ? a * std::cyl_bessel_j(0.0, k * x[1]) : 0;
    return fluid::Primitive{rho0 + dp / (c0 * c0), 0, 0, 0, p0 + dp};
  });
  solid::Mesh tube = solid::axisymmetric_rectangle(L, 1e-3, 30, 10);
  for (auto& node : tube.nodes) node[1] += R;
  solid::tag_cylinder_faces(tube, L, 2 * (R + 1e-3)); // every face wetted, the bore lateral
  solid::SolidOptions so;
  so.damage.model = solid::DamageModel::none;
  so.material.rho = 1e12;
  solid::SolidModel wall(std::move(tube), so);
  StaggeredIntegrator run(fluid, wall, {order, 0.25});
  while (run.time() < t * (1 - 1e-14)) run.step(std::min(run.stable_dt(), t - run.time()));
  double err = 0.0, volume = 0.0;
  const fluid::IndexBox b = fluid.grid().interior();
  for (int j = b.lo[1]; j < b.hi[1]; ++j)
    for (int i = b.lo[0]; i < b.hi[0]; ++i) {
      const std::size_t c = fluid.grid().index(i, j, 0);
      const auto x = fluid.grid().centre(c);
      if (!fluid.active()[c] || x[0] < 1.2e-3 || x[0] > 1.8e-3 || x[1] > R) continue;
      const double exact = a * std::cyl_bessel_j(0.0, k * x[1]) * std::cos(omega * t);
      err += std::abs(fluid.cell_state(c).p - p0 - exact) * x[1];
      volume += x[1];
    }
  return {err / (a * volume), h};
}

// 10, 20, 40 cells across the bore (theta 0.7 and 0.3). Measured: second order 2.09 2.11 and
// 2.10 2.05, first order 1.01-1.25. Broken on purpose: the former face state reads 1.26 1.07 and
// 1.25 1.09 and fails.
TEST(EmbeddedWallOrder, RadialModeInATube) {
  for (double offset : {0.2, 0.8})
    for (auto order : {InterfaceOrder::first, InterfaceOrder::second}) {
      std::array<std::pair<double, double>, 3> e{};
      for (int k = 0; k < 3; ++k) e[k] = tube_mode_error(10 << k, offset, order);
      auto o = [&](int k) {
        return std::log(e[k].first / e[k + 1].first) / std::log(e[k].second / e[k + 1].second);
      };
      std::printf("tube wall at offset %.1f, %s-order flux: L1 %.3e %.3e %.3e, orders %.2f %.2f\n",
                  offset, order == InterfaceOrder::first ? "first" : "second", e[0].first,
                  e[1].first, e[2].first, o(0), o(1));
      for (int k = 0; k < 2; ++k) {
        if (order == InterfaceOrder::second) {
          EXPECT_GE(o(k), 1.8) << offset;
        } else {
          EXPECT_GT(o(k), 0.85) << offset;
          EXPECT_LT(o(k), 1.5) << offset;
        }
      }
    }
}

} // namespace
} // namespace shockfrac::coupling
