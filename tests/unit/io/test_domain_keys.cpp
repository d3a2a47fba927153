// fluid.grid.symmetry, solid.body.offset and solid.body.rotate: read, written back in the
// resolved case, and refused with the key, the value and what was expected.
#include "core/error.hpp"
#include "io/case.hpp"
#include "run/case_warnings.hpp"
#include "support/case_error.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using test::contains;

namespace {

io::CaseOptions validation_3d(std::vector<std::string> set) {
  return io::load_case(std::filesystem::path(SHOCKFRAC_SOURCE_DIR) / "cases/validation-3d.yaml",
                       set);
}

std::string error_of(std::vector<std::string> set) {
  try {
    const auto c = validation_3d(set);
    run::refuse_impossible_case(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(DomainKeys, SymmetrySetsAndTheirDefaultBoxes) {
  EXPECT_EQ(validation_3d({}).fluid.grid.symmetry, (SymmetryPlanes{true, true}));
  const auto half =
      validation_3d({"fluid.grid.symmetry=[z]", "fluid.grid.min=[-20 mm, -9 mm, 0 mm]",
                     "fluid.grid.refine.min=[-18 mm, -5.2 mm, 0 mm]"});
  EXPECT_EQ(half.fluid.grid.symmetry, (SymmetryPlanes{false, true}));
  EXPECT_EQ(half.solid->body.symmetry, half.fluid.grid.symmetry);
  // The resolved case reads back to the same planes and placement.
  const auto placed =
      validation_3d({"fluid.grid.symmetry=[]", "fluid.grid.min=[-20 mm, -9 mm, -9 mm]",
                     "fluid.grid.refine.min=[-18 mm, -5.2 mm, -5.2 mm]",
                     "solid.body.offset=[0 mm, 0.5 mm, -0.5 mm]",
                     "solid.body.rotate={axis: [0, 0, 1], angle: 10}"});
  const auto again = io::parse_case(io::resolved_case_yaml(placed), "resolved.yaml");
  EXPECT_EQ(again.fluid.grid.symmetry, (SymmetryPlanes{false, false}));
  EXPECT_EQ(again.solid->body.offset, placed.solid->body.offset);
  EXPECT_EQ(again.solid->body.rotate.angle, 10.0);
  EXPECT_EQ(again.solid->body.rotate.axis, (Vec3{0, 0, 1}));
  // Without a grid box given, the default box spans the axis where there is no plane.
  const std::string full_case = "geometry: 3d\nfluid: {grid: {symmetry: []}}\n";
  const auto full = io::parse_case(full_case, "case.yaml");
  EXPECT_EQ(full.fluid.grid.min[1], -full.fluid.grid.max[1]);
  EXPECT_EQ(full.fluid.grid.refine_min[2], -full.fluid.grid.refine_max[2]);
}

TEST(DomainKeys, BadValuesNameTheKeyTheValueAndWhatWasExpected) {
  std::string e = error_of({"fluid.grid.symmetry=[x]"});
  EXPECT_TRUE(contains(e, "fluid.grid.symmetry") && contains(e, "'x'") && contains(e, "[z]")) << e;
  e = error_of({"fluid.grid.symmetry=[z, z]"});
  EXPECT_TRUE(contains(e, "each at most once")) << e;
  e = error_of({"fluid.grid.min=[-20 mm, -3 mm, 0 mm]"});
  EXPECT_TRUE(contains(e, "fluid.grid.min") && contains(e, "lower y bound must be 0") &&
              contains(e, "-0.003"))
      << e;
  e = error_of({"fluid.grid.symmetry=[z]", "fluid.grid.refine.min=[-18 mm, 0 mm, 0 mm]"});
  EXPECT_TRUE(contains(e, "fluid.grid.min") && contains(e, "must hold y = 0")) << e;
  e = test::case_error("geometry: axisymmetric\nfluid: {grid: {symmetry: [z]}}\n");
  EXPECT_TRUE(contains(e, "fluid.grid.symmetry") && contains(e, "only the 3d geometry")) << e;
  e = error_of({"solid.body.offset=[1 mm, 2 mm]"});
  EXPECT_TRUE(contains(e, "solid.body.offset") && contains(e, "got 2 values")) << e;
  e = error_of({"solid.body.rotate={axis: [0, 0, 0], angle: 5}"});
  EXPECT_TRUE(contains(e, "solid.body.rotate.axis") && contains(e, "non-zero direction")) << e;
  e = error_of({"solid.body.rotate={axis: [0, 0, 1], angle: 5, centre: 0}"});
  EXPECT_TRUE(contains(e, "centre")) << e;
  // Placed out of the refined box (y up to 5.2 mm): refused, naming the keys.
  e = error_of({"solid.body.offset=[0 mm, 1 mm, 0 mm]"});
  EXPECT_TRUE(contains(e, "leaves the refined box") && contains(e, "solid.body.offset")) << e;
}
