// 3D domains with a chosen set of symmetry planes (fluid.grid.symmetry): the centred cylinder of
// cases/validation-3d.yaml at h = 0.5 mm in the slice [y, z], the half [z] and the full []
// domains (whose grids and meshes are the slice's mirror images) gives the same fracture and
// fields; a cylinder offset in y in the half domain loads the water unsymmetrically. Cheap: the
// grid's sides at 7 mm (the body's radius is 4.7 mm; the refined box's 5.5 mm are 11 cells, so
// the cells of the half and full grids mirror the slice's), one slice run for both comparisons, the
// end just past the first erosion.
#include "coupling/staggered.hpp"
#include "diagnostics/solid_diagnostics.hpp"
#include "io/case.hpp"
#include "support/incident.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace shockfrac;

namespace {

struct DomainRun {
  std::size_t elements = 0, eroded = 0;
  double volume = 0, D_avg = 0, peak = 0, first_time = -1, solid_dt = 0, fluid_energy = 0;
  double peak_before = 0;       // sigma_1 peak before the first erosion, Pa
  std::vector<Vec3> first_step; // where the elements of the first erosion step were
  Vec3 peak_at{};
  double asymmetry = 0; // max |p(x, y, z) - p(x, -y, z)| / max |p - p0| over the fluid cells
};

std::vector<std::string> coarse(std::vector<std::string> more) {
  std::vector<std::string> o{"solid.h=0.5 mm", "fluid.grid.h=0.5 mm", "time.end=7 us",
                             "output.every=8 us", "output.probes=[]"};
  o.insert(o.end(), more.begin(), more.end());
  return o;
}

// The grid box of validation-3d across y = 0 and/or z = 0 where `planes` has no plane there.
std::vector<std::string> grid_for(const std::string& planes) {
  const bool y = planes.find('y') != std::string::npos, z = planes.find('z') != std::string::npos;
  const std::string ylo = y ? "0 mm" : "-7 mm", zlo = z ? "0 mm" : "-7 mm";
  const std::string ry = y ? "0 mm" : "-5.5 mm", rz = z ? "0 mm" : "-5.5 mm";
  return {"fluid.grid.symmetry=" + planes, "fluid.grid.min=[-20 mm, " + ylo + ", " + zlo + "]",
          "fluid.grid.max=[14 mm, 7 mm, 7 mm]",
          "fluid.grid.refine.min=[-18 mm, " + ry + ", " + rz + "]",
          "fluid.grid.refine.max=[11 mm, 5.5 mm, 5.5 mm]"};
}

DomainRun run(const std::vector<std::string>& overrides) {
  const io::CaseOptions o = io::load_case(
      std::filesystem::path(SHOCKFRAC_SOURCE_DIR) / "cases/validation-3d.yaml", overrides);
  fluid::FluidSolver fluid(o.fluid, test::incident(o.fluid, *o.shock));
  solid::SolidModel solid(*o.solid, o.geometry);
  coupling::StaggeredIntegrator step(fluid, solid, o.coupling);
  while (step.time() < o.time.end * (1 - 1e-12))
    step.step(std::min(step.stable_dt(), o.time.end - step.time()));
  DomainRun r;
  r.elements = solid.elements();
  r.eroded = solid.eroded_count();
  r.volume = solid.volume();
  r.D_avg = diagnostics::damage_average(solid);
  r.peak = solid.peak_sigma1().value;
  r.peak_at = solid.peak_sigma1().position;
  r.solid_dt = solid.stable_dt();
  r.fluid_energy = fluid.totals().energy;
  if (const auto& p = solid.peak_sigma1_before_fracture()) r.peak_before = p->value;
  if (!solid.erosion_events().empty()) {
    r.first_time = solid.erosion_events().front().time;
    for (const auto& e : solid.erosion_events())
      if (e.time == r.first_time) r.first_step.push_back(e.position);
  }
  // Mirror pairs across y = 0 of a grid symmetric in y (the half domain's).
  const auto& g = fluid.grid();
  const auto n = g.cells_per_axis(), gh = g.ghosts();
  double diff = 0, scale = 0;
  for (int k = gh[2]; k < gh[2] + n[2]; ++k)
    for (int j = gh[1]; j < gh[1] + n[1] / 2; ++j)
      for (int i = gh[0]; i < gh[0] + n[0]; ++i) {
        const std::size_t a = g.index(i, j, k), b = g.index(i, 2 * gh[1] + n[1] - 1 - j, k);
        if (!fluid.active()[a] || !fluid.active()[b]) continue;
        const double pa = fluid.cell_state(a).p, pb = fluid.cell_state(b).p;
        diff = std::max(diff, std::abs(pa - pb));
        scale = std::max(scale, std::abs(pa - o.fluid.ambient.p));
      }
  r.asymmetry = scale > 0 ? diff / scale : 0;
  return r;
}

// |y| and |z|: the full domain's first element may be any mirror image of the slice's.
Vec3 folded(Vec3 x) {
  return {x[0], std::abs(x[1]), std::abs(x[2])};
}

// The whole body and domain from the slice's mirror images: the same fields until the first
// erosion (measured: the peak sigma_1 before it within 1e-14 of the slice's; the fluid's energy at
// the end, after the erosions, within 7e-11), which comes in the same solid step at the mirror
// image of an element the slice erodes in that step (elements that reach D_c in one step erode in
// mesh order, and after that the order of the sums differs). Until session 9 the peaks differed by
// 2e-5 (half) and 3.5e-5 (full): the slice's Gauss points near y = 0 and z = 0 averaged the
// interface stars of their own side only; the stars' mirror images (coupling/star_mirrors.hpp)
// closed the gap.
void expect_same_fracture(const DomainRun& slice, const DomainRun& r, int copies) {
  ASSERT_GT(slice.eroded, 0u) << "the coarse slice fractures before 7 us";
  EXPECT_EQ(r.elements, std::size_t(copies) * slice.elements);
  // Volumes and energies are of the whole body and domain (x 2 per symmetry plane).
  EXPECT_NEAR(r.volume, slice.volume, 1e-12 * slice.volume);
  EXPECT_NEAR(r.fluid_energy, slice.fluid_energy, 1e-9 * std::abs(slice.fluid_energy));
  EXPECT_NEAR(r.peak_before, slice.peak_before, 1e-11 * slice.peak_before);
  EXPECT_NEAR(r.D_avg, slice.D_avg, 0.05 * slice.D_avg);
  ASSERT_GE(r.first_time, 0.0);
  EXPECT_NEAR(r.first_time, slice.first_time, slice.solid_dt) << "within one solid step";
  double nearest = 1.0;
  for (const Vec3& x : slice.first_step) {
    const Vec3 a = folded(r.first_step.front()), b = folded(x);
    nearest = std::min(nearest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
  }
  EXPECT_LT(nearest, 0.5e-3) << "within one element";
  const double ratio = double(r.eroded) / double(copies * slice.eroded);
  EXPECT_NEAR(ratio, 1.0, 0.25) << r.eroded << " against " << slice.eroded << " x " << copies;
}

} // namespace

TEST(SymmetryDomains, TheHalfAndFullDomainsGiveTheSlicesFracture) {
  const DomainRun slice = run(coarse(grid_for("[y, z]")));
  const DomainRun half = run(coarse(grid_for("[z]")));
  expect_same_fracture(slice, half, 2);
  EXPECT_LT(half.asymmetry, 1e-9) << "the centred body's half domain is symmetric about y = 0";
  expect_same_fracture(slice, run(coarse(grid_for("[]"))), 4);
}

TEST(SymmetryDomains, AnOffAxisCylinderLoadsTheWaterUnsymmetrically) {
  // 2 mm off the axis in y in the half domain: the wave's g(r) and the body break the mirror.
  auto o = coarse(grid_for("[z]"));
  o.push_back("time.end=4 us");
  o.push_back("solid.body.offset=[0 mm, 2 mm, 0 mm]");
  o.push_back("solid.body.diameter=7 mm");
  const DomainRun off = run(o);
  EXPECT_GT(off.asymmetry, 0.05);
  EXPECT_GT(off.peak, 0.0);
  EXPECT_GT(off.peak_at[1], 2e-3 - 3.5e-3 - 1e-9);
}
