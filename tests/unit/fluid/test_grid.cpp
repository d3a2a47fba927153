// Grid: node placement (uniform, stretched, exact bounds), metrics per geometry, bad options.
#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/grid.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace shockfrac;
using namespace shockfrac::fluid;

namespace {
GridOptions box(std::vector<double> min, std::vector<double> max, double h) {
  GridOptions g;
  g.min = std::move(min);
  g.max = std::move(max);
  g.h = h;
  return g;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Grid, UniformAxisLandsOnBoundsWithSpacingAtMostH) {
  const auto n = axis_nodes(-1e-3, 2.05e-3, 0.1e-3, false, 0, 0, 1.08, 0);
  ASSERT_EQ(n.size(), 32u); // ceil(30.5) = 31 cells
  EXPECT_EQ(n.front(), -1e-3);
  EXPECT_EQ(n.back(), 2.05e-3);
  for (std::size_t i = 1; i < n.size(); ++i) {
    EXPECT_LE(n[i] - n[i - 1], 0.1e-3 * (1 + 1e-12));
    EXPECT_NEAR(n[i] - n[i - 1], 3.05e-3 / 31, 1e-15);
  }
}

TEST(Grid, StretchedAxisGrowsGeometricallyAndLandsOnBounds) {
  const double h = 0.1e-3, s = 1.1;
  const auto n = axis_nodes(-20e-3, 15e-3, h, true, -2e-3, 3e-3, s, 0);
  EXPECT_EQ(n.front(), -20e-3);
  EXPECT_EQ(n.back(), 15e-3);
  int uniform = 0;
  for (std::size_t i = 1; i < n.size(); ++i) {
    const double w = n[i] - n[i - 1];
    ASSERT_GT(w, 0.0);
    if (n[i - 1] >= -2e-3 - 1e-12 && n[i] <= 3e-3 + 1e-12) {
      EXPECT_NEAR(w, h, 1e-12);
      ++uniform;
    } else if (n[i] > 3e-3 + 1e-12 && n[i - 1] > 3e-3 + 1e-9) {
      EXPECT_NEAR(w / (n[i - 1] - n[i - 2]), s, 1e-9); // constant ratio outside the box
    }
  }
  EXPECT_EQ(uniform, 50);
  // The stretched cells are scaled down at most one cell's growth: first outer cell <= h s.
  const auto it = std::find_if(n.begin(), n.end(), [](double x) { return x > 3e-3 + 1e-12; });
  EXPECT_LE(*it - *(it - 1), h * s * (1 + 1e-12));
  EXPECT_GT(*it - *(it - 1), h);
}

TEST(Grid, AxisymmetricMetrics) {
  const Grid g(Geometry::axisymmetric, box({0, 0}, {2e-3, 1e-3}, 0.1e-3));
  const auto gh = g.ghosts();
  double volume = 0;
  const IndexBox b = g.interior();
  for (int j = b.lo[1]; j < b.hi[1]; ++j)
    for (int i = b.lo[0]; i < b.hi[0]; ++i) volume += g.volume(g.index(i, j, 0));
  EXPECT_NEAR(volume, 2e-3 * 1e-3 * 1e-3 / 2, 1e-18); // per radian: L R^2 / 2
  // Axis faces have zero area; upper radial face area r dx.
  const std::size_t axis_cell = g.index(gh[0], gh[1], 0);
  EXPECT_EQ(g.face_area(axis_cell, 1, -1), 0.0);
  EXPECT_NEAR(g.face_area(axis_cell, 1, 1), 0.1e-3 * 0.1e-3, 1e-20);
  EXPECT_NEAR(g.face_area(axis_cell, 0, -1), 0.05e-3 * 0.1e-3, 1e-20);
  EXPECT_NEAR(g.source_weight(gh[1] + 3), 1.0 / 0.35e-3, 1e-6);
  EXPECT_NEAR(g.full_domain_factor(), 2 * std::numbers::pi, 1e-15);
}

TEST(Grid, IndexingAndInactiveAxes) {
  const Grid g(Geometry::two_d, box({0, 0}, {1, 2}, 0.25));
  EXPECT_EQ(g.cells_per_axis()[0], 4);
  EXPECT_EQ(g.cells_per_axis()[1], 8);
  EXPECT_EQ(g.cells_per_axis()[2], 1);
  EXPECT_EQ(g.ghosts()[2], 0);
  const int gl = Grid::ghost_layers;
  EXPECT_EQ(g.ghosts()[0], gl);
  EXPECT_EQ(g.storage_cells(), std::size_t(4 + 2 * gl) * std::size_t(8 + 2 * gl));
  const std::size_t c = g.index(gl + 1, gl + 3, 0);
  EXPECT_EQ(g.coordinates(c), (std::array<int, 3>{gl + 1, gl + 3, 0}));
  EXPECT_NEAR(g.centre(c)[0], 0.375, 1e-15);
  EXPECT_NEAR(g.centre(c)[1], 0.875, 1e-15);
  EXPECT_EQ(g.nodes(2).size(), 1u);
  EXPECT_TRUE(g.is_interior(c));
  EXPECT_FALSE(g.is_interior(g.index(gl - 1, 5, 0)));
}

TEST(Grid, BadOptionsAreRefusedWithTheKey) {
  EXPECT_NE(error_of([] { Grid(Geometry::one_d, box({0}, {1}, 0.0)); }).find("fluid.grid.h"),
            std::string::npos);
  EXPECT_NE(error_of([] { Grid(Geometry::one_d, box({0}, {1}, -1e-3)); }).find("fluid.grid.h"),
            std::string::npos);
  EXPECT_NE(error_of([] { Grid(Geometry::one_d, box({1}, {1}, 0.1)); }).find("fluid.grid.max"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              Grid(Geometry::two_d, box({0, 2}, {1, 1}, 0.1));
            }).find("fluid.grid.max"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              Grid(Geometry::three_d, box({0, 0}, {1, 1}, 0.1));
            }).find("fluid.grid.min"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              Grid(Geometry::axisymmetric, box({0, -1}, {1, 1}, 0.1));
            }).find("radial"),
            std::string::npos);
  GridOptions s = box({0}, {1}, 0.1);
  s.stretch = 0.9;
  EXPECT_NE(error_of([&] { Grid(Geometry::one_d, s); }).find("fluid.grid.stretch"),
            std::string::npos);
}

TEST(FluidSolverOptions, UnstableCflRefused) {
  FluidOptions o;
  o.geometry = Geometry::one_d;
  o.grid = box({0}, {1e-3}, 0.1e-3);
  o.initial.type = InitialType::ambient;
  for (Integrator in : {Integrator::rk4, Integrator::ssprk3}) {
    o.scheme.integrator = in;
    o.cfl = 1.2;
    EXPECT_NE(error_of([&] { FluidSolver(o, std::nullopt); }).find("time.cfl"), std::string::npos);
    o.cfl = 0.0;
    EXPECT_NE(error_of([&] { FluidSolver(o, std::nullopt); }).find("time.cfl"), std::string::npos);
    o.cfl = 0.9;
    EXPECT_NO_THROW(FluidSolver(o, std::nullopt));
  }
  o.initial.type = InitialType::incident_shock;
  EXPECT_NE(error_of([&] { FluidSolver(o, std::nullopt); }).find("shock"), std::string::npos);
}
