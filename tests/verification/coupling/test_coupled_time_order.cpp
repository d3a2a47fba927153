// Temporal order of the staggered coupling (physics.md 3.5) on the quantities it governs: the
// wall load (mean pressure on the proximal face) and the solid stress at a depth, for a smooth
// pulse on an elastic slab, 1D and axisymmetric. Fixed grid and mesh, 4 step sizes dt, dt/2,
// dt/4, dt/8 that all land on the output time; the Richardson differences give two orders.
// The fluid runs without a limiter: a limiter (van Leer, MP5) makes the semi-discrete operator
// non-differentiable where it switches, and at one instant the load then carries switching noise
// of ~1e-5 of its value (measured: differences -13.5, +31.7, +4.8 Pa on 2.3 MPa with van Leer),
// far below the coupling's own error (the lagged variant's 4.7 kPa) but above the second-order
// differences, so the order of the load cannot be read there (issue 20's 0.117).
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <optional>

namespace shockfrac::coupling {
namespace {

constexpr double rho0 = 1000.0, p0 = 1e5, gam = 6.12, p_inf = 343e6;
constexpr double t_out = 1.2e-6; // s: the pulse's peak left the wall 0.17 us before

// A right-running simple wave (exact isentrope, u = 2 (c - c0) / (gamma - 1)): a 2 MPa Gaussian
// of half-width 0.4 mm centred 1.5 mm in front of the wall (1 ppm of its peak at the wall).
fluid::Primitive pulse(double x) {
  const double xc = -1.5e-3, w = 0.4e-3, a = 2e6;
  const double p = p0 + a * std::exp(-(x - xc) * (x - xc) / (w * w));
  const double rho = rho0 * std::pow((p + p_inf) / (p0 + p_inf), 1.0 / gam);
  const double c = std::sqrt(gam * (p + p_inf) / rho), c0 = std::sqrt(gam * (p0 + p_inf) / rho0);
  return {rho, 2.0 * (c - c0) / (gam - 1.0), 0.0, 0.0, p};
}

struct Variant {
  Geometry geometry = Geometry::one_d;
  InterfaceOrder order = InterfaceOrder::second;
  bool predict = true; // the wall velocity of the loads predicted to their time level
  fluid::Limiter limiter = fluid::Limiter::none;
};

struct Probe {
  double load = 0.0;   // Pa, mean gauge pressure on the proximal face
  double stress = 0.0; // Pa, sigma_xx on the axis 0.5 mm deep
};

fluid::FluidOptions water(const Variant& v) {
  fluid::FluidOptions o;
  o.geometry = v.geometry;
  o.initial.type = fluid::InitialType::ambient;
  o.scheme.limiter = v.limiter;
  // The wall (x = 0) 0.3 of a cell past a face (theta = 0.8): the two interface variants differ.
  if (v.geometry == Geometry::one_d) {
    o.grid.h = 0.04e-3;
    o.grid.min = {-6e-3 - 0.3 * o.grid.h};
    o.grid.max = {6e-3};
  } else {
    o.grid.h = 0.1e-3;
    o.grid.min = {-4e-3 - 0.3 * o.grid.h, 0.0};
    o.grid.max = {4e-3, 2.5e-3};
    o.boundary.sides[3] = fluid::SideCondition::slip_wall; // r = 2.5 mm: the plane wave is exact
  }
  return o;
}

solid::SolidModel slab(const Variant& v) {
  solid::SolidOptions so;
  so.damage.model = solid::DamageModel::none;
  if (v.geometry == Geometry::one_d) return {solid::bar_mesh(4e-3, 40), so};
  so.body.length = 3e-3;
  so.body.diameter = 3e-3;
  so.h = 0.1e-3;
  return {so, v.geometry};
}

double proximal_load(const solid::SolidModel& s, const std::vector<double>& p) {
  double force = 0.0, area = 0.0;
  for (const auto& f : s.wetted_faces()) {
    if (f.tag != solid::FaceTag::proximal) continue;
    for (int g = 0; g < f.n_gauss; ++g) {
      force += p[f.first_gauss + g] * f.gauss[g].weight;
      area += f.gauss[g].weight;
    }
  }
  return force / area;
}

Probe run(const Variant& v, int steps) {
  fluid::FluidSolver fluid(water(v), std::nullopt);
  fluid.set_state([](const std::array<double, 3>& x) { return pulse(x[0]); });
  solid::SolidModel solid = slab(v);
  StaggeredOptions o{v.order, 0.25};
  o.predict_wall_velocity = v.predict;
  StaggeredIntegrator coupled(fluid, solid, o);
  const double dt = t_out / steps;
  for (int k = 0; k < steps; ++k) coupled.step(dt);
  EXPECT_EQ(coupled.last_substeps(), 1);
  return {proximal_load(solid, coupled.loads()), solid.sample("sigma_xx", {0.5e-3, 0, 0})};
}

struct Orders {
  std::array<double, 2> load{}, stress{};
};

// Runs at coarsest, 2x, 4x and 8x as many steps: three differences d_k of consecutive runs, two
// orders log2(d_k / d_(k+1)) (the coarse and the fine pair).
Orders time_orders(const Variant& v, int coarsest) {
  std::array<Probe, 4> r;
  for (int k = 0; k < 4; ++k) r[k] = run(v, coarsest << k);
  Orders o;
  for (int k = 0; k < 2; ++k) {
    o.load[k] =
        std::log2(std::abs(r[k].load - r[k + 1].load) / std::abs(r[k + 1].load - r[k + 2].load));
    o.stress[k] = std::log2(std::abs(r[k].stress - r[k + 1].stress) /
                            std::abs(r[k + 1].stress - r[k + 2].stress));
  }
  std::printf("%s, interface %s, wall velocity %s, limiter %d (%d..%d steps):\n",
              v.geometry == Geometry::one_d ? "1D" : "axisymmetric",
              v.order == InterfaceOrder::first ? "first" : "second",
              v.predict ? "predicted" : "lagged", int(v.limiter), coarsest, coarsest << 3);
  std::printf("  load %.9g %.9g %.9g %.9g Pa, differences %.3g %.3g %.3g, orders %.3f %.3f\n",
              r[0].load, r[1].load, r[2].load, r[3].load, r[0].load - r[1].load,
              r[1].load - r[2].load, r[2].load - r[3].load, o.load[0], o.load[1]);
  std::printf("  stress %.9g %.9g %.9g %.9g Pa, differences %.3g %.3g %.3g, orders %.3f %.3f\n",
              r[0].stress, r[1].stress, r[2].stress, r[3].stress, r[0].stress - r[1].stress,
              r[1].stress - r[2].stress, r[2].stress - r[3].stress, o.stress[0], o.stress[1]);
  return o;
}

// Coarsest runs: 1D 100 steps of 12 ns (fluid CFL 0.43, one solid step each); axisymmetric 240
// steps of 5 ns (the axis triangles' stable step is 13 ns: one solid step each). With the
// second-order embedded wall's face state from the cell behind (fluid_solid_riemann.hpp) 120
// axisymmetric steps are not yet asymptotic: the load's coarse pair read 1.32 (then 2.03).
constexpr int coarsest_1d = 100, coarsest_axi = 240;

void expect_second_order(const Orders& o) {
  for (int k = 0; k < 2; ++k) {
    EXPECT_GE(o.load[k], 1.8) << "load, pair " << k;
    EXPECT_GE(o.stress[k], 1.8) << "stress, pair " << k;
  }
}

// The wall velocity of the loads half a step behind (StaggeredOptions::predict_wall_velocity
// false) is first order: the check that the measure can fail. About 1 (0.99-1.02 measured on the
// fine pairs; a coarse pair reads up to 1.33 in axisymmetry, still far from 2). The axisymmetric
// stress reads 0.67, 0.86 (load 0.998, 0.999): with e(dt) = C1 dt + C2 dt^2 a pair's order is
// 1 + log2((1 + r) / (1 + r / 2)), r = C2 dt / C1 at the coarser dt, and r = -0.34 halving gives
// both; [0.6, 1.4] holds for -0.39 <= r <= 0.9, and a second-order stress (2) still fails.
void expect_first_order(const Orders& o) {
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(o.load[k], 0.8) << "load, pair " << k;
    EXPECT_LT(o.load[k], 1.4) << "load, pair " << k;
    EXPECT_GT(o.stress[k], 0.6) << "stress, pair " << k;
    EXPECT_LT(o.stress[k], 1.4) << "stress, pair " << k;
  }
}

TEST(CoupledTimeOrder, SlabIsSecondOrderWithBothInterfaceVariants1D) {
  for (auto order : {InterfaceOrder::first, InterfaceOrder::second})
    expect_second_order(time_orders({Geometry::one_d, order, true}, coarsest_1d));
}

TEST(CoupledTimeOrder, LaggedWallVelocityIsFirstOrder1D) {
  expect_first_order(time_orders({Geometry::one_d, InterfaceOrder::second, false}, coarsest_1d));
}

TEST(CoupledTimeOrder, SlabIsSecondOrderWithBothInterfaceVariantsAxisymmetric) {
  for (auto order : {InterfaceOrder::first, InterfaceOrder::second})
    expect_second_order(time_orders({Geometry::axisymmetric, order, true}, coarsest_axi));
}

TEST(CoupledTimeOrder, LaggedWallVelocityIsFirstOrderAxisymmetric) {
  expect_first_order(
      time_orders({Geometry::axisymmetric, InterfaceOrder::second, false}, coarsest_axi));
}

} // namespace
} // namespace shockfrac::coupling
