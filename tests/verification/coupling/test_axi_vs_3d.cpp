// Coupled axisymmetric against the coupled 3D 90-degree slice (physics.md 2.1, issue 5): the same
// small cylinder under the same planar incident pulse gives the same sigma_1 history on the axis.
// Damage is off; the window ends before the scattered waves come back from the far field.
#include "coupling/staggered.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/case.hpp"
#include "solid/solid_model.hpp"
#include "support/incident.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace shockfrac;

namespace {

constexpr double L = 4e-3, d = 4e-3; // m: the cylinder
constexpr double x_probe = 0.5 * L;  // m: axis point of the comparison
constexpr double t_sample = 0.05e-6; // s between samples
constexpr double t_end = 3.0e-6;     // s: P wave, distal reflection and lateral releases

// A smooth 20 MPa pulse (Eq. 22 with beta = 2: p ~ (1 - t/T)^2 ends smoothly at T = 1.5 us),
// planar, its front 0.3 mm before the proximal face; non-reflecting far field.
std::string case_yaml(bool three_d, double h_fluid, double h_solid) {
  const std::string lo = three_d ? "[-4 mm, 0 mm, 0 mm]" : "[-4 mm, 0 mm]";
  const std::string hi = three_d ? "[8 mm, 5 mm, 5 mm]" : "[8 mm, 5 mm]";
  const std::string rlo = three_d ? "[-3 mm, 0 mm, 0 mm]" : "[-3 mm, 0 mm]";
  const std::string rhi = three_d ? "[4.6 mm, 2.6 mm, 2.6 mm]" : "[4.6 mm, 2.6 mm]";
  return fmt::format(R"(
name: axi-vs-3d
geometry: {}
time: {{end: 3 us, cfl: 0.5}}
fluid:
  grid: {{min: {}, max: {}, h: {} mm, refine: {{min: {}, max: {}}}, stretch: 1.15}}
solid:
  body: {{shape: cylinder, length: 4 mm, diameter: 4 mm}}
  h: {} mm
  damage: {{model: none}}
shock:
  waveform: {{alpha: 1.0, beta: 2.0, t1: 0.15, duration: 2 us, p_max: 20 MPa}}
  front: -0.3 mm
  radial_profile: none
)",
                     three_d ? "3d" : "axisymmetric", lo, hi, h_fluid * 1e3, rlo, rhi,
                     h_solid * 1e3);
}

struct History {
  std::vector<double> sigma1, sigma_xx; // Pa, ball averages at t = k t_sample, k = 1..
  std::size_t elements = 0, cells = 0;
  double seconds = 0;
};

/// Runs the coupled case and samples the volume averages of sigma_1 and sigma_xx over the
/// elements whose centroids lie within `radius` of the axis point (constant-strain tetrahedra are
/// noisy element by element; the same ball in both geometries).
History run(bool three_d, double h_fluid, double h_solid, double radius) {
  const auto start = std::chrono::steady_clock::now();
  const io::CaseOptions o = io::parse_case(case_yaml(three_d, h_fluid, h_solid), "axi-vs-3d.yaml");
  fluid::FluidSolver fluid(o.fluid, test::incident(o.fluid, *o.shock));
  solid::SolidModel solid(*o.solid, o.geometry);
  coupling::StaggeredIntegrator integrator(fluid, solid, {});
  std::vector<std::size_t> near;
  for (std::size_t e = 0; e < solid.elements(); ++e) {
    const auto c = solid.centroid(e);
    if (std::hypot(c[0] - x_probe, std::hypot(c[1], c[2])) < radius) near.push_back(e);
  }
  EXPECT_GT(near.size(), 5u);
  History h;
  h.elements = solid.elements();
  h.cells = fluid.active_cells();
  const int samples = static_cast<int>(std::lround(t_end / t_sample));
  for (int k = 1; k <= samples; ++k) {
    const double t_next = k * t_sample;
    // Equal steps to the sample time: a sliver step before a full one excites the staggered
    // load extrapolation (see the report of issue 5).
    const double span = t_next - integrator.time();
    const int n = static_cast<int>(std::ceil(span / integrator.stable_dt() - 1e-9));
    for (int i = 0; i < n; ++i) integrator.step(span / n);
    double s1 = 0, sxx = 0, v = 0;
    for (auto e : near) {
      const double w = solid.element_volume(e);
      s1 += w * solid.sigma1(e), sxx += w * solid.stress(e)[0], v += w;
    }
    h.sigma1.push_back(s1 / v);
    h.sigma_xx.push_back(sxx / v);
  }
  h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return h;
}

struct Difference {
  double peak = 0, max_diff = 0; // Pa
  double relative() const { return max_diff / peak; }
};

/// Largest |a - b| and |a| over the samples up to t_max (s).
Difference difference(const std::vector<double>& a, const std::vector<double>& b, double t_max) {
  Difference r;
  for (std::size_t k = 0; k < a.size() && (k + 1) * t_sample <= t_max + 1e-12; ++k) {
    r.peak = std::max(r.peak, std::abs(a[k]));
    r.max_diff = std::max(r.max_diff, std::abs(a[k] - b[k]));
  }
  return r;
}

// The early window: the incident P wave, its distal reflection back at the probe and that
// wave's first release from the lateral surface, t_hit + 1.5 L / C_L + (d / 2) / C_L = 2.14 us.
// The whole window adds the tensile peak (focusing of lateral releases on the axis).
void compare(double h_fluid, double h_solid, double radius, double bound_early, double bound_all) {
  const History axi = run(false, h_fluid, h_solid, radius);
  const History slice = run(true, h_fluid, h_solid, radius);
  if (std::getenv("SHOCKFRAC_DUMP"))
    for (std::size_t k = 0; k < axi.sigma1.size(); ++k)
      std::printf("%.3f %.3f %.3f %.3f %.3f\n", (k + 1) * t_sample * 1e6, axi.sigma1[k] * 1e-6,
                  slice.sigma1[k] * 1e-6, axi.sigma_xx[k] * 1e-6, slice.sigma_xx[k] * 1e-6);
  const double C_L = 4142.7, t_hit = 0.3e-3 / 1449.06;
  const double t_early = t_hit + 1.5 * L / C_L + 0.5 * d / C_L;
  const Difference s1 = difference(axi.sigma1, slice.sigma1, t_early);
  const Difference xx = difference(axi.sigma_xx, slice.sigma_xx, t_early);
  const Difference s1_all = difference(axi.sigma1, slice.sigma1, t_end);
  std::printf("[ coupled ] axi (%zu elements, %zu cells, %.1f s) vs 3D slice (%zu tets, %zu cells, "
              "%.1f s), h = %.2f / %.2f mm, ball %.2f mm at x = %.1f mm on the axis:\n"
              "            to t = %.2f us: sigma_1 peak %.2f MPa, max difference %.2f %%; sigma_xx "
              "peak %.2f MPa, max difference %.2f %%\n"
              "            to t = %.2f us: sigma_1 peak %.2f MPa, max difference %.2f %%\n",
              axi.elements, axi.cells, axi.seconds, slice.elements, slice.cells, slice.seconds,
              h_fluid * 1e3, h_solid * 1e3, radius * 1e3, x_probe * 1e3, t_early * 1e6,
              s1.peak * 1e-6, 100 * s1.relative(), xx.peak * 1e-6, 100 * xx.relative(), t_end * 1e6,
              s1_all.peak * 1e-6, 100 * s1_all.relative());
  // The transmitted wave is about 1.7 x 20 MPa, less the lateral release at the probe: a broken
  // coupling (no load, or a doubled one) fails here before the comparison.
  EXPECT_GT(xx.peak, 20e6);
  EXPECT_LT(xx.peak, 40e6);
  EXPECT_GT(s1.peak, 5e6);
  EXPECT_LT(s1.relative(), bound_early);
  EXPECT_LT(xx.relative(), bound_early);
  EXPECT_LT(s1_all.relative(), bound_all);
}

} // namespace

// Full window: 1.6 % at h = 0.2 mm. It was 8.3 % (and 8.7 % at h = 0.1 mm) while the far field
// took its incoming invariant from the ambient at rest: the lateral sides (r = 5 mm; y, z = 5 mm)
// answered the planar pulse running along them with a rarefaction, converging on the axis in
// axisymmetry and planar in 3D, that deepened the tensile peak by 4-5 MPa near the body.
TEST(CoupledAxiVs3D, Sigma1HistoryOnTheAxisCoarse) {
  compare(0.2e-3, 0.2e-3, 0.6e-3, 0.05, 0.05);
}

// The finer pair (20 s): full window 0.6 %.
TEST(CoupledAxiVs3D, DISABLED_Sigma1HistoryOnTheAxisFine) {
  compare(0.1e-3, 0.1e-3, 0.4e-3, 0.05, 0.05);
}
