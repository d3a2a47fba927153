// The solid gives the same bits on any thread count (explicit_dynamics.cpp): with nonlocal damage
// (physics.md 6.1), stress release and erosion, tet4 and tri3 runs on 1, 2 and 3 threads agree in
// u, v, D, the energy budget (physics.md 6.2: sums in block order), the peak stress and the
// erosion events.
#include "solid/solid_model.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

struct Outcome {
  std::vector<double> u, v, D, energies, events;
};

void append(std::vector<double>& out, const EnergyBalance& b) {
  out.insert(out.end(), {b.time, b.W_in, b.E_k, b.E_s, b.E_d, b.E_er, b.E_q, b.E_0, b.W_in_max,
                         b.residual_max});
}

void append(std::vector<double>& out, const PeakStress& p) {
  out.insert(out.end(), {p.value, p.position[0], p.position[1], p.position[2], p.time,
                         static_cast<double>(p.element)});
}

void append(std::vector<double>& out, const ErosionEvent& ev) {
  out.insert(out.end(), {ev.time, static_cast<double>(ev.element), ev.mass_removed,
                         ev.momentum_removed[0], ev.momentum_removed[1], ev.momentum_removed[2]});
}

/// `steps` steps in tension up to 2 sigma_star (elements fail, release and erode) with a
/// proximal load that changes sign, on `threads` threads.
Outcome nonlocal_run(Geometry g, int threads, int steps) {
  omp_set_num_threads(threads);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = g == Geometry::three_d ? 0.06e-3 : 0.012e-3;
  o.damage.regularization = {Regularization::nonlocal, 0.05e-3};
  o.damage.alpha = 1e-5;
  o.damage.release_time = 2e-8;
  SolidModel m(o, g);
  EXPECT_GE(m.elements(), 16384u); // above the parallel threshold
  const int nc = m.components();
  const double eps = 40e6 / (m.material().lambda0() + 2 * m.material().mu0());
  std::vector<double> u(nc * m.nodes(), 0.0);
  for (std::size_t i = 0; i < m.nodes(); ++i) { // sigma_xx from 0 to 80 MPa along x
    const double x = m.mesh().nodes[i][0];
    u[nc * i] = eps * x * x / o.body.length;
  }
  m.set_displacement(u);
  Outcome r;
  for (int n = 0; n < steps; ++n) {
    m.set_uniform_pressure("proximal", 30e6 * std::sin(0.2 * n));
    m.step(m.stable_dt());
    append(r.energies, m.energy_balance());
    append(r.energies, m.max_sigma1());
  }
  omp_set_num_threads(1);
  append(r.energies, m.peak_sigma1());
  r.u.assign(m.displacements().begin(), m.displacements().end());
  r.v.assign(m.velocities().begin(), m.velocities().end());
  r.D = m.damage_history().D;
  for (const auto& ev : m.erosion_events()) append(r.events, ev);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_same_bits(Geometry g, int steps) {
  const Outcome one = nonlocal_run(g, 1, steps);
  EXPECT_GT(one.events.size(), 0u); // it eroded
  for (const int threads : {2, 3}) {
    const Outcome other = nonlocal_run(g, threads, steps);
    EXPECT_TRUE(same_bits(other.u, one.u)) << threads << " threads";
    EXPECT_TRUE(same_bits(other.v, one.v)) << threads << " threads";
    EXPECT_TRUE(same_bits(other.D, one.D)) << threads << " threads";
    EXPECT_TRUE(same_bits(other.energies, one.energies)) << threads << " threads";
    EXPECT_TRUE(same_bits(other.events, one.events)) << threads << " threads";
  }
}

} // namespace

TEST(SolidThreadCount, Tri3NonlocalRunWithErosionKeepsItsBits) {
  expect_same_bits(Geometry::axisymmetric, 40);
}

TEST(SolidThreadCount, Tet4NonlocalRunWithErosionKeepsItsBits) {
  expect_same_bits(Geometry::three_d, 30);
}
