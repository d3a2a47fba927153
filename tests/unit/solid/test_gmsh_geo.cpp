// Issue 18: a .geo without a mesh command is meshed through the Gmsh API at solid.h, in either
// curve-loop orientation, axisymmetric and 3D.
#include "core/error.hpp"
#include "solid/gmsh_io.hpp"
#include "support/sphere_geo.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

double total_measure(const Mesh& m) {
  double v = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e) v += signed_measure(m, e);
  return v;
}

double longest_edge(const Mesh& m) {
  const int npe = nodes_per_element(m.type);
  double longest = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e)
    for (int a = 0; a < npe; ++a)
      for (int b = a + 1; b < npe; ++b) {
        const auto& p = m.nodes[m.node(e, a)];
        const auto& q = m.nodes[m.node(e, b)];
        longest = std::max(longest, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
      }
  return longest;
}

constexpr double R = 2.5e-3;

} // namespace

TEST(SolidGmshGeo, AxisymmetricSphereIsMeshedAtSolidH) {
  const auto dir = test::scratch_dir("geo_axi");
  std::filesystem::create_directories(dir);
  test::write_axisymmetric_sphere_geo(dir / "sphere.geo", R, false);
  const Mesh coarse = read_msh(dir / "sphere.geo", Geometry::axisymmetric, 0.4e-3);
  const Mesh fine = read_msh(dir / "sphere.geo", Geometry::axisymmetric, 0.2e-3);
  EXPECT_EQ(coarse.type, ElementType::tri3);
  EXPECT_LE(longest_edge(coarse), 1.5 * 0.4e-3);
  EXPECT_LE(longest_edge(fine), 1.5 * 0.2e-3);
  // Halving h quadruples the triangles (within 30 %).
  const double ratio = double(fine.elements()) / coarse.elements();
  EXPECT_NEAR(ratio, 4.0, 1.2);
  // The planar area of the half disc, pi R^2 / 2, within the polygon's chord error.
  EXPECT_NEAR(total_measure(fine), 0.5 * std::numbers::pi * R * R, 0.01 * R * R);
  std::filesystem::remove_all(dir);
}

TEST(SolidGmshGeo, EitherCurveLoopOrientationGivesTheSameMesh) {
  const auto dir = test::scratch_dir("geo_orientation");
  std::filesystem::create_directories(dir);
  test::write_axisymmetric_sphere_geo(dir / "a.geo", R, false);
  test::write_axisymmetric_sphere_geo(dir / "b.geo", R, true);
  const Mesh a = read_msh(dir / "a.geo", Geometry::axisymmetric, 0.3e-3);
  const Mesh b = read_msh(dir / "b.geo", Geometry::axisymmetric, 0.3e-3);
  EXPECT_EQ(a.elements(), b.elements());
  EXPECT_NEAR(total_measure(a), total_measure(b), 1e-9 * total_measure(a));
  // One of the two loops runs clockwise in (x, r): all its triangles were reoriented.
  EXPECT_EQ(a.reoriented + b.reoriented, a.elements());
  EXPECT_TRUE(a.reoriented == 0 || b.reoriented == 0);
  std::filesystem::remove_all(dir);
}

TEST(SolidGmshGeo, SphereSliceIsMeshedWithTetrahedra) {
  const auto dir = test::scratch_dir("geo_3d");
  std::filesystem::create_directories(dir);
  test::write_sphere_slice_geo(dir / "sphere.geo", R);
  const Mesh m = read_msh(dir / "sphere.geo", Geometry::three_d, 0.5e-3);
  EXPECT_EQ(m.type, ElementType::tet4);
  EXPECT_LE(longest_edge(m), 2.5 * 0.5e-3); // a target size: tetrahedra stretch more
  const double quarter = std::numbers::pi * R * R * R / 3.0; // the slice: (4/3 pi R^3) / 4
  EXPECT_NEAR(total_measure(m), quarter, 0.03 * quarter);
  std::filesystem::remove_all(dir);
}

// A file that meshes itself (`Mesh 2;`, its own point sizes) is remeshed at solid.h.
TEST(SolidGmshGeo, MeshCommandInTheFileIsOverridden) {
  const auto dir = test::scratch_dir("geo_mesh_command");
  std::filesystem::create_directories(dir);
  test::write_axisymmetric_sphere_geo(dir / "plain.geo", R, false);
  test::write_axisymmetric_sphere_geo(dir / "meshed.geo", R, false);
  std::ofstream(dir / "meshed.geo", std::ios::app)
      << "Characteristic Length{1, 2, 3, 4} = 1e-3;\nMesh 2;\n";
  const Mesh plain = read_msh(dir / "plain.geo", Geometry::axisymmetric, 0.3e-3);
  const Mesh meshed = read_msh(dir / "meshed.geo", Geometry::axisymmetric, 0.3e-3);
  EXPECT_EQ(meshed.elements(), plain.elements());
  std::filesystem::remove_all(dir);
}

TEST(SolidGmshGeo, NonPositiveSizeIsRefusedNamingSolidH) {
  const auto dir = test::scratch_dir("geo_h");
  std::filesystem::create_directories(dir);
  test::write_axisymmetric_sphere_geo(dir / "sphere.geo", R, false);
  try {
    read_msh(dir / "sphere.geo", Geometry::axisymmetric, 0.0);
    FAIL() << "h = 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("solid.h"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
