// Axisymmetric against the 3D slice: the same cylinder under the same proximal pulse gives the
// same sigma_1 history at an axis point (coarse meshes), within 3 % of its peak.
#include "solid/mesh_generation.hpp"
#include "solid_verification.hpp"

#include <cstdio>
#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

/// sigma_1 history, volume-averaged over the elements within `radius` of the axis point x (the
/// same ball in both models: constant-strain tetrahedra are noisy element by element).
std::vector<double> sigma1_history(SolidModel& model, double x, double radius, double dt,
                                   int samples, double P, double T) {
  std::vector<std::uint32_t> near;
  for (std::size_t e = 0; e < model.elements(); ++e) {
    const auto c = model.centroid(e);
    if (std::hypot(c[0] - x, std::hypot(c[1], c[2])) < radius)
      near.push_back(static_cast<std::uint32_t>(e));
  }
  std::vector<double> out;
  for (int k = 1; k <= samples; ++k) {
    verify::run_pressure(
        model, "proximal", [&](double t) { return verify::sin2_pulse(t, P, T); }, k * dt,
        [](const SolidModel&) {});
    double s = 0.0, v = 0.0;
    for (auto e : near)
      s += model.element_volume(e) * model.sigma1(e), v += model.element_volume(e);
    out.push_back(s / v);
  }
  return out;
}

} // namespace

TEST(SolidAxiVs3D, Sigma1HistoryOnTheAxis) {
  const double L = 4e-3, d = 4e-3, P = 20e6, T = 1.0e-6, x = 3.2e-3;
  SolidOptions o;
  o.damage.model = DamageModel::none;
  o.body.length = L, o.body.diameter = d;
  o.h = 0.1e-3; // coarse: about 10 tetrahedra across the probe ball of radius 0.4 mm
  const double radius = 0.4e-3;
  SolidModel slice(o, Geometry::three_d);
  o.h = 0.05e-3;
  SolidModel axi(o, Geometry::axisymmetric);
  const double dt = 0.05e-6;
  const int samples = 60; // 3 us: the pulse, its distal reflection (tension) and lateral waves
  const auto a = sigma1_history(axi, x, radius, dt, samples, P, T);
  const auto b = sigma1_history(slice, x, radius, dt, samples, P, T);
  double peak = 0.0, err = 0.0;
  for (int k = 0; k < samples; ++k) peak = std::max(peak, std::abs(a[k]));
  for (int k = 0; k < samples; ++k) err = std::max(err, std::abs(a[k] - b[k]));
  std::printf("[ solid ] axisymmetric vs 3D slice (%zu tets), sigma_1 at x = %.1f mm on the axis: "
              "peak %.2f MPa, max difference %.2f %% of peak\n",
              slice.elements(), x * 1e3, peak * 1e-6, 100 * err / peak);
  EXPECT_GT(peak, 0.5 * P);
  EXPECT_LT(err / peak, 0.03);
}
