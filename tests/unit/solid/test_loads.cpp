// Surface pressure loads: zero net force on a closed surface, p x area on a flat face, the 2 pi r
// weight of axisymmetric faces, and the consistent distribution over nodes.
#include "core/error.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

Vec3 net_force(std::span<const double> f, int nc) {
  Vec3 s{0, 0, 0};
  for (std::size_t i = 0; i < f.size(); ++i) s[i % nc] += f[i];
  return s;
}

double tagged_area(const SolidModel& m, FaceTag t) {
  double a = 0.0;
  for (const auto& f : m.wetted_faces())
    if (f.tag == t) a += f.area;
  return a;
}

} // namespace

TEST(SolidLoads, ClosedSurfaceGivesZeroNetForce) {
  const Mesh mesh = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3);
  std::vector<SurfaceFace> all; // wetted and symmetry faces: a closed surface
  std::uint32_t g = 0;
  for (const auto& f : mesh.faces) {
    all.push_back(make_face(mesh, f.element, f.local, f.tag));
    all.back().first_gauss = g;
    g += all.back().n_gauss;
  }
  const double p = 1e7;
  std::vector<double> pg(g, p), f(3 * mesh.nodes.size(), 0.0);
  add_pressure_forces(all, pg, 3, f);
  const auto F = net_force(f, 3);
  const double scale = p * 2e-3 * 1e-3;
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(F[k]), 1e-12 * scale) << k;
}

TEST(SolidLoads, SliceWettedAndFlatFaces) {
  const double L = 2e-3, R = 1e-3, p = 2e7;
  SolidOptions o;
  o.body.length = L, o.body.diameter = 2 * R, o.h = 0.4e-3;
  SolidModel model(o, Geometry::three_d);
  model.set_uniform_pressure("wetted", p);
  auto F = net_force(model.external_force(), 3);
  EXPECT_LT(std::abs(F[0]), 1e-12 * p * R * R);
  EXPECT_NEAR(F[1], -p * L * R, 1e-12 * p * L * R); // balances the symmetry plane y = 0
  EXPECT_NEAR(F[2], -p * L * R, 1e-12 * p * L * R);
  model.set_uniform_pressure("proximal", p);
  F = net_force(model.external_force(), 3);
  const double A = tagged_area(model, FaceTag::proximal);
  EXPECT_NEAR(A, 0.25 * std::numbers::pi * R * R, 0.04 * R * R); // faceted at h = 0.4 R
  EXPECT_NEAR(F[0], p * A, 1e-13 * p * A);                       // traction -p n, n = -x
  EXPECT_LT(std::abs(F[1]) + std::abs(F[2]), 1e-12 * p * A);
  EXPECT_THROW(model.set_uniform_pressure("symmetry_y", p), InputError);
  EXPECT_THROW(model.set_uniform_pressure("proximall", p), InputError);
}

TEST(SolidLoads, AxisymmetricFacesCarryTwoPiR) {
  const double L = 2e-3, R = 1e-3, p = 3e7;
  const int nr = 5;
  const Mesh mesh = axisymmetric_rectangle(L, R, 8, nr);
  SolidModel model(mesh, SolidOptions{});
  model.set_uniform_pressure("proximal", p);
  const auto f = model.external_force();
  auto F = net_force(f, 2);
  EXPECT_NEAR(F[0], p * std::numbers::pi * R * R, 1e-13 * p * R * R);
  EXPECT_EQ(F[1], 0.0);
  // Consistent nodal forces on x = 0: 2 pi p int N_i r dr = 2 pi p dr r_i (interior nodes).
  const double dr = R / nr;
  for (std::size_t i = 0; i < model.nodes(); ++i) {
    const auto& x = mesh.nodes[i];
    if (x[0] != 0.0 || x[1] <= 0.0 || x[1] >= R * (1 - 1e-12)) continue;
    EXPECT_NEAR(f[2 * i], 2 * std::numbers::pi * p * dr * x[1], 1e-12 * p * R * R) << x[1];
  }
  model.set_uniform_pressure("lateral", p);
  F = net_force(model.external_force(), 2);
  EXPECT_NEAR(F[1], -p * 2 * std::numbers::pi * R * L, 1e-12 * p * R * L);
  EXPECT_LT(std::abs(F[0]), 1e-12 * p * R * L);
  EXPECT_NEAR(tagged_area(model, FaceTag::lateral), 2 * std::numbers::pi * R * L, 1e-15);
  // Per-Gauss-point pressure: p = linear in r on the proximal face is integrated exactly.
  std::vector<double> pg(model.gauss_points(), 0.0);
  for (const auto& face : model.wetted_faces())
    if (face.tag == FaceTag::proximal)
      for (int g = 0; g < face.n_gauss; ++g) pg[face.first_gauss + g] = p * face.gauss[g].x[1] / R;
  model.set_face_pressure(pg);
  F = net_force(model.external_force(), 2);
  EXPECT_NEAR(F[0], p / R * 2 * std::numbers::pi * R * R * R / 3, 1e-12 * p * R * R);
  EXPECT_THROW(model.set_face_pressure(std::vector<double>(3, 0.0)), InputError);
}
