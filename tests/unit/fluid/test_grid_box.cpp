// Grid boxes (design.md 6): a box's metrics, ghosts included, are the whole grid's; probe shares
// of the boxes add up to the whole grid's sample.
#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/grid.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::fluid;

namespace {
GridOptions stretched_axisymmetric() {
  GridOptions g;
  g.min = {-4e-3, 0.0};
  g.max = {3e-3, 2e-3};
  g.h = 0.2e-3;
  g.refine = true;
  g.refine_min = {-2e-3, 0.0};
  g.refine_max = {1e-3, 1e-3};
  g.stretch = 1.1;
  return g;
}
} // namespace

TEST(GridBox, MetricsAreTheWholeGridsIncludingGhostsOnTheCut) {
  const Grid whole(Geometry::axisymmetric, stretched_axisymmetric());
  const auto n = whole.cells_per_axis();
  const GridBox box{{5, 4, 0}, {n[0] - 3, n[1], 1}};
  const Grid part(Geometry::axisymmetric, stretched_axisymmetric(), box);
  EXPECT_EQ(part.offset(), (std::array<int, 3>{5, 4, 0}));
  EXPECT_EQ(part.cells_per_axis(), (std::array<int, 3>{n[0] - 8, n[1] - 4, 1}));
  EXPECT_EQ(part.global_cells_per_axis(), n);
  for (int a = 0; a < 2; ++a)
    for (int s = 0; s < part.storage_extent()[a]; ++s) {
      const int w = s + box.lo[a]; // the same cell in the whole grid's storage
      EXPECT_EQ(part.centre(a, s), whole.centre(a, w));
      EXPECT_EQ(part.width(a, s), whole.width(a, w));
      EXPECT_EQ(part.face_weight(a, s, -1), whole.face_weight(a, w, -1));
      EXPECT_EQ(part.face_weight(a, s, 1), whole.face_weight(a, w, 1));
      EXPECT_EQ(part.volume_factors(a)[s], whole.volume_factors(a)[w]);
    }
  for (int s = 0; s < part.storage_extent()[1]; ++s)
    EXPECT_EQ(part.source_weight(s), whole.source_weight(s + box.lo[1]));
  EXPECT_EQ(part.nodes(0).front(), whole.nodes(0)[5]);
  EXPECT_EQ(part.nodes(0).back(), whole.nodes(0)[std::size_t(n[0] - 3)]);
}

TEST(GridBox, RefusesACutBoxThinnerThanTheGhostLayers) {
  const Grid whole(Geometry::axisymmetric, stretched_axisymmetric());
  const int nx = whole.cells_per_axis()[0];
  EXPECT_THROW(Grid(Geometry::axisymmetric, stretched_axisymmetric(), {{0, 0, 0}, {2, 0, 0}}),
               InputError);
  EXPECT_THROW(Grid(Geometry::axisymmetric, stretched_axisymmetric(), {{0, 0, 0}, {nx + 1, 0, 0}}),
               InputError);
  EXPECT_NO_THROW(Grid(Geometry::axisymmetric, stretched_axisymmetric(), {{0, 0, 0}, {3, 0, 0}}));
}

TEST(GridBox, ProbeSharesOfTwoBoxesAddUpToTheWholeSample) {
  FluidOptions o;
  o.geometry = Geometry::axisymmetric;
  o.grid = stretched_axisymmetric();
  o.initial.type = InitialType::ambient;
  const FluidSolver whole(o, std::nullopt);
  const int nx = whole.grid().cells_per_axis()[0], half = nx / 2;
  FluidSolver left(o, std::nullopt, {{0, 0, 0}, {half, 0, 0}});
  FluidSolver right(o, std::nullopt, {{half, 0, 0}, {nx, 0, 0}});
  // A pressure that varies along x, set on the whole grid and on both boxes.
  const auto field = [](const std::array<double, 3>& x) {
    return Primitive{1000.0, 0.0, 0.0, 0.0, 1e5 + 1e9 * x[0] + 3e8 * x[1]};
  };
  FluidSolver reference(o, std::nullopt);
  reference.set_state(field);
  left.set_state(field);
  right.set_state(field);
  // The cut between the boxes lies between the two centres bracketing x_cut.
  const double x_cut = reference.grid().global_centres(0)[std::size_t(half)] - 1e-6;
  for (const std::array<double, 3> x :
       {std::array<double, 3>{x_cut, 0.3e-3, 0.0}, std::array<double, 3>{-3.9e-3, 0.0, 0.0},
        std::array<double, 3>{2.9e-3, 1.9e-3, 0.0}}) {
    const SampleSum a = left.sample_sum(x), b = right.sample_sum(x);
    const SampleSum sum{{a.weighted.rho + b.weighted.rho, 0, 0, 0, a.weighted.p + b.weighted.p},
                        a.weight + b.weight};
    const Primitive expected = reference.sample(x);
    EXPECT_NEAR(sample_value(sum).p, expected.p, 1e-12 * std::abs(expected.p));
    EXPECT_NEAR(sample_value(sum).rho, expected.rho, 1e-12 * expected.rho);
  }
  EXPECT_GT(left.sample_sum({x_cut, 0.3e-3, 0.0}).weight, 0.0);
  EXPECT_GT(right.sample_sum({x_cut, 0.3e-3, 0.0}).weight, 0.0);
}
