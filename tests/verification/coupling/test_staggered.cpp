// Coupled FIVER runs against exact answers (verification.md 3, issue 5): plane transmission into
// a slab (transmitted stress, arrival, reflection), quiescence of a body at rest in fluid at rest,
// exact loads of a uniform pressure per face.
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"
#include "support/incident.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <optional>
#include <vector>

namespace shockfrac::coupling {
namespace {

fluid::FluidOptions water_1d(double lo, double hi, double h) {
  fluid::FluidOptions o;
  o.geometry = Geometry::one_d;
  o.grid.min = {lo};
  o.grid.max = {hi};
  o.grid.h = h;
  o.cfl = 0.5;
  return o;
}

solid::SolidOptions stone() {
  solid::SolidOptions s;
  s.damage.model = solid::DamageModel::none;
  return s;
}

// A bar so heavy (rho 1e12 kg/m3, Z2 ~ 1e5 Z1) that the fluid cannot move it: a rigid wall, or a
// piston at the velocity it is given.
solid::SolidModel heavy_bar(double length, double h, double velocity) {
  solid::SolidOptions so = stone();
  so.material.rho = 1e12;
  solid::SolidModel bar(solid::bar_mesh(length, int(std::lround(length / h))), so);
  bar.set_velocity(std::vector<double>(bar.nodes(), velocity));
  return bar;
}

// The position of the first crossing of p = level (Pa) scanning from x0 towards x1 (m).
double crossing(const fluid::FluidSolver& fluid, double x0, double x1, double level) {
  const double dx = (x1 - x0) / 20000;
  double p_prev = fluid.sample({x0, 0, 0}).p;
  for (int i = 1; i <= 20000; ++i) {
    const double x = x0 + i * dx, p = fluid.sample({x, 0, 0}).p;
    if ((p - level) * (p_prev - level) <= 0.0) return x - dx * (p - level) / (p - p_prev);
    p_prev = p;
  }
  return std::nan("");
}

// A 20 MPa (gauge) shock on a rigid wall: p* = 40.66 MPa gauge (verification.md 3), the wall
// load is the star pressure and the slab does not move.
TEST(Coupled, RigidWallReflectsShock) {
  const double h = 0.02e-3;
  auto fo = water_1d(-6e-3, 4e-3, h);
  fo.initial.type = fluid::InitialType::riemann;
  fo.initial.x0 = -1e-3;
  fo.initial.left = {1009.298122, 13.5738450, 20.1e6}; // behind a 20 MPa shock (Hugoniot)
  fluid::FluidSolver fluid(fo, std::nullopt);
  solid::SolidModel wall = heavy_bar(2e-3, h, 0.0);
  StaggeredIntegrator run(fluid, wall, {InterfaceOrder::second, 0.25});
  while (run.time() < 1.5e-6) run.step(run.stable_dt());
  const double p_wall = run.loads()[0], p_near = fluid.sample({-0.2e-3, 0, 0}).p - 1e5;
  // The reflected shock left the wall at t_hit = 1 mm / 1473.42 m/s with speed ~ -1466 m/s.
  const double x_shock = crossing(fluid, -0.05e-3, -3e-3, 0.5 * (40.66e6 + 20.1e6));
  std::printf("rigid wall: load %.5g MPa, p(-0.2 mm) %.5g MPa (exact 40.66), shock at %.4f mm, "
              "wall displacement %.3g m\n",
              p_wall * 1e-6, p_near * 1e-6, x_shock * 1e3, wall.displacements()[0]);
  EXPECT_NEAR(p_wall, 40.66e6, 0.005 * 40.66e6);
  EXPECT_NEAR(p_near, 40.66e6, 0.005 * 40.66e6);
  EXPECT_LT(std::abs(wall.displacements()[0]), 1e-6 * h);
}

// Piston pushed into water at rest at 10 m/s (verification.md 5): p* = 14.7697 MPa, shock speed
// 1466.97 m/s. The bar also withdraws from the water on its far side (rarefaction there).
TEST(Coupled, PistonPushedIntoWater) {
  const double h = 0.02e-3;
  auto fo = water_1d(-6e-3, 4e-3, h);
  fo.initial.type = fluid::InitialType::ambient;
  fluid::FluidSolver fluid(fo, std::nullopt);
  solid::SolidModel piston = heavy_bar(2e-3, h, -10.0);
  StaggeredIntegrator run(fluid, piston, {InterfaceOrder::second, 0.25});
  const double level = 0.5 * (14.7697e6 + 1e5);
  double t1 = 0.0, x1 = 0.0;
  while (run.time() < 3e-6) {
    run.step(run.stable_dt());
    if (t1 == 0.0 && run.time() >= 1e-6) t1 = run.time(), x1 = crossing(fluid, 0.0, -5e-3, level);
  }
  const double x2 = crossing(fluid, 0.0, -5e-3, level);
  const double speed = (x2 - x1) / (run.time() - t1);
  const double p_wall = run.loads()[0] + 1e5;
  const double x_wall = piston.displacements()[0];
  const double p_mid = fluid.sample({0.5 * (x_wall + x2), 0, 0}).p;
  std::printf("piston in: wall p* %.6g MPa, plateau %.6g MPa (exact 14.7697), shock speed %.2f "
              "m/s (exact -1466.97), searches %d\n",
              p_wall * 1e-6, p_mid * 1e-6, speed, run.intersector().searches());
  EXPECT_NEAR(p_wall, 14.7697e6, 0.005 * 14.7697e6);
  EXPECT_NEAR(p_mid, 14.7697e6, 0.005 * 14.7697e6);
  EXPECT_NEAR(speed, -1466.97, 0.005 * 1466.97);
  EXPECT_GT(run.intersector().searches(), 1); // it moved more than a quarter cell
}

// Piston withdrawn at 10 m/s (verification.md 1, 5): wall p* = -14.2130 MPa, a rarefaction fan
// between -1449.06 and -1413.46 m/s whose mid-velocity point u = 5 m/s sits at x/t = -1431.26.
TEST(Coupled, PistonWithdrawnFromWater) {
  const double h = 0.02e-3;
  auto fo = water_1d(-14e-3, 4e-3, h);
  fo.initial.type = fluid::InitialType::ambient;
  fluid::FluidSolver fluid(fo, std::nullopt);
  solid::SolidModel piston = heavy_bar(2e-3, h, 10.0);
  StaggeredIntegrator run(fluid, piston, {InterfaceOrder::second, 0.25});
  while (run.time() < 8e-6) run.step(run.stable_dt());
  const double p_wall = run.loads()[0] + 1e5;
  // Velocity profile: the u = 5 m/s point of the fan.
  double x_mid = std::nan("");
  for (double x = -13e-3; x < -10e-3; x += 1e-7)
    if (fluid.sample({x, 0, 0}).u >= 5.0) {
      x_mid = x;
      break;
    }
  const double x_exact = -1431.26 * run.time();
  const double u_plateau = fluid.sample({-3e-3, 0, 0}).u, p_plateau = fluid.sample({-3e-3, 0, 0}).p;
  std::printf("piston out: wall p* %.6g MPa (exact -14.2130), plateau u %.4f m/s p %.6g MPa, fan "
              "mid at %.4f mm (exact %.4f mm), swept cells ok\n",
              p_wall * 1e-6, u_plateau, p_plateau * 1e-6, x_mid * 1e3, x_exact * 1e3);
  EXPECT_NEAR(p_wall, -14.2130e6, 0.005 * 14.2130e6);
  EXPECT_NEAR(p_plateau, -14.2130e6, 0.005 * 14.2130e6);
  EXPECT_NEAR(u_plateau, 10.0, 0.02);
  EXPECT_NEAR(x_mid, x_exact, 2 * h);
}

// A plane 20 MPa pulse (smooth rise, no tail: beta = 1 ends it at T = 1 us) in water hits a 10 mm
// stone slab at normal incidence (verification.md 3). Incident and reflected peaks are read at the
// probe 1.5 mm in front of the slab, where they pass at different times; the limiter's clipping of
// the peak on its way is calibrated out by a free run without the slab: R is measured against the
// free incident peak after the same path (at +1.5 mm), T against the free peak at the face x = 0.
TEST(Coupled, PlaneTransmissionIntoSlab1D) {
  const double h = 0.02e-3, L = 10e-3, x_probe = -1.5e-3;
  auto fo = water_1d(-12e-3, 14e-3, h);
  fo.initial.type = fluid::InitialType::incident_shock;
  fluid::ShockOptions shock;
  shock.waveform.alpha = 1.0;
  shock.waveform.beta = 1.0;
  shock.waveform.t1 = 0.05;
  shock.waveform.duration = 1e-6;
  shock.waveform.p_max = 20e6;
  shock.front = -3e-3;
  double free_face = 0.0, free_mirror = 0.0;
  {
    fluid::FluidSolver free(fo, test::incident(fo, shock));
    while (free.time() < 3.5e-6) {
      free.advance(free.stable_dt());
      free_face = std::max(free_face, free.sample({0.0, 0, 0}).p - 1e5);
      free_mirror = std::max(free_mirror, free.sample({-x_probe, 0, 0}).p - 1e5);
    }
  }
  fluid::FluidSolver fluid(fo, test::incident(fo, shock));
  const solid::SolidOptions so = stone();
  solid::SolidModel solid(solid::bar_mesh(L, int(L / h)), so);
  // The speed of the incident's leading half-peak point (simple wave: c + u).
  double x_half = -1e9, speed = 0.0;
  for (double x = shock.front; x > shock.front - 1e-3; x -= 1e-7) {
    const auto q = fluid.sample({x, 0, 0});
    if (q.p - 1e5 >= 0.5 * 20e6) {
      x_half = x;
      speed = q.u + fluid.eos().sound_speed(q.rho, q.p);
      break;
    }
  }
  StaggeredIntegrator run(fluid, solid, {InterfaceOrder::second, 0.25});
  const double C_L = solid.material().C_L(); // from E, nu, rho: 4142.7 m/s
  const double Z1 = 1000.0 * 1449.06, Z2 = so.material.rho * C_L;
  const double T = 2.0 * Z2 / (Z1 + Z2), R = (Z2 - Z1) / (Z1 + Z2);
  const double t_split = (x_probe - shock.front) / 1449.06 + 1e-6 + 0.2e-6;
  double incident = 0.0, reflected = 0.0, s_min = 0.0, t_arrival = -1.0, s_prev = 0.0, t_prev = 0;
  while (run.time() < 4.6e-6) {
    run.step(run.stable_dt());
    const double s = solid.sample("sigma_xx", {1e-3, 0, 0});
    const double p = fluid.sample({x_probe, 0, 0}).p - 1e5;
    (run.time() < t_split ? incident : reflected) =
        std::max(run.time() < t_split ? incident : reflected, p);
    s_min = std::min(s_min, s);
    // First crossing of half the expected transmitted peak (linear in time between steps).
    const double half = -0.5 * T * 20e6;
    if (t_arrival < 0 && s <= half && s_prev > half)
      t_arrival = t_prev + (half - s_prev) / (s - s_prev) * (run.time() - t_prev);
    s_prev = s;
    t_prev = run.time();
  }
  const double t_expect = (-x_half) / speed + 1e-3 / C_L;
  const double T_meas = -s_min / free_face, R_meas = reflected / free_mirror;
  std::printf("transmission: incident %.4g MPa at the probe, free %.4g MPa at x = 0, %.4g MPa at "
              "+1.5 mm\n",
              incident * 1e-6, free_face * 1e-6, free_mirror * 1e-6);
  std::printf("transmission: T %.4f (exact %.4f, error %.2f %%), R %.4f (exact "
              "%.4f, error %.2f %%), arrival %.4f us (expected %.4f us), substeps %d\n",
              T_meas, T, 100 * (T_meas / T - 1), R_meas, R, 100 * (R_meas / R - 1), t_arrival * 1e6,
              t_expect * 1e6, run.last_substeps());
  EXPECT_NEAR(T_meas, T, 0.03 * T);
  EXPECT_NEAR(R_meas, R, 0.05 * R);
  EXPECT_NEAR(t_arrival, t_expect, 0.05e-6);
}

TEST(Coupled, QuiescenceAxisymmetric) {
  fluid::FluidOptions fo;
  fo.geometry = Geometry::axisymmetric;
  fo.grid.min = {-2e-3, 0.0};
  fo.grid.max = {4e-3, 3e-3};
  fo.grid.h = 0.15e-3;
  fo.initial.type = fluid::InitialType::ambient;
  fluid::FluidSolver fluid(fo, std::nullopt);
  solid::SolidOptions so = stone();
  so.body.length = 2e-3;
  so.body.diameter = 2e-3;
  so.h = 0.2e-3;
  solid::SolidModel solid(so, Geometry::axisymmetric);
  StaggeredIntegrator run(fluid, solid, {InterfaceOrder::second, 0.25});
  EXPECT_GT(run.intersector().interface_faces().size(), 10u);
  for (int n = 0; n < 500; ++n) run.step(run.stable_dt());
  double umax = 0.0;
  for (double d : solid.displacements()) umax = std::max(umax, std::abs(d));
  const double vmax = fluid.totals().max_speed;
  std::printf("quiescence: max fluid speed %.3g m/s (%.3g c0), max solid displacement %.3g m\n",
              vmax, vmax / 1449.06, umax);
  EXPECT_LT(vmax, 1e-6 * 1449.06);
  EXPECT_LT(umax, 1e-18);
}

// A cylinder at rest in water at rest under a uniform 10 MPa excess pressure: every Gauss point
// of the wetted surface gets exactly that pressure (no point without a star nearby, corners
// included), so the load on each face group is -dp n A exactly, with the revolved areas in
// axisymmetry (pi R^2, 2 pi R L) and the quarter's in 3D (pi R^2 / 4 on the polygon, R L along
// y and z on the lateral faces).
void uniform_pressure_loads(Geometry g) {
  const double L = 2e-3, R = 1e-3, dp = 10e6;
  fluid::FluidOptions fo;
  fo.geometry = g;
  fo.grid.min = g == Geometry::three_d ? std::vector<double>{-1e-3, 0, 0} : std::vector{-1e-3, 0.0};
  fo.grid.max =
      g == Geometry::three_d ? std::vector<double>{3e-3, 2e-3, 2e-3} : std::vector{3e-3, 2e-3};
  fo.grid.h = 0.2e-3;
  fo.initial.type = fluid::InitialType::ambient;
  fluid::FluidSolver fluid(fo, std::nullopt);
  const fluid::Primitive q{fo.ambient.rho, 0, 0, 0, fo.ambient.p + dp};
  fluid.set_state([&](const std::array<double, 3>&) { return q; });
  solid::SolidOptions so = stone();
  so.body.length = L;
  so.body.diameter = 2 * R;
  so.h = 0.25e-3;
  solid::SolidModel solid(so, g);
  const StaggeredIntegrator run(fluid, solid, {});
  const auto& p = run.loads();
  std::array<std::array<double, 3>, 3> force{}; // proximal, distal, lateral
  std::size_t off = 0;
  for (const auto& f : solid.wetted_faces()) {
    const int k = f.tag == solid::FaceTag::proximal ? 0 : f.tag == solid::FaceTag::distal ? 1 : 2;
    for (int i = 0; i < f.n_gauss; ++i) {
      off += std::abs(p[f.first_gauss + i] - dp) > 1e-9 * dp ? 1 : 0;
      for (int c = 0; c < solid.components(); ++c)
        force[k][c] -= p[f.first_gauss + i] * f.gauss[i].weight * f.normal[c];
    }
  }
  const bool axi = g == Geometry::axisymmetric;
  const double pi = std::numbers::pi;
  // The 3D polygon's end area, 8 tetrahedron sides per quarter circle or more.
  const double end = axi ? pi * R * R : 0.25 * pi * R * R;
  std::printf("uniform pressure (%s): F proximal %.6g N, distal %.6g N, lateral (%.6g, %.6g, "
              "%.6g) N; %zu Gauss points off\n",
              axi ? "axisymmetric" : "3D", force[0][0], force[1][0], force[2][0], force[2][1],
              force[2][2], off);
  EXPECT_EQ(off, 0u);
  EXPECT_NEAR(force[0][0], -force[1][0], 1e-9 * dp * end);
  EXPECT_NEAR(force[0][0], dp * end, (axi ? 1e-9 : 0.03) * dp * end);
  EXPECT_NEAR(force[2][0], 0.0, 1e-9 * dp * end);
  if (axi) {
    EXPECT_NEAR(force[2][1], -dp * 2 * pi * R * L, 1e-9 * dp * 2 * pi * R * L);
  } else {
    EXPECT_NEAR(force[2][1], -dp * R * L, 1e-9 * dp * R * L);
    EXPECT_NEAR(force[2][2], -dp * R * L, 1e-9 * dp * R * L);
  }
}

TEST(Coupled, UniformPressureLoadsPerFaceAxisymmetric) {
  uniform_pressure_loads(Geometry::axisymmetric);
}

TEST(Coupled, UniformPressureLoadsPerFace3D) {
  uniform_pressure_loads(Geometry::three_d);
}

// The staggered scheme's order in dt (load and stress, 1D and axisymmetric, both interface
// variants, 4 step sizes) is measured in test_coupled_time_order.cpp.

} // namespace
} // namespace shockfrac::coupling
