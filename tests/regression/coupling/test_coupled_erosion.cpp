// The embedded boundary through a coupled erosion (physics.md 3.2, docs/model.md 7.2.5): the
// eroding coarse validation run (tests/support/eroding_run.hpp's case and overrides) stepped
// here through fluid, solid and StaggeredIntegrator, checking after every step that erodes: the
// wetted surface and its loads are rebuilt, swept cells hold admissible states, the cells the
// intersector keeps inactive are exactly the fluid's inactive ones, nothing closes before the
// first erosion, and min_gap_cells = 1 closes a subset of what 4 closes on the same surface.
#include "coupling/solver_adapters.hpp"
#include "coupling/staggered.hpp"
#include "io/case.hpp"
#include "support/eroding_run.hpp"
#include "support/incident.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <vector>

using namespace shockfrac;

namespace {

struct ErosionStats {
  std::size_t eroded = 0, erosion_steps = 0, rebuilt = 0, swept = 0, closed_max = 0;
};

// The run of `case_file` with min_gap_cells = min_gap; gtest assertions inside.
ErosionStats eroding_run(const std::string& case_file, const std::vector<std::string>& overrides,
                         int min_gap, bool crack_reaches_the_water = true) {
  ErosionStats st;
  const io::CaseOptions o =
      io::load_case(std::filesystem::path(SHOCKFRAC_SOURCE_DIR) / case_file, overrides);
  fluid::FluidSolver fluid(o.fluid, test::incident(o.fluid, *o.shock));
  solid::SolidModel solid(*o.solid, o.geometry);
  coupling::StaggeredIntegrator run(
      fluid, solid, {coupling::InterfaceOrder::second, o.coupling.research_fraction, min_gap});
  const double p_inf = fluid.eos().p_inf;
  std::size_t faces = solid.wetted_faces().size();
  while (run.time() < o.time.end * (1 - 1e-12)) {
    const std::vector<std::uint8_t> before(fluid.active().begin(), fluid.active().end());
    run.step(std::min(run.stable_dt(), o.time.end - run.time()));
    const auto& x = run.intersector();
    EXPECT_EQ(fluid.active_cells(), fluid.cells() - x.inactive_cells()) << "t " << run.time();
    if (solid.eroded_count() == 0) {
      EXPECT_EQ(x.closed_cells(), 0u) << "an intact body closes no cell";
      continue;
    }
    // Swept cells (inactive before the step, fluid after it): admissible states.
    for (std::size_t c = 0; c < before.size(); ++c) {
      if (before[c] || !fluid.active()[c]) continue;
      const fluid::Primitive q = fluid.cell_state(c);
      EXPECT_TRUE(std::isfinite(q.rho) && std::isfinite(q.p) && q.rho > 0 && q.p + p_inf > 0)
          << "swept cell " << c << " at t " << run.time();
      ++st.swept;
    }
    if (solid.eroded_count() == st.eroded) continue;
    // This step eroded: the wetted faces, their Gauss points and the loads are rebuilt.
    st.eroded = solid.eroded_count();
    ++st.erosion_steps;
    st.rebuilt += solid.wetted_faces().size() != faces ? 1 : 0;
    faces = solid.wetted_faces().size();
    EXPECT_EQ(run.loads().size(), solid.gauss_points());
    for (double p : run.loads()) EXPECT_TRUE(std::isfinite(p));
    // min_gap_cells on the current surface: m = 1 closes a subset of what m = 4 closes, and m = 4
    // keeps inactive every cell the body covers.
    const auto s = coupling::make_surface(solid, solid.displacements(), solid.velocities());
    coupling::Intersector m1(coupling::make_lattice(fluid.grid()), 0.25, 1),
        m4(coupling::make_lattice(fluid.grid()), 0.25, 4);
    m1.search(s.surface);
    m4.search(s.surface);
    for (std::size_t c = 0; c < m1.active().size(); ++c)
      if (!m1.active()[c] && m4.active()[c])
        ADD_FAILURE() << "cell " << c << ": closed by 1, not 4";
    EXPECT_LE(m1.closed_cells(), m4.closed_cells());
    EXPECT_EQ(m1.inactive_cells() - m1.closed_cells(), m4.inactive_cells() - m4.closed_cells());
    st.closed_max = std::max(st.closed_max, x.closed_cells());
  }
  std::printf("[ coupled ] %s erosion, min_gap_cells %d: %zu elements in %zu steps, wetted faces "
              "rebuilt %zu times, %zu swept cells, closed cells up to %zu\n",
              case_file.c_str(), min_gap, st.eroded, st.erosion_steps, st.rebuilt, st.swept,
              st.closed_max);
  EXPECT_GT(st.eroded, 20u);
  if (crack_reaches_the_water) {
    EXPECT_GT(st.rebuilt, 0u);
  }
  return st;
}

const std::string axisymmetric_case = "cases/validation-coarse.yaml";

} // namespace

// The default: the crack's narrow gaps stay closed (dry) and no cell is swept.
TEST(CoupledErosion, NarrowCracksStayClosedWithMinGapFour) {
  const ErosionStats st = eroding_run(axisymmetric_case, test::eroding_run_overrides(), 4);
  EXPECT_GT(st.closed_max, 0u);
}

// m = 1 closes only sealed pockets: the crack opens to the water, its cells are swept in.
TEST(CoupledErosion, CracksFillWithMinGapOne) {
  const ErosionStats st = eroding_run(axisymmetric_case, test::eroding_run_overrides(), 1);
  EXPECT_GT(st.swept, 0u);
}

// The 3D slice at solid and fluid h = 0.5 mm (first erosion near 7.1 us; about 110 elements by
// 8 us): the step-by-step checks in 3D, symmetry planes included. At this resolution the crack
// stays inside the body up to 10 us (an interior cavity is not wetted: no face rebuilt, no cell
// swept or closed), so the rebuild and the swept cells are covered by the axisymmetric runs.
TEST(CoupledErosion, ThreeDimensionalSliceErodes) {
  eroding_run("cases/validation-3d.yaml",
              {"solid.h=0.5 mm", "fluid.grid.h=0.5 mm", "time.end=8 us", "output.every=8 us",
               "output.probes=[]"},
              4, false);
}
