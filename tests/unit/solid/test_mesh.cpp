// Built-in cylinder meshes: counts, tags, volumes, orientation, adjacency.
#include "core/error.hpp"
#include "solid/mesh_generation.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

std::map<FaceTag, double> tag_areas(const Mesh& m) {
  std::map<FaceTag, double> a;
  for (const auto& f : m.faces) a[f.tag] += face_area(m, f.nodes);
  return a;
}

} // namespace

TEST(SolidMesh, AxisymmetricRectangleIsTaggedAndOriented) {
  const double L = 2e-3, R = 1e-3;
  const Mesh m = cylinder_mesh(Geometry::axisymmetric, L, 2 * R, 0.25e-3);
  EXPECT_EQ(m.type, ElementType::tri3);
  EXPECT_EQ(m.elements(), 2u * 8 * 4);
  EXPECT_EQ(m.nodes.size(), 9u * 5);
  double revolved = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e) {
    ASSERT_GT(signed_measure(m, e), 0.0);
    EXPECT_GT(element_quality(m, e), 0.8);
    double rbar = 0.0;
    for (int a = 0; a < 3; ++a) rbar += m.nodes[m.node(e, a)][1] / 3.0;
    revolved += 2 * std::numbers::pi * rbar * signed_measure(m, e);
  }
  EXPECT_NEAR(revolved, std::numbers::pi * R * R * L, 1e-12 * R * R * L);
  auto a = tag_areas(m);
  EXPECT_NEAR(a[FaceTag::proximal], std::numbers::pi * R * R, 1e-15);
  EXPECT_NEAR(a[FaceTag::distal], std::numbers::pi * R * R, 1e-15);
  EXPECT_NEAR(a[FaceTag::lateral], 2 * std::numbers::pi * R * L, 1e-15);
  EXPECT_EQ(a[FaceTag::axis], 0.0); // revolved area of the axis is zero
  std::size_t axis = 0;
  for (const auto& f : m.faces) axis += f.tag == FaceTag::axis;
  EXPECT_EQ(axis, 8u);
  EXPECT_EQ(m.faces.size(), 2u * (8 + 4));
}

TEST(SolidMesh, AdjacencyIsSymmetric) {
  const Mesh m = cylinder_mesh(Geometry::axisymmetric, 1e-3, 1e-3, 0.1e-3);
  for (std::size_t e = 0; e < m.elements(); ++e)
    for (int f = 0; f < 3; ++f) {
      const auto nb = m.adjacency[e * 3 + f];
      if (nb < 0) {
        EXPECT_EQ(m.faces[-1 - nb].element, e);
        continue;
      }
      bool back = false;
      for (int g = 0; g < 3; ++g) back |= m.adjacency[nb * 3 + g] == static_cast<int>(e);
      EXPECT_TRUE(back);
    }
}

TEST(SolidMesh, GmshCylinderSliceIsTaggedAndPositive) {
  const double L = 2e-3, R = 1e-3, h = 0.3e-3;
  const Mesh m = cylinder_mesh(Geometry::three_d, L, 2 * R, h);
  ASSERT_EQ(m.type, ElementType::tet4);
  ASSERT_GT(m.elements(), 100u);
  double v = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e) {
    ASSERT_GT(signed_measure(m, e), 0.0);
    EXPECT_GT(element_quality(m, e), 0.05);
    v += signed_measure(m, e);
  }
  const double exact = 0.25 * std::numbers::pi * R * R * L;
  EXPECT_NEAR(v, exact, 0.02 * exact); // faceted lateral surface
  auto a = tag_areas(m);
  EXPECT_NEAR(a[FaceTag::symmetry_y], L * R, 1e-12 * L * R);
  EXPECT_NEAR(a[FaceTag::symmetry_z], L * R, 1e-12 * L * R);
  EXPECT_NEAR(a[FaceTag::proximal], 0.25 * std::numbers::pi * R * R, 0.02 * R * R);
  EXPECT_NEAR(a[FaceTag::lateral], 0.5 * std::numbers::pi * R * L, 0.02 * R * L);
  for (const auto& f : m.faces) {
    if (f.tag != FaceTag::lateral) continue;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(std::hypot(m.nodes[f.nodes[k]][1], m.nodes[f.nodes[k]][2]), R, 1e-9);
    }
  }
}

TEST(SolidMesh, BarAndErrors) {
  const Mesh m = cylinder_mesh(Geometry::one_d, 1e-3, 1e-3, 0.1e-3);
  EXPECT_EQ(m.elements(), 10u);
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[0].tag, FaceTag::proximal);
  EXPECT_EQ(m.faces[1].tag, FaceTag::distal);
  EXPECT_THROW(cylinder_mesh(Geometry::axisymmetric, -1, 1, 0.1), InputError);
  EXPECT_THROW(cylinder_mesh(Geometry::two_d, 1, 1, 0.1), InputError);
}
