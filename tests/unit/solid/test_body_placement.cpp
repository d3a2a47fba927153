// The built-in cylinder as slice, half and whole body (mirror images of the slice), its volume
// and tags; the body's placement (offset, rotation) and its refusal across a symmetry plane.
#include "core/error.hpp"
#include "diagnostics/body_shadow.hpp"
#include "solid/body_placement.hpp"
#include "solid/gmsh_io.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"
#include "support/sphere_geo.hpp"
#include "support/temp_dir.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

constexpr SymmetryPlanes slice{true, true}, half{false, true}, whole{false, false};

std::size_t tagged(const Mesh& m, FaceTag t) {
  std::size_t n = 0;
  for (const auto& f : m.faces) n += f.tag == t;
  return n;
}

double volume(const Mesh& m) {
  double v = 0;
  for (std::size_t e = 0; e < m.elements(); ++e) v += signed_measure(m, e);
  return v;
}

SolidOptions cylinder(SymmetryPlanes planes, Vec3 offset = {}) {
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3, o.h = 0.4e-3;
  o.body.symmetry = planes;
  o.body.offset = offset;
  o.damage.regularization.type = Regularization::local;
  return o;
}

std::string error_of(const SolidOptions& o, Geometry g = Geometry::three_d) {
  try {
    SolidModel model(o, g);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(BodyPlacement, TheCylinderIsMeshedAsSliceHalfOrWhole) {
  const Mesh s = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3, slice);
  const Mesh h = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3, half);
  const Mesh w = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3, whole);
  EXPECT_EQ(h.elements(), 2 * s.elements());
  EXPECT_EQ(w.elements(), 4 * s.elements());
  EXPECT_NO_THROW(check_elements(w, "whole cylinder")); // mirrored elements reoriented
  EXPECT_NEAR(volume(h), 2 * volume(s), 1e-12 * volume(s));
  EXPECT_NEAR(volume(w), 4 * volume(s), 1e-12 * volume(s));
  EXPECT_GT(tagged(s, FaceTag::symmetry_y), 0u);
  EXPECT_EQ(tagged(h, FaceTag::symmetry_y), 0u);
  EXPECT_EQ(tagged(h, FaceTag::symmetry_z), 2 * tagged(s, FaceTag::symmetry_z));
  EXPECT_EQ(tagged(w, FaceTag::symmetry_y) + tagged(w, FaceTag::symmetry_z), 0u);
  EXPECT_EQ(tagged(w, FaceTag::lateral), 4 * tagged(s, FaceTag::lateral));
  // Every model reports the whole body: 2 per symmetry plane.
  const double V = SolidModel(cylinder(slice), Geometry::three_d).volume();
  EXPECT_NEAR(SolidModel(cylinder(half), Geometry::three_d).volume(), V, 1e-12 * V);
  EXPECT_NEAR(SolidModel(cylinder(whole), Geometry::three_d).volume(), V, 1e-12 * V);
  // The energy's shadow: the same disc from the slice and from the whole body.
  const auto profile = waveform::RadialProfile::lithotripter_focal;
  const double a = diagnostics::shadow_weighted_area(s, profile);
  EXPECT_NEAR(diagnostics::shadow_weighted_area(w, profile), a, 1e-9 * a);
  EXPECT_NEAR(diagnostics::shadow_weighted_area(h, profile), a, 1e-9 * a);
}

TEST(BodyPlacement, OffsetAndRotationMoveTheNodes) {
  Mesh m;
  m.nodes = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  BodyOptions b;
  b.rotate = {{0.0, 0.0, 2.0}, 90.0};
  b.offset = {0.5, 0.0, 0.0};
  place_body(m, b);
  EXPECT_NEAR(m.nodes[0][0], 0.5, 1e-15);
  EXPECT_NEAR(m.nodes[0][1], 1.0, 1e-15);
  EXPECT_NEAR(m.nodes[1][0], -0.5, 1e-15);
  EXPECT_NEAR(m.nodes[1][1], 0.0, 1e-15);
  // A placed model keeps its volume and orientation; its box is the body box's.
  SolidOptions o = cylinder(half, {1e-3, 2e-3, 0.0});
  o.body.rotate = {{0.0, 0.0, 1.0}, 30.0};
  const SolidModel model(o, Geometry::three_d);
  const double V = std::numbers::pi * 1e-6 * 2e-3;
  EXPECT_NEAR(model.volume(), V, 0.05 * V);
  const Box3 box = bounding_box(model.mesh()), expected = body_box(o.body, Geometry::three_d);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(box.lo[i], expected.lo[i], 0.02e-3) << i;
    EXPECT_NEAR(box.hi[i], expected.hi[i], 0.02e-3) << i;
  }
}

TEST(BodyPlacement, ABodyAcrossADeclaredPlaneIsRefused) {
  // Off its plane y = 0 the slice's cut face would be wetted by nothing: refused.
  std::string e = error_of(cylinder(slice, {0.0, 1e-3, 0.0}));
  EXPECT_NE(e.find("'symmetry_y' is not on its plane y = 0"), std::string::npos) << e;
  e = error_of(cylinder(half, {0.0, 0.0, 1e-3}));
  EXPECT_NE(e.find("symmetry_z"), std::string::npos) << e;
  SolidOptions tilted = cylinder(half);
  tilted.body.rotate = {{0.0, 1.0, 0.0}, 20.0};
  e = error_of(tilted);
  EXPECT_NE(e.find("crosses the symmetry plane z = 0"), std::string::npos) << e;
  e = error_of(cylinder(slice, {0.0, 1e-3, 0.0}), Geometry::axisymmetric);
  EXPECT_NE(e.find("solid.body.offset"), std::string::npos) << e;
  EXPECT_NE(e.find("expected [dx, 0, 0]"), std::string::npos) << e;
}

TEST(BodyPlacement, AGmshBodyHasTheGroupsOfTheDeclaredPlanesOnly) {
  const auto dir = test::scratch_dir("body_placement");
  std::filesystem::create_directories(dir);
  const auto whole_geo = dir / "sphere.geo", slice_geo = dir / "slice.geo";
  test::write_whole_sphere_geo(whole_geo, 1e-3);
  test::write_sphere_slice_geo(slice_geo, 1e-3);
  const Mesh w = read_msh(whole_geo, Geometry::three_d, 0.4e-3, whole);
  EXPECT_GT(w.elements(), 0u);
  const double R = 1e-3, V = 4.0 / 3.0 * std::numbers::pi * R * R * R;
  EXPECT_NEAR(volume(w), V, 0.1 * V);
  auto refused = [](const std::filesystem::path& p, SymmetryPlanes s) {
    try {
      read_msh(p, Geometry::three_d, 0.4e-3, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refused(whole_geo, slice).find("'symmetry_y' is missing"), std::string::npos);
  EXPECT_NE(refused(slice_geo, whole).find("does not have (fluid.grid.symmetry: [])"),
            std::string::npos);
  // Its box without meshing (Gmsh's bounding box of the geometry).
  const auto box = file_bounding_box(whole_geo);
  EXPECT_NEAR(box[0][1], -R, 0.01 * R);
  EXPECT_NEAR(box[1][0], 2 * R, 0.01 * R);
}
