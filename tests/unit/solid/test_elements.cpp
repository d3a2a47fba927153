// Element kernels: patch tests (exact uniform strain and stress, zero interior force), rigid
// motion, principal stresses, lumped masses and the element stability bound.
#include "core/error.hpp"
#include "solid/elements.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <set>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

SolidOptions elastic_options() {
  SolidOptions o;
  o.damage.model = DamageModel::none;
  return o;
}

std::set<std::uint32_t> boundary_nodes(const Mesh& m) {
  std::set<std::uint32_t> b;
  for (const auto& f : m.faces)
    for (int a = 0; a < nodes_per_face(m.type); ++a) b.insert(f.nodes[a]);
  return b;
}

} // namespace

TEST(SolidElements, Tet4PatchTestIsExact) {
  const Mesh mesh = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3);
  SolidModel model(mesh, elastic_options());
  const double G[3][3] = {{1e-4, 2e-5, -3e-5}, {4e-5, -2e-4, 1e-5}, {-1e-5, 3e-5, 5e-5}};
  const double a0[3] = {1e-6, -2e-6, 3e-6};
  std::vector<double> u(3 * model.nodes());
  for (std::size_t i = 0; i < model.nodes(); ++i)
    for (int k = 0; k < 3; ++k) {
      u[3 * i + k] = a0[k];
      for (int j = 0; j < 3; ++j) u[3 * i + k] += G[k][j] * mesh.nodes[i][j];
    }
  model.set_displacement(u);
  Sym6 eps{G[0][0],
           G[1][1],
           G[2][2],
           0.5 * (G[0][1] + G[1][0]),
           0.5 * (G[1][2] + G[2][1]),
           0.5 * (G[0][2] + G[2][0])};
  const auto& mat = model.material();
  const Sym6 exact = hooke(eps, mat.lambda0(), mat.mu0());
  double max_err = 0.0;
  for (std::size_t e = 0; e < model.elements(); ++e) {
    const Sym6 s = model.stress(e);
    for (int k = 0; k < 6; ++k) max_err = std::max(max_err, std::abs(s[k] - exact[k]));
  }
  EXPECT_LT(max_err, 1e-9 * std::abs(exact[1]));
  const auto f = model.internal_force();
  const auto b = boundary_nodes(mesh);
  double fmax = 0.0, fscale = 0.0;
  for (std::size_t i = 0; i < model.nodes(); ++i)
    for (int k = 0; k < 3; ++k) {
      fscale = std::max(fscale, std::abs(f[3 * i + k]));
      if (!b.count(static_cast<std::uint32_t>(i))) fmax = std::max(fmax, std::abs(f[3 * i + k]));
    }
  EXPECT_GT(fscale, 0.0);
  EXPECT_LT(fmax, 1e-9 * fscale);
}

TEST(SolidElements, AxisymmetricPatchTestIsExactWithHoop) {
  const Mesh mesh = axisymmetric_rectangle(2e-3, 1e-3, 6, 5);
  SolidModel model(mesh, elastic_options());
  // u_x = a0 + a1 x + a2 r, u_r = c r: eps_xx = a1, eps_rr = eps_tt = c, gamma_xr = a2.
  const double a0 = 1e-6, a1 = 2e-4, a2 = -6e-5, c = -1e-4;
  std::vector<double> u(2 * model.nodes());
  for (std::size_t i = 0; i < model.nodes(); ++i) {
    u[2 * i] = a0 + a1 * mesh.nodes[i][0] + a2 * mesh.nodes[i][1];
    u[2 * i + 1] = c * mesh.nodes[i][1];
  }
  model.set_displacement(u);
  const auto& mat = model.material();
  const Sym6 exact = hooke({a1, c, c, 0.5 * a2, 0, 0}, mat.lambda0(), mat.mu0());
  for (std::size_t e = 0; e < model.elements(); ++e) {
    const Sym6 s = model.stress(e);
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(s[k], exact[k], 1e-9 * std::abs(exact[0])) << e << k;
  }
  EXPECT_NE(exact[2], 0.0);
  EXPECT_NEAR(model.stress(0)[2], exact[2], 1e-9 * std::abs(exact[2])); // hoop
  // Uniform sigma_xr is not an axisymmetric equilibrium (d sigma_xr/dr + sigma_xr/r != 0): the
  // interior-force check uses the equilibrated field without shear.
  for (std::size_t i = 0; i < model.nodes(); ++i) u[2 * i] -= a2 * mesh.nodes[i][1];
  model.set_displacement(u);
  const auto f = model.internal_force();
  const auto b = boundary_nodes(mesh);
  double fmax = 0.0, fscale = 0.0;
  for (std::size_t i = 0; i < model.nodes(); ++i)
    for (int k = 0; k < 2; ++k) {
      fscale = std::max(fscale, std::abs(f[2 * i + k]));
      if (!b.count(static_cast<std::uint32_t>(i))) fmax = std::max(fmax, std::abs(f[2 * i + k]));
    }
  EXPECT_LT(fmax, 1e-9 * fscale);
}

TEST(SolidElements, RigidMotionGivesZeroForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1e-3, 1e-3);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<Vec3, 4> x{Vec3{0, 0, 0}, Vec3{1e-3, 0, 0}, Vec3{0, 1e-3, 0}, Vec3{0, 0, 1e-3}};
    for (auto& p : x)
      for (auto& c : p) c += 0.2 * U(rng);
    const auto g = tet4_geometry(x);
    ASSERT_GT(g.volume, 0.0);
    const Vec3 t{U(rng), U(rng), U(rng)}, w{1e-3 * U(rng), 1e-3 * U(rng), 1e-3 * U(rng)};
    std::array<double, 12> u{};
    for (int a = 0; a < 4; ++a) {
      const Vec3 r = x[a];
      const Vec3 wr{w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2],
                    w[0] * r[1] - w[1] * r[0]};
      for (int k = 0; k < 3; ++k) u[3 * a + k] = t[k] + wr[k];
    }
    const auto f = tet4_force(g.g, g.volume, hooke(tet4_strain(g.g, u), 1e10, 1e10));
    for (double fi : f) EXPECT_LT(std::abs(fi), 1e-12 * 1e10 * 1e-3 * 1e-3); // vs E |u| h
  }
  const std::array<Vec3, 3> xt{Vec3{0, 0, 0}, Vec3{1e-3, 0, 0}, Vec3{0.3e-3, 0.7e-3, 0}};
  const auto g = axi_tri3_geometry(xt);
  const std::array<double, 6> u{2e-6, 0, 2e-6, 0, 2e-6, 0}; // axial translation
  for (double fi : axi_tri3_force(g, hooke(axi_tri3_strain(g, u), 1e10, 1e10)))
    EXPECT_NEAR(fi, 0.0, 1e-12 * 1e10 * 2e-6 * 1e-3);
  // ... and a radial translation is not rigid in axisymmetry (hoop strain).
  const std::array<double, 6> ur{0, 1e-6, 0, 1e-6, 0, 1e-6};
  EXPECT_NEAR(axi_tri3_strain(g, ur)[2], 1e-6 / g.r_bar, 1e-18);
}

TEST(SolidElements, MaxPrincipalMatchesEigen) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-50e6, 50e6);
  for (int trial = 0; trial < 200; ++trial) {
    Sym6 s{U(rng), U(rng), U(rng), U(rng), U(rng), U(rng)};
    if (trial % 4 == 0) s[3] = s[4] = s[5] = 0.0;
    if (trial % 7 == 0) s = {1e6, 1e6, 1e6, 0, 0, 0};
    Eigen::Matrix3d A;
    A << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
    const double ref = es.eigenvalues().maxCoeff();
    EXPECT_NEAR(max_principal(s), ref, 1e-7 * 50e6);
    EXPECT_TRUE(max_principal_may_exceed(s, ref - 1.0));
    EXPECT_FALSE(max_principal_may_exceed(s, ref + 1e-6 * 50e6 + std::sqrt(2.0 / 3.0) * 300e6));
  }
  EXPECT_DOUBLE_EQ(max_principal_axi({-5e6, 2e6, 3e6, 0, 0, 0}), 3e6);
  EXPECT_NEAR(max_principal_axi({0, 0, -1e6, 4e6, 0, 0}), 4e6, 1e-6);
}

TEST(SolidElements, AxisymmetricLumpedMassIsRevolvedAndPositiveOnAxis) {
  const std::array<Vec3, 3> x{Vec3{0, 0, 0}, Vec3{1e-3, 0, 0}, Vec3{0, 1e-3, 0}};
  const auto g = axi_tri3_geometry(x);
  const auto m = axi_tri3_lumped_mass(g, x, 2000.0);
  EXPECT_GT(m[0], 0.0);
  EXPECT_GT(m[1], 0.0);
  EXPECT_NEAR(m[0] + m[1] + m[2], 2000.0 * g.weight, 1e-12 * m[2]);
  EXPECT_NEAR(m[2] / m[0], 2.0, 1e-12); // (2 r_i + r_j + r_k): 2e-3 / 1e-3
}

TEST(SolidElements, StableStepBoundsTheGlobalSpectrum) {
  // Global omega_max from a dense eigenproblem of a small model; the element bound must hold.
  const Mesh mesh = axisymmetric_rectangle(1e-3, 0.5e-3, 4, 2);
  SolidModel model(mesh, elastic_options());
  const std::size_t nd = 2 * model.nodes();
  Eigen::MatrixXd K(nd, nd);
  std::vector<double> u(nd, 0.0);
  for (std::size_t j = 0; j < nd; ++j) {
    u.assign(nd, 0.0);
    u[j] = 1.0;
    model.set_displacement(u);
    const auto f = model.internal_force();
    for (std::size_t i = 0; i < nd; ++i) K(i, j) = f[i];
  }
  const auto m = model.nodal_masses();
  for (std::size_t i = 0; i < nd; ++i)
    for (std::size_t j = 0; j < nd; ++j) K(i, j) /= std::sqrt(m[i / 2] * m[j / 2]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K + K.transpose()));
  const double omega = std::sqrt(es.eigenvalues().maxCoeff());
  const double dt_global = 2.0 / omega;
  EXPECT_LE(model.critical_dt(), dt_global * (1 + 1e-9));
  EXPECT_GT(model.critical_dt(), 0.6 * dt_global);
  const double C_L = model.material().C_L();
  EXPECT_GT(model.critical_dt() * C_L / model.min_element_size(), 0.5);
}
