// The solid gives the same bits on any thread count (explicit_dynamics.cpp): with nonlocal damage
// (physics.md 6.1), stress release and erosion, tet4 and tri3 runs on 1, 2 and 3 threads agree in
// u, v, D, the energy budget (physics.md 6.2: sums in block order), the peak stress and the
// erosion events. And tet4's stresses computed in lanes (tet4_block.hpp) keep the bits of the
// scalar kernels of elements.hpp.
#include "solid/elements.hpp"
#include "solid/solid_model.hpp"
#include "support/same_bits.hpp"
#include "support/solid_prestress.hpp"

#include <cstring>
#include <gtest/gtest.h>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;
using shockfrac::test::same_bits;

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
  test::prestress_along_x(m, o.body.length);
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

TEST(SolidThreadCount, Tet4LanesGiveTheScalarKernelsBits) {
  omp_set_num_threads(1);
  SolidOptions o;
  o.body.length = 1e-3, o.body.diameter = 1e-3, o.h = 0.08e-3;
  SolidModel m(o, Geometry::three_d);
  const Mesh& mesh = m.mesh();
  std::vector<double> u(3 * m.nodes());
  for (std::size_t d = 0; d < u.size(); ++d) u[d] = 1e-6 * std::sin(0.37 * double(d) + 1.0);
  m.set_displacement(u);
  // The scalar reference: elements.hpp's kernels, the forces summed in element order, the
  // strain energy in blocks of 512 elements.
  const double lam = m.material().lambda0(), mu = m.material().mu0();
  std::vector<double> f(u.size(), 0.0);
  double energy = 0.0, block_energy = 0.0;
  for (std::size_t e = 0; e < mesh.elements(); ++e) {
    std::array<Vec3, 4> x;
    std::array<double, 12> ue;
    for (int a = 0; a < 4; ++a) {
      x[a] = mesh.nodes[mesh.node(e, a)];
      for (int c = 0; c < 3; ++c) ue[3 * a + c] = u[3 * mesh.node(e, a) + c];
    }
    const Tet4Geometry geo = tet4_geometry(x);
    const Sym6 eps = tet4_strain(geo.g, ue), s = hooke(eps, lam, mu);
    double ee = 0.0;
    ee += 0.5 * geo.volume *
          (s[0] * eps[0] + s[1] * eps[1] + s[2] * eps[2] +
           2.0 * (s[3] * eps[3] + s[4] * eps[4] + s[5] * eps[5]));
    block_energy += ee;
    if ((e + 1) % 512 == 0 || e + 1 == mesh.elements()) energy += block_energy, block_energy = 0.0;
    const auto fe = tet4_force(geo.g, geo.volume, s);
    for (int a = 0; a < 4; ++a)
      for (int c = 0; c < 3; ++c) f[3 * mesh.node(e, a) + c] += fe[3 * a + c];
  }
  EXPECT_TRUE(same_bits(m.internal_force(), f));
  EXPECT_EQ(m.strain_energy(), m.body_factor() * energy);
}
