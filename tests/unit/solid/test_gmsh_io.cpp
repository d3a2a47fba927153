// Gmsh .msh 4.1 round trip, inverted elements reoriented, and the refusal of files without
// required groups or with degenerate elements.
#include "core/error.hpp"
#include "solid/gmsh_io.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"

#include <filesystem>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <map>
#include <omp.h>
#include <unistd.h>

using namespace shockfrac;
using namespace shockfrac::solid;
namespace fs = std::filesystem;

namespace {

fs::path temp_file(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("shockfrac_solid_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::map<FaceTag, double> tag_areas(const Mesh& m) {
  std::map<FaceTag, double> a;
  for (const auto& f : m.faces) a[f.tag] += face_area(m, f.nodes);
  return a;
}

double total_measure(const Mesh& m) {
  double v = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e) v += signed_measure(m, e);
  return v;
}

std::string error_of(const fs::path& p, Geometry g) {
  try {
    read_msh(p, g);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(SolidGmsh, CylinderSliceRoundTrips) {
  const Mesh m = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.35e-3);
  const auto path = temp_file("slice.msh");
  write_msh(m, path);
  const Mesh r = read_msh(path, Geometry::three_d);
  EXPECT_EQ(r.nodes.size(), m.nodes.size());
  EXPECT_EQ(r.elements(), m.elements());
  EXPECT_EQ(r.faces.size(), m.faces.size());
  EXPECT_NEAR(total_measure(r), total_measure(m), 1e-12 * total_measure(m));
  const auto a = tag_areas(m), b = tag_areas(r);
  ASSERT_EQ(a.size(), 5u);
  for (const auto& [tag, area] : a) EXPECT_NEAR(b.at(tag), area, 1e-12 * area) << to_string(tag);
  fs::remove(path);
}

// Gmsh sets OpenMP's thread count to its own General.NumThreads: meshing must leave the
// caller's count as it was (the 3D validation run went single-threaded before this).
TEST(SolidGmsh, MeshingKeepsTheOpenMpThreadCount) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(3);
  cylinder_mesh(Geometry::three_d, 1e-3, 1e-3, 0.4e-3);
  EXPECT_EQ(omp_get_max_threads(), 3);
  omp_set_num_threads(before);
}

TEST(SolidGmsh, AxisymmetricRoundTrips) {
  const Mesh m = axisymmetric_rectangle(2e-3, 1e-3, 6, 3);
  const auto path = temp_file("axi.msh");
  write_msh(m, path);
  const Mesh r = read_msh(path, Geometry::axisymmetric);
  EXPECT_EQ(r.elements(), m.elements());
  const auto a = tag_areas(m), b = tag_areas(r);
  for (const auto& [tag, area] : a) EXPECT_NEAR(b.at(tag), area, 1e-12 * (area + 1e-9));
  fs::remove(path);
}

TEST(SolidGmsh, FileWithoutSymmetryGroupIsRefused) {
  Mesh m = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.5e-3);
  for (auto& f : m.faces)
    if (f.tag == FaceTag::symmetry_y) f.tag = FaceTag::wetted;
  const auto path = temp_file("nosym.msh");
  write_msh(m, path);
  EXPECT_THAT(error_of(path, Geometry::three_d), testing::HasSubstr("'symmetry_y' is missing"));
  Mesh a = axisymmetric_rectangle(2e-3, 1e-3, 4, 2);
  for (auto& f : a.faces)
    if (f.tag == FaceTag::axis) f.tag = FaceTag::lateral;
  write_msh(a, path);
  EXPECT_THAT(error_of(path, Geometry::axisymmetric), testing::HasSubstr("'axis' is missing"));
  fs::remove(path);
}

// Issue 18: Gmsh promises no orientation; an inverted element is reoriented and counted, a
// degenerate one refused.
TEST(SolidGmsh, InvertedElementIsReorientedDegenerateAndMissingAreRefused) {
  Mesh m = axisymmetric_rectangle(2e-3, 1e-3, 4, 2);
  const double measure = total_measure(m);
  std::swap(m.connectivity[3 * 5 + 1], m.connectivity[3 * 5 + 2]);
  const auto path = temp_file("inverted.msh");
  write_msh(m, path);
  const Mesh r = read_msh(path, Geometry::axisymmetric);
  EXPECT_EQ(r.reoriented, 1u);
  EXPECT_NEAR(total_measure(r), measure, 1e-12 * measure);
  m.connectivity[3 * 5 + 2] = m.connectivity[3 * 5 + 1];
  write_msh(m, path);
  EXPECT_THAT(error_of(path, Geometry::axisymmetric), testing::HasSubstr("degenerate"));
  EXPECT_THAT(error_of(temp_file("absent.msh"), Geometry::three_d),
              testing::HasSubstr("cannot open"));
  fs::remove(path);
}

// Issue 19: a mesh file that vanished before the run reads it is an I/O error (exit 3).
TEST(SolidGmsh, VanishedFileIsAnIOError) {
  EXPECT_THROW(read_msh(temp_file("vanished.msh"), Geometry::three_d), IOError);
}

// Issue 18: the slice written with every tetrahedron inverted (as a mirrored drawing gives) reads
// back reoriented and steps exactly as the file written as it is.
TEST(SolidGmsh, AnInvertedMeshStepsAsTheOriginal) {
  Mesh m = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.5e-3);
  const auto straight = temp_file("straight.msh"), inverted = temp_file("all_inverted.msh");
  write_msh(m, straight);
  for (std::size_t e = 0; e < m.elements(); ++e)
    std::swap(m.connectivity[4 * e + 2], m.connectivity[4 * e + 3]);
  write_msh(m, inverted);
  const Mesh a = read_msh(straight, Geometry::three_d), b = read_msh(inverted, Geometry::three_d);
  EXPECT_EQ(a.reoriented, 0u);
  EXPECT_EQ(b.reoriented, b.elements());
  SolidOptions o;
  o.damage.regularization.type = Regularization::local;
  SolidModel sa(a, o), sb(b, o);
  sa.set_uniform_pressure("proximal", 30e6);
  sb.set_uniform_pressure("proximal", 30e6);
  for (int i = 0; i < 20; ++i) {
    sa.step(sa.stable_dt());
    sb.step(sb.stable_dt());
  }
  EXPECT_EQ(sa.positions(), sb.positions());
  EXPECT_EQ(sa.peak_sigma1().value, sb.peak_sigma1().value);
  fs::remove(straight);
  fs::remove(inverted);
}
