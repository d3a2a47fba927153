// fluid::validate_grid, the one check of the grid's bounds: each bad value refused with its key
// (io adds the file and line; tests/unit/io/test_case.cpp).
#include "core/error.hpp"
#include "fluid/fluid_options.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;

namespace {

fluid::GridOptions box() {
  fluid::GridOptions g;
  g.min = {-2e-3, 0.0};
  g.max = {2e-3, 1e-3};
  return g;
}

// The key the grid is refused at, "" when it passes.
std::string refused_key(const fluid::GridOptions& g, Geometry geometry = Geometry::axisymmetric) {
  try {
    fluid::validate_grid(g, geometry);
  } catch (const OptionError& e) {
    return e.key();
  }
  return "";
}

} // namespace

TEST(ValidateGrid, EachBadBoundIsRefusedAtItsKey) {
  EXPECT_EQ(refused_key(box()), "");
  auto g = box();
  g.min = {0.0};
  EXPECT_EQ(refused_key(g), "fluid.grid.min");
  g = box(), g.max[0] = -3e-3;
  EXPECT_EQ(refused_key(g), "fluid.grid.max");
  g = box(), g.h = 0.0;
  EXPECT_EQ(refused_key(g), "fluid.grid.h");
  g = box(), g.stretch = 2.5;
  EXPECT_EQ(refused_key(g), "fluid.grid.stretch");
  g = box(), g.min[1] = 0.5e-3;
  EXPECT_EQ(refused_key(g), "fluid.grid.min");    // the axis
  EXPECT_EQ(refused_key(g, Geometry::two_d), ""); // planar: any lower y
  g = box(), g.refine = true, g.refine_min = {-3e-3, 0.0}, g.refine_max = {1e-3, 1e-3};
  EXPECT_EQ(refused_key(g), "fluid.grid.refine"); // outside the grid
  g.refine_min = {-1e-3};
  EXPECT_EQ(refused_key(g), "fluid.grid.refine.min");
}
