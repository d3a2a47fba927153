// Owner-computes force assembly: the plan's ranges and shared nodes, and a run whose
// displacements, velocities and damage keep their bits on 1, 2 and 3 threads (tri3 and tet4,
// with elements eroding).
#include "solid/force_assembly.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/solid_model.hpp"
#include "support/solid_prestress.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using namespace shockfrac;
using namespace shockfrac::solid;

TEST(ForceAssembly, SharedNodesAreThoseOfSeveralRanges) {
  const Mesh mesh = axisymmetric_rectangle(4e-3, 2e-3, 40, 20);
  const ForceAssembly p = plan_force_assembly(mesh, 3);
  ASSERT_EQ(p.range.size(), 4u);
  EXPECT_EQ(p.range.front(), 0u);
  EXPECT_EQ(p.range.back(), mesh.elements());
  std::vector<int> ranges(mesh.nodes.size(), 0), last(mesh.nodes.size(), -1);
  for (int t = 0; t < 3; ++t)
    for (std::size_t e = p.range[t]; e < p.range[t + 1]; ++e)
      for (int a = 0; a < 3; ++a)
        if (const auto n = mesh.node(e, a); last[n] != t) last[n] = t, ++ranges[n];
  std::size_t entries = 0;
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) EXPECT_EQ(p.shared[n], ranges[n] > 1);
  for (std::size_t e = 0; e < mesh.elements(); ++e) {
    bool touches = false;
    for (int a = 0; a < 3; ++a)
      if (p.shared[mesh.node(e, a)]) touches = true, ++entries;
    EXPECT_EQ(p.slot[e] >= 0, touches);
  }
  EXPECT_GT(p.shared_ids.size(), 0u);
  EXPECT_EQ(p.entries.size(), entries);
  EXPECT_EQ(plan_force_assembly(mesh, 1).shared_ids.size(), 0u); // one range: nothing shared
}

namespace {

struct RunState {
  std::vector<double> u, v, D;
  std::size_t eroded = 0;
};

/// `steps` steps in tension up to 2 sigma_star with a fast damage law (elements erode),
/// plus a proximal load; the state after them.
RunState tension_run(Geometry g, int threads, int steps) {
  omp_set_num_threads(threads);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = g == Geometry::three_d ? 0.06e-3 : 0.012e-3;
  o.damage.regularization.type = Regularization::local;
  o.damage.alpha = 1e-5;
  SolidModel m(o, g);
  EXPECT_GE(m.elements(), 16384u); // above the parallel threshold
  test::prestress_along_x(m, o.body.length);
  RunState r;
  for (int n = 0; n < steps; ++n) {
    m.set_uniform_pressure("proximal", 30e6 * std::sin(0.2 * n));
    r.eroded += m.step(m.stable_dt()).eroded;
  }
  omp_set_num_threads(1);
  r.u.assign(m.displacements().begin(), m.displacements().end());
  r.v.assign(m.velocities().begin(), m.velocities().end());
  r.D = m.damage_history().D;
  return r;
}

void expect_same_bits(Geometry g, int steps) {
  const RunState one = tension_run(g, 1, steps);
  EXPECT_GT(one.eroded, 0u);
  for (const int threads : {2, 3}) {
    const RunState other = tension_run(g, threads, steps);
    EXPECT_EQ(other.eroded, one.eroded) << threads << " threads";
    EXPECT_TRUE(other.u == one.u) << threads << " threads";
    EXPECT_TRUE(other.v == one.v) << threads << " threads";
    EXPECT_TRUE(other.D == one.D) << threads << " threads";
  }
}

} // namespace

TEST(ForceAssembly, Tri3RunKeepsItsBitsOnAnyThreadCount) {
  expect_same_bits(Geometry::axisymmetric, 60);
}

TEST(ForceAssembly, Tet4RunKeepsItsBitsOnAnyThreadCount) {
  expect_same_bits(Geometry::three_d, 20);
}
